"""Built-in Unified English Braille, uncontracted (grade 1): one line of print to 6-dot cells.

Rules followed, from The Rules of Unified English Braille, 2nd ed., ICEB 2013 (symbols and
their sources are in controller/ueb_tables.py and, for the general and technical symbols of
UEB Section 3 and the Guidelines for Technical Material, controller/ueb_symbols.py):
  §4.1  letters a-z.  §4.2  accented letters: the modifier precedes its letter; a capital
        indicator precedes the modifier; letters with a stroke (ø, đ) likewise.  §4.3  a
        ligature (æ) is its two letters with ⠘⠖ between; a capital one takes ⠠ on each.
        §4.4, §4.5  eng, schwa, Greek letters and the other letters of ueb_tables, capitalised
        like any letter.
  §3    general symbols; a symbol with a line through it (≠, ∉) is the symbol then ⠈⠱.
  Tech §6.1  a vulgar fraction (½) is a simple numeric fraction ⠼⠁⠌⠃, with its own ⠼ after a
        whole number (3½, Tech §6.2); the fraction slash ⁄ between digits likewise.
  §6.2  ⠼ before a digit; comma and period inside a number stay in numeric mode (1,234;
        3.5); a number that begins with a period or comma takes ⠼ before it (.7) unless a
        letter or digit comes just before (x.5, No.16 keep the full stop as punctuation).
  §6.6.1  the numeric space ⠐ for a space between thousands groups, recognised only in the
        form 1-3 digits then groups of exactly 3 ("4 500 000", not "N12 7BT"); a count before
        a 3-digit number ("3 100-page books") is misread as one number.
  §6.3  numeric mode ends at a space or any other symbol (hyphen, dash, slash, colon, letter,
        capital indicator...): the next digit takes ⠼ again (9-10, 7:30).
  §5.2, §5.6, §6.5  the grade 1 symbol indicator ⠰ before a letter a-j that follows a digit,
        or a period or comma in numeric mode (3b, 4.b); not before k-z (3rd) nor before a
        capital, whose indicator ends numeric mode (3B).
  §7    punctuation; the non-directional ASCII " becomes the opening or closing nonspecific
        quotation mark (§7.6) by position, the nondirectional ⠠⠶ when spaced on both sides;
        ’ is a closing single quote after an open ‘ when no letter follows, or when spaced
        on both sides, otherwise an apostrophe; a straight ' is an apostrophe.
        A tab or no-break space is a blank cell, like a space.
  §8.3  ⠠ before a single capital.  §8.4  ⠠⠠ before two or more capitals of a
        letters-sequence, ended by any non-letter (ANGLO-SAXON, DON'T).  §8.6  ⠠⠄ when lower
        case follows in the same letters-sequence (ABCs).  §8.5  ⠠⠠⠠ before three or more
        consecutive symbols-sequences whose letters are all capitals (letterless ones such as
        "1975" between them belong to the passage), ⠠⠄ after the last one, before closing
        marks that were opened before the passage so that indicators nest (§8.6.2).
Not implemented (documented limits): contractions (grade 2: use liblouis); §5.7 and §7.1.3
grade 1 indicators that only prevent a contracted reading (standing-alone letters, "a;b"),
which uncontracted braille does not need; grade 1 word and passage indicators (§5.3-5.4);
§6.6 numeric space beyond thousands grouping (in "16 00", a phone number or an ISBN the space
stays a space and the next group takes ⠼: telling them from two numbers needs a human);
superscripts and subscripts (§3.24), typeforms (§9: the translator takes no emphasis), general
fractions and the rest of technical notation; a capitals passage never spans lines (each line
is its own text element).
"""
import re
import unicodedata
from collections import ChainMap
from dataclasses import dataclass, field

from controller import ueb_symbols as S
from controller import ueb_tables as T
from controller.braille import EightDotError, cell_of_unicode, from_unicode, is_unicode_braille

