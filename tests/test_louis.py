"""liblouis through ctypes: grade 2, other tables, errors, and a cross-check of the built-in
grade 1 translator against liblouis's en-ueb-g1.ctb. Skipped where liblouis is absent, except
the test of the message that says what to install."""
import ctypes.util
import os

import pytest

from controller import louis
from controller.braille import NORTH_AMERICAN_BRAILLE_ASCII, from_unicode
from controller.translate import UntranslatableError, translate


# skipped where liblouis is missing, a failure under CI=true (tests/conftest.py)
needs_louis = pytest.mark.needs_library("liblouis", louis.missing_reason())


@needs_louis
@pytest.mark.parametrize("text, braille", [
    ("the", "⠮"), ("and", "⠯"), ("the and", "⠮⠀⠯"),
    ("Hello, world!", "⠠⠓⠑⠇⠇⠕⠂⠀⠸⠺⠖"),          # world: the initial-letter contraction ⠸⠺
])
def test_grade_2_contractions(text, braille):
    result = translate(text, grade=2)
    assert result.unicode == braille
    assert result.table.startswith("en-ueb-g2.ctb (liblouis 3")


@needs_louis
def test_other_tables_by_name_and_lines():
    assert translate("the", table="en-us-g2.ctb").unicode == "⠮"
    assert translate("the", table="en-ueb-g1").unicode == "⠞⠓⠑"     # extension optional
    result = translate("the\nand", grade=2)
    assert result.unicode == "⠮\n⠯" and result.line_starts == [0, 1]


@needs_louis
def test_widechar_size_is_handled():
    assert louis.library().lou_charSize() in (2, 4)
    assert translate("a\U0001F600b", table="en-ueb-g1.ctb", on_unknown="mark").untranslated \
        == [(1, "\U0001F600")]


# Sentences where the built-in translator and liblouis 3.24's en-ueb-g1.ctb agree.
AGREEING = [
    "Hello, world!", "The quick brown fox jumps over the lazy dog.",
    "It's 3:45 p.m. on 12/25/2023.", "I have 1,234 apples and 3.5 pears.",
    "Call 1-800-555-0199 now!", 'She said, "Yes!"', "(See page 7.)", "NASA and the FBI met.",
    "THIS IS VERY LOUD", "The 1st, 2nd and 3rd place.", "1a 2b 3c 4k", "x-ray well-known",
    "Price: $20.50 or \u20ac15", "50% off & free", "What? Why! How...", "email me@example.com",
    "McDONALD'S", "ABCs and DVDs", "\u00c9tude in \u00c9", "na\u00efve caf\u00e9", "I AM OK",
    "AB 12 CD", "1914\u201318", "9-10", "4..7", "report3.doc", "FOR SALE: 1975 FIREBIRD",
    "CAUTION: WET PAINT!", "IT'S A HOAX! (APRIL FOOL!)", "x.5 .7 ,7", "[a] {b} <c>",
    "a/b a\\b", "it\u2019s \u2018quoted\u2019", "2+2=4", "#1 * 3", "unSELFish", "1er 2d 3m",
    "$.50", "4 500 000", "\u00a9 \u00ae \u2122 \u00b0 \u2020 \u2021 \u2022 \u00a7 \u00b6",
    "caf\u00e9 au lait, \u00bd cup, \u00b15 \u00b0C", "3\u00bd cups", "\u00c6tna \u0152DIPUS",
    "\u00d8resund stra\u00dfe \u0141\u00d3D\u0179", "\u03b1 + \u03b2 = \u03a3",
    "x \u2260 y, x \u2209 A", "I \u2019 you", "\u00bfQu\u00e9? \u00a1S\u00ed!", "E\u266d 10\u00a2",
]

# Where they differ, and why ours is kept (each "ours" is asserted in test_translate.py too):
DIFFERING = {
    # liblouis puts a numeric space between any two digits split by a space; Rules §6.7.1
    # p.64 transcribes the postcode "N12 7BT" as two numbers (liblouis marks its own test of
    # this example as failing)
    "N12 7BT": "⠠⠝⠼⠁⠃⠀⠼⠛⠠⠠⠃⠞",
    # a-j after a digit needs ⠰ (Rules §6.5) also inside a capitals passage, where G is
    # written without ⠠; liblouis's en-ueb-g2 specs expect that (liblouis issue 1323), g1 omits it
    "ABC 456G HIJ": "⠠⠠⠠⠁⠃⠉⠀⠼⠙⠑⠋⠰⠛⠀⠓⠊⠚⠠⠄",
    # Rules §8.6.2: the terminator may precede or follow punctuation, best nested: ours closes
    # the passage before the quote that was opened before it; liblouis after
    '"HELLO THERE WORLD"': "⠦⠠⠠⠠⠓⠑⠇⠇⠕⠀⠞⠓⠑⠗⠑⠀⠺⠕⠗⠇⠙⠠⠄⠴",
    # liblouis applies Rules §7.1.3 (⠰ before punctuation that could be read as a contraction,
    # here the groupsigns bb and cc); in uncontracted braille nothing is read as a contraction
    "a;b a:b": "⠁⠆⠃⠀⠁⠒⠃",
    # the same for the arrows (Rules §3.2): liblouis writes ⠰ before the arrow indicator ⠳,
    # which guards against reading ⠳ as the contraction "ou" (§5.7)
    "\u2192 \u2190": "⠳⠕⠀⠳⠪",
    # Rules §6.5: a-j after a digit takes ⠰, also after the digits of a fraction or before a
    # ligature that begins with a-j; liblouis omits it (⠼⠁⠁ would read 11)
    "\u00bda 1\u00e6": "⠼⠁⠌⠃⠰⠁⠀⠼⠁⠰⠁⠘⠖⠑",
    # Tech §6.1: the fraction slash between digits is the simple fraction line; liblouis has
    # no braille for U+2044
    "1\u20442": "⠼⠁⠌⠃",
    # Rules §7.6: a " with spaces on both sides neither opens nor closes a quotation: the
    # nondirectional mark; liblouis takes it as opening
    'say " here': "⠎⠁⠽⠀⠠⠶⠀⠓⠑⠗⠑",
}


