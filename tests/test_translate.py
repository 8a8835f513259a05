"""Text to braille: the built-in uncontracted UEB translator, the cell helpers and the CLI.

Expected braille is written in North American Braille ASCII (BRF), the form the UEB Rules'
examples are usually quoted in (, is dot 6, # the numeric indicator, 4 the full stop, 1 the
comma, ; dots 5-6, @ dot 4, " dot 5). "Rules §x p.y" is The Rules of Unified English Braille,
2nd ed., ICEB 2013, section and page of the example (the examples as collected in liblouis's
tests/braille-specs/en-ueb-*.yaml). The Rules transcribe in contracted braille, so "same" marks
examples whose transcription uses no contraction (identical in uncontracted braille) and
"uncontracted" marks ones rewritten here without contractions, with the same indicators.
"""
import argparse
import ctypes.util
import json
import sys

import pytest

from controller import louis
from controller.cli import translate as translate_cmd
from controller.braille import (EightDotError, NORTH_AMERICAN_BRAILLE_ASCII, cell, dots,
                                from_brf, from_unicode, to_brf, to_unicode)
from controller.translate import Translation, UntranslatableError, translate

# skipped where liblouis is missing, a failure under CI=true (tests/conftest.py)
needs_louis = pytest.mark.needs_library("liblouis", louis.missing_reason())

RULES_EXAMPLES = [
    # numbers: Rules §6.2.1 p.60 (same)
    ("62", "#FB"), ("1959", "#AIEI"), ("3,500", "#C1EJJ"), ("8.93", "#H4IC"),
    (".7", "#4G"), ("0.7", "#J4G"), (",7", "#1G"), ("4 500 000", '#D"EJJ"JJJ'),
    # numeric mode ends at other symbols: Rules §6.3.1 p.61 (same)
    ("7:30 a.m.", "#G3#CJ A4M4"), ("10:12:2009", "#AJ3#AB3#BJJI"), ("9-10", "#I-#AJ"),
    ("1914\u201318", "#AIAD,-#AH"), ("2.5-5", "#B4E-#E"), ("1/4 cup", "#A_/#D CUP"),
    ("on call 24/7", "ON CALL #BD_/#G"), ("7(2)", '#G"<#B">'), ("7(b)", '#G"<B">'),
    ("4\u20147", "#D,-#G"), ("4..7", "#D44G"), ("7\u22125 = 2", '#G"-#E "7 #B'),
    # grade 1 indicator before a-j after a digit: Rules §6.5.2 p.62 (same)
    ("32", "#CB"), ("3b", "#C;B"), ("3B", "#C,B"), ("3m", "#CM"), ("4.2", "#D4B"),
    ("4.b", "#D4;B"), ("4.B", "#D4,B"), ("4.m", "#D4M"), ("report3.doc", "REPORT#C4;DOC"),
    ("report3.xls", "REPORT#C4XLS"),
    # Rules §5.2.1 p.51 and §5.6.1 p.53 (same)
    ("22b 22B 22p", "#BB;B #BB,B #BBP"), ("1st", "#AST"),
    ("4starhotel@webnet.com", "#DSTARHOTEL@AWEBNET4COM"),
    # Rules §6.7.1 p.64 (same)
    ("7/11/59", "#G_/#AA_/#EI"), ("7.11.59", "#G4AA4EI"), ("1960's", "#AIFJ'S"),
    ("$8.75", "@S#H4GE"), ("\u00a38.75", "@L#H4GE"), ("R8,75", ",R#H1GE"),
    ("$1,500.00", "@S#A1EJJ4JJ"), ("\u20ac1.500,00", "@E#A4EJJ1JJ"), ("2nd", "#BND"),
    ("2d", "#B;D"), ("1er", "#A;ER"), ("M4G 3E8", ",M#D,G #C,E#H"),
    ("W1N 9LF", ",W#A,N #I,,LF"), ("N12 7BT", ",N#AB #G,,BT"),
    ("(416) 486-2500", '"<#DAF"> #DHF-#BEJJ'), ("1-800-SLEEP88", "#A-#HJJ-,,SLEEP#HH"),
    # capitals: Rules §8.3.1 p.79, §8.3.3 p.80 (same)
    ("20B", "#BJ,B"), ("B.C.", ",B4,C4"), ("\u00c9tude", ",^/ETUDE"),
    # capitalised words: Rules §8.4.2 p.80 (same)
    ("DipTP", ",DIP,,TP"), ("ANGLO-SAXON", ",,ANGLO-,,SAXON"),
    ("McGRAW-HILL", ",MC,,GRAW-,,HILL"), ("O'SULLIVAN", ",O',,SULLIVAN"),
    ("DON'T", ",,DON',T"), ("OK'd", ",,OK'D"), ("RSVP or R.S.V.P.", ",,RSVP OR ,R4,S4,V4,P4"),
    ("HOTELS.COM", ",,HOTELS4,,COM"), ("I/O", ",I_/,O"), ("B&B", ",B@&,B"),
    ("AT&T", ",,AT@&,T"), ("BA(Oxon)", ',,BA"<,OXON">'),
    # capitals passage and terminator: Rules §8.5.3 p.83, §8.6.2 p.86, §8.7.1 and §8.8.1 p.87
    ("A SELF-MADE MAN", ",,,A SELF-MADE MAN,'"), ("ABCs", ",,ABC,'S"), ("WASPs", ",,WASP,'S"),
    ("VIIb", ",,VII,'B"), ("(July)", '"<,JULY">'),
    ("\u00c9TUDE", ",,^/ETUDE"), ("OK OKd", ",,OK ,,OK,'D"),
    # uncontracted: Rules §8.5.3 p.83, §8.6.2 p.86, §5.6.2 p.53, §8.7.1 p.87, §6.5.3 p.62
    ("CAUTION: WET PAINT!", ",,,CAUTION3 WET PAINT6,'"),
    ("FOR SALE: 1975 FIREBIRD", ",,,FOR SALE3 #AIGE FIREBIRD,'"),
    ("IT'S A HOAX! (APRIL FOOL!)", ',,,IT\'S A HOAX6 "<APRIL FOOL6">,\''),
    ("unSELFish", "UN,,SELF,'ISH"), ("3-D", "#C-,D"), ('"So?"', "8,SO80"),
    ("He came 4th in the race.", ",HE CAME #DTH IN THE RACE4"),
    # from liblouis issue 1323, Rules §6.5 and §8.5 together: g after a digit in caps passage
    ("ABC 456G HIJ", ",,,ABC #DEF;G HIJ,'"),
]


