"""Unified English Braille symbols as data, for the built-in uncontracted (grade 1) translator.

Source of every entry: The Rules of Unified English Braille, Second Edition 2013, International
Council on English Braille (ICEB), cited below as "UEB §n" (section of the Rules); "Tech §n" is
the ICEB's Guidelines for Technical Material (2008, updated 2014); a few letters and signs the
Rules do not list are as the ICEB symbols list gives them, which liblouis's
en-ueb-symbols_harness.yaml quotes (tests/test_ueb_harness.py runs every case of it). Each
symbol is written as Unicode braille, whose dots can be read off directly (⠠ is dot 6, ⠤ dots
3-6). The general and technical symbols of UEB Section 3 are in controller/ueb_symbols.py.
These symbols were also compared with liblouis 3.24's en-ueb-g1.ctb on this project's
development machine (tests/test_louis.py keeps that comparison running where liblouis is).
"""

# UEB §4.1: the English alphabet (lower-case letters; capitals take the §8 indicators).
LETTERS = dict(zip("abcdefghijklmnopqrstuvwxyz",
                   "⠁⠃⠉⠙⠑⠋⠛⠓⠊⠚⠅⠇⠍⠝⠕⠏⠟⠗⠎⠞⠥⠧⠺⠭⠽⠵"))

# UEB §6.1-6.2: in numeric mode the letters a-j are the digits 1-9 and 0.
DIGITS = dict(zip("1234567890", "⠁⠃⠉⠙⠑⠋⠛⠓⠊⠚"))

# Indicators.
NUMERIC_INDICATOR = "⠼"              # UEB §6.2 (dots 3-4-5-6); also sets grade 1 mode, §5.6
GRADE_1_SYMBOL_INDICATOR = "⠰"       # UEB §5.2 (dots 5-6)
CAPITAL_LETTER_INDICATOR = "⠠"       # UEB §8.3: dot 6 prefix, the next letter is a capital
CAPITALS_WORD_INDICATOR = "⠠⠠"       # UEB §8.4: capitals mode for the letters-sequence
CAPITALS_PASSAGE_INDICATOR = "⠠⠠⠠"   # UEB §8.5: capitals mode for three or more sequences
CAPITALS_TERMINATOR = "⠠⠄"           # UEB §8.6
NUMERIC_SPACE = "⠐"                  # UEB §6.6.1: a space separating digit groups of a number

# UEB §7 (punctuation). The ASCII double quote is non-directional in print: the translator
# picks the opening or closing nonspecific quotation mark (UEB §7.6) from its position.
PUNCTUATION = {
    ",": "⠂",          # comma, UEB §7; also the comma inside numbers, §6.2
    ";": "⠆",          # semicolon
    ":": "⠒",          # colon
    ".": "⠲",          # full stop (period); also the decimal point in numbers, §6.2
    "!": "⠖",          # exclamation mark
    "?": "⠦",          # question mark
    "'": "⠄",          # apostrophe (a straight single quote is always taken as one)
    "-": "⠤",          # hyphen, UEB §7.2
    "\u2010": "⠤",     # ‐ hyphen
    "\u2011": "⠤",     # ‑ non-breaking hyphen
    "\u2013": "⠠⠤",    # – en dash: the dash, UEB §7.2 (and Appendix 3)
    "\u2014": "⠠⠤",    # — em dash: the dash, UEB §7.2
    "\u2015": "⠐⠠⠤",   # ― horizontal bar: the long dash, UEB §7.2
    "\u2026": "⠲⠲⠲",   # … ellipsis, UEB §7.3
    "(": "⠐⠣",         # round brackets (parentheses), UEB §7
    ")": "⠐⠜",
    "[": "⠨⠣",         # square brackets, UEB §7
    "]": "⠨⠜",
    "{": "⠸⠣",         # curly brackets (braces), UEB §7
    "}": "⠸⠜",
    "/": "⠸⠌",         # forward slash (solidus), UEB §7
    "\\": "⠸⠡",        # backslash, UEB §7
    "\u201c": "⠦",     # “ opening nonspecific quotation mark, UEB §7.6
    "\u201d": "⠴",     # ” closing nonspecific quotation mark, UEB §7.6
    "\u2018": "⠠⠦",    # ‘ opening single quotation mark, UEB §7.6
    "\u00ab": "⠸⠦",    # « opening angle quotation mark (guillemet), UEB §7.6
    "\u00bb": "⠸⠴",    # » closing angle quotation mark, UEB §7.6
    "\u00a1": "⠘⠰⠖",   # ¡ inverted exclamation mark, UEB §7 (ICEB symbols list)
    "\u00bf": "⠘⠰⠦",   # ¿ inverted question mark
}
OPENING_DOUBLE_QUOTE = "⠦"           # UEB §7.6, for an ASCII " that opens a quotation
CLOSING_DOUBLE_QUOTE = "⠴"           # UEB §7.6, for an ASCII " that closes one
NONDIRECTIONAL_DOUBLE_QUOTE = "⠠⠶"   # UEB §7.6, for an ASCII " spaced on both sides
CLOSING_SINGLE_QUOTE = "⠠⠴"          # UEB §7.6, for ’ closing a ‘ (else ’ is an apostrophe)
APOSTROPHE = "⠄"                     # UEB §7