@needs_louis
@pytest.mark.parametrize("text", AGREEING)
def test_builtin_grade_1_agrees_with_liblouis(text):
    assert translate(text).unicode == translate(text, table="en-ueb-g1.ctb").unicode


@needs_louis
@pytest.mark.parametrize("text, ours", list(DIFFERING.items()))
def test_known_differences_from_liblouis(text, ours):
    assert translate(text).unicode == ours
    # if liblouis ever agrees, move the sentence to AGREEING
    assert translate(text, table="en-ueb-g1.ctb", on_unknown="mark").unicode != ours


@needs_louis
def test_missing_table_names_close_matches():
    with pytest.raises(louis.TableNotFound) as caught:
        translate("x", table="en-ueb-g3.ctb")
    message = str(caught.value)
    assert "no liblouis table named 'en-ueb-g3.ctb'" in message
    assert "did you mean" in message and "en-ueb-g2.ctb" in message and "\n" not in message
    with pytest.raises(louis.TableNotFound, match="the tables are in"):
        translate("x", table="zzzzqqqq")


@needs_louis
def test_untranslatable_through_liblouis():
    # liblouis writes '\x2603' in braille (with an 8-dot backslash) for a char it lacks
    assert louis.is_undefined(louis.find_table("en-ueb-g2.ctb"), "\u2603")
    with pytest.raises(UntranslatableError, match=r"'\u2603' \(U\+2603\) at column 2 with "
                       r"en-ueb-g2.ctb \(liblouis"):
        translate("a\u2603b", grade=2)
    marked = translate("a\u2603b", table="en-ueb-g1.ctb", on_unknown="mark")
    assert marked.unicode == "⠁⠿⠃" and marked.untranslated == [(1, "\u2603")]


@needs_louis
def test_eight_dot_output_is_refused():
    if not os.path.exists(os.path.join(louis.DEFAULT_TABLES_DIR, "en-us-comp8.ctb")):
        pytest.skip("en-us-comp8.ctb not in this liblouis-data")
    with pytest.raises(UntranslatableError, match="needs dots 7-8"):
        translate("A", table="en-us-comp8.ctb")     # 8-dot computer braille: capital A has dot 7


@needs_louis
def test_brf_table_is_liblouis_en_us_brf():
    theirs = {cell: char for char, cell in louis.display_table("en-us-brf.dis").items()}
    assert len(theirs) == 64
    assert all(NORTH_AMERICAN_BRAILLE_ASCII[p] == ch for p, ch in theirs.items()), theirs


@needs_louis
def test_display_tables_and_escapes_read_as_liblouis_reads_them():
    assert louis.unescape(r"a\\b\sc\x2019\t") == "a\\b c\u2019\t"
    assert louis.unescape(r"\x20 \q") == "x20 q"     # too short for \xhhhh: the x itself
    nabcc = louis.display_table("text_nabcc.dis")
    assert nabcc["a"] == 1 and nabcc[" "] == 0 and nabcc["`"] == 0x08 and nabcc["A"] == 0x41
    path = louis.find_table("en-ueb-g2.ctb")
    assert louis.translate_to_display(path, "Hello, world! AT&T") == ",hello1 _w6 ,,at`&,t"


def test_unavailable_library_says_what_to_install(monkeypatch):
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: None)
    monkeypatch.setattr(louis, "_LIBRARY", None)
    with pytest.raises(louis.LouisUnavailable) as caught:
        translate("the", grade=2)
    assert str(caught.value) == (
        "liblouis is not installed: install Debian's liblouis20 and liblouis-data "
        "(apt-get install liblouis20 liblouis-data) for --grade 2 and --table")
    assert isinstance(caught.value, RuntimeError)
    assert from_unicode(translate("the").unicode) == [0x1E, 0x13, 0x11]   # grade 1 still works
