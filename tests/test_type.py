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


def _unmarked(lines, mark):
    """The cells of divided lines with each line's trailing continuation ``mark`` dropped."""
    out = []
    for line in lines[:-1]:
        assert line[-1] == mark
        out += line[:-1]
    return out + lines[-1]


def test_a_word_longer_than_the_line_is_divided_with_ueb_hyphens():
    """UEB §10.13.1: a word divided between lines ends each part but the last with a hyphen
    (dots 3-6). A 100-letter word on a 40-cell line: 39 + hyphen, 39 + hyphen, 22; the
    letters read back whole. (It was cut at 40, 40, 20 with no mark.)"""
    from controller.layout import HYPHEN
    word = translate("a" * 100).cells
    lines = wrap(word, 40)
    assert [len(x) for x in lines] == [40, 40, 22]
    assert _unmarked(lines, HYPHEN) == word
    assert [len(x) for x in wrap([1] * 25, 10)] == [10, 10, 7]


def test_a_divided_number_keeps_numeric_mode_with_the_line_continuation_indicator():
    """UEB §6.10.3-6.10.5: a number divided between digits ends its line with the one-cell
    line continuation indicator (dot 5), not a hyphen, which would end numeric mode
    (§6.3.1); the next line has no numeric indicator. With separating commas the division
    falls after a comma (§6.10.2)."""
    from controller.layout import COMMA, LINE_CONTINUATION, NUMERIC_INDICATOR, numeric_after
    digits = translate("1" * 60).cells
    lines = wrap(digits, 40)
    assert [len(x) for x in lines] == [40, 22] and lines[1][0] != NUMERIC_INDICATOR
    assert _unmarked(lines, LINE_CONTINUATION) == digits and numeric_after(lines[0])
    grouped = translate("1,234,567,890,123,456,789,012,345,678,901,234").cells
    first = wrap(grouped, 40)[0]
    assert first[-2:] == [COMMA, LINE_CONTINUATION]


def test_a_division_never_ends_on_a_prefix_or_adds_a_second_hyphen():
    """UEB §1.2.5-1.2.7: the capital indicator (dot 6) stays with its letter: a capital at
    the line's last cells moves to the next line whole. §10.13: a word with its own hyphen
    is divided there, with no hyphen added."""
    from controller.layout import HYPHEN
    capital = translate("a" * 38 + "Bcd" + "e" * 10).cells
    lines = wrap(capital, 40)
    assert lines[0] == [1] * 38 + [HYPHEN] and lines[1][:2] == translate("B").cells
    hyphenated = translate("a" * 30 + "-" + "b" * 30).cells
    lines = wrap(hyphenated, 40)
    assert lines == [hyphenated[:31], hyphenated[31:]] and lines[0][-1] == HYPHEN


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
    assert r["wrong_dots"] == [] and r["refresh_time_ms"] > 0
    assert r["coil_pulse_energy_closed_form_mJ"] > 0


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


def test_plot_writes_the_timeline_into_a_directory_and_names_it(typed, tmp_path):
    """--plot DIR, as in every command: the PNG is written into DIR (made if missing) and
    named on stderr, and listed in --json; a file in place of DIR is a one-line error."""
    out = tmp_path / "figures"
    code, printed = typed("ab", "--plot", str(out))
    png = out / report_type_timeline_file()
    assert code == 0 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"wrote {png}" in printed.err
    code, printed = typed("ab", "--plot", str(out), "--json")
    assert json.loads(printed.out)["plots"] == [str(png)]
    code, printed = typed("ab", "--plot", str(png))
    assert code == 2 and "not a directory" in printed.err and printed.err.count("\n") == 1


def report_type_timeline_file():
    from controller.timeline_plot import TIMELINE_FILE
    return TIMELINE_FILE


def test_a_negative_power_loss_time_is_refused(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["type", "ab", "--power-loss-ms", "-1"])
    err = capsys.readouterr().err
    assert stop.value.code == 2 and ">= 0 ms" in err and err.count("\n") == 1
