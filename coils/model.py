"""The coil as the rest of the simulator sees it: R, L, turns and field per ampere at its own
dot and at every other dot of a line, from the configuration (air core, or the FE model of a
soft-magnetic core when ``core.enabled``)."""
from dataclasses import dataclass

import numpy as np

from coils.effective import crosstalk_matrix, neighbour_summary
from coils.field import AirCoreCoil
from coils.geometry import coil_properties
from coils.inductance import air_core_inductance


@dataclass(frozen=True)
class CoilModel:
    """SI: resistance (ohm), inductance (H), field per ampere at the own dot (T/A), the
    nearest neighbour's (T/A, same line, signed), and the line's crosstalk matrix (T/A)."""
    turns: int
    resistance: float
    inductance: float
    wheeler_inductance: float
    copper_mass: float
    heat_capacity: float
    own_field_per_ampere: float
    neighbour_field_per_ampere: float
    neighbour_distance: float
    crosstalk: np.ndarray
    core: bool

    @property
    def time_constant(self):
        return self.inductance / self.resistance


def coil_field_model(config):
    """(field function for the own dot, cheaper one for the neighbours, inductance H)."""
    g = config.coil
    n = coil_properties(g).turns
    if config.core.enabled:
        try:
            from coils.core_fe import solve_core  # scikit-fem only when a core asks for it
        except ImportError:
            raise ValueError("core.enabled: the soft-magnetic core model is not available "
                             "in this version; set core.enabled to false") from None
        solution = solve_core(config, current=1.0)
        return solution.field_per_ampere, solution.field_per_ampere, solution.inductance
    coil = AirCoreCoil.from_geometry(g, n)
    inductance = air_core_inductance(g.inner_radius, g.outer_radius, g.length, n)
    return coil.field, coil.coarse().field, inductance


def coil_model(config):
    """The ``CoilModel`` of a ``CoilSystemConfig``."""
    props = coil_properties(config.coil)
    own, far, inductance = coil_field_model(config)
    matrix = crosstalk_matrix(own, config.layout, config.coil.gap_to_dot, far_field=far)
    summary = neighbour_summary(matrix, config.layout)
    distance, neighbour = summary["neighbours"][0]
    return CoilModel(turns=props.turns, resistance=props.resistance, inductance=inductance,
                     wheeler_inductance=props.wheeler_inductance,
                     copper_mass=props.copper_mass, heat_capacity=props.heat_capacity,
                     own_field_per_ampere=summary["own_T_per_A"],
                     neighbour_field_per_ampere=neighbour, neighbour_distance=distance,
                     crosstalk=matrix, core=config.core.enabled)
