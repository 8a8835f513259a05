"""What follows from a coil's geometry: turns, wire length, resistance, copper mass, and the
inductance by Wheeler's multilayer formula (the field-based value is in ``coils.inductance``)."""
import math
from dataclasses import dataclass

from coils.wire import (COPPER_DENSITY, COPPER_SPECIFIC_HEAT, awg_area, awg_diameter,
                        copper_resistivity)


@dataclass(frozen=True)
class CoilProperties:
    """Derived, SI: turns, wire length (m), resistance at 20 degC (ohm), copper mass (kg),
    heat capacity of the copper (J/K), Wheeler inductance (H)."""
    turns: int
    wire_diameter: float
    wire_length: float
    resistance: float
    copper_mass: float
    heat_capacity: float
    wheeler_inductance: float


def turns(geometry):
    """Whole turns that fit: fill factor * winding cross-section / copper area of one wire."""
    window = (geometry.outer_radius - geometry.inner_radius) * geometry.length
    n = int(geometry.fill_factor * window / awg_area(geometry.wire_awg))
    if n < 1:
        raise ValueError(f"wire_awg: gauge {geometry.wire_awg} does not fit one turn in the "
                         f"winding window")
    return n


def mean_radius(geometry):
    return 0.5 * (geometry.inner_radius + geometry.outer_radius)


def wheeler_inductance(n_turns, mean_r, length, depth):
    """Wheeler's multilayer air-core formula (Proc. IRE 16, 1928, p. 1398):
    L[uH] = 0.8 a^2 N^2 / (6a + 9b + 10c) with a, b, c in inches, i.e. in metres
    L[H] = 31.5e-6 N^2 a^2 / (6a + 9b + 10c) (a mean radius, b length, c winding depth).
    Wheeler states about 1 % when the three denominator terms are of like size."""
    inch = 0.0254
    a, b, c = mean_r / inch, length / inch, depth / inch
    return 0.8e-6 * a * a * n_turns * n_turns / (6 * a + 9 * b + 10 * c)


def coil_properties(geometry, temperature_rise=0.0):
    """All derived quantities of ``geometry`` (a ``CoilGeometry``)."""
    n = turns(geometry)
    area = awg_area(geometry.wire_awg)
    wire_length = n * 2.0 * math.pi * mean_radius(geometry)
    mass = COPPER_DENSITY * area * wire_length
    return CoilProperties(
        turns=n,
        wire_diameter=awg_diameter(geometry.wire_awg),
        wire_length=wire_length,
        resistance=copper_resistivity(temperature_rise) * wire_length / area,
        copper_mass=mass,
        heat_capacity=mass * COPPER_SPECIFIC_HEAT,
        wheeler_inductance=wheeler_inductance(
            n, mean_radius(geometry), geometry.length,
            geometry.outer_radius - geometry.inner_radius),
    )
