"""Braille on a line of the display: word wrap and panning, as braille displays do.

Each line of the text starts a new display line; within it, words (runs of cells between blank
cells) are wrapped whole onto lines of ``cells_per_line``; a word longer than a line is cut at
the line's end and continues on the next (displays have no room for a hyphen rule; UEB's
continuation rules are for embossed pages). The reader pans: one display line after another.
"""


def _words(cells):
    """The words of one text line and their blank runs: [(word cells, blanks after)]."""
    words, current, blanks = [], [], 0
    for c in cells:
        if c == 0:
            blanks += 1
            continue
        if blanks and current:
            words.append((current, blanks))
            current = []
        elif blanks and not current:
            words.append(([], blanks))      # leading blanks are kept (indentation)
        blanks = 0
        current.append(c)
    if current:
        words.append((current, 0))
    return words


def wrap(cells, cells_per_line):
    """Display lines (lists of cells, none longer than ``cells_per_line``) of one text line."""
    if cells_per_line < 1:
        raise ValueError(f"cells_per_line must be at least 1, got {cells_per_line}")
    lines, line, gap = [], [], 0
    for word, blanks in _words(cells):
        if not word:                            # leading blanks: an indented line
            line, gap = [0] * min(blanks, cells_per_line), 0
            continue
        sep = gap if line else 0
        if line and len(line) + sep + len(word) > cells_per_line:
            lines.append(line)
            line, sep = [], 0
        while len(word) > cells_per_line:       # longer than a whole line: cut it
            lines.append(word[:cells_per_line])
            word = word[cells_per_line:]
        line = line + [0] * sep + word
        gap = blanks
    if line or not lines:
        lines.append(line)
    return lines


def pages(translation, cells_per_line):
    """Every display line of a translated text, in reading (panning) order."""
    out = []
    for text_line in translation.lines():
        out += wrap(text_line, cells_per_line)
    return out
