"""Units at the edges: the unit tags a configuration key or CLI option may carry.

Inside the code everything is SI. A configuration field declares the unit users write it in
(``field(metadata={"unit": "mm"})``); the YAML key is then ``<name>_mm`` and the value is
multiplied by ``SI_SCALE["mm"]`` once, on loading.
"""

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
