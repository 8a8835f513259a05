"""Braille on a line of the display: word wrap and panning, as braille displays do.

Each line of the text starts a new display line; within it, words (runs of cells between blank
cells) are wrapped whole onto lines of ``cells_per_line``. A word longer than a line is divided
as UEB divides a word between braille lines (The Rules of Unified English Braille, 2nd ed.
2013, ICEB; ``divide``):

- §10.13.1: a hyphen (dots 3-6) ends each part but the last; at a hyphen the word already has
  (in its latter half of the line), it is divided there with no hyphen added (§10.13);
- §6.10.1-6.10.5: inside numeric mode (§6.1.1, §6.2.1, §6.3.1) the one-cell line continuation
  indicator (dot 5) ends the part instead, after a separating comma where one is near the
  line's end (§6.10.2); it does not end numeric mode, so the next part has no numeric
  indicator (a hyphen would end it, §6.3.1);
- §1.2.5-1.2.7: a part never ends on a prefix (dots 3-4-5-6, or a cell of right-column dots
  only): a prefix belongs to the root after it.

The word is divided on its cells as translated: grade 2's contraction rules for divided words
(§10.13.2 on) are not applied. The reader pans: one display line after another.
"""

HYPHEN = 0b100100              # dots 3-6, UEB §7.2
LINE_CONTINUATION = 0b010000   # dot 5, the one-cell line continuation indicator, UEB §6.10.3
NUMERIC_INDICATOR = 0b111100   # dots 3-4-5-6, UEB §6.1.1
COMMA = 0b000010               # dot 2
PREFIXES = {0b001000, 0b010000, 0b011000, 0b100000, 0b101000, 0b110000, 0b111000,
            NUMERIC_INDICATOR}                        # UEB §1.2.5: the 8 prefixes
# what numeric mode may hold (UEB §6.2.1): digits a-j, full stop, comma, the numeric space's
# dot 5 (with its digit) and the line continuation indicator, the simple fraction line
NUMERIC_MODE = {1, 3, 9, 25, 17, 11, 27, 19, 10, 26, 0b110010, COMMA, 0b010000, 0b001100}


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
        if len(word) > cells_per_line:          # longer than a whole line: divide it
            *parts, word = divide(word, cells_per_line)
            lines += parts
        line = line + [0] * sep + word
        gap = blanks
    if line or not lines:
        lines.append(line)
    return lines


def numeric_after(cells):
    """Whether numeric mode holds after ``cells`` (UEB §6.1.1: set by the numeric indicator;
    §6.3.1: ended by any symbol numeric mode may not hold, §6.2.1)."""
    on = False
    for c in cells:
        on = c == NUMERIC_INDICATOR or (on and c in NUMERIC_MODE)
    return on


def _division_point(word, start, width):
    """Where (index into ``word``) the part from ``start`` ends: (end, mark added or None)."""
    reach = start + width
    for k in range(reach, start + width // 2, -1):          # an own hyphen, not a sign's
        if word[k - 1] == HYPHEN and (k - 2 < start or word[k - 2] not in PREFIXES):
            return k, None
    k = reach - 1                                            # one cell left for the mark
    numeric = numeric_after(word[:k])
    if numeric:
        commas = [j for j in range(k, start + width // 2, -1) if word[j - 1] == COMMA]
        k = commas[0] if commas else k
    while k - 1 > start and word[k - 1] in PREFIXES:        # never end on a prefix
        k -= 1
    return k, LINE_CONTINUATION if numeric_after(word[:k]) else HYPHEN


def divide(word, width):
    """The parts (each at most ``width`` cells) of a word longer than ``width``, as UEB
    divides a word between lines (module docstring); a line of one cell has no room for a
    mark, and the word is cut there."""
    if width < 2:
        return [word[k:k + 1] for k in range(len(word))]
    parts, start = [], 0
    while len(word) - start > width:
        end, mark = _division_point(word, start, width)
        parts.append(word[start:end] + ([mark] if mark is not None else []))
        start = end
    return parts + [word[start:]]


def pages(translation, cells_per_line):
    """Every display line of a translated text, in reading (panning) order."""
    out = []
    for text_line in translation.lines():
        out += wrap(text_line, cells_per_line)
    return out
