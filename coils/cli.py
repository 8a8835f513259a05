"""The ``power`` subcommand: the power budget of the configured coils, as a table or JSON.

``register(subparsers)`` adds the subcommand to the ``braille-sim`` parser; the caller loads
the device configuration and calls ``run_power(args, coil_config)``. A ValueError carries a
one-line message naming the bad field."""
import json
import math
from pathlib import Path

from coils.drive import PulseLibrary
from coils.power import power_budget_with_runs


def register(subparsers):
    """Add ``power`` to an argparse subparsers object; returns its parser."""
    p = subparsers.add_parser("power", help="power budget of the coils and their driver",
                              description="Per pulse, per worst-case line refresh and per "
                                          "reading session: current, field, energy, heat, "
                                          "battery; each configured limit with its margin.")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="DIR", help="write current, field and rail PNGs to DIR")
    p.add_argument("--critical-field-mT", type=float, default=None, dest="critical_field_mT",
                   help="field the dot needs to snap (default: response surface or config)")
    p.add_argument("--pulse-library", metavar="DIR", default=None,
                   help="where SPICE transients are cached (default ~/.cache/braille-sim)")
    return p


SECTIONS = (("coil", "coil"), ("pulse", "one pulse"), ("line", "worst-case line refresh"),
            ("session", "reading session"))


def _split_key(key):
    """('peak current', 'A') from 'peak_current_A'; keys without a unit keep an empty one."""
    units = ("mT_per_A", "percent", "ohm", "uH", "us", "mg", "mm", "mT", "mJ", "mW", "Wh",
             "ms", "A", "V", "K", "h")
    for unit in units:
        if key.endswith("_" + unit):
            return key[: -len(unit) - 1].replace("_", " "), unit.replace("_per_", "/")
    return key.replace("_", " "), ""


def _fmt(value):
    if isinstance(value, bool) or isinstance(value, str):
        return str(value)
    if isinstance(value, int):
        return str(value)
    return f"{value:.4g}" if math.isfinite(value) else str(value)


def format_table(budget):
    """The budget as aligned text: one block per section, then the limits."""
    lines = []
    for key, title in SECTIONS:
        lines.append(f"{title}:")
        for name, value in budget[key].items():
            label, unit = _split_key(name)
            lines.append(f"  {label:<34} {_fmt(value):>12} {unit}")
    lines.append("limits:")
    for lim in budget["limits"]:
        verdict = "pass" if lim["pass"] else "FAIL"
        sign = ">=" if lim["kind"] == "min" else "<="
        lines.append(f"  {lim['name']:<24} {_fmt(lim['value']):>10} {lim['unit']:<3} "
                     f"{sign} {_fmt(lim['limit']):>8} {lim['unit']:<3} {verdict}  "
                     f"margin {lim['margin_percent']:+.1f} %")
    return "\n".join(lines)


def run_power(args, coil_config, critical_field_T=None):
    """Print the budget of ``coil_config`` (a CoilSystemConfig). The critical field comes
    from --critical-field-mT, else ``critical_field_T`` (e.g. the response surface), else
    the configuration. Returns 0 when every limit passes, 1 otherwise."""
    critical = critical_field_T
    if getattr(args, "critical_field_mT", None) is not None:
        if not args.critical_field_mT > 0:
            raise ValueError(f"--critical-field-mT: must be positive, got "
                             f"{args.critical_field_mT!r}")
        critical = args.critical_field_mT * 1e-3
    library = PulseLibrary(getattr(args, "pulse_library", None))
    budget, runs = power_budget_with_runs(coil_config, critical, library)
    if getattr(args, "plot", None):
        from coils.plots import write_pulse_plots
        budget["plots"] = [str(p) for p in write_pulse_plots(Path(args.plot), budget, runs)]
    if getattr(args, "json", False):
        print(json.dumps(budget, indent=2, sort_keys=False))
    else:
        print(format_table(budget))
        for path in budget.get("plots", []):
            print(f"wrote {path}")
    return 0 if all(lim["pass"] for lim in budget["limits"]) else 1
