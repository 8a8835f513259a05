"""The ``braille-sim`` command. Subcommands register here; bad input ends in one line, no traceback."""
import argparse
import difflib
import json
import sys

from controller.config import ConfigError, load_config


class _Parser(argparse.ArgumentParser):
    """argparse with a 'did you mean' for unknown options and one-line errors."""

    def error(self, message):
        if "unrecognized arguments" in message:
            known = [s for p in _all_parsers(self) for a in p._actions for s in a.option_strings]
            bad = message.split(":", 1)[1].split()
            hints = [difflib.get_close_matches(b.split("=")[0], known, n=1) for b in bad]
            hint = "".join(f" (did you mean {h[0]}?)" for h in hints if h)
            message += hint
        self.exit(2, f"braille-sim: error: {message}\n")


def _all_parsers(parser):
    """The parser and its subcommands' parsers (unknown options surface at the top level)."""
    found = [parser]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                found += _all_parsers(sub)
    return found


def _positive_float(name):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"{name} must be positive, got {text}")
        return value
    return parse


def _float(text):
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


def _add_dot(sub):
    p = sub.add_parser("dot", help="characterize one dot by finite elements (fabrication, "
                       "critical pressure, critical field, blocking force)")
    p.add_argument("--config", metavar="FILE", help="device configuration (YAML); default: shipped")
    p.add_argument("--thickness-mm", type=_positive_float("--thickness-mm"))
    p.add_argument("--prestretch", type=_positive_float("--prestretch"))
    p.add_argument("--diameter-mm", type=_positive_float("--diameter-mm"))
    p.add_argument("--pressure-kPa", type=_float, action="append", default=[], metavar="DP",
                   help="also compute B_c (and F for DP > 0) at this pressure difference; repeatable")
    p.add_argument("--sweep", type=int, default=0, metavar="N",
                   help="sweep B_c over dP in (-P_cr, P_cr) and F over [0, P_cr) with N levels")
    p.add_argument("--mesh-level", type=int, default=0, choices=range(0, 3),
                   help="0: production mesh; each level halves the elements in both directions")
    p.add_argument("--modes", type=int, default=8, metavar="N",
                   help="check the ON state and the writing and suction paths against azimuthal "
                        "Fourier modes n = 1..N (0: skip); default 8")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--save", metavar="FILE", help="save the full characterization (JSON)")
    p.add_argument("--plot", metavar="DIR", help="write PNG figures of the curves into DIR")
    p.set_defaults(run=_run_dot)


def _run_dot(args):
    import dataclasses
    from dotfe import characterize
    from controller.report import dot_report, dot_summary_json, plot_dot
    cfg = load_config(args.config)
    changes = {k: v for k, v in (("thickness", args.thickness_mm), ("diameter", args.diameter_mm))
               if v is not None}
    changes = {k: v * 1e-3 for k, v in changes.items()}
    if args.prestretch is not None:
        changes["prestretch"] = args.prestretch
    design = dataclasses.replace(cfg.dot, **changes)
    mesh = cfg.mesh
    for _ in range(args.mesh_level):
        mesh = mesh.refined()
    if args.sweep < 0 or args.sweep == 1:
        raise ValueError("--sweep needs 0 (none) or at least 2 levels")
    progress = None if args.json else (lambda step: print(f"  ... {step}", file=sys.stderr,
                                                          flush=True))
    if args.modes < 0:
        raise ValueError("--modes needs 0 (skip) or a number of modes")
    result = characterize(design, cfg.material, mesh, pressures_kPa=args.pressure_kPa,
                          sweep_levels=args.sweep, progress=progress, azimuthal_modes=args.modes)
    if args.save:
        result.save(args.save)
    if args.plot:
        plot_dot(result, args.plot)
    print(json.dumps(dot_summary_json(result)) if args.json else dot_report(result))
    return 0 if result.converged else 1