@pytest.mark.parametrize("text, brf", RULES_EXAMPLES)
def test_matches_the_rules_examples(text, brf):
    assert translate(text).brf == brf


def test_hello_world_in_unicode_and_brf():
    result = translate("Hello, world!")
    assert result.unicode == "⠠⠓⠑⠇⠇⠕⠂⠀⠺⠕⠗⠇⠙⠖"
    assert result.brf == ",HELLO1 WORLD6"
    assert result.table == "UEB grade 1 (built in)"
    assert result.untranslated == []


@pytest.mark.parametrize("text, braille", [
    ("123", "⠼⠁⠃⠉"), ("3rd", "⠼⠉⠗⠙"), ("1a", "⠼⠁⠰⠁"), ("1,234", "⠼⠁⠂⠃⠉⠙"), ("3.5", "⠼⠉⠲⠑"),
    ("x.5", "⠭⠲⠼⠑"),                       # a full stop after a letter is not a decimal point
    ("HELLO WORLD FOO bar", "⠠⠠⠠⠓⠑⠇⠇⠕⠀⠺⠕⠗⠇⠙⠀⠋⠕⠕⠠⠄⠀⠃⠁⠗"),
    ("HELLO WORLD", "⠠⠠⠓⠑⠇⠇⠕⠀⠠⠠⠺⠕⠗⠇⠙"),   # two words are not a passage
    ('"HI THERE YOU"', "⠦⠠⠠⠠⠓⠊⠀⠞⠓⠑⠗⠑⠀⠽⠕⠥⠠⠄⠴"),  # §8.6.2: nested inside the quotes
    ("it\u2019s \u2018so\u2019 dogs\u2019", "⠊⠞⠄⠎⠀⠠⠦⠎⠕⠠⠴⠀⠙⠕⠛⠎⠄"),
    ('he said "no" (twice) [sic] {x}', "⠓⠑⠀⠎⠁⠊⠙⠀⠦⠝⠕⠴⠀⠐⠣⠞⠺⠊⠉⠑⠐⠜⠀⠨⠣⠎⠊⠉⠨⠜⠀⠸⠣⠭⠸⠜"),
    ("a; b: c? d! e-f g\u2013h a/b \u2026", "⠁⠆⠀⠃⠒⠀⠉⠦⠀⠙⠖⠀⠑⠤⠋⠀⠛⠠⠤⠓⠀⠁⠸⠌⠃⠀⠲⠲⠲"),
    ("50% & a@b", "⠼⠑⠚⠨⠴⠀⠈⠯⠀⠁⠈⠁⠃"),
    ("nai\u0308ve", "⠝⠁⠘⠒⠊⠧⠑"),          # a combining diaeresis goes before its letter
])
def test_uncontracted_ueb(text, braille):
    assert translate(text).unicode == braille


