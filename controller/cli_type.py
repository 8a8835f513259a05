"""`braille-sim type "TEXT"`: the main job. The text in braille on the simulated display, the
firmware's refresh plan, and the verified outcome of every refresh a reader would see."""
import json
import sys
import time
from pathlib import Path

from controller.translate import UntranslatableError, translate

STEPPED_UP_TO = 5        # refreshes simulated time-stepped by default; more use the slot model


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
    p.add_argument("--config", metavar="FILE", help="device configuration (YAML); default: shipped")
    p.add_argument("--surface", metavar="FILE", help="response surface (default: the shipped one)")
    p.add_argument("--plot", metavar="FILE", help="write the timeline (chamber pressure, coil "
                   "currents, dot states) as PNG")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)
    return p


def _not_negative(text):
    import argparse
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of ms, got {text!r}") from None
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"must be >= 0 ms, got {text}")
    return value


def _text(args):
    if (args.text is None) == (args.file is None):
        raise ValueError("give the text or --file FILE (one of them)")
    if args.file:
        path = Path(args.file)
        if not path.is_file():
            raise ValueError(f"{args.file}: no such file")
        try:
            return path.read_text(encoding="utf-8").rstrip("\n")
        except UnicodeDecodeError as err:
            raise ValueError(f"{args.file}: not UTF-8 text (byte {err.start})") from None
    return sys.stdin.read().rstrip("\n") if args.text == "-" else args.text


def _display(args):
    from dotfe.surface import ResponseSurface
    from controller.config import load_config
    from controller.display import Display
    config = load_config(args.config)
    surface = ResponseSurface.load(args.surface) if args.surface else None
    say = None if args.json else (lambda s: print(f"  ... {s}", file=sys.stderr, flush=True))
    return Display.build(config, surface, progress=say)


def run(args):
    from controller.layout import pages
    if args.lines is not None and args.lines < 1:
        raise ValueError(f"--lines must be at least 1, got {args.lines}")
    text = _text(args)
    try:
        translation = translate(text, grade=args.grade or 1, table=args.table)
    except UntranslatableError as err:
        raise err.with_hint("the display shows only what the table translates") from None
    if args.plot:
        from controller.timeline_plot import check_plot_path
        check_plot_path(args.plot)
        if args.model == "slots":
            raise ValueError("--plot needs the time-stepped model (--model stepped or auto)")
    display = _display(args)
    lines = pages(translation, display.cells_per_line)[:args.lines]
    model = args.model if args.model != "auto" else (
        "stepped" if len(lines) <= STEPPED_UP_TO or args.plot else "slots")
    start = time.perf_counter()
    results, recovery = [], None
    for k, cells in enumerate(lines):
        loss = args.power_loss_ms * 1e-3 if (k == 0 and args.power_loss_ms is not None) else None
        results.append(display.show_cells(cells, model, power_loss_at=loss))
        if loss is not None:
            recovery = display.power_up(model)
    wall = time.perf_counter() - start
    from controller import report_type
    if args.plot:
        from controller.timeline_plot import plot_timeline
        plot_timeline(results + ([recovery] if recovery else []), display, args.plot)
    summary = report_type.summary(translation, lines, results, recovery, display, model, wall)
    if args.json:
        print(json.dumps(summary, ensure_ascii=False))
    else:
        print(report_type.text_report(summary, results, display))
        if args.plot:
            print(f"timeline written to {args.plot}")
    return 0 if summary["all_correct"] else 1

