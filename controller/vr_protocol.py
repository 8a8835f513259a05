"""BRLTTY's Virtual ('vr') braille driver protocol, and the rule that puts its 8-dot cells on
our 6-dot line.

The protocol (BRLTTY's Drivers/Braille/Virtual/README) is plain-text lines of space-delimited
words, numbers and double-quoted strings (escapes: \\\\, \\", \\Xhh), case-blind outside
strings. The display sends ``cells COLUMNS`` first, then may send any BRLTTY command name
(``FWINRT``, ``LNDN``, ``Route 3``, ...) and ``quit``; the driver sends ``Braille "DOTS"`` (the dot
numbers of each cell, ``|`` between cells), ``Visual "TEXT"`` and ``Status "DOTS"``.

The 6-dot rule (``six_dot``): dots 1-6 of a cell are shown as sent; dots 7 and 8, which our
cells do not have, are not shown, and every one of them is counted and reported (the refresh
log's ``dots_7_8_dropped``, the live view, a warning on the first): never dropped silently.
BRLTTY sends them for capitals in its default 8-dot text table and for the underline cursor;
``-t brf`` and the preferences in ``controller.brltty.SIX_DOT_PREFERENCES`` avoid them.
"""
from dataclasses import dataclass

from coils.config import DOTS_PER_CELL

SIX_DOT_MASK = (1 << DOTS_PER_CELL) - 1          # dots 1-6
MAX_LINE_BYTES = 64 * 1024                       # a longer line is garbage, not a command
_ESCAPES = {"\\": "\\", '"': '"'}
_DRIVER_COMMANDS = ("braille", "visual", "status")


class ProtocolError(ValueError):
    """A line from the driver that does not follow the protocol (one line of text)."""


@dataclass(frozen=True)
class Message:
    """One line from the driver: ``kind`` is "braille" (``cells``: 8-dot bitmasks, bit k-1 =
    dot k), "visual" or "status" (``text``: the string)."""
    kind: str
    text: str = ""
    cells: tuple = ()


def decode(raw: bytes) -> str:
    """The text of one received line, without its LF or CR LF; ProtocolError when it is not
    UTF-8 text (binary garbage)."""
    line = raw.rstrip(b"\n").rstrip(b"\r")
    try:
        text = line.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ProtocolError(f"not UTF-8 text (byte 0x{line[err.start]:02X} at "
                            f"{err.start})") from None
    if any(ord(c) < 0x20 and c != "\t" for c in text):
        raise ProtocolError("control characters in a command line")
    return text


def _string(rest: str) -> str:
    """The quoted string that ``rest`` is (leading blanks allowed), unescaped."""
    rest = rest.strip(" \t")
    if not rest.startswith('"'):
        raise ProtocolError("expected a double-quoted string")
    out, k = [], 1
    while k < len(rest):
        c = rest[k]
        if c == '"':
            if rest[k + 1:].strip(" \t"):
                raise ProtocolError("text after the closing quote")
            return "".join(out)
        if c == "\\":
            nxt = rest[k + 1:k + 2]
            if nxt in _ESCAPES:
                out.append(_ESCAPES[nxt])
                k += 2
                continue
            if nxt in ("X", "x"):
                try:
                    out.append(chr(int(rest[k + 2:k + 4], 16)))
                except ValueError:
                    raise ProtocolError("bad \\X escape in a string") from None
                k += 4
                continue
            raise ProtocolError(f"unknown escape \\{nxt} in a string")
        out.append(c)
        k += 1
    raise ProtocolError("unterminated string")


def parse_dots(text: str) -> tuple:
    """The cells of a dots string ("1257|15||6": cells split by '|', dot numbers 1-8, blanks
    ignored) as 8-dot bitmasks."""
    cells = []
    for k, field in enumerate(text.split("|"), start=1):
        mask = 0
        for ch in field.replace(" ", "").replace("\t", ""):
            if not "1" <= ch <= "8":
                raise ProtocolError(f"cell {k}: {ch!r} is not a dot number 1-8")
            mask |= 1 << (int(ch) - 1)
        cells.append(mask)
    return tuple(cells)


def parse(raw: bytes) -> Message:
    """The message of one line from the driver; ProtocolError (one line) when malformed or
    unknown."""
    text = decode(raw)
    word, _, rest = text.strip(" \t").partition(" ")
    kind = word.lower()
    if not kind:
        raise ProtocolError("empty command line")
    if kind not in _DRIVER_COMMANDS:
        raise ProtocolError(f"unknown command {word[:20]!r}")
    string = _string(rest)
    if kind == "visual":
        return Message(kind, text=string)
    return Message(kind, text=string, cells=parse_dots(string))


def six_dot(cells) -> tuple:
    """(6-dot cells, dropped) of 8-dot cells by the 6-dot rule: dots 7-8 are not shown;
    ``dropped`` lists (cell number from 1, dot) of each one left out."""
    shown, dropped = [], []
    for k, mask in enumerate(cells, start=1):
        shown.append(mask & SIX_DOT_MASK)
        dropped += [(k, dot) for dot in (7, 8) if mask >> (dot - 1) & 1]
    return shown, dropped


def cells_line(columns: int) -> bytes:
    return f"cells {int(columns)}\n".encode()


def command_line(command: str) -> bytes:
    """The line that sends a BRLTTY command ("FWINRT", "Route 3", "quit"): a name of letters
    and digits and an optional number; ValueError otherwise (never a malformed line out)."""
    parts = command.split()
    if not 1 <= len(parts) <= 2 or not parts[0].isalnum() or not parts[0].isascii():
        raise ValueError(f"not a BRLTTY command: {command!r} (a name such as FWINRT, "
                         "optionally a number: Route 3)")
    if len(parts) == 2 and not (parts[1].isdigit() and parts[1].isascii()):
        raise ValueError(f"not a BRLTTY command: {command!r} (its operand must be a number)")
    return (" ".join(parts) + "\n").encode()
