"""Magnet wire: the copper diameter of each AWG gauge and the properties of copper.

Sources:
- AWG diameters: ASTM B258, d_n = 0.127 mm * 92 ** ((36 - n) / 39).
- Resistivity 1.7241e-8 ohm m at 20 degC, temperature coefficient 0.00393 /K and density
  8890 kg/m^3: the International Annealed Copper Standard, IEC 60028 (1925).
- Specific heat 385 J/(kg K) at 25 degC: CRC Handbook of Chemistry and Physics (copper,
  0.385 J/(g K)).
"""
import math

COPPER_RESISTIVITY_20C = 1.7241e-8   # ohm m, IEC 60028
COPPER_TEMPERATURE_COEFFICIENT = 0.00393  # 1/K at 20 degC, IEC 60028
COPPER_DENSITY = 8890.0               # kg/m^3, IEC 60028
COPPER_SPECIFIC_HEAT = 385.0          # J/(kg K), CRC Handbook

AWG_MIN, AWG_MAX = 10, 50


def awg_diameter(awg):
    """Bare copper diameter (m) of American Wire Gauge ``awg`` (ASTM B258)."""
    if not AWG_MIN <= awg <= AWG_MAX:
        raise ValueError(f"wire_awg: must be from {AWG_MIN} to {AWG_MAX}, got {awg!r}")
    return 0.127e-3 * 92.0 ** ((36 - awg) / 39.0)


def awg_area(awg):
    """Copper cross-section (m^2) of gauge ``awg``."""
    return math.pi * awg_diameter(awg) ** 2 / 4.0


def copper_resistivity(temperature_rise=0.0):
    """Resistivity (ohm m) of annealed copper ``temperature_rise`` kelvin above 20 degC."""
    return COPPER_RESISTIVITY_20C * (1.0 + COPPER_TEMPERATURE_COEFFICIENT * temperature_rise)

