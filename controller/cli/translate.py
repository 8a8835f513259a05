"""`braille-sim translate "TEXT"`: text to braille, printed as Unicode braille, BRF or JSON;
`--check` compares the built-in grade 1 with liblouis's en-ueb-g1.ctb and names the
differences."""
import json
import sys
from pathlib import Path

from controller.ueb_tables import UNKNOWN_PLACEHOLDER

_MAX_NAMED = 5                  # differing characters named per line by --check
_BYTE_ORDER_MARK = "\ufeff"


def register(sub):
    """Add the translate subcommand to an argparse subparsers object; returns its parser."""
    p = sub.add_parser("translate", help="translate text to braille cells (UEB grade 1 built "
                       "in; grade 2 and other tables through liblouis)")
    p.add_argument("text", nargs="?", help="the text to translate; '-' reads it from standard "
                   "input; each line gives one line of braille")
    p.add_argument("--file", metavar="FILE", help="read the text from FILE (UTF-8; a byte "
                   "order mark at its start is dropped)")
    choice = p.add_mutually_exclusive_group()
    choice.add_argument("--grade", type=int, choices=(1, 2), default=None,
                        help="1: uncontracted UEB, built in (default); 2: contracted UEB "
                        "(liblouis en-ueb-g2.ctb)")
    choice.add_argument("--table", metavar="NAME", help="a liblouis table, e.g. en-ueb-g1.ctb, "
                        "en-us-g2.ctb (from /usr/share/liblouis/tables)")
    choice.add_argument("--check", action="store_true", help="translate with the built-in "
                        "grade 1 and with liblouis's en-ueb-g1.ctb and name the lines and "
                        "characters where they differ (exit status 1 when they do)")
    output = p.add_mutually_exclusive_group()
    output.add_argument("--brf", action="store_true",
                        help="print North American Braille ASCII instead of Unicode braille")
    output.add_argument("--json", action="store_true", help="print one JSON object: text, "
                        "unicode, brf, table, cells as lists of dot numbers")
    p.add_argument("--mark-unknown", action="store_true",
                   help=f"put {UNKNOWN_PLACEHOLDER} for characters the table cannot translate "
                   "(named on stderr) instead of failing")
    p.set_defaults(run=run)
    return p


def read_text(text, file):
    """The text to translate: the argument, standard input ('-') or FILE, exactly one."""
    if (text is None) == (file is None):
        raise ValueError("give the text or --file FILE (one of them)")
    if file is None:
        return sys.stdin.read().rstrip("\n") if text == "-" else text
    path = Path(file)
    if not path.is_file():
        raise ValueError(f"{file}: no such file")
    try:
        content = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as err:
        raise ValueError(f"{file}: not UTF-8 text (byte {err.start})") from None
    return content.removeprefix(_BYTE_ORDER_MARK).rstrip("\n")


def run(args) -> int:
    from controller.translate import UntranslatableError, translate
    text = read_text(args.text, args.file)
    if args.check:
        return _check(text, args)
    try:
        result = translate(text, grade=args.grade or 1, table=args.table,
                           on_unknown="mark" if args.mark_unknown else "raise")
    except UntranslatableError as err:
        raise err.with_hint(f"--mark-unknown puts {UNKNOWN_PLACEHOLDER} in their place") from None
    if args.json:
        print(json.dumps(result.to_json(), ensure_ascii=False))
    else:
        print(result.brf if args.brf else result.unicode)
    if result.untranslated:
        print(f"braille-sim: warning: {UNKNOWN_PLACEHOLDER} stands for untranslated "
              f"{result.untranslated_listed()}",
              file=sys.stderr)
    return 0


def _check(text, args) -> int:
    """Print where the built-in grade 1 and liblouis's en-ueb-g1.ctb differ; 1 if they do."""
    from controller.translate import compare_with_liblouis
    from controller.ueb import TABLE_NAME
    theirs, differences = compare_with_liblouis(text)
    lines = text.count("\n") + 1
    if args.json:
        print(json.dumps({"built_in": TABLE_NAME, "liblouis": theirs, "lines": lines,
                          "differences": [_difference_json(d) for d in differences]},
                         ensure_ascii=False))
        return 1 if differences else 0
    form = "brf" if args.brf else "unicode"
    for d in differences:
        print(f"line {d.line}: {d.text!r}")
        print(f"  built in  {getattr(d.ours, form)}")
        print(f"  liblouis  {getattr(d.theirs, form)}")
        print(f"  differs at {_named(d)}")
    verdict = (f"{len(differences)} of {lines} line(s) differ" if differences
               else f"all {lines} line(s) agree")
    print(f"{TABLE_NAME} against {theirs}: {verdict}")
    return 1 if differences else 0


def _named(difference):
    """The differing characters of a line, by column, at most _MAX_NAMED of them."""
    named = [f"column {offset + 1} {char!r}" for offset, char in difference.differing]
    more = len(named) - _MAX_NAMED
    return ", ".join(named[:_MAX_NAMED]) + (f" and {more} more" if more > 0 else "")


def _difference_json(difference):
    return {"line": difference.line, "text": difference.text,
            "built_in": difference.ours.unicode, "liblouis": difference.theirs.unicode,
            "built_in_brf": difference.ours.brf, "liblouis_brf": difference.theirs.brf,
            "columns": [offset + 1 for offset, _ in difference.differing]}