# UEB §3 (general symbols).
SYMBOLS = {
    "&": "⠈⠯",         # ampersand, UEB §3.1
    "*": "⠐⠔",         # asterisk, UEB §3.3
    "\u2020": "⠈⠠⠹",   # † dagger, UEB §3.3
    "\u2021": "⠈⠠⠻",   # ‡ double dagger, UEB §3.3
    "\u2022": "⠸⠲",    # • bullet, UEB §3.5
    "^": "⠈⠢",         # caret, UEB §3.6
    "@": "⠈⠁",         # commercial at, UEB §3.7
    "\u00a9": "⠘⠉",    # © copyright, UEB §3.8
    "\u00ae": "⠘⠗",    # ® registered
    "\u2122": "⠘⠞",    # ™ trademark
    "$": "⠈⠎",         # dollar, UEB §3.10
    "\u00a2": "⠈⠉",    # ¢ cent
    "\u00a3": "⠈⠇",    # £ pound
    "\u20ac": "⠈⠑",    # € euro
    "\u00a5": "⠈⠽",    # ¥ yen
    "\u00b0": "⠘⠚",    # ° degree, UEB §3.11
    "\u2032": "⠶",     # ′ prime (feet, minutes), UEB §3.15
    "\u2033": "⠶⠶",    # ″ double prime (inches, seconds), UEB §3.15
    "+": "⠐⠖",         # plus, UEB §3.17
    "=": "⠐⠶",         # equals
    "\u00d7": "⠐⠦",    # × multiplication
    "\u00f7": "⠐⠌",    # ÷ division
    "\u2212": "⠐⠤",    # − minus
    "<": "⠈⠣",         # less-than
    ">": "⠈⠜",         # greater-than
    "#": "⠸⠹",         # number sign, UEB §3.19
    "\u00b6": "⠘⠏",    # ¶ paragraph sign, UEB §3.20
    "\u00a7": "⠘⠎",    # § section sign
    "%": "⠨⠴",         # percent, UEB §3.21
    "~": "⠈⠔",         # tilde (swung dash), UEB §3.25
    "_": "⠨⠤",         # low line (underscore), UEB §7.2.3
}

# UEB §4.2: modifiers (accents), written before the letter they modify (§4.2.1); a capital
# indicator goes before the modifier (§4.2.2, §8.3). Keys are Unicode combining marks; an
# accented letter such as é is decomposed (NFD) into its letter and marks.
MODIFIERS = {
    "\u0300": "⠘⠡",    # grave
    "\u0301": "⠘⠌",    # acute
    "\u0302": "⠘⠩",    # circumflex
    "\u0303": "⠘⠻",    # tilde
    "\u0304": "⠈⠤",    # macron
    "\u0306": "⠈⠬",    # breve
    "\u0308": "⠘⠒",    # diaeresis (umlaut)
    "\u030a": "⠘⠫",    # ring
    "\u030c": "⠘⠬",    # caron (háček)
    "\u0327": "⠘⠯",    # cedilla
    "\u0335": "⠈⠒",    # short stroke overlay: horizontal stroke
    "\u0336": "⠈⠒",    # long stroke overlay: horizontal stroke
    "\u0337": "⠈⠡",    # short solidus overlay: diagonal stroke
    "\u0338": "⠈⠡",    # long solidus overlay: diagonal stroke
}

