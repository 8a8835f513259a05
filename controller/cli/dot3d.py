"""``braille-sim dot3d``: one dot in 3-D (``dotfe.solid3d``): fabrication, the tilted field
through the snap ON -> OFF at dP = 0, the critical pressure P_cr and the field under the
pressure assist dP = -0.45 P_cr (``--no-pressure`` skips both, ``--no-writing`` the two field
ramps), and the flat indenter's blocking force (``--no-indenter`` skips it)."""
import dataclasses
import json

from controller.cli.common import add_config, number, positive_float, say
from dotfe.design import DotDesign

MAX_TILT_DEG = 10.0        # beyond this the field is not "nearly axial": the model's question


def register(sub):
    p = sub.add_parser("dot3d", help="one dot in 3-D: fabrication, the tilted field through "
                       "the snap, P_cr, the pressure-assisted field and the blocking force (the "
                       "reference for the axisymmetric model's thresholds)")
    add_config(p)
    shipped = DotDesign()
    p.add_argument("--thickness-mm", type=positive_float("--thickness-mm"),
                   help=f"plate thickness t (default: the device file's; shipped "
                        f"{shipped.thickness * 1e3:g} mm)")
    p.add_argument("--prestretch", type=positive_float("--prestretch"),
                   help=f"pre-stretch lambda (default: the device file's; shipped "
                        f"{shipped.prestretch:g})")
    p.add_argument("--diameter-mm", type=positive_float("--diameter-mm"),
                   help=f"dot diameter D (default: the device file's; shipped "
                        f"{shipped.diameter * 1e3:g} mm)")
    p.add_argument("--mesh-3d", type=int, nargs=3, default=(48, 10, 3),
                   metavar=("AROUND", "RING", "THROUGH"),
                   help="O-grid cells around the circle (a multiple of 8), in the ring, and "
                        "quadratic cells through t (default 48 10 3: 27,405 unknowns, about "
                        "8-18 min on 2 cores for the writing alone, 30-60 min with P_cr, the "
                        "assisted writing and the indenter)")
    p.add_argument("--remanence", choices=("quadrant", "radial"), default="quadrant",
                   help="the paper's four magnetized quadrants, or their radial equivalent "
                        "(what the axisymmetric model uses)")
    p.add_argument("--tilt-deg", type=number, default=1.0,
                   help=f"field misalignment in the x-z plane (default 1, the paper's; "
                        f"0 to {MAX_TILT_DEG:g})")
    p.add_argument("--solver", choices=("pardiso", "superlu"), default=None,
                   help="sparse direct solver (default: PARDISO where pypardiso is installed, "
                        "`pip install braille-sim[pardiso]`, else SuperLU)")
    p.add_argument("--full-model", action="store_true",
                   help="the whole disk, not the half the y = 0 mirror allows")
    p.add_argument("--no-pressure", action="store_true",
                   help="skip the critical pressure P_cr and the pressure-assisted writing")
    p.add_argument("--assist-pressure-kPa", type=number, default=None,
                   help="chamber pressure difference of the assisted writing, < 0 (suction; "
                        "default -0.45 P_cr, the 3-D model's own P_cr)")
    p.add_argument("--no-writing", action="store_true",
                   help="skip the field ramps (at dP = 0 and under the assist): with "
                        "--no-indenter, P_cr alone")
    p.add_argument("--no-indenter", action="store_true",
                   help="skip the blocking force (the flat indenter, 0.8 D, pressed on the pole)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)
    return p


def run(args):
    from controller.config import load_config
    from dotfe.solid3d.characterize import characterize3d, table
    from dotfe.solid3d.mesh import Mesh3DSpec
    if not 0 <= args.tilt_deg <= MAX_TILT_DEG:
        raise ValueError(f"--tilt-deg must lie in [0, {MAX_TILT_DEG:g}], got {args.tilt_deg:g}")
    if args.assist_pressure_kPa is not None and not args.assist_pressure_kPa < 0:
        raise ValueError(f"--assist-pressure-kPa must be negative (suction helps ON->OFF), got "
                         f"{args.assist_pressure_kPa:g}")
    for skipped in ("no_pressure", "no_writing"):
        if args.assist_pressure_kPa is not None and getattr(args, skipped):
            raise ValueError(f"--assist-pressure-kPa and --{skipped.replace('_', '-')} "
                             f"contradict each other")
    around, ring, through = args.mesh_3d
    spec = Mesh3DSpec(around, ring, through, half=not args.full_model)   # checks the counts
    cfg = load_config(args.config)
    changes = {k: v * 1e-3 for k, v in (("thickness", args.thickness_mm),
                                        ("diameter", args.diameter_mm)) if v is not None}
    if args.prestretch is not None:
        changes["prestretch"] = args.prestretch
    design = dataclasses.replace(cfg.dot, **changes)
    result = characterize3d(design, cfg.material, spec, remanence=args.remanence,
                            tilt_deg=args.tilt_deg, backend=args.solver,
                            say=lambda text: say(text.lstrip('. ')),   # stderr, --json too
                            pressure=not args.no_pressure, indenter=not args.no_indenter,
                            assist_pressure_kPa=args.assist_pressure_kPa,
                            writing=not args.no_writing)
    print(json.dumps(dataclasses.asdict(result)) if args.json else table(result))
    return 1 if result.snapped is False else 0        # a writing that did not snap
