"""``braille-sim margins``: does the configured device's half-select scheme work?"""
import json
import sys

from controller.cli.common import add_config, add_no_cache, output_dir, say


def register(sub):
    p = sub.add_parser("margins", help="write and read margins of the configured device "
                       "(half-select: field and pressure against the scattered thresholds)")
    add_config(p)
    add_no_cache(p)
    p.add_argument("--surface", metavar="FILE", help="response surface (default: the shipped one)")
    p.add_argument("--lines", type=int, default=20, help="Monte Carlo lines for the write yield")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="DIR", help="write PNG figures of the margins into DIR "
                   "(B_c spread against the write fields, the read window)")
    p.set_defaults(run=run)
    return p


def run(args):
    from cell.margins_report import margins_report
    from controller.build_cache import BuildCache
    from controller.margins import device_line_margins
    from controller.config import load_config
    cfg = load_config(args.config)
    if args.lines < 1:
        raise ValueError("--lines must be at least 1")
    if args.plot:
        output_dir("--plot", args.plot)    # a bad DIR fails before the margins are computed
    m, line = device_line_margins(cfg, args.surface, args.lines, say,
                                  BuildCache(say=say, enabled=not args.no_cache))
    if args.plot:
        from cell.margins_plots import plot_margins
        for path in plot_margins(m, line, cfg, args.plot)[0]:
            print(f"wrote {path}", file=sys.stderr)
    print(json.dumps(m.to_dict(), default=float) if args.json
          else margins_report(m, cfg, args.lines))
    return 0 if m.works else 1