TABLE_NAME = "UEB grade 1 (built in)"
LETTER, DIGIT, SPACE, MARK, BRAILLE, UNKNOWN = "letter", "digit", "space", "mark", "braille", "?"
_GROUPED_NUMBER = re.compile(r"(?<![\d.,])\d{1,3}(?: \d{3})+(?!\d)")    # "4 500 000"
_VULGAR_FRACTION = re.compile(r"[0-9]+\u2044[0-9]+")     # the compatibility form of ½, ⅒
_SIGNS = ChainMap(T.PUNCTUATION, T.SYMBOLS, *S.TABLES)      # print symbols that are no letters
_DIGIT_CELLS = set(T.DIGITS.values())       # a-j: read as digits in numeric mode


@dataclass
class _Symbol:
    """One print symbol of the line and the braille that stands for it."""
    kind: str
    pos: int                                   # offset of its (first) character in the line
    char: str
    parts: list = field(default_factory=list)  # (braille string, offset): modifiers, then letter
    upper: bool = False
    role: str = ""                 # "open", "close", "point" (. and ,), "fraction line"...
    reason: str = ""               # why an UNKNOWN symbol has no braille
    body_at: int = 0               # a letter's modifiers are parts[:body_at]
    capital_again: list = field(default_factory=list)  # parts a capital ⠠ repeats before (Æ)


def translate_line(line: str):
    """(cells, source offsets, unknowns) for one line without its newline. Each unknown is
    (offset, char, reason) and stands in the cells as ueb_tables.UNKNOWN_PLACEHOLDER."""
    symbols = _classify(line)
    before, after = _capitals_indicators(symbols)
    return _emit(symbols, before, after)


def _classify(line):
    symbols, open_single = [], 0
    numeric_spaces = {m.start() + k for m in _GROUPED_NUMBER.finditer(line)
                      for k, ch in enumerate(m.group()) if ch == " "}
    for pos, ch in enumerate(line):
        prev = line[pos - 1] if pos else ""
        after_char = line[pos + 1] if pos + 1 < len(line) else ""
        if symbols and _attach_combining_mark(symbols[-1], ch, pos):
            continue
        sym = _Symbol(MARK, pos, ch)
        if pos in numeric_spaces:
            sym.role, sym.parts = "numeric space", [(T.NUMERIC_SPACE, pos)]
        elif ch in T.SPACES or ch == "\u2800":
            sym.kind = SPACE
            sym.parts = [("⠀", pos)]
        elif ch in T.DIGITS:
            sym.kind, sym.parts = DIGIT, [(T.DIGITS[ch], pos)]
        elif _VULGAR_FRACTION.fullmatch(unicodedata.normalize("NFKD", ch)):
            symbols += _fraction_symbols(ch, pos)
            continue
        elif ch == T.FRACTION_SLASH:
            sym.role, sym.parts = "fraction line", [(T.SIMPLE_FRACTION_LINE, pos)]
        elif is_unicode_braille(ch):
            _classify_braille(sym)
        elif ch in ('"', "\u2019"):
            open_single = _classify_quote(sym, prev, after_char, open_single)
        elif ch in _SIGNS:
            open_single += ch == "\u2018"
            sym.role = ("open" if ch in T.OPENERS else "close" if ch in T.CLOSERS
                        else "point" if ch in ".," else "")
            sym.parts = [(_SIGNS[ch], pos)]
        else:
            _classify_letter(sym)
        symbols.append(sym)
    return symbols


def _attach_combining_mark(last, ch, pos):
    """Whether ch, a combining mark, belongs to the symbol before it: a modifier goes before
    its letter (UEB §4.2.1), a negating line after its symbol (≠ is = and U+0338)."""
    if ch in T.MODIFIERS and last.kind == LETTER:
        last.parts.insert(last.body_at, (T.MODIFIERS[ch], pos))
        last.body_at += 1
        last.capital_again = [i + 1 for i in last.capital_again]
        return True
    if ch in S.NEGATING_MARKS and last.kind == MARK and last.parts:
        last.parts.append((S.NEGATION, pos))
        return True
    return False


def _fraction_symbols(ch, pos):
    """A vulgar fraction (½) as its digits and fraction line (Tech §6.1); the first digit
    starts a number of its own, also after a whole number (3½, Tech §6.2)."""
    symbols = []
    for k, part in enumerate(unicodedata.normalize("NFKD", ch)):
        if part == T.FRACTION_SLASH:
            symbols.append(_Symbol(MARK, pos, ch, [(T.SIMPLE_FRACTION_LINE, pos)],
                                   role="fraction line"))
        else:
            symbols.append(_Symbol(DIGIT, pos, ch, [(T.DIGITS[part], pos)],
                                   role="fraction start" if k == 0 else ""))
    return symbols


