"""liblouis through ctypes: grade 2 and any other installed braille table, as 6-dot cells.

Only the system library is used (Debian's liblouis20 and liblouis-data), no Python binding.
Output is requested as dot patterns (dotsIO) in Unicode braille (ucBrl), so the result does
not depend on a table's display (.dis) mapping. Mode values are liblouis.h's translationModes
in liblouis 3.x: dotsIO = 4, ucBrl = 64, noUndefined = 128 (2.x headers had ucBrl = 128,
which is why versions before 3 are refused).
"""
import ctypes
import ctypes.util
import difflib
import os
import re

from controller.braille import ALL_SIX_DOTS, UNICODE_BRAILLE_BASE, UNICODE_BRAILLE_LAST
from controller.ueb_tables import UNKNOWN_PLACEHOLDER

MODE_DOTS_IO, MODE_UNICODE_BRAILLE, MODE_NO_UNDEFINED = 4, 64, 128
DEFAULT_TABLES_DIR = "/usr/share/liblouis/tables"
TABLE_EXTENSIONS = (".ctb", ".utb", ".tbl", ".cti", ".uti", ".dis")
INSTALL_HINT = ("install Debian's liblouis20 and liblouis-data "
                "(apt-get install liblouis20 liblouis-data) for --grade 2 and --table")

_ESCAPE = re.compile(r"\\(x[0-9a-fA-F]{4}|y[0-9a-fA-F]{5}|z[0-9a-fA-F]{8}|.)", re.DOTALL)
_ESCAPED_CHARS = {"e": "\x1b", "f": "\f", "n": "\n", "r": "\r", "s": " ", "t": "\t", "v": "\v"}
_LIBRARY = None                     # the loaded library; tests reset it to simulate absence
_UNDEFINED_CACHE = {}               # (table path, char) -> True when the table lacks the char
_log_messages = []
_LOG_CALLBACK_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_char_p)


class LouisUnavailable(RuntimeError):
    """liblouis (the library or its tables) is not installed."""


class TableNotFound(ValueError):
    """No liblouis table of that name."""


class LouisError(RuntimeError):
    """liblouis refused a table or a translation."""


@_LOG_CALLBACK_TYPE
def _keep_log_message(level, message):
    # liblouis writes its errors to stderr by default; keep them for our one-line messages
    _log_messages.append(message.decode("utf-8", "replace"))


def library():
    """The loaded liblouis; LouisUnavailable, saying what to install, when it is absent."""
    global _LIBRARY
    if _LIBRARY is not None:
        return _LIBRARY
    name = ctypes.util.find_library("louis")
    if name is None:
        raise LouisUnavailable(f"liblouis is not installed: {INSTALL_HINT}")
    try:
        lib = ctypes.CDLL(name)
    except OSError as err:
        raise LouisUnavailable(f"liblouis ({name}) could not be loaded ({err}): {INSTALL_HINT}")
    lib.lou_version.restype = ctypes.c_char_p
    lib.lou_charSize.restype = ctypes.c_int
    lib.lou_checkTable.argtypes = [ctypes.c_char_p]
    lib.lou_registerLogCallback(_keep_log_message)
    major = lib.lou_version().decode().split(".")[0]
    if not major.isdigit() or int(major) < 3:
        raise LouisUnavailable(f"liblouis {lib.lou_version().decode()} is too old (3.0 or "
                               f"newer is needed): {INSTALL_HINT}")
    _LIBRARY = lib
    return lib


def missing_reason():
    """None when liblouis and its UEB tables load, else why not (for the tests' needs_library
    marker, like coils.spice.ngspice_missing_reason)."""
    try:
        library()
        find_table("en-ueb-g2.ctb")
    except (LouisUnavailable, TableNotFound) as err:
        return str(err)
    return None


def version() -> str:
    return library().lou_version().decode()


def tables_dirs() -> list:
    """Where tables are looked for: $LOUIS_TABLEPATH (comma-separated), then Debian's place."""
    dirs = [d for d in os.environ.get("LOUIS_TABLEPATH", "").split(",") if d]
    return dirs + [DEFAULT_TABLES_DIR]


def find_table(name: str) -> str:
    """The path of the table NAME (a file name such as en-ueb-g2.ctb, the same without its
    extension, or a path); TableNotFound with close matches when there is none."""
    if os.sep in name:
        if os.path.isfile(name):
            return os.path.abspath(name)
        raise TableNotFound(f"no liblouis table file {name}")
    dirs = [d for d in tables_dirs() if os.path.isdir(d)]
    if not dirs:
        raise LouisUnavailable(f"liblouis tables are not installed (no {DEFAULT_TABLES_DIR}): "
                               f"{INSTALL_HINT}")
    for directory in dirs:
        for candidate in [name] + [name + ext for ext in (".ctb", ".utb")]:
            path = os.path.join(directory, candidate)
            if os.path.isfile(path):
                return path
    known = sorted({f for d in dirs for f in os.listdir(d) if f.endswith(TABLE_EXTENSIONS)})
    close = difflib.get_close_matches(name, known, n=3, cutoff=0.6)
    hint = f" (did you mean {', '.join(close)}?)" if close else f"; the tables are in {dirs[0]}"
    raise TableNotFound(f"no liblouis table named {name!r}{hint}")


