"""The power budget (``coils.power``) as aligned text: one block per section, then the limits
with their margins."""
import math
import textwrap

SECTIONS = (("coil", "coil"), ("pulse", "one pulse"),
            ("line", "worst-case line refresh, coil pulses only (every dot flips; `type`'s "
                     "refresh time adds the chamber's suction and pressure phases, whose energy "
                     "is not modelled)"),
            ("session", "reading session"))

# what a section's figures mean where two models give one quantity
NOTES = {"line": ("coil pulse energy twice: SPICE is this budget's (the saturating core, the "
                  "sagging rail); closed form is what `type` books for each pulse (the same "
                  "saturating coil on an ideal rail, coils.model.Drive), above SPICE by the "
                  "current's sag under the rail's droop")}

UNITS = ("mT_per_A", "percent", "ohm", "uH", "us", "mg", "mm", "mT", "mJ", "mW", "Wh",
         "ms", "A", "V", "K", "h")


def split_key(key):
    """('peak current', 'A') from 'peak_current_A'; keys without a unit keep an empty one."""
    for unit in UNITS:
        if key.endswith("_" + unit):
            return key[: -len(unit) - 1].replace("_", " "), unit.replace("_per_", "/")
    return key.replace("_", " "), ""


def format_value(value):
    """Booleans, strings and integers as they are; floats to 4 significant digits."""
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
            label, unit = split_key(name)
            lines.append(f"  {label:<34} {format_value(value):>12} {unit}")
        if key in NOTES:
            lines += textwrap.wrap(f"({NOTES[key]})", 94, initial_indent="  ",
                                   subsequent_indent="   ")
    lines.append("limits:")
    for lim in budget["limits"]:
        verdict = "pass" if lim["pass"] else "FAIL"
        sign = ">=" if lim["kind"] == "min" else "<="
        lines.append(f"  {lim['name']:<24} {format_value(lim['value']):>10} {lim['unit']:<3} "
                     f"{sign} {format_value(lim['limit']):>8} {lim['unit']:<3} {verdict}  "
                     f"margin {lim['margin_percent']:+.1f} %")
    return "\n".join(lines)
