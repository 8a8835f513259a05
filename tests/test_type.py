"""`braille-sim type`, the main job, and the layout it pans through."""
import json

import pytest

from controller import report_type
from controller.cli import main
from controller.layout import pages, wrap
from controller.translate import translate


def test_wrap_keeps_words_whole_and_lines_short():
    """No line exceeds the display; words shorter than a line are never cut; the words read
    back in order."""
    cells = translate("the quick brown fox jumps over the lazy dog " * 3).cells
    lines = wrap(cells, 12)
    assert all(len(line) <= 12 for line in lines)
    words = lambda cs: [w for w in "".join(chr(0x2800 + c) for c in cs).split("\u2800") if w]
    assert sum((words(line) for line in lines), []) == words(cells)
    assert words(lines[0]) == words(translate("the quick").cells)


def test_a_word_longer_than_the_line_is_cut_and_continues():
    lines = wrap([1] * 25, 10)
    assert [len(x) for x in lines] == [10, 10, 5]


def test_each_text_line_starts_a_display_line():
    assert len(pages(translate("ab\ncd"), 40)) == 2


@pytest.fixture
def typed(monkeypatch, new_display, capsys):
    monkeypatch.setattr(report_type, "build_display", lambda *args, **kw: new_display())

    def run(*argv):
        code = main(["type", *argv])
        return code, capsys.readouterr()
    return run


def test_main_job_shows_hello_world_verified(typed):
    """The README's main job: the braille of "Hello, world!" (UEB grade 1: capital sign,
    letters, comma dot 2, exclamation dots 2-3-5) and a verified refresh."""
    code, out = typed("Hello, world!", "--json")
    s = json.loads(out.out)
    assert code == 0 and s["all_correct"]
    assert s["refreshes"][0]["braille"] == "⠠⠓⠑⠇⠇⠕⠂⠀⠺⠕⠗⠇⠙⠖"
    r = s["refreshes"][0]
    assert r["set_dots"] == 36 and r["slots"] == 9 and r["naive_slots"] == 36
    assert r["wrong_dots"] == [] and r["refresh_time_ms"] > 0 and r["energy_mJ"] > 0


def test_main_job_text_report_names_the_outcome(typed):
    code, out = typed("Hello, world!")
    assert code == 0
    assert "every dot where it should be" in out.out and "refresh" in out.out


def test_power_loss_is_reported_and_recovered(typed):
    code, out = typed("Hello, world!", "--power-loss-ms", "36", "--json")
    s = json.loads(out.out)
    assert s["refreshes"][0]["interrupted_at_ms"] == pytest.approx(36)
    assert s["recovery"]["correct"] and s["all_correct"] and code == 0


def test_untranslatable_text_is_one_line_error(typed):
    code, out = typed("snow \u2603")
    assert code == 2
    assert out.err.count("\n") == 1 and "U+2603" in out.err


def test_text_and_file_are_exclusive(typed, tmp_path):
    code, out = typed("a", "--file", str(tmp_path / "x.txt"))
    assert code == 2 and "one of them" in out.err


def test_plot_writes_a_png_of_the_timeline(typed, tmp_path):
    """The PNG exists (magic bytes); a directory in place of the file is a one-line error."""
    out = tmp_path / "t.png"
    code, _ = typed("ab", "--plot", str(out))
    assert code == 0 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, err = typed("ab", "--plot", str(tmp_path))
    assert code == 2 and "file name" in err.err


def test_a_negative_power_loss_time_is_refused(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["type", "ab", "--power-loss-ms", "-1"])
    err = capsys.readouterr().err
    assert stop.value.code == 2 and ">= 0 ms" in err and err.count("\n") == 1