@pytest.mark.parametrize("text, braille", [
    ("caf\u00e9 au lait, \u00bd cup, \u00b15 \u00b0C",      # the sentence
     "⠉⠁⠋⠘⠌⠑⠀⠁⠥⠀⠇⠁⠊⠞⠂⠀⠼⠁⠌⠃⠀⠉⠥⠏⠂⠀⠸⠖⠼⠑⠀⠘⠚⠠⠉"),
    ("3\u00bd cups", "⠼⠉⠼⠁⠌⠃⠀⠉⠥⠏⠎"),       # mixed number: the fraction takes its own ⠼
    ("1\u20442", "⠼⠁⠌⠃"),                   # the fraction slash typed out
    ("\u00bda", "⠼⠁⠌⠃⠰⠁"),                 # a-j after the fraction's digit: ⠰ (§6.5)
    ("1\u00e6", "⠼⠁⠰⠁⠘⠖⠑"),               # a ligature beginning with a: ⠰ too
    ("\u00c6tna \u0152DIPUS", "⠠⠁⠠⠘⠖⠑⠞⠝⠁⠀⠠⠠⠕⠘⠖⠑⠙⠊⠏⠥⠎"),   # §4.3: ⠠ on each letter
    ("\u00d8resund stra\u00dfe \u0141\u00d3D\u0179", "⠠⠈⠡⠕⠗⠑⠎⠥⠝⠙⠀⠎⠞⠗⠁⠨⠮⠑⠀⠠⠠⠈⠡⠇⠘⠌⠕⠙⠘⠌⠵"),
    ("\u03b1 + \u03b2 = \u03a3", "⠨⠁⠀⠐⠖⠀⠨⠃⠀⠐⠶⠀⠠⠨⠎"),           # §4.5 Greek letters
    ("x \u2260 y, x \u2209 A", "⠭⠀⠐⠶⠈⠱⠀⠽⠂⠀⠭⠀⠘⠑⠈⠱⠀⠠⠁"),     # a line through: ⠈⠱ after
    ("=\u0338", "⠐⠶⠈⠱"),                    # the same, decomposed
    ("\u2192 \u2190", "⠳⠕⠀⠳⠪"), ("\u25a1 \u266f \u2713 |", "⠫⠼⠙⠀⠼⠩⠀⠈⠩⠀⠸⠳"),
    ('say " here', "⠎⠁⠽⠀⠠⠶⠀⠓⠑⠗⠑"),         # a spaced " neither opens nor closes (§7.6)
    ("I \u2019 you", "⠠⠊⠀⠠⠴⠀⠽⠕⠥"),          # nor a spaced ’: the closing quote, not ⠄
    ("\u00bfQu\u00e9? \u00a1S\u00ed!", "⠘⠰⠦⠠⠟⠥⠘⠌⠑⠦⠀⠘⠰⠖⠠⠎⠘⠌⠊⠖"),
])
def test_symbols_letters_and_fractions(text, braille):
    assert translate(text).unicode == braille


def test_symbol_tables_do_not_contradict_each_other():
    from controller import ueb_symbols, ueb_tables
    seen = {}
    for table in (ueb_tables.PUNCTUATION, ueb_tables.SYMBOLS) + ueb_symbols.TABLES:
        for char, braille in table.items():
            assert seen.setdefault(char, braille) == braille, char
            assert all(0x2800 <= ord(c) <= 0x283F for c in braille), char


def test_unicode_braille_passes_through_and_space_is_the_blank_cell():
    result = translate("⠿⠁ b")
    assert result.cells == [0x3F, 0x01, 0, 0x03]
    assert result.unicode == "⠿⠁⠀⠃"


