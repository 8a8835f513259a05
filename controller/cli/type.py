"""`braille-sim type "TEXT"`: the main job. The text in braille on the simulated display, the
firmware's refresh plan, and the verified outcome of every refresh a reader would see."""
import argparse
import json
import sys
import unicodedata
from pathlib import Path

from controller.cli.common import add_config, add_no_cache, number, output_dir, say
from controller.report_type import STEPPED_UP_TO


def register(sub):
    p = sub.add_parser("type", help="show text on the simulated display: braille, the refresh "
                       "plan, and every dot verified (the main job)")
    p.add_argument("text", nargs="?", help="the text; '-' reads standard input")
    p.add_argument("--file", metavar="FILE", help="read the text from FILE (UTF-8)")
    choice = p.add_mutually_exclusive_group()
    choice.add_argument("--grade", type=int, choices=(1, 2), default=None,
                        help="1: uncontracted UEB, built in (default); 2: liblouis en-ueb-g2")
    choice.add_argument("--table", metavar="NAME", help="a liblouis table")
    p.add_argument("--lines", type=int, metavar="N", help="show at most N display lines "
                   "(panning through the text); default: all")
    p.add_argument("--model", choices=("auto", "stepped", "slots"), default="auto",
                   help=f"stepped: every pulse time-stepped; slots: per-dot dynamic thresholds "
                   f"(fast); auto: stepped up to {STEPPED_UP_TO} refreshes")
    p.add_argument("--power-loss-ms", type=_not_negative, metavar="T", help="cut the power T "
                   "ms into the first refresh, then power up and recover")
    p.add_argument("--mark-unknown", action="store_true", help="show a placeholder cell for "
                   "characters the table cannot translate (named on stderr) instead of failing")
    add_config(p)
    add_no_cache(p)
    p.add_argument("--surface", metavar="FILE", help="response surface (default: the shipped one)")
    p.add_argument("--plot", metavar="DIR", help="write the timeline PNG into DIR (up to 6 "
                   "time-stepped refreshes: chamber pressure, coil currents and dot states, a "
                   "panel each; more: one bar a refresh)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)
    return p


def _not_negative(text):
    value = number(text)                 # a finite number, else a one-line error
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0 ms, got {text}")
    return value


def _text(args):
    """The text to show: the argument, standard input ('-') or --file (UTF-8, a byte-order
    mark at its start dropped), without invisible format characters (``_visible``)."""
    if (args.text is None) == (args.file is None):
        raise ValueError("give the text or --file FILE (one of them)")
    if args.file:
        path = Path(args.file)
        if not path.is_file():
            raise ValueError(f"{args.file}: no such file")
        try:
            text = path.read_text(encoding="utf-8-sig").rstrip("\n")
        except UnicodeDecodeError as err:
            raise ValueError(f"{args.file}: not UTF-8 text (byte {err.start})") from None
    else:
        text = sys.stdin.read().rstrip("\n") if args.text == "-" else args.text
    text = _visible(text)
    if not text.strip():
        raise ValueError("the text is empty: nothing to show")
    return text


def _visible(text):
    """``text`` without Unicode format characters (category Cf: zero-width space and joiners,
    the soft hyphen, a byte-order mark): they draw nothing, and braille has no cell for them.
    Saying so on stderr, once per kind."""
    dropped = {}
    for c in text:
        if unicodedata.category(c) == "Cf":
            dropped[c] = dropped.get(c, 0) + 1
    for c, n in dropped.items():
        name = unicodedata.name(c, "format character")
        print(f"  ... dropped {n} x U+{ord(c):04X} ({name.lower()}): it draws nothing and "
              "has no braille cell", file=sys.stderr)
    return "".join(c for c in text if c not in dropped)


def run(args):
    from controller.report_type import type_text
    if args.lines is not None and args.lines < 1:
        raise ValueError(f"--lines must be at least 1, got {args.lines}")
    if args.plot:
        output_dir("--plot", args.plot)        # before the simulation, not after
    summary, report = type_text(_text(args), grade=args.grade or 1, table=args.table,
                                lines=args.lines, model=args.model,
                                power_loss_ms=args.power_loss_ms, config=args.config,
                                surface=args.surface, plot=args.plot,
                                progress=say, cache=not args.no_cache,
                                mark_unknown=args.mark_unknown)
    for path in summary.get("plots", []):
        print(f"wrote {path}", file=sys.stderr)
    if args.json:
        print(json.dumps(summary, ensure_ascii=False))
    else:
        print(report)
    return 0 if summary["all_correct"] else 1
