"""`braille-sim translate "TEXT"`: text to braille, printed as Unicode braille, BRF or JSON."""
import json
import sys

from controller.ueb_tables import UNKNOWN_PLACEHOLDER


def register(sub):
    """Add the translate subcommand to an argparse subparsers object; returns its parser."""
    p = sub.add_parser("translate", help="translate text to braille cells (UEB grade 1 built "
                       "in; grade 2 and other tables through liblouis)")
    p.add_argument("text", help="the text to translate; '-' reads it from standard input; "
                   "each line gives one line of braille")
    choice = p.add_mutually_exclusive_group()
    choice.add_argument("--grade", type=int, choices=(1, 2), default=None,
                        help="1: uncontracted UEB, built in (default); 2: contracted UEB "
                        "(liblouis en-ueb-g2.ctb)")
    choice.add_argument("--table", metavar="NAME", help="a liblouis table, e.g. en-ueb-g1.ctb, "
                        "en-us-g2.ctb (from /usr/share/liblouis/tables)")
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


def run(args) -> int:
    from controller.translate import UntranslatableError, translate
    text = sys.stdin.read().rstrip("\n") if args.text == "-" else args.text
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
        listed = ", ".join(f"{ch!r} at offset {offset}" for offset, ch in result.untranslated)
        print(f"braille-sim: warning: {UNKNOWN_PLACEHOLDER} stands for untranslated {listed}",
              file=sys.stderr)
    return 0