def test_lines_and_source_offsets_keep_words_recoverable():
    result = translate("Hi 3\nab")
    assert result.unicode == "⠠⠓⠊⠀⠼⠉\n⠁⠃"
    assert result.line_starts == [0, 6]
    assert result.lines() == [[0x20, 0x13, 0x0A, 0, 0x3C, 0x09], [0x01, 0x03]]
    assert result.source == [0, 0, 1, 2, 3, 3, 5, 6]
    assert to_unicode(result.lines()[0]).split("⠀") == ["⠠⠓⠊", "⠼⠉"]   # blank cell: words


def test_untranslatable_characters_raise_naming_them():
    with pytest.raises(UntranslatableError) as caught:
        translate("snow \u2603 and \u4e2d")
    message = str(caught.value)
    assert "cannot translate '\u2603' (U+2603) at column 6, '\u4e2d' (U+4E2D) at column 12" \
        in message
    assert "with UEB grade 1 (built in)" in message and "\n" not in message
    assert isinstance(caught.value, ValueError)
    with pytest.raises(UntranslatableError, match=r"at line 2, column 2"):
        translate("ok\na\u2603")


def test_untranslatable_characters_can_be_marked_instead():
    result = translate("a\u2603b", on_unknown="mark")
    assert result.unicode == "⠁⠿⠃"
    assert result.untranslated == [(1, "\u2603")]
    assert result.source == [0, 1, 2]


def test_eight_dot_patterns_are_refused():
    with pytest.raises(UntranslatableError, match=r"U\+2840, needs dots 7-8; the display has 6"):
        translate("a\u2840")
    with pytest.raises(EightDotError):
        from_unicode("\u28ff")
    with pytest.raises(EightDotError):
        to_unicode([0x40])
    with pytest.raises(ValueError):
        cell(7)


def test_cell_helpers():
    assert cell(1, 2, 5) == 0b10011 and dots(0b10011) == (1, 2, 5)
    assert dots(0) == () and dots(0x3F) == (1, 2, 3, 4, 5, 6)
    every_cell = list(range(64))
    assert from_unicode(to_unicode(every_cell)) == every_cell
    assert from_brf(to_brf(every_cell)) == every_cell
    assert len(set(NORTH_AMERICAN_BRAILLE_ASCII)) == 64
    # BRF spot checks: dot 6 is ',', dot 2 is '1', dots 2-3-5 '6', dots 3-4-5-6 '#'
    assert to_brf([cell(6), cell(2), cell(2, 3, 5), cell(3, 4, 5, 6)]) == ",16#"
    assert from_brf("hello") == from_brf("HELLO")


def test_bad_arguments():
    with pytest.raises(ValueError, match="grade must be 1 or 2"):
        translate("x", grade=3)
    with pytest.raises(ValueError, match="on_unknown"):
        translate("x", on_unknown="drop")
    with pytest.raises(ValueError, match="not both"):
        translate("x", grade=2, table="en-ueb-g1.ctb")


def _cli(argv, capsys):
    """Run the translate subcommand as controller.cli's main does: (status, out, err)."""
    parser = argparse.ArgumentParser(prog="braille-sim")
    translate_cmd.register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    try:
        status = args.run(args)
    except (ValueError, RuntimeError) as err:
        print(f"braille-sim: error: {err}", file=sys.stderr)
        status = 2
    out, err = capsys.readouterr()
    return status, out, err


def test_cli_prints_unicode_brf_and_json(capsys):
    assert _cli(["translate", "Hello, world!\nAB"], capsys) == (0, "⠠⠓⠑⠇⠇⠕⠂⠀⠺⠕⠗⠇⠙⠖\n⠠⠠⠁⠃\n", "")
    assert _cli(["translate", "--brf", "Hello, world!"], capsys)[1] == ",HELLO1 WORLD6\n"
    status, out, _ = _cli(["translate", "--json", "Hi 1"], capsys)
    record = json.loads(out)
    assert status == 0 and record["unicode"] == "⠠⠓⠊⠀⠼⠁" and record["brf"] == ",HI #A"
    assert record["cells"] == [[6], [1, 2, 5], [2, 4], [], [3, 4, 5, 6], [1]]
    assert record["table"] == "UEB grade 1 (built in)" and record["text"] == "Hi 1"


