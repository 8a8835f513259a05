"""``braille-sim surface build|info`` and ``braille-sim design``: response surfaces and the
design space of a dot."""
import argparse
import dataclasses
import json
import sys

import numpy as np
import yaml

from dotfe.surface_file import SurfaceGrid, grid_steps
from controller.config import ConfigError, load_config

GRID_KEYS = tuple(f.name for f in dataclasses.fields(SurfaceGrid))   # defaults: SurfaceGrid


def value_list(name):
    """'0.1,0.2' or a range 'start:stop:step' (stop included) into a tuple of floats."""
    def parse(text):
        try:
            if ":" in text:
                start, stop, step = (float(x) for x in text.split(":"))
                if step <= 0 or stop < start:
                    raise ValueError
                return grid_steps(start, stop, step)
            return tuple(float(x) for x in text.split(",") if x.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{name} takes numbers 'a,b,c' or a range 'start:stop:step', got {text!r}") from None
    return parse


def load_grid(path):
    """A grid YAML file: any of thickness_mm, prestretch, diameter_mm (lists) and pressure_levels."""
    import difflib
    try:
        with open(path) as fh:
            data = yaml.safe_load(fh) or {}
    except yaml.YAMLError as err:
        raise ConfigError(f"{path}: not valid YAML ({str(err).splitlines()[0]})") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a grid file is a mapping of {', '.join(GRID_KEYS)}")
    for key in data:
        if key not in GRID_KEYS:
            close = difflib.get_close_matches(str(key), GRID_KEYS, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise ConfigError(f"{path}: unknown grid key '{key}'{hint}")
    return {k: (tuple(v) if isinstance(v, list) else v) for k, v in data.items()}


def register(sub, parser_class):
    surface = sub.add_parser("surface", help="build or inspect a dot response surface")
    ssub = surface.add_subparsers(dest="surface_command", required=True, parser_class=parser_class)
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
    c.add_argument("--min-thickness-mm", type=float, default=0.0,
                   help="check only cells of thicker plates (thin ones are slow to compute)")
    c.add_argument("--workers", type=int, default=1, help="local processes (default 1)")
    c.set_defaults(run=run_check)
    st = ssub.add_parser("stability", help="add the azimuthal-mode stability (wrinkling, "
                         "asymmetric writing) to a surface file's designs that lack it")
    st.add_argument("file", help="surface file (rewritten in place, atomically, design by design)")
    st.add_argument("--workers", type=int, default=1, help="local processes (default 1)")
    st.set_defaults(run=run_stability)
    d = sub.add_parser("design", help="the feasible design region of a dot, with and without "
                       "pneumatic assist (from a response surface)")
    d.add_argument("--surface", metavar="FILE", help="surface file (default: the shipped one)")
    d.add_argument("--min-height-mm", type=float, default=0.4,
                   help="smallest dot height that meets the spec (default 0.4, Library of "
                        "Congress; the paper's Fig. 3a uses 0.48)")
    d.add_argument("--plot", metavar="DIR", help="write the design-space figures (PNG) into DIR")
    d.add_argument("--json", action="store_true", help="print one JSON object")
    d.set_defaults(run=run_design)


def _grid_from_args(args):
    grid = {}
    if args.grid:
        grid.update(load_grid(args.grid))
    for key in GRID_KEYS:
        value = getattr(args, key)
        if value is not None:
            grid[key] = value
    return grid


def run_build(args):
    from dotfe.surface_build import build_command, build_surface, stderr_progress
    if args.workers < 1:
        raise ValueError("--workers must be at least 1")
    grid = SurfaceGrid(**_grid_from_args(args))
    cfg = load_config(args.config)
    computed = 0
    try:
        computed = build_surface(args.out, grid, cfg.material, cfg.mesh, workers=args.workers,
                                 dask_address=args.dask, command=build_command(grid, args.config),
                                 progress=stderr_progress, retry_failed=args.retry_failed)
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
    if args.json:
        print(json.dumps(summary))
        return 0
    print(surface.describe())
    return 0


def run_stability(args):
    from dotfe.units import section_from_mapping
    from dotfe.surface_file import read_surface
    from dotfe.design import Material, MeshSpec
    from dotfe.surface_build import stderr_progress
    from dotfe.surface_stability import add_stability
    if args.workers < 1:
        raise ValueError("--workers must be at least 1")
    payload = read_surface(args.file)
    material = section_from_mapping(Material, payload["material"])
    mesh = section_from_mapping(MeshSpec, payload["mesh"])
    count = add_stability(args.file, material, mesh, args.workers, stderr_progress)
    print(f"{args.file}: {count} designs checked against azimuthal modes")
    return 0


def run_check(args):
    from dotfe.surface import ResponseSurface
    from dotfe.surface_build import stderr_progress
    from dotfe.surface_check import cell_centres, interpolation_errors
    surface = ResponseSurface.load(args.file)
    centres = [c for c in cell_centres(surface) if c[0] >= args.min_thickness_mm]
    if not centres or args.points < 1:
        raise ValueError("no grid cell with four computed corners to check" if not centres
                         else "--points must be at least 1")
    pick = np.unique(np.linspace(0, len(centres) - 1, min(args.points, len(centres))).round())
    points = [centres[int(i)] for i in pick]
    rows = interpolation_errors(surface, points, args.workers, stderr_progress)
    names = ("height", "critical_pressure", "critical_field", "blocking_force")
    print(f"interpolation error of {surface.path} at {len(points)} cell centres (worst over "
          "the pressure levels; relative to the fresh FE run)")
    print("  t (mm)  lambda  " + "".join(f"{n:>19}" for n in names))
    worst = {n: 0.0 for n in names}
    for (t, lam, _), err in rows:
        if err is None:
            print(f"  {t:6g}  {lam:6g}  fresh FE run failed: not compared")
            continue
        print(f"  {t:6g}  {lam:6g}  " + "".join(f"{100 * err[n]:>18.2f}%" for n in names))
        worst = {n: max(worst[n], err[n]) for n in names}
    print("  worst           " + "".join(f"{100 * worst[n]:>18.2f}%" for n in names))
    return 0


def run_design(args):
    from cell.design_space import design_report, design_space
    from dotfe.surface import ResponseSurface
    from dotfe.design import HEIGHT_RANGE_MM
    space = design_space(ResponseSurface.load(args.surface),
                         (args.min_height_mm, HEIGHT_RANGE_MM[1]))
    if args.plot:
        from cell.design_plots import plot_design_space
        for path in plot_design_space(space, args.plot):
            print(f"wrote {path}", file=sys.stderr)
    print(json.dumps(space.to_dict()) if args.json else design_report(space))
    return 0
