"""liblouis's own UEB conformance files, shipped in tests/data/liblouis (provenance and licence
in its README.md), run through braille-sim.

Grade 1: every case of en-ueb-g1_harness.yaml and en-ueb-symbols_harness.yaml through the
built-in translator, no liblouis needed. A case matches exactly, or is listed in
GRADE_1_EXCEPTIONS with the UEB rule under which our braille is the correct one; an xfail case
must still differ (as in liblouis, an unexpected pass fails). The translator takes no emphasis,
so the typeform cases are counted, not run.

Grade 2 (needs liblouis): the UEB rulebook files of the liblouis release installed here
(3.24.0: en-ueb-02 ... en-ueb-10-13) through our liblouis path, translate(grade=2). Our wrapper
must not change what liblouis says: its cells must be exactly liblouis's own output
(lou_translate as liblouis's harness calls it, read through the table's display table), and
liblouis must pass its own file as the file's xfail marks say. The current upstream rulebook
file (en-ueb.yaml, newer than the installed library) is run too: the wrapper must reproduce
liblouis there as well, and the cases where liblouis 3.24 does not yet give what upstream now
expects are counted, not failed.
Each test prints its counts on one summary line (also to the terminal, past output capture).
"""
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from controller import louis
from controller.translate import translate

# skipped where liblouis is missing, a failure under CI=true (tests/conftest.py)
needs_louis = pytest.mark.needs_library("liblouis", louis.missing_reason())

DATA = Path(__file__).parent / "data" / "liblouis"
GRADE_1_FILES = ("en-ueb-g1_harness.yaml", "en-ueb-symbols_harness.yaml")
GRADE_2_FILES = ("en-ueb-02-stand_alone.yaml", "en-ueb-03-symbols.yaml",
                 "en-ueb-05-grade_1_mode.yaml", "en-ueb-06-numeric_mode.yaml",
                 "en-ueb-08-capitalization.yaml", "en-ueb-09-typeforms.yaml",
                 "en-ueb-10-07-contractions.yaml", "en-ueb-10-13-contractions.yaml")
UPSTREAM_RULEBOOK = "en-ueb.yaml"
HARNESS_LIBLOUIS_VERSION = "3.24.0"     # the release the GRADE_2_FILES come from

# (file, input) -> (our braille, the UEB rule under which it is correct and the harness's is
# not). None are needed at present: every case of both files matches exactly.
GRADE_1_EXCEPTIONS = {}

# (file, input) -> why liblouis does not pass its own case although the file does not mark it
# xfail, for the GRADE_2_FILES on the installed liblouis. None at present.
GRADE_2_LIBLOUIS_EXCEPTIONS = {}

# The upstream en-ueb.yaml (newer than the installed liblouis) expects some braille that
# liblouis 3.24's tables do not yet give; each case, by the upstream change that explains it.
UPSTREAM_CHANGES = {
    "numeric space only for a no-break space between digits (liblouis 558754a4, in 3.29)": [
        "4\xa0500\xa0000", "population: 3\xa0245\xa0000", "ISBN: 978\xa01\xa055468\xa0513\xa04",
        "phone: (61) 3\xa01234\xa05678", "date: 1947\xa008\xa031", "time: 16\xa000",
        "1\xa02\xa03\xa04", "\u00a37 8s 9d", "N12 7BT"],
    "grade 1 indicator before a-j after a digit inside a capitals passage (liblouis issue "
    "1323)": ["ABC 456G HIJ", "ABC 45FG HIJ", "ABC 4EFG HIJ", "AB123456G DWP CR"],
    "groupsigns after a capital indicator inside a word (liblouis issue 1451, f0b54822, in "
    "3.29)": ["AttenTION!", "AWful", "ExperiMental", "MyAncestor", "ARound", "WE GO ARound",
              "dAnce", "PayLESS", "OffEnce", "RefIty", "getFullName", "CarLess"],
    "shortforms in all-capitals words before 'VE (liblouis b3bc5095, 2026)": [
        "COULD'VE", "COULD\u2019VE", "MUST'VE", "MUST\u2019VE", "SHOULD'VE", "SHOULD\u2019VE",
        "WOULD'VE", "WOULD\u2019VE"],
    "contraction rules revised after 3.24 (Rules §10.12.2 yrs, §10.12.4 somers)": [
        "3 yrs 6 mths", "somers"],
}