def _add_power(sub):
    from coils.cli import register
    p = register(sub)
    p.add_argument("--config", metavar="FILE", help="device configuration (YAML); default: shipped")
    p.add_argument("--write-pressure-kPa", type=_float, default=None,
                   help="one chamber pressure difference (suction < 0) at which the dot's ON->OFF "
                        "critical field is computed; default: the configured write phases, "
                        "erase at the vacuum level and set at the supply level, the larger B_c")
    p.set_defaults(run=_run_power)


def _write_phases(cfg, pressure_kPa):
    """(direction, dP in Pa) of each write the coil must manage: the configured erase (ON->OFF
    at the vacuum level) and set (OFF->ON at the supply level), or ON->OFF at one pressure."""
    if pressure_kPa is not None:
        return [("on_to_off", pressure_kPa * 1e3)]
    chamber = cfg.cell.chamber
    return [("on_to_off", chamber.vacuum_gauge_pressure), ("off_to_on", chamber.supply_gauge_pressure)]


def _surface_critical_field(cfg, phases):
    """The largest B_c (T) over the phases from the shipped response surface, or None when the
    design, material or mesh is not the surface's (the reason is printed)."""
    from dotfe.units import section_to_mapping
    from dotfe.surface import ResponseSurface
    d = cfg.dot
    try:
        surface = ResponseSurface.load()
        if (surface.payload["material"] != section_to_mapping(cfg.material)
                or surface.payload["mesh"] != section_to_mapping(cfg.mesh)):
            print("  ... response surface not usable here (another material or mesh)",
                  file=sys.stderr)
            return None
        dot = surface.dot(d.thickness * 1e3, d.prestretch, d.diameter * 1e3)
        fields = [dot.critical_field(dP, direction) for direction, dP in phases]
    except ValueError as err:           # outside the grid, a failed neighbour, no surface
        print(f"  ... response surface not usable here ({err})", file=sys.stderr)
        return None
    print("  ... critical field of the configured dot " + ", ".join(
        f"{dir_} at dP = {dP / 1e3:g} kPa: {1e3 * b:.1f} mT" for (dir_, dP), b in zip(phases, fields))
        + f" (response surface {surface.path.name})", file=sys.stderr, flush=True)
    return max(fields)


def _dot_critical_field(cfg, pressure_kPa):
    """The configured dot's critical field (T) for the write phases (the larger of erase and
    set): from the shipped response surface when the design lies in its grid and its material
    and mesh are the configuration's; otherwise from the dot model, using the mirror relation
    B_c OFF->ON(+dP) = B_c ON->OFF(-dP). Never a hand-set threshold."""
    phases = _write_phases(cfg, pressure_kPa)
    field = _surface_critical_field(cfg, phases)
    if field is not None:
        return field
    from dotfe.fabrication import fabricate
    from dotfe.loading import critical_load, pressurize
    fab = fabricate(cfg.dot, cfg.material, cfg.mesh)
    fields = []
    for direction, dP in phases:
        dP_on_to_off = dP if direction == "on_to_off" else -dP
        print(f"  ... critical field of the configured dot, {direction} at dP = {dP / 1e3:g} kPa "
              "(dotfe)", file=sys.stderr, flush=True)
        u = pressurize(fab, fab.u_on, dP_on_to_off)
        fields.append(critical_load(fab, u, "field", dP_on_to_off).critical_load)
    return max(fields)


def _run_power(args):
    from coils.cli import run_power
    cfg = load_config(args.config)
    field = None
    if args.critical_field_mT is None:
        field = _dot_critical_field(cfg, args.write_pressure_kPa)
    return run_power(args, cfg.coils, critical_field_T=field)


def build_parser():
    parser = _Parser(prog="braille-sim", description="Simulator of a refreshable braille display "
                     "made of bistable hard-magnetic elastomer shells.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_dot(sub)
    _add_power(sub)
    from controller import cli_surface
    cli_surface.register(sub, _Parser)
    from controller import cli_cell
    cli_cell.register(sub)
    from controller import cli_text
    cli_text.register(sub)
    from controller import cli_type
    cli_type.register(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except (ConfigError, ValueError, OSError, RuntimeError) as err:  # incl. ContinuationFailure
        print(f"braille-sim: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
