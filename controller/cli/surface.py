"""``braille-sim surface build|info|check|stability``: dot response surfaces."""
import argparse
import math
import json
import sys

from dotfe.surface_file import grid_steps
from dotfe.surface_tools import GRID_KEYS
from controller.cli.common import number, say


MAX_GRID_VALUES = 200        # per axis: a grid of more is days of FE work, refused


def value_list(name):
    """'0.1,0.2' or a range 'start:stop:step' (stop included) into a tuple of positive finite
    floats (at most MAX_GRID_VALUES)."""
    def parse(text):
        try:
            if ":" in text:
                start, stop, step = (float(x) for x in text.split(":"))
                if not (step > 0 and stop >= start and (stop - start) / step < MAX_GRID_VALUES):
                    raise ValueError
                values = grid_steps(start, stop, step)
            else:
                values = tuple(float(x) for x in text.split(",") if x.strip())
            if not values or len(values) > MAX_GRID_VALUES or \
                    not all(math.isfinite(v) and v > 0 for v in values):
                raise ValueError
            return values
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{name} takes positive finite numbers 'a,b,c' or a range 'start:stop:step' (at "
                f"most {MAX_GRID_VALUES} values), got {text!r}") from None
    return parse


def register(sub):
    surface = sub.add_parser("surface", help="build or inspect a dot response surface")
    ssub = surface.add_subparsers(dest="surface_command", required=True,
                                  parser_class=type(surface))
    b = ssub.add_parser("build", help="characterize a grid of designs into a surface file "
                        "(parallel, resumable)")
    b.add_argument("--out", metavar="FILE", default="surface.json",
                   help="surface file to write; an existing one of the same grid is resumed")
    b.add_argument("--grid", metavar="YAML", help="grid file (keys: " + ", ".join(GRID_KEYS) + ")")
    b.add_argument("--thickness-mm", type=value_list("--thickness-mm"))
    b.add_argument("--prestretch", type=value_list("--prestretch"))
    b.add_argument("--diameter-mm", type=value_list("--diameter-mm"))
    b.add_argument("--pressure-levels", type=int, metavar="N",
                   help="odd number of dP levels over (-0.9, 0.9) P_cr (default 5)")
    b.add_argument("--config", metavar="FILE", help="device configuration for material and "
                   "mesh (YAML); default: shipped")
    b.add_argument("--workers", type=int, default=1, help="local processes (default 1)")
    b.add_argument("--dask", metavar="tcp://HOST:PORT", help="run on this Dask scheduler")
    b.add_argument("--retry-failed", action="store_true",
                   help="also recompute the designs whose records list a failure")
    b.set_defaults(run=run_build)
    i = ssub.add_parser("info", help="print what a surface file holds")
    i.add_argument("file", nargs="?", help="surface file (default: the shipped one)")
    i.add_argument("--json", action="store_true", help="print one JSON object")
    i.set_defaults(run=run_info)
    c = ssub.add_parser("check", help="measure the interpolation error: fresh FE runs at the "
                        "centres of grid cells against the surface")
    c.add_argument("file", nargs="?", help="surface file (default: the shipped one)")
    c.add_argument("--points", type=int, default=8, metavar="N",
                   help="cell centres to check, spread over the grid (default 8)")
    c.add_argument("--min-thickness-mm", type=number, default=0.0,
                   help="check only cells of thicker plates (thin ones are slow to compute)")
    c.add_argument("--workers", type=int, default=1, help="local processes (default 1)")
    c.set_defaults(run=run_check)
    st = ssub.add_parser("stability", help="add the azimuthal-mode stability (wrinkling, "
                         "asymmetric writing) to a surface file's designs that lack it")
    st.add_argument("file", help="surface file (rewritten in place, atomically, design by design)")
    st.add_argument("--workers", type=int, default=1, help="local processes (default 1)")
    st.set_defaults(run=run_stability)
    return surface


def _workers(args):
    if args.workers < 1:
        raise ValueError("--workers must be at least 1")


def run_build(args):
    from dotfe.surface_build import build_command, build_surface
    from dotfe.surface_tools import surface_grid
    from controller.config import load_config
    _workers(args)
    grid = surface_grid(args.grid, **{key: getattr(args, key) for key in GRID_KEYS})
    cfg = load_config(args.config)
    computed = 0
    try:
        computed = build_surface(args.out, grid, cfg.material, cfg.mesh, workers=args.workers,
                                 dask_address=args.dask, command=build_command(grid, args.config),
                                 progress=say, retry_failed=args.retry_failed)
    except KeyboardInterrupt:
        print(f"braille-sim: interrupted; every finished design is saved in {args.out}: rerun "
              "the same command to compute the rest", file=sys.stderr)
        return 130
    print(f"{args.out}: {computed} designs computed")
    return run_info(argparse.Namespace(file=args.out, json=False))


def run_info(args):
    from dotfe.surface import ResponseSurface
    surface = ResponseSurface.load(args.file)
    summary = surface.summary()
    print(json.dumps(summary) if args.json else surface.describe())
    return 0


def run_check(args):
    from dotfe.surface_tools import interpolation_report
    _workers(args)
    if args.points < 1:
        raise ValueError(f"--points must be at least 1, got {args.points}")
    print(interpolation_report(args.file, args.points, args.min_thickness_mm, args.workers, say))
    return 0


def run_stability(args):
    from dotfe.surface_tools import add_stability_to_file
    _workers(args)
    count = add_stability_to_file(args.file, args.workers, say)
    print(f"{args.file}: {count} designs checked against azimuthal modes")
    return 0