# UEB §4.2: letters with a stroke have no Unicode decomposition; this table gives one, into
# the letter and the stroke (horizontal U+0335, ⠈⠒, or diagonal U+0337, ⠈⠡, as the glyph's
# stroke lies). Keys are lower case; a capital is looked up by its lower-case form.
STROKED_LETTERS = {
    "\u0111": "d\u0335",   # đ
    "\u0127": "h\u0335",   # ħ
    "\u0167": "t\u0335",   # ŧ
    "\u0180": "b\u0335",   # ƀ
    "\u0268": "i\u0335",   # ɨ (capital Ɨ)
    "\u01b6": "z\u0335",   # ƶ
    "\u01e5": "g\u0335",   # ǥ
    "\u0249": "j\u0335",   # ɉ
    "\u024d": "r\u0335",   # ɍ
    "\u024f": "y\u0335",   # ɏ
    "\u1d7d": "p\u0335",   # ᵽ (capital Ᵽ)
    "\ua741": "k\u0335",   # ꝁ
    "\ua751": "p\u0335",   # ꝑ p with stroke through descender
    "\ua757": "q\u0335",   # ꝗ q with stroke through descender
    "\ua799": "f\u0335",   # ꞙ
    "\u00f8": "o\u0337",   # ø
    "\u0142": "l\u0337",   # ł
    "\u2c65": "a\u0337",   # ⱥ (capital Ⱥ)
    "\u023c": "c\u0337",   # ȼ
    "\u2c66": "t\u0337",   # ⱦ (capital Ⱦ)
    "\u0247": "e\u0337",   # ɇ
    "\ua743": "k\u0337",   # ꝃ
    "\ua759": "q\u0337",   # ꝙ
    "\ua75f": "v\u0337",   # ꝟ
}

# UEB §4.3: a ligature is its two letters with the ligature indicator ⠘⠖ between them; a
# capital ligature (Æ) takes a capital indicator on each letter (⠠⠁⠠⠘⠖⠑, ICEB symbols list).
LIGATURE_INDICATOR = "⠘⠖"
LIGATURES = {"\u00e6": "ae", "\u0153": "oe", "\u0133": "ij"}      # æ œ ĳ

# Letters outside the English alphabet that are signs of their own (lower case; a capital
# takes ⠠ before the sign): UEB §4.4 eng and schwa; sharp s and the Old English letters as the
# ICEB symbols list gives them.
OTHER_LETTERS = {
    "\u014b": "⠘⠝",     # ŋ eng, UEB §4.4
    "\u0259": "⠸⠢",     # ə schwa (capital Ə), UEB §4.4
    "\u00df": "⠨⠮",     # ß sharp s (capital ẞ)
    "\u00f0": "⠼⠫",     # ð eth
    "\u00fe": "⠼⠮",     # þ thorn
    "\u01bf": "⠼⠺",     # ƿ wynn (capital Ƿ)
    "\u021d": "⠼⠽",     # ȝ yogh
}

# UEB §4.5: Greek letters, the Greek letter indicator ⠨ then the letter's cell. Final sigma is
# sigma. A capital takes ⠠ before the indicator; accents (tonos) come through MODIFIERS.
GREEK_LETTER_INDICATOR = "⠨"
GREEK_LETTERS = dict(zip("αβγδεζηθικλμνξοπρςστυφχψω",
                         "⠁⠃⠛⠙⠑⠵⠱⠹⠊⠅⠇⠍⠝⠭⠕⠏⠗⠎⠎⠞⠥⠋⠯⠽⠺"))

# Tech §6.1 (simple numeric fractions): numerator, ⠌, denominator under one numeric indicator.
# A vulgar fraction character (½) is read through its Unicode compatibility form (1⁄2); a
# fraction after a whole number takes its own numeric indicator (mixed number, Tech §6.2).
SIMPLE_FRACTION_LINE = "⠌"
FRACTION_SLASH = "\u2044"

# Characters that open or close a bracketed or quoted stretch: a capitals passage that starts
# inside one ends before its closing mark, so that indicators nest (UEB §8.6.2).
OPENERS = set("([{\u201c\u2018\u00ab")
CLOSERS = set(")]}\u201d\u00bb")

# Not UEB: what stands for a character the table cannot translate when the caller asks for
# marking instead of an error. All six dots, chosen because it is easy to feel on the display;
# note that in contracted braille it is also the wordsign "for", so the Translation's
# `untranslated` list, not the cell, is the record of what was replaced.
UNKNOWN_PLACEHOLDER = "⠿"

# Whitespace other than the space that is shown as a blank cell (a tab is not a braille
# concept; a no-break space is a space).
SPACES = {" ", "\t", "\u00a0"}
