"""What `braille-sim type` does with the text it is given: an empty text is refused before any
work, a byte-order mark and zero-width characters are dropped and named, --lines says what it
leaves out, --mark-unknown shows a placeholder instead of failing."""
import pytest

from controller import cli


@pytest.fixture
def text_reaching_the_display(monkeypatch):
    """The text `type` passes on, captured instead of simulated."""
    seen = []

    def capture(text, **kwargs):
        seen.append(text)
        return {"all_correct": True}, "report"
    import controller.report_type
    monkeypatch.setattr(controller.report_type, "type_text", capture)
    return seen


@pytest.mark.parametrize("text", ["", "   ", "\u200b"])
def test_an_empty_text_is_refused_before_any_work(text, text_reaching_the_display, capsys):
    assert cli.main(["type", text]) == 2
    err = capsys.readouterr().err
    assert "the text is empty: nothing to show" in err and "Traceback" not in err
    assert text_reaching_the_display == []


def test_a_byte_order_mark_and_zero_width_characters_are_dropped_and_named(
        tmp_path, text_reaching_the_display, capsys):
    path = tmp_path / "text.txt"
    path.write_bytes("\ufeffHi\u200b there\u00ad!\n".encode("utf-8"))
    assert cli.main(["type", "--file", str(path)]) == 0
    assert text_reaching_the_display == ["Hi there!"]
    err = capsys.readouterr().err
    assert "U+200B (zero width space)" in err and "U+00AD (soft hyphen)" in err
    assert "U+FEFF" not in err                     # the file's mark is not text


def test_lines_says_what_it_leaves_out_and_mark_unknown_shows_a_placeholder(tmp_path, capsys):
    path = tmp_path / "long.txt"
    path.write_text("word " * 100 + "\u263a")      # 13 display lines of 40 cells
    assert cli.main(["type", "--file", str(path), "--lines", "1", "--model", "slots",
                     "--mark-unknown", "--json"]) == 0
    captured = capsys.readouterr()
    assert "showing 1 of the text's 13 display lines" in captured.err
    assert "'\u263a' at offset 500" in captured.err
    assert '"display_lines_of_text": 13' in captured.out and "\u283f" in captured.out
    assert cli.main(["type", "\u263a"]) == 2
    assert "--mark-unknown shows a placeholder" in capsys.readouterr().err