def _classify_quote(sym, prev, after_char, open_single):
    """The ASCII double quote and ’ by position (UEB §7.6); returns the open ‘ count. Standing
    alone (nothing but spaces either side) they neither open nor close: the nondirectional "
    and the closing single quote; ’ elsewhere closes an open ‘ unless a letter follows, else
    it is an apostrophe."""
    pos = sym.pos
    alone = prev in T.SPACES | {""} and after_char in T.SPACES | {""}
    if sym.char == '"':
        opening = prev == "" or prev in T.SPACES or prev in T.OPENERS or prev in "-\u2013\u2014/"
        sym.role = "" if alone else "open" if opening else "close"
        sym.parts = [(T.NONDIRECTIONAL_DOUBLE_QUOTE if alone else
                      T.OPENING_DOUBLE_QUOTE if opening else T.CLOSING_DOUBLE_QUOTE, pos)]
        return open_single
    closing = alone or (open_single > 0 and not after_char.isalpha())
    sym.role = "close" if closing else ""
    sym.parts = [(T.CLOSING_SINGLE_QUOTE if closing else T.APOSTROPHE, pos)]
    return max(open_single - closing, 0)


def _classify_braille(sym):
    try:
        cell_of_unicode(sym.char)
    except EightDotError:
        sym.kind, sym.reason = UNKNOWN, "needs dots 7-8; the display has 6"
        return
    sym.kind, sym.parts = BRAILLE, [(sym.char, sym.pos)]


def _letter_body(lower):
    """The braille of a lower-case letter, one string per letter it is written with (two for
    a ligature, UEB §4.3); None when it is no letter the tables know."""
    if lower in T.LETTERS:
        return [T.LETTERS[lower]]
    if lower in T.OTHER_LETTERS:
        return [T.OTHER_LETTERS[lower]]
    if lower in T.GREEK_LETTERS:
        return [T.GREEK_LETTER_INDICATOR + T.GREEK_LETTERS[lower]]
    if lower in T.LIGATURES:
        first, second = T.LIGATURES[lower]
        return [T.LETTERS[first], T.LIGATURE_INDICATOR + T.LETTERS[second]]
    return None


def _classify_letter(sym):
    """A letter (possibly accented: decomposed into letter and modifiers), a symbol known in
    a decomposed form (≠, 〈), or unknown."""
    base, *marks = unicodedata.normalize("NFD", sym.char)
    lower = base.lower()
    if lower in T.STROKED_LETTERS:
        lower, stroke = T.STROKED_LETTERS[lower]
        marks.insert(0, stroke)
    body = _letter_body(lower)
    if body is not None and all(m in T.MODIFIERS for m in marks):
        sym.kind, sym.upper = LETTER, base.isupper()
        sym.parts = [(T.MODIFIERS[m], sym.pos) for m in marks]
        sym.body_at = len(sym.parts)
        sym.capital_again = [len(sym.parts) + k for k in range(1, len(body))]
        sym.parts += [(braille, sym.pos) for braille in body]
    elif base in _SIGNS and all(m in S.NEGATING_MARKS for m in marks):
        sym.parts = [(_SIGNS[base], sym.pos)] + [(S.NEGATION, sym.pos)] * len(marks)
    else:
        sym.kind = UNKNOWN


def _sequences(symbols):
    """(start, end) index ranges of the symbols-sequences: the runs between spaces."""
    ranges, start = [], None
    for i, sym in enumerate(symbols + [_Symbol(SPACE, -1, " ")]):
        if sym.kind != SPACE and start is None:
            start = i
        elif sym.kind == SPACE and start is not None:
            ranges.append((start, i))
            start = None
    return ranges


def _all_capitals(symbols, start, end):
    """None for a sequence without letters; else whether all its letters are capitals."""
    letters = [s for s in symbols[start:end] if s.kind == LETTER]
    return all(s.upper for s in letters) if letters else None


