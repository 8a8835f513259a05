"""``braille-sim power``: the power budget of the configured coils, as a table or JSON."""
import json
import sys

from controller.cli.common import add_config, add_no_cache, number, output_dir, positive_float, say


def register(sub):
    p = sub.add_parser("power", help="power budget of the coils and their driver",
                       description="Per pulse, per worst-case line refresh and per "
                                   "reading session: current, field, energy, heat, "
                                   "battery; each configured limit with its margin.")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="DIR", help="write current, field and rail PNGs to DIR")
    p.add_argument("--critical-field-mT", type=positive_float("--critical-field-mT"), default=None,
                   dest="critical_field_mT",
                   help="field the dot needs to snap (default: response surface or config)")
    p.add_argument("--pulse-library", metavar="DIR", default=None,
                   help="where SPICE transients are cached (default ~/.cache/braille-sim)")
    add_config(p)
    add_no_cache(p)
    p.add_argument("--write-pressure-kPa", type=number, default=None,
                   help="one chamber pressure difference (suction < 0) at which the dot's ON->OFF "
                        "critical field is computed; default: the configured write phases, "
                        "erase at the vacuum level and set at the supply level, the larger B_c")
    p.set_defaults(run=run)
    return p


def run(args):
    """Print the budget; 0 when every limit passes, 1 otherwise."""
    from pathlib import Path
    from coils.power_table import format_table
    from controller.build_cache import BuildCache, cached_coil_model
    from controller.config import load_config
    from controller.power import device_power_budget
    cfg = load_config(args.config)
    for option, directory in (("--plot", args.plot), ("--pulse-library", args.pulse_library)):
        if directory:
            output_dir(option, directory)      # before the transients, not after
    critical = None
    if args.critical_field_mT is not None:
        if not args.critical_field_mT > 0:
            raise ValueError(f"--critical-field-mT: must be positive, got "
                             f"{args.critical_field_mT!r}")
        critical = args.critical_field_mT * 1e-3
    model = cached_coil_model(BuildCache(say=say, enabled=not args.no_cache), cfg)
    budget, runs = device_power_budget(cfg, critical, args.write_pressure_kPa,
                                       args.pulse_library, say, model=model)
    if args.plot:
        from coils.plots import write_pulse_plots
        paths, _ = write_pulse_plots(Path(args.plot), budget, runs, model.own_field)
        budget["plots"] = [str(p) for p in paths]
    for path in budget.get("plots", []):
        print(f"wrote {path}", file=sys.stderr)
    if args.json:
        print(json.dumps(budget, indent=2, sort_keys=False))
    else:
        print(format_table(budget))
    return 0 if all(lim["pass"] for lim in budget["limits"]) else 1
