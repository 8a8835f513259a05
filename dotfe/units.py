"""Units at the edges and the house rules of every configuration section.

The foundation every package may use (it imports nothing of the project): SI inside the code,
the unit users write at the edges (YAML keys, CLI options, surface files) declared once per
field, and the rules a section of the device file obeys:

- a section is a frozen dataclass of SI fields; ``field(default=..., metadata=unit("mm"))``
  declares that users write it in mm, so its key is ``<name>_mm`` (``thickness_mm``);
- each section checks its own ranges in ``__post_init__`` with :func:`check` and the rule
  builders below, raising ``ValueError`` naming the field;
- :func:`section_from_mapping` builds a section from a mapping of unit-tagged keys (an unknown
  key, a bare name or a wrong unit is refused with a 'did you mean'), and
  :func:`section_to_mapping` writes one back in the units users write.

Which sections make up a device is the business of the package on top
(``controller.config``); the rules are the same for all of them.
"""
import dataclasses
import difflib
import math

MU0 = 4e-7 * math.pi  # vacuum permeability, T m / A; the SI 2019 value differs by 5e-10 relative

SI_SCALE = {
    "": 1.0,
    "m": 1.0, "mm": 1e-3, "um": 1e-6,
    "Pa": 1.0, "kPa": 1e3, "MPa": 1e6,
    "T": 1.0, "mT": 1e-3,
    "N": 1.0, "mN": 1e-3,
    "A": 1.0, "mA": 1e-3,
    "V": 1.0, "mV": 1e-3,
    "ohm": 1.0, "mohm": 1e-3,
    "H": 1.0, "mH": 1e-3, "uH": 1e-6,
    "s": 1.0, "ms": 1e-3, "us": 1e-6, "min": 60.0, "h": 3600.0,
    "F": 1.0, "mF": 1e-3, "uF": 1e-6,
    "W": 1.0, "mW": 1e-3,
    "J": 1.0, "mJ": 1e-3, "uJ": 1e-6, "Wh": 3600.0,
    "K": 1.0, "degC": 1.0,  # temperature differences only
    "Hz": 1.0,
    "kg": 1.0, "g": 1e-3, "mg": 1e-6,
    "mAh": 3.6,  # coulombs
    "kA_per_m": 1e3, "kg_per_m3": 1.0,
    "dm3_per_s_bar": 1e-8,   # sonic conductance (ISO 6358): 1 dm^3/(s bar) = 1e-8 m^3/(s Pa)
    "mm3": 1e-9, "mL": 1e-6,
}


def to_si(value, unit):
    """Convert a number given in ``unit`` to SI (0.28 mm gives exactly 0.28e-3)."""
    scale = SI_SCALE[unit]
    if scale < 1.0:  # divide by the exact integer 1/scale: no rounding surprise
        return float(value) / round(1.0 / scale)
    return float(value) * scale


def from_si(value, unit):
    """Convert an SI number to ``unit``."""
    scale = SI_SCALE[unit]
    if scale < 1.0:
        return float(value) * round(1.0 / scale)
    return float(value) / scale


# ---- declaring and checking a section's fields ------------------------------------------------

def unit(name):
    """Field metadata: users write this field in ``name`` (``field(metadata=unit("mm"))``)."""
    return {"unit": name}


def check(obj, rules):
    """Raise ValueError naming the first field of ``obj`` that breaks its rule.

    ``rules`` is a list of ``(field name, predicate, what it must be)``."""
    for name, rule, text in rules:
        value = getattr(obj, name)
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"{name}: must be a finite number, got {value!r}")
        if not rule(value):
            raise ValueError(f"{name}: must be {text}, got {value!r}")


def positive(name):
    return (name, lambda v: v > 0, "positive")


def non_negative(name):
    return (name, lambda v: v >= 0, "zero or positive")


def fraction(name):
    """In (0, 1]."""
    return (name, lambda v: 0 < v <= 1, "in (0, 1]")


