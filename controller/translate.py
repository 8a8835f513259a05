"""Text to braille cells for the display: the one entry point, translate().

Grade 1 (uncontracted Unified English Braille) is built in (controller/ueb.py) and needs no
system library; grade 2 (en-ueb-g2.ctb) and any other table go through liblouis
(controller/louis.py). Each line of the text is translated on its own. Characters a table
cannot translate are never dropped: translate() raises UntranslatableError naming them, or,
with on_unknown="mark", puts ueb_tables.UNKNOWN_PLACEHOLDER (⠿) in their place and lists
them in Translation.untranslated.
"""
from dataclasses import dataclass, field

from controller import ueb
from controller.braille import dots, to_brf, to_unicode
from controller.ueb_tables import UNKNOWN_PLACEHOLDER

GRADE_2_TABLE = "en-ueb-g2.ctb"
_MAX_LISTED = 5                     # unknown characters named in one error message


@dataclass(frozen=True)
class Translation:
    """The braille for a text. Offsets are 0-based indices into `text`."""
    text: str
    cells: list                  # every line's cells, one after the other (int bitmasks)
    table: str                   # the table's name, e.g. "UEB grade 1 (built in)"
    untranslated: list           # (offset, char) of each character replaced by the placeholder
    source: list                 # for each cell, the offset of the character it stands for
    line_starts: list            # index into cells where each line begins; [0] for one line
    unicode: str = field(init=False)   # Unicode braille, lines separated by "\n"
    brf: str = field(init=False)       # North American Braille ASCII, lines separated by "\n"

    def __post_init__(self):
        object.__setattr__(self, "unicode", "\n".join(to_unicode(c) for c in self.lines()))
        object.__setattr__(self, "brf", "\n".join(to_brf(c) for c in self.lines()))

    def lines(self) -> list:
        """The cells of each line. Within a line the blank cell 0 separates words."""
        ends = self.line_starts[1:] + [len(self.cells)]
        return [self.cells[a:b] for a, b in zip(self.line_starts, ends)]

    def untranslated_listed(self) -> str:
        """The untranslated characters as a user reads them: "'☺' at offset 5, ..."."""
        return ", ".join(f"{ch!r} at offset {offset}" for offset, ch in self.untranslated)

    def to_json(self) -> dict:
        return {"text": self.text, "unicode": self.unicode, "brf": self.brf,
                "table": self.table, "cells": [list(dots(c)) for c in self.cells],
                "line_starts": self.line_starts,
                "untranslated": [[offset, char] for offset, char in self.untranslated]}


class UntranslatableError(ValueError):
    """Characters the table has no braille for (or that need dots 7-8)."""

    def __init__(self, text, unknowns, table, hint=f"on_unknown='mark' puts "
                 f"{UNKNOWN_PLACEHOLDER} in their place"):
        self.text, self.unknowns, self.table, self.hint = text, unknowns, table, hint
        super().__init__(self._message())

    def with_hint(self, hint):
        """The same error with another remedy named (the command line has its own)."""
        return UntranslatableError(self.text, self.unknowns, self.table, hint)

    def _message(self):
        multiline = "\n" in self.text
        named = []
        for offset, char, reason in self.unknowns[:_MAX_LISTED]:
            line = self.text.count("\n", 0, offset)
            column = offset - (self.text.rfind("\n", 0, offset) + 1) + 1
            where = f"line {line + 1}, column {column}" if multiline else f"column {column}"
            note = f", {reason}" if reason else ""
            named.append(f"{char!r} (U+{ord(char):04X}{note}) at {where}")
        more = len(self.unknowns) - _MAX_LISTED
        listed = ", ".join(named) + (f" and {more} more" if more > 0 else "")
        return f"cannot translate {listed} with {self.table}; {self.hint}"


def translate(text: str, grade: int = 1, table: str = None,
              on_unknown: str = "raise") -> Translation:
    """Braille for text: grade 1 built in, grade 2 or a named liblouis table through liblouis.
    on_unknown: "raise" (UntranslatableError) or "mark" (placeholder, listed)."""
    if on_unknown not in ("raise", "mark"):
        raise ValueError(f"on_unknown must be 'raise' or 'mark', not {on_unknown!r}")
    if grade not in (1, 2):
        raise ValueError(f"grade must be 1 or 2, not {grade!r}")
    if table is not None and grade != 1:
        raise ValueError("give a grade or a table, not both")
    if table is None and grade == 1:
        translate_line, table_name = ueb.translate_line, ueb.TABLE_NAME
    else:
        translate_line, table_name = _louis_translator(table or GRADE_2_TABLE)
    cells, source, line_starts, unknowns, offset = [], [], [], [], 0
    for line in text.split("\n"):
        body = line[:-1] if line.endswith("\r") else line     # a CRLF line ending
        line_cells, line_source, line_unknowns = translate_line(body)
        line_starts.append(len(cells))
        cells += line_cells
        source += [offset + p for p in line_source]
        unknowns += [(offset + p, ch, why) for p, ch, why in line_unknowns]
        offset += len(line) + 1
    if unknowns and on_unknown == "raise":
        raise UntranslatableError(text, unknowns, table_name)
    return Translation(text=text, cells=cells, table=table_name,
                       untranslated=[(p, ch) for p, ch, _ in unknowns],
                       source=source, line_starts=line_starts)


def _louis_translator(table):
    """A translate_line for a liblouis table, and the table's display name."""
    from controller import louis
    louis.library()                 # LouisUnavailable first: it says what to install
    path = louis.find_table(table)
    louis.check_table(path)
    name = f"{path.rsplit('/', 1)[-1]} (liblouis {louis.version()})"
    return (lambda line: louis.translate_line(path, line)), name


CHECK_TABLE = "en-ueb-g1.ctb"       # what `translate --check` compares the built-in grade 1 with


@dataclass(frozen=True)
class LineDifference:
    """One line where the built-in grade 1 and liblouis's table give different braille."""
    line: int                    # 1-based
    text: str                    # the print line
    ours: Translation
    theirs: Translation
    differing: list              # (0-based offset in the line, char) whose braille differs


def compare_with_liblouis(text: str, table: str = CHECK_TABLE):
    """(liblouis table name, [LineDifference]) for the lines of text whose built-in grade 1
    braille differs from liblouis's `table`. Untranslatable characters are marked on both
    sides, so they count as differences only when one side knows them."""
    differences, theirs_name = [], ""
    for number, line in enumerate(text.split("\n"), start=1):
        line = line[:-1] if line.endswith("\r") else line
        ours = translate(line, on_unknown="mark")
        theirs = translate(line, table=table, on_unknown="mark")
        theirs_name = theirs.table
        if ours.cells != theirs.cells:
            by_ours, by_theirs = _cells_by_source(ours), _cells_by_source(theirs)
            offsets = sorted(set(by_ours) | set(by_theirs))
            differing = [(o, line[o]) for o in offsets if by_ours.get(o) != by_theirs.get(o)]
            differences.append(LineDifference(number, line, ours, theirs, differing))
    return theirs_name, differences


def _cells_by_source(translation):
    """{offset of a print character: the cells that stand for it}."""
    cells = {}
    for cell, offset in zip(translation.cells, translation.source):
        cells.setdefault(offset, []).append(cell)
    return cells
