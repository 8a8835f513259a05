"""``braille-sim dot``: characterize one dot by finite elements."""
import json
import os
import sys

from controller.cli.common import add_config, number, output_dir, output_file, positive_float, say
from dotfe.design import DotDesign

MAX_SWEEP_LEVELS = 101       # a sweep of more levels is hours of FE work: refused
MAX_MODES = 32
# the four dP = 0 steps after fabrication take 0.6-1.3 s each: a third process buys little
DEFAULT_WORKERS = min(2, os.cpu_count() or 1)


def register(sub):
    p = sub.add_parser("dot", help="characterize one dot by finite elements (fabrication, "
                       "critical pressure, critical field, blocking force)")
    add_config(p)
    shipped = DotDesign()      # the shipped device file's dot (tests/test_config.py)
    p.add_argument("--thickness-mm", type=positive_float("--thickness-mm"),
                   help="plate thickness t (default: the device file's; shipped "
                        f"{shipped.thickness * 1e3:g} mm)")
    p.add_argument("--prestretch", type=positive_float("--prestretch"),
                   help="pre-stretch lambda (default: the device file's; shipped "
                        f"{shipped.prestretch:g})")
    p.add_argument("--diameter-mm", type=positive_float("--diameter-mm"),
                   help="dot diameter D (default: the device file's; shipped "
                        f"{shipped.diameter * 1e3:g} mm)")
    p.add_argument("--pressure-kPa", type=number, action="append", default=[], metavar="DP",
                   help="also compute B_c (and F for DP > 0) at this pressure difference; repeatable")
    p.add_argument("--sweep", type=int, default=0, metavar="N",
                   help="sweep B_c over dP in (-P_cr, P_cr) and F over [0, P_cr) with N levels")
    p.add_argument("--mesh-level", type=int, default=0, choices=range(0, 3),
                   help="0: production mesh; each level splits every element in two in both "
                        "directions (a convergence check: 4x the unknowns a level)")
    p.add_argument("--modes", type=int, default=8, metavar="N",
                   help="check the ON state and the writing and suction paths against azimuthal "
                        "Fourier modes n = 1..N (0: skip); default 8")
    p.add_argument("--workers", type=int, default=DEFAULT_WORKERS, metavar="N",
                   help="processes for the steps after fabrication, which are independent "
                        f"(default {DEFAULT_WORKERS}: this machine's cores, at most 2)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--save", metavar="FILE", help="save the full characterization (JSON)")
    p.add_argument("--plot", metavar="DIR", help="write PNG figures of the curves into DIR")
    p.set_defaults(run=run)
    return p


def _design(dot, args):
    """The configured dot with the options' changes (mm on the command line, m inside)."""
    import dataclasses
    changes = {k: v * 1e-3 for k, v in (("thickness", args.thickness_mm),
                                        ("diameter", args.diameter_mm)) if v is not None}
    if args.prestretch is not None:
        changes["prestretch"] = args.prestretch
    return dataclasses.replace(dot, **changes)


def run(args):
    from dotfe import characterize
    from dotfe.report import dot_report, dot_summary_json, plot_dot
    from controller.config import load_config
    cfg = load_config(args.config)
    design = _design(cfg.dot, args)
    mesh = cfg.mesh
    for _ in range(args.mesh_level):
        mesh = mesh.refined()
    if args.sweep < 0 or args.sweep == 1 or args.sweep > MAX_SWEEP_LEVELS:
        raise ValueError(f"--sweep needs 0 (none) or 2 to {MAX_SWEEP_LEVELS} levels")
    if not 0 <= args.modes <= MAX_MODES:
        raise ValueError(f"--modes needs 0 (skip) or a number of modes up to {MAX_MODES}")
    if args.workers < 1:
        raise ValueError("--workers must be at least 1")
    if args.save:
        output_file("--save", args.save)
    if args.plot:
        output_dir("--plot", args.plot)
    mesh.elements_along_radius(design)       # an absurd D/t is refused here, not run for hours
    result = characterize(design, cfg.material, mesh, pressures_kPa=args.pressure_kPa,
                          sweep_levels=args.sweep, azimuthal_modes=args.modes,
                          progress=say, workers=args.workers)      # on stderr: with --json too
    if args.save:
        result.save(args.save)
        print(f"wrote {args.save}", file=sys.stderr)
    if args.plot:
        path, _ = plot_dot(result, args.plot)
        print(f"wrote {path}", file=sys.stderr)
    print(json.dumps(dot_summary_json(result)) if args.json else dot_report(result))
    return 0 if result.converged else 1
