"""Braille cells: the 6-dot pattern type and its Unicode and Braille ASCII (BRF) forms.

A cell is an int bitmask with bit k-1 set when dot k is raised, dots numbered 1-2-3 down the
left column and 4-5-6 down the right. That is exactly the offset of the Unicode braille
character from U+2800, so conversion to and from Unicode is an addition. The display has six
dots per cell: patterns with dot 7 or 8 (U+2840-U+28FF) are refused, never folded into 6 dots.
"""
from typing import Iterable

from coils.config import DOTS_PER_CELL

Cell = int                      # bit k-1 = dot k; 0 is the blank cell (a space)
BLANK: Cell = 0
ALL_SIX_DOTS: Cell = (1 << DOTS_PER_CELL) - 1      # 0x3F
UNICODE_BRAILLE_BASE = 0x2800
UNICODE_BRAILLE_LAST = 0x28FF

# North American Braille ASCII, the 64-character code of BRF (braille-ready format) files
# used by BANA ("Braille Formats", BANA) and by embossers and notetakers in North America: the
# character for each cell, indexed by the cell's bitmask. The same table is liblouis's
# tables/en-us-brf.dis; tests/test_louis.py checks the two agree, cell by cell.
NORTH_AMERICAN_BRAILLE_ASCII = (
    " A1B'K2L@CIF/MSP\"E3H9O6R^DJG>NTQ,*5<-U8V.%[$+X!&;:4\\0Z7(_?W]#Y)=")
_CELL_OF_BRF = {ch: cell for cell, ch in enumerate(NORTH_AMERICAN_BRAILLE_ASCII)}


class EightDotError(ValueError):
    """A braille pattern uses dot 7 or 8, which a 6-dot display cannot show."""


def cell(*dot_numbers: int) -> Cell:
    """The cell with the given dots raised: cell(1, 2, 5) is the letter h."""
    pattern = 0
    for dot in dot_numbers:
        if not 1 <= dot <= DOTS_PER_CELL:
            raise ValueError(f"a 6-dot cell has dots 1 to 6, not {dot}")
        pattern |= 1 << (dot - 1)
    return pattern


def dots(pattern: Cell) -> tuple:
    """The raised dots of a cell, in increasing order: dots(0b10011) == (1, 2, 5)."""
    _check_cell(pattern)
    return tuple(k + 1 for k in range(DOTS_PER_CELL) if pattern >> k & 1)


def _check_cell(pattern: Cell) -> None:
    if not isinstance(pattern, int) or not 0 <= pattern <= ALL_SIX_DOTS:
        if isinstance(pattern, int) and 0 <= pattern <= 0xFF:
            raise EightDotError(f"cell 0x{pattern:02X} uses dot 7 or 8; this is a 6-dot display")
        raise ValueError(f"not a 6-dot cell: {pattern!r} (expected an int from 0 to 63)")


def is_unicode_braille(char: str) -> bool:
    """True for the characters of the Unicode Braille Patterns block, U+2800 to U+28FF."""
    return UNICODE_BRAILLE_BASE <= ord(char) <= UNICODE_BRAILLE_LAST


def cell_of_unicode(char: str) -> Cell:
    """The cell of one Unicode braille character; EightDotError for dots 7 and 8."""
    if not is_unicode_braille(char):
        raise ValueError(f"{char!r} (U+{ord(char):04X}) is not a Unicode braille pattern")
    pattern = ord(char) - UNICODE_BRAILLE_BASE
    if pattern > ALL_SIX_DOTS:
        raise EightDotError(f"{char!r} (U+{ord(char):04X}) uses dot 7 or 8; "
                            "this is a 6-dot display")
    return pattern


def to_unicode(cells: Iterable[Cell]) -> str:
    """Unicode braille for the cells (the blank cell is U+2800, not an ASCII space)."""
    out = []
    for pattern in cells:
        _check_cell(pattern)
        out.append(chr(UNICODE_BRAILLE_BASE + pattern))
    return "".join(out)


def from_unicode(text: str) -> list:
    """The cells of a string of Unicode braille; an ASCII space is read as the blank cell."""
    return [BLANK if ch == " " else cell_of_unicode(ch) for ch in text]


def to_brf(cells: Iterable[Cell]) -> str:
    """North American Braille ASCII for the cells (letters in upper case, as BRF files have)."""
    out = []
    for pattern in cells:
        _check_cell(pattern)
        out.append(NORTH_AMERICAN_BRAILLE_ASCII[pattern])
    return "".join(out)


def from_brf(text: str) -> list:
    """The cells of a line of North American Braille ASCII (either letter case)."""
    cells = []
    for column, ch in enumerate(text, start=1):
        pattern = _CELL_OF_BRF.get(ch.upper())
        if pattern is None:
            raise ValueError(f"{ch!r} at column {column} is not North American Braille ASCII")
        cells.append(pattern)
    return cells