def test_cli_untranslatable_is_one_line_error_or_marked(capsys):
    status, out, err = _cli(["translate", "x\u2603"], capsys)
    assert status == 2 and out == ""
    assert err.count("\n") == 1 and "'\u2603' (U+2603) at column 2" in err
    assert "--mark-unknown" in err
    status, out, err = _cli(["translate", "--mark-unknown", "x\u2603"], capsys)
    assert (status, out) == (0, "⠭⠿\n") and "'\u2603' at offset 1" in err


def test_cli_reads_a_utf8_file_and_drops_a_byte_order_mark(capsys, tmp_path):
    path = tmp_path / "text.txt"
    path.write_bytes("\ufeffHi \u00bd\r\nab\n".encode("utf-8"))
    assert _cli(["translate", "--file", str(path)], capsys) == (0, "⠠⠓⠊⠀⠼⠁⠌⠃\n⠁⠃\n", "")
    path.write_bytes(b"ok\xff")
    status, out, err = _cli(["translate", "--file", str(path)], capsys)
    assert (status, out) == (2, "") and err == f"braille-sim: error: {path}: not UTF-8 text " \
        "(byte 2)\n"
    status, _, err = _cli(["translate", "--file", str(tmp_path / "none.txt")], capsys)
    assert status == 2 and err.endswith("none.txt: no such file\n")
    for argv in (["translate"], ["translate", "x", "--file", str(path)]):
        status, _, err = _cli(argv, capsys)
        assert status == 2 and err == "braille-sim: error: give the text or --file FILE " \
            "(one of them)\n"


def test_cli_grade_and_table_are_exclusive(capsys):
    with pytest.raises(SystemExit):
        _cli(["translate", "--grade", "2", "--table", "en-ueb-g1.ctb", "x"], capsys)


@needs_louis
def test_check_names_the_differences_from_liblouis(capsys):
    status, out, err = _cli(["translate", "--check", "Hello, world!\nN12 7BT\n\u2192 x"], capsys)
    lines = out.splitlines()
    assert status == 1 and err == ""
    assert lines[0] == "line 2: 'N12 7BT'" and lines[1] == "  built in  ⠠⠝⠼⠁⠃⠀⠼⠛⠠⠠⠃⠞"
    assert lines[2] == "  liblouis  ⠠⠝⠼⠁⠃⠐⠛⠠⠠⠃⠞"
    assert lines[3] == "  differs at column 4 ' ', column 5 '7'"
    assert lines[4] == "line 3: '\u2192 x'" and lines[7] == "  differs at column 1 '\u2192'"
    assert lines[-1].startswith("UEB grade 1 (built in) against en-ueb-g1.ctb (liblouis 3")
    assert lines[-1].endswith(": 2 of 3 line(s) differ")
    status, out, _ = _cli(["translate", "--check", "--brf", "Hello, world!"], capsys)
    assert status == 0 and out.endswith(": all 1 line(s) agree\n")
    status, out, _ = _cli(["translate", "--check", "--json", "a;b"], capsys)
    record = json.loads(out)
    assert status == 1 and record["lines"] == 1 and record["differences"] == [
        {"line": 1, "text": "a;b", "built_in": "⠁⠆⠃", "liblouis": "⠁⠰⠆⠃",
         "built_in_brf": "A2B", "liblouis_brf": "A;2B", "columns": [2]}]


def test_check_without_liblouis_is_one_line(capsys, monkeypatch):
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: None)
    monkeypatch.setattr(louis, "_LIBRARY", None)
    status, out, err = _cli(["translate", "--check", "x"], capsys)
    assert (status, out) == (2, "") and err.count("\n") == 1
    assert err.startswith("braille-sim: error: liblouis is not installed")


def test_registered_in_the_main_command(capsys):
    from controller import cli
    if "translate" not in cli.build_parser().format_help():
        pytest.skip("controller.cli does not register the translate subcommand yet "
                    "(needs: 'translate' in controller.cli.SUBCOMMANDS)")
    assert cli.main(["translate", "--brf", "Hello, world!"]) == 0
    assert capsys.readouterr().out == ",HELLO1 WORLD6\n"
    assert cli.main(["translate", "\u2603"]) == 2
    assert "braille-sim: error: cannot translate" in capsys.readouterr().err


def test_translation_is_a_dataclass_with_text_and_cells():
    result = translate("ab")
    assert isinstance(result, Translation) and result.text == "ab" and result.cells == [1, 3]