@dataclass(frozen=True)
class SpecCase:
    file: str
    line: int
    text: str
    expected: str
    xfail: bool
    typeform: dict


def read_spec(path):
    """(display table, cases) of a liblouis YAML test file, read as liblouis's lou_checkyaml
    reads it: top-level keys may repeat (each "tests" list counts, in order), every value is a
    string, and backslash escapes are liblouis's (louis.unescape), not YAML's."""
    with open(path, encoding="utf-8") as handle:
        root = yaml.compose(handle)
    display, cases = None, []
    for key, value in root.value:
        if key.value == "display":
            display = value.value
        elif key.value == "tests":
            cases += [_spec_case(Path(path).name, item) for item in value.value]
    return display, cases


def _spec_case(file, node):
    text, expected, *rest = node.value
    options = {k.value: v for k, v in (rest[0].value if rest else [])}
    xfail = "xfail" in options and options["xfail"].value not in ("false", "off")
    typeform = ({k.value: v.value for k, v in options["typeform"].value}
                if "typeform" in options else {})
    return SpecCase(file, node.start_mark.line + 1, louis.unescape(text.value),
                    louis.unescape(expected.value), xfail, typeform)


@pytest.fixture
def summary(capsys):
    """say(line): print a counts line to the terminal, past pytest's output capture."""
    def say(line):
        with capsys.disabled():
            print(f"\n{line}")
    return say


def test_spec_reader_follows_liblouis_conventions(tmp_path):
    path = tmp_path / "spec.yaml"
    path.write_text("display: a.dis\ntests:\n  - [x, '1']\n  - [\\\\, '\\x2019']\n"
                    "  - [’, ⠴, {xfail: true}]\n  - - y\n    - z\n    - xfail: got q\n"
                    "display: b.dis\ntests:\n  - [a\\sb, c, {xfail: off}]\n"
                    "  - - two words\n    - t w\n    - typeform:\n        italic: '+++      '\n",
                    encoding="utf-8")
    display, cases = read_spec(path)
    assert display == "b.dis"                               # keys repeat; the last display
    assert [c.text for c in cases] == ["x", "\\", "’", "y", "a b", "two words"]
    assert [c.expected for c in cases][:2] == ["1", "\u2019"]     # '1' stays a string
    assert [c.xfail for c in cases] == [False, False, True, True, False, False]
    assert cases[5].typeform == {"italic": "+++      "} and cases[0].line == 3


def _grade_1_outcome(case):
    """(outcome, detail) of one grade 1 case through the built-in translator."""
    if case.typeform:
        return "typeform", ""
    ours = translate(case.text, on_unknown="mark").unicode.replace("\u2800", " ")
    exception = GRADE_1_EXCEPTIONS.get((case.file, case.text))
    if case.xfail:
        return ("xfail", "") if ours != case.expected else ("failure", "unexpected pass")
    if ours == case.expected:
        return ("matched", "") if exception is None else ("failure", "listed but matches")
    if exception is not None and ours == exception[0]:
        return "explained", exception[1]
    return "failure", f"ours {ours}, expected {case.expected}"


def test_grade_1_harness_files(summary):
    outcomes, failures = Counter(), []
    for name in GRADE_1_FILES:
        display, cases = read_spec(DATA / name)
        assert display == "unicode-without-blank.dis"       # expected text is Unicode braille
        for case in cases:
            outcome, detail = _grade_1_outcome(case)
            outcomes[outcome] += 1
            if outcome == "failure":
                failures.append(f"{case.file}:{case.line} {case.text!r}: {detail}")
    summary(f"UEB grade 1 harness (built in): {sum(outcomes.values())} cases, "
            f"{outcomes['matched']} matched, {outcomes['explained']} explained by a UEB rule, "
            f"{outcomes['xfail']} xfail, {outcomes['typeform']} typeform (not run: no "
            f"emphasis), {outcomes['failure']} failures")
    assert not failures, "\n".join(failures[:20])
    assert sum(outcomes.values()) == 660 and outcomes["typeform"] == 9
    assert outcomes["matched"] + outcomes["explained"] == 648 and outcomes["xfail"] == 3


