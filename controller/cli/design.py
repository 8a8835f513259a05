"""``braille-sim design``: the feasible design region of a dot, from a response surface."""
import json
import sys

from controller.cli.common import output_dir, positive_float


def register(sub):
    d = sub.add_parser("design", help="the feasible design region of a dot, with and without "
                       "pneumatic assist (from a response surface)")
    d.add_argument("--surface", metavar="FILE", help="surface file (default: the shipped one)")
    d.add_argument("--min-height-mm", type=positive_float("--min-height-mm"), default=0.4,
                   help="smallest dot height that meets the spec (default 0.4, Library of "
                        "Congress; the paper's Fig. 3a uses 0.48)")
    d.add_argument("--threshold", choices=("effective", "axisymmetric"), default="effective",
                   help="judge designs on the effective thresholds (the lower of the "
                        "axisymmetric fold and the first asymmetric onset; default) or on the "
                        "axisymmetric folds alone")
    d.add_argument("--plot", metavar="DIR", help="write the design-space figures (PNG) into DIR")
    d.add_argument("--json", action="store_true", help="print one JSON object")
    d.set_defaults(run=run)
    return d


def run(args):
    from cell.design_space import design_report, design_space
    from dotfe.surface import ResponseSurface
    from dotfe.design import HEIGHT_RANGE_MM
    if args.plot:
        output_dir("--plot", args.plot)
    space = design_space(ResponseSurface.load(args.surface),
                         (args.min_height_mm, HEIGHT_RANGE_MM[1]), args.threshold)
    if args.plot:
        from cell.design_plots import plot_design_space
        for path in plot_design_space(space, args.plot):
            print(f"wrote {path}", file=sys.stderr)
    print(json.dumps(space.to_dict()) if args.json else design_report(space))
    return 0