def open_fraction(name):
    """In (0, 1)."""
    return (name, lambda v: 0 < v < 1, "in (0, 1)")


# ---- sections from and to mappings of unit-tagged keys ----------------------------------------

class ConfigError(ValueError):
    """A configuration that cannot be loaded; the message is one line naming the problem."""


def unit_of(f):
    return f.metadata.get("unit", "")


def key_of(f):
    """The key users write for field ``f``: its name and its unit (``thickness_mm``)."""
    u = unit_of(f)
    return f"{f.name}_{u}" if u else f.name


def did_you_mean(key, candidates):
    """' (did you mean 'x'?)' for the closest candidate, or ''."""
    close = difflib.get_close_matches(key, candidates, n=1, cutoff=0.5)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _field_for_key(cls, key, where):
    """The dataclass field a key names, or a ConfigError saying what is wrong."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    by_key = {key_of(f): f for f in fields.values()}
    if key in by_key:
        return by_key[key]
    if key in fields:  # the bare name of a field that needs a unit
        raise ConfigError(f"{where}{key}: missing unit (did you mean '{key_of(fields[key])}'?)")
    for name, f in fields.items():  # right name, wrong unit
        if key.startswith(name + "_") and key[len(name) + 1:] in SI_SCALE:
            raise ConfigError(f"{where}{key}: wrong unit for '{name}' "
                              f"(did you mean '{key_of(f)}'?)")
    raise ConfigError(f"{where}{key}: unknown key{did_you_mean(key, list(by_key))}")


def _convert(f, value, where):
    if isinstance(f.type, type) and dataclasses.is_dataclass(f.type):
        return section_from_mapping(f.type, value, where + f.name + ".")
    expected = {bool: (bool, "true or false"), int: (int, "an integer"), str: (str, "text")}
    if f.type in expected:
        kind, text = expected[f.type]
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise ConfigError(f"{where}{key_of(f)}: expected {text}, got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where}{key_of(f)}: expected a number, got {value!r}")
    return to_si(value, unit_of(f))


def section_from_mapping(cls, mapping, where=""):
    """Build dataclass ``cls`` from a mapping of unit-tagged keys, converting to SI."""
    if mapping is None:
        mapping = {}
    if not isinstance(mapping, dict):
        raise ConfigError(f"{where.rstrip('.') or 'config'}: expected a mapping of keys, "
                          f"got {type(mapping).__name__}")
    values = {}
    for key, value in mapping.items():
        f = _field_for_key(cls, str(key), where)
        values[f.name] = _convert(f, value, where)
    try:
        obj = cls(**values)
    except (TypeError, ValueError) as err:
        raise ConfigError(_in_user_terms(cls, mapping, str(err), where)) from None
    return obj


def _in_user_terms(cls, mapping, message, where):
    """A section's rule message (``name: must be ..., got <SI value>``, from ``check``) with
    the key the user wrote and the value as written, in its unit."""
    name, _, rest = message.partition(": ")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    if name not in fields or not rest:
        prefix = where.rstrip(".")
        return f"{prefix}: {message}" if prefix else message
    f = fields[name]
    key = key_of(f)
    rule, sep, got = rest.rpartition(", got ")
    if sep and key in mapping:                   # the value as the user wrote it
        rest = f"{rule}, got {mapping[key]!r}"
    elif sep and unit_of(f):                     # a default: in the unit users write
        try:
            rest = f"{rule}, got {from_si(float(got), unit_of(f)):g} (the default)"
        except ValueError:
            pass
    return f"{where}{key}: {rest}"


def section_to_mapping(obj):
    """The mapping of a dataclass in the units users write (inverse of the loader)."""
    out = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            out[f.name] = section_to_mapping(value)
        elif isinstance(value, (bool, int, str)):
            out[key_of(f)] = value
        else:
            out[key_of(f)] = round(from_si(value, unit_of(f)), 12)
    return out