def test_grade_1_exceptions_cite_a_rule():
    for (file, text), (ours, rule) in GRADE_1_EXCEPTIONS.items():
        assert file in GRADE_1_FILES and "UEB §" in rule
        assert translate(text).unicode.replace("\u2800", " ") == ours


def _grade_2_outcome(case, path, display):
    """(outcome, detail) of one grade 2 case: liblouis's own verdict, and whether our wrapper
    gives exactly liblouis's cells."""
    if case.typeform:
        return "typeform", ""
    raw = louis.translate_to_display(path, case.text)
    ours = translate(case.text, grade=2, on_unknown="mark")
    # liblouis writes a space character (tab, no-break space) as itself, a blank cell
    raw_cells = [0 if ch.isspace() else display.get(ch, -1) for ch in raw]
    if all(0 <= c <= 0x3F for c in raw_cells):
        if ours.cells != raw_cells or ours.untranslated:
            return "wrapper", f"liblouis {raw!r}, ours {ours.brf!r}"
    elif not ours.untranslated:             # liblouis wrote dots 7-8 or an escape
        return "wrapper", f"liblouis {raw!r} needs 8 dots, ours {ours.brf!r} unmarked"
    passes = raw == case.expected
    if case.xfail:
        return ("xfail", "") if not passes else ("unexpected pass", raw)
    return ("matched", "") if passes else ("liblouis differs", f"liblouis {raw!r}, "
                                          f"expected {case.expected!r}")


def _run_grade_2(names):
    path = louis.find_table("en-ueb-g2.ctb")
    outcomes, details = Counter(), {}
    for name in names:
        display_name, cases = read_spec(DATA / name)
        display = louis.display_table(display_name or "text_nabcc.dis")
        for case in cases:
            outcome, detail = _grade_2_outcome(case, path, display)
            outcomes[outcome] += 1
            details.setdefault(outcome, []).append((case, detail))
    return outcomes, details


def _grade_2_line(label, outcomes):
    return (f"{label}: {sum(outcomes.values())} cases, {outcomes['matched']} matched, "
            f"{outcomes['xfail']} xfail, {outcomes['liblouis differs']} where liblouis "
            f"{louis.version()} differs from the file, {outcomes['unexpected pass']} "
            f"unexpected passes, {outcomes['typeform']} typeform (not run: the wrapper takes "
            f"no emphasis), {outcomes['wrapper']} wrapper changes")


@needs_louis
def test_grade_2_rulebook_of_the_installed_liblouis(summary):
    outcomes, details = _run_grade_2(GRADE_2_FILES)
    summary(_grade_2_line(f"UEB grade 2 rulebook (liblouis {HARNESS_LIBLOUIS_VERSION} files)",
                          outcomes))
    wrapper = [f"{c.file}:{c.line} {c.text!r}: {d}" for c, d in details.get("wrapper", [])]
    assert not wrapper, "\n".join(wrapper[:20])
    if louis.version() != HARNESS_LIBLOUIS_VERSION:
        pytest.skip(f"liblouis {louis.version()} is not {HARNESS_LIBLOUIS_VERSION}: its own "
                    "verdicts on these files are not checked (the wrapper still is)")
    unexplained = [f"{c.file}:{c.line} {c.text!r}: {d}"
                   for outcome in ("liblouis differs", "unexpected pass")
                   for c, d in details.get(outcome, [])
                   if (c.file, c.text) not in GRADE_2_LIBLOUIS_EXCEPTIONS]
    assert not unexplained, "\n".join(unexplained[:20])
    assert sum(outcomes.values()) == 1410 and outcomes["matched"] > 1000


@needs_louis
def test_grade_2_upstream_rulebook_through_the_wrapper(summary):
    outcomes, details = _run_grade_2([UPSTREAM_RULEBOOK])
    summary(_grade_2_line("UEB grade 2 rulebook (upstream en-ueb.yaml)", outcomes))
    wrapper = [f"{c.file}:{c.line} {c.text!r}: {d}" for c, d in details.get("wrapper", [])]
    assert not wrapper, "\n".join(wrapper[:20])
    assert sum(outcomes.values()) == 2242 and outcomes["matched"] > 1500
    if louis.version() == HARNESS_LIBLOUIS_VERSION:
        differing = sorted(c.text for c, _ in details.get("liblouis differs", []))
        assert differing == sorted(t for texts in UPSTREAM_CHANGES.values() for t in texts)