def _capitals_passages(symbols):
    """(first, last) sequence ranges of the capitals passages (UEB §8.5)."""
    passages, run = [], []                  # run: sequences that could make one passage
    for start, end in _sequences(symbols) + [(len(symbols), len(symbols))]:
        caps = _all_capitals(symbols, start, end) if start < end else False
        if caps is None and run:
            run.append((start, end, False))
            continue
        if caps:
            run.append((start, end, True))
            continue
        while run and not run[-1][2]:       # a passage ends on a capitalised sequence
            run.pop()
        if sum(1 for r in run if r[2]) >= 3:
            passages.append(((run[0][0], run[0][1]), (run[-1][0], run[-1][1])))
        run = []
    return passages


def _capitals_indicators(symbols):
    """Indicator strings to emit before and after given symbol indices (UEB §8)."""
    before, after, in_passage = {}, {}, set()
    for (first_start, first_end), (last_start, last_end) in _capitals_passages(symbols):
        in_passage.update(range(first_start, last_end))
        letters = [i for i in range(first_start, first_end) if symbols[i].kind == LETTER]
        before[letters[0]] = T.CAPITALS_PASSAGE_INDICATOR
        openers = sum(1 for i in range(first_start, letters[0]) if symbols[i].role == "open")
        closers = 0
        while (closers < openers and last_end - 1 - closers > last_start
               and symbols[last_end - 1 - closers].role == "close"):
            closers += 1
        after[last_end - 1 - closers] = T.CAPITALS_TERMINATOR
    i = 0
    while i < len(symbols):
        if symbols[i].kind != LETTER or i in in_passage:
            i += 1
            continue
        end = i
        while end < len(symbols) and symbols[end].kind == LETTER:
            end += 1
        _word_capitals(symbols, i, end, before, after)
        i = end
    return before, after


def _word_capitals(symbols, start, end, before, after):
    """Capital indicators inside one letters-sequence symbols[start:end] (UEB §8.3-8.4, 8.6)."""
    i = start
    while i < end:
        if not symbols[i].upper:
            i += 1
            continue
        run_end = i
        while run_end < end and symbols[run_end].upper:
            run_end += 1
        if run_end - i == 1:
            before[i] = T.CAPITAL_LETTER_INDICATOR
        else:
            before[i] = T.CAPITALS_WORD_INDICATOR
            if run_end < end:               # lower case follows in the same letters-sequence
                after[run_end - 1] = T.CAPITALS_TERMINATOR
        i = run_end


def _starts_number(symbols, i):
    """A period or comma that begins a number (".7"): a digit follows, no letter precedes."""
    nxt = symbols[i + 1] if i + 1 < len(symbols) else None
    prev = symbols[i - 1] if i else None
    return nxt is not None and nxt.kind == DIGIT and (prev is None or prev.kind != LETTER)


def _emit(symbols, before, after):
    cells, sources, unknowns, numeric = [], [], [], False

    def put(braille, pos):
        for pattern in from_unicode(braille):
            cells.append(pattern)
            sources.append(pos)

    for i, sym in enumerate(symbols):
        prefix = before.get(i, "")
        if sym.kind == LETTER and numeric and not prefix and sym.parts[0][0][0] in _DIGIT_CELLS:
            put(T.GRADE_1_SYMBOL_INDICATOR, sym.pos)
        put(prefix, sym.pos)
        if sym.kind == DIGIT and (not numeric or sym.role == "fraction start"):
            put(T.NUMERIC_INDICATOR, sym.pos)
        elif sym.role == "point" and not numeric and _starts_number(symbols, i):
            put(T.NUMERIC_INDICATOR, sym.pos)
            numeric = True
        if sym.kind == UNKNOWN:
            unknowns.append((sym.pos, sym.char, sym.reason))
            put(T.UNKNOWN_PLACEHOLDER, sym.pos)
        for k, (braille, pos) in enumerate(sym.parts):
            if k in sym.capital_again and prefix == T.CAPITAL_LETTER_INDICATOR:
                put(prefix, pos)            # each letter of a capital ligature (UEB §4.3)
            put(braille, pos)
        continues = sym.kind == DIGIT or (
            sym.role in ("point", "numeric space", "fraction line") and numeric)
        numeric = continues and i not in after
        put(after.get(i, ""), sym.pos)
    return cells, sources, unknowns