def check_table(path: str) -> None:
    """LouisError, with liblouis's own reason, when the table does not compile."""
    lib = library()
    del _log_messages[:]
    if not lib.lou_checkTable(os.fsencode(path)):
        reason = "; ".join(m for m in _log_messages if m) or "no reason given"
        raise LouisError(f"liblouis could not compile table {os.path.basename(path)}: {reason}")


def _encode(text):
    """The widechar buffer for text (liblouis is built with 2- or 4-byte characters) and, for
    each code unit, the offset of the character it belongs to."""
    size = library().lou_charSize()
    if size == 4:
        return text.encode("utf-32-le"), list(range(len(text))), size
    units, owner = [], []
    for offset, ch in enumerate(text):
        encoded = ch.encode("utf-16-le")
        units.append(encoded)
        owner += [offset] * (len(encoded) // 2)
    return b"".join(units), owner, size


def _translate(path, text, mode):
    """liblouis's output characters and, for each, the offset of its source character."""
    lib = library()
    data, owner, size = _encode(text)
    n_units = len(owner)
    capacity = 16 * n_units + 64
    for _ in range(4):              # grow the buffer when the output did not fit
        inbuf = ctypes.create_string_buffer(data, len(data))
        outbuf = ctypes.create_string_buffer(capacity * size)
        inlen, outlen = ctypes.c_int(n_units), ctypes.c_int(capacity)
        input_pos = (ctypes.c_int * capacity)()
        ok = lib.lou_translate(os.fsencode(path), inbuf, ctypes.byref(inlen), outbuf,
                               ctypes.byref(outlen), None, None, None, input_pos, None, mode)
        if not ok:
            raise LouisError(f"liblouis could not translate {text!r} with "
                             f"{os.path.basename(path)}")
        if inlen.value >= n_units:
            break
        capacity *= 4
    else:
        raise LouisError(f"liblouis output for {text!r} did not fit in {capacity} cells")
    raw = outbuf.raw[:outlen.value * size].decode("utf-32-le" if size == 4 else "utf-16-le")
    return raw, [owner[min(p, n_units - 1)] for p in input_pos[:outlen.value]]


def is_undefined(path: str, char: str) -> bool:
    """Whether the table has no braille for char: alone, with noUndefined, it gives nothing.
    (Without noUndefined liblouis writes an escape such as '\\x2603' in braille instead.)"""
    key = (path, char)
    if key not in _UNDEFINED_CACHE:
        raw, _ = _translate(path, char, MODE_DOTS_IO | MODE_UNICODE_BRAILLE | MODE_NO_UNDEFINED)
        _UNDEFINED_CACHE[key] = raw == ""
    return _UNDEFINED_CACHE[key]


def translate_line(path: str, line: str):
    """(cells, source offsets, unknowns) for one line, like ueb.translate_line: what the table
    cannot translate, and output with dots 7-8, becomes one placeholder per character."""
    if not line:
        return [], [], []
    raw, sources = _translate(path, line, MODE_DOTS_IO | MODE_UNICODE_BRAILLE)
    undefined = {i for i, ch in enumerate(line) if not ch.isspace() and is_undefined(path, ch)}
    cells, cell_sources, unknowns = [], [], {}
    for out_char, source in zip(raw, sources):
        code = ord(out_char)
        if not UNICODE_BRAILLE_BASE <= code <= UNICODE_BRAILLE_LAST:
            raise LouisError(f"liblouis gave {out_char!r}, not a braille pattern, for "
                             f"{line!r} (dotsIO|ucBrl mode not honoured?)")
        pattern = code - UNICODE_BRAILLE_BASE
        reason = ("" if source in undefined else
                  "needs dots 7-8; the display has 6" if pattern > ALL_SIX_DOTS else None)
        if reason is None:
            cells.append(pattern)
            cell_sources.append(source)
        elif source not in unknowns:      # one placeholder for the whole escape sequence
            unknowns[source] = (source, line[source], reason)
            cells.append(ord(UNKNOWN_PLACEHOLDER) - UNICODE_BRAILLE_BASE)
            cell_sources.append(source)
    return cells, cell_sources, sorted(unknowns.values())


def unescape(text: str) -> str:
    """A string as liblouis reads its tables and test files: \\\\ is a backslash, \\s a space,
    \\xhhhh (\\yhhhhh, \\zhhhhhhhh) a character by its code, any other escaped character is
    itself (liblouis's parseChars)."""
    def replace(match):
        code = match.group(1)
        return chr(int(code[1:], 16)) if len(code) > 1 else _ESCAPED_CHARS.get(code, code)
    return _ESCAPE.sub(replace, text)


def display_table(name: str) -> dict:
    """{character: cell} of a liblouis display table (.dis) such as text_nabcc.dis; a cell may
    use dots 7-8 (bit 6-7), as liblouis's 8-dot displays do."""
    cells = {}
    with open(find_table(name), encoding="utf-8") as handle:
        for line in handle:
            fields = line.split()
            if len(fields) >= 3 and fields[0] == "display":
                dot_numbers = "" if fields[2] == "0" else fields[2]
                cells[unescape(fields[1])] = sum(1 << (int(d) - 1) for d in dot_numbers)
    return cells


def translate_to_display(path: str, text: str) -> str:
    """liblouis's own output for text, in the characters of the table's display table, as its
    test harness (lou_checkyaml) compares it: no dotsIO, no 6-dot check, no placeholders."""
    return _translate(path, text, 0)[0] if text else ""
