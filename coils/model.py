"""The coil as the rest of the simulator sees it: R, L, turns and field per ampere at its own
dot and at every other dot of a line, from the configuration (air core, or the FE model of a
soft-magnetic core when ``core.enabled``); its drive as the line simulator and the firmware
take it (``Drive``: closed-form currents, no rail droop) and the period of a write slot."""
from dataclasses import dataclass

import numpy as np

from coils.effective import crosstalk_matrix, neighbour_summary
from coils.field import AirCoreCoil
from coils.geometry import coil_properties
from coils.inductance import air_core_inductance
from coils.saturating_pulse import pulse_current, pulse_decay_time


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
    field_curve_current: np.ndarray    # A, from 0, increasing
    field_curve_field: np.ndarray      # T: the own dot's effective field at those currents
    field_curve_linkage: np.ndarray    # Wb-turns: the coil's flux linkage at those currents

    @property
    def time_constant(self):
        return self.inductance / self.resistance

    @property
    def saturation(self):
        """(currents, chord-equivalent currents) (A): the current a coil of constant field per
        ampere (``own_field_per_ampere``, the crosstalk matrix's) would need for the field
        this one gives at each current."""
        return self.field_curve_current, self.field_curve_field / self.own_field_per_ampere

    def own_field(self, current):
        """Effective field (T) at the own dot at ``current`` (A), saturating core included."""
        return self.own_field_per_ampere * equivalent_current(self.saturation, current)

    @property
    def flux_linkage(self):
        """(currents A, flux linkage Wb-turns): the saturating core's psi(i) (``Drive``'s
        current follows it), or the air coil's L i."""
        return self.field_curve_current, self.field_curve_linkage


def equivalent_current(saturation, current):
    """The chord-equivalent current (``CoilModel.saturation``) of ``current`` (A, signed):
    linear between the table's points, on its last slope beyond them."""
    c, e = saturation
    a = np.abs(np.asarray(current, float))
    slope = (e[-1] - e[-2]) / (c[-1] - c[-2])
    inside = np.interp(a, c, e)
    return np.sign(current) * np.where(a <= c[-1], inside, e[-1] + slope * (a - c[-1]))


@dataclass(frozen=True)
class Drive:
    """The electrical drive of every coil: rail voltage, resistance (the coil's plus two
    switches'), inductance, diode drop. An H-bridge puts the rail across the coil for the pulse
    width (I rises as V/R (1 - exp(-t/tau)), tau = L/R), then the body diodes return it to the
    rail (L dI/dt = -(V + 2 V_d) - R I until I = 0): ``coils.drive``'s circuit without its rail
    droop. A cored coil's current follows its saturating flux linkage instead (``linkage``,
    the table ngspice gets too: ``coils.saturating_pulse``), so it rises faster as the core
    saturates; ``inductance`` is then the 1 A chord, for reports."""
    voltage: float
    resistance: float
    inductance: float
    diode_drop: float
    saturation: tuple = None   # CoilModel.saturation; None: a field linear in the current
    linkage: tuple = None      # CoilModel.flux_linkage of a cored coil; None: L constant

    @classmethod
    def of(cls, config, model):
        """The drive of a ``CoilSystemConfig``'s coils (``model``: their ``CoilModel``)."""
        bridge = config.bridge
        return cls(config.supply.voltage, model.resistance + 2 * bridge.on_resistance,
                   model.inductance, bridge.diode_forward_voltage, model.saturation,
                   model.flux_linkage if model.core else None)

    def field_current(self, current):
        """The chord-equivalent current of ``current`` (A): what multiplies the crosstalk
        matrix (T/A, the chord at 1 A) to give the field of a saturating core."""
        if self.saturation is None:
            return np.asarray(current, float)
        return equivalent_current(self.saturation, current)

    def field_drive(self, t, width):
        """``field_current`` of the pulse's current at t (s): the field's time course."""
        return self.field_current(self.current(t, width))

    @property
    def tau(self):
        return self.inductance / self.resistance

    def current(self, t, width):
        """I(t) (A) of a pulse starting at t = 0, polarity +1 (through the saturating flux
        linkage where there is one: ``coils.saturating_pulse``)."""
        if self.linkage is not None:
            return pulse_current(t, self.voltage, self.resistance, self.diode_drop,
                                 *self.linkage, width)
        t = np.asarray(t, float)
        i_inf = self.voltage / self.resistance
        rise = i_inf * (1.0 - np.exp(-np.clip(t, 0, width) / self.tau))
        i_end = i_inf * (1.0 - np.exp(-width / self.tau))
        back = (self.voltage + 2 * self.diode_drop) / self.resistance
        after = np.maximum(-back + (i_end + back) * np.exp(-np.clip(t - width, 0, None) / self.tau),
                           0.0)
        return np.where(t < 0, 0.0, np.where(t <= width, rise, after))

    def energy(self, width, points=4000):
        """(energy drawn from the rail, energy burnt in coil and switches) of one pulse (J):
        the rail gives V I during the pulse and takes V I back through the diodes after it."""
        t = np.linspace(0.0, width + self.decay_time(width), points)
        i = self.current(t, width)
        sign = np.where(t <= width, 1.0, -1.0)
        return (float(self.voltage * np.trapezoid(sign * i, t)),
                float(self.resistance * np.trapezoid(i * i, t)))

    def decay_time(self, width):
        """Time (s) the current takes to fall to 0 after a pulse of ``width`` (s) ends."""
        if self.linkage is not None:
            return pulse_decay_time(self.voltage, self.resistance, self.diode_drop,
                                    *self.linkage, width)
        i_end = self.voltage / self.resistance * (1.0 - np.exp(-width / self.tau))
        back = (self.voltage + 2 * self.diode_drop) / self.resistance
        return self.tau * np.log((i_end + back) / back)


def slot_period(width, slot_gap, drive=None):
    """Time (s) from the start of one write slot to the next: the pulse ``width``, then, given
    a ``drive``, the time its current takes to decay to 0 (the firmware waits it out), then the
    ``slot_gap``. Without a drive the gap alone stands for the decay (the power budget's
    nominal refresh time)."""
    decay = 0.0 if drive is None else drive.decay_time(width)
    return width + decay + slot_gap


def _core_fe():
    try:
        from coils import core_fe  # scikit-fem only when a core asks for it
    except ImportError:
        raise ValueError("core.enabled: the soft-magnetic core model is not available "
                         "in this version; set core.enabled to false") from None
    return core_fe


def coil_field_model(config, curve_currents=()):
    """(field function for the own dot, cheaper one for the neighbours, inductance H, and for
    a core (the own dot's effective field T, the flux linkage Wb-turns) at each of
    ``curve_currents`` A, or None for an air coil)."""
    g = config.coil
    n = coil_properties(g).turns
    if config.core.enabled:
        chord, field, linkage = _core_fe().chord_and_field_curve(config, curve_currents)
        return chord.field_per_ampere, chord.field_per_ampere, chord.inductance, (field,
                                                                                 linkage)
    coil = AirCoreCoil.from_geometry(g, n)
    inductance = air_core_inductance(g.inner_radius, g.outer_radius, g.length, n)
    return coil.field, coil.coarse().field, inductance, None


FIELD_CURVE_POINTS = 10    # FE solves of the saturating core's field and flux linkage
FLUX_HEADROOM = 1.25       # the core's tables reach this times V_supply / R_coil
FLUX_GRADING = 1.5         # currents (k / n)^1.5: denser at low current, where the knee is


def graded_currents(config, resistance, points):
    """The currents (A, increasing, from 0) of a saturating core's table for a coil of
    ``resistance`` ohm on the config's supply: ``points`` + 1, up to FLUX_HEADROOM V / R."""
    top = FLUX_HEADROOM * config.supply.voltage / resistance
    return top * (np.arange(points + 1) / points) ** FLUX_GRADING


def own_field_curve(config, resistance, own_per_ampere, core_field=None):
    """(currents A, own dot's effective field T) from 0 to FLUX_HEADROOM V / R: the
    saturating core's FE (``coils.core_fe.own_field_curve``; ``core_field``, its values at
    the currents, when solved already), or the air coil's line."""
    currents = graded_currents(config, resistance, FIELD_CURVE_POINTS)
    if not config.core.enabled:
        return currents[[0, -1]], own_per_ampere * currents[[0, -1]]
    if core_field is None:
        core_field = _core_fe().own_field_curve(config, currents[1:])
    return currents, np.r_[0.0, core_field]


def coil_model(config):
    """The ``CoilModel`` of a ``CoilSystemConfig``."""
    props = coil_properties(config.coil)
    currents = graded_currents(config, props.resistance, FIELD_CURVE_POINTS)[1:]
    own, far, inductance, core_curves = coil_field_model(config, currents)
    matrix = crosstalk_matrix(own, config.layout, config.coil.gap_to_dot, far_field=far)
    summary = neighbour_summary(matrix, config.layout)
    distance, neighbour = summary["neighbours"][0]
    core_field, core_linkage = core_curves if core_curves else (None, None)
    curve = own_field_curve(config, props.resistance, summary["own_T_per_A"], core_field)
    linkage = np.r_[0.0, core_linkage] if core_curves else inductance * curve[0]
    return CoilModel(turns=props.turns, resistance=props.resistance, inductance=inductance,
                     wheeler_inductance=props.wheeler_inductance,
                     copper_mass=props.copper_mass, heat_capacity=props.heat_capacity,
                     own_field_per_ampere=summary["own_T_per_A"],
                     neighbour_field_per_ampere=neighbour, neighbour_distance=distance,
                     crosstalk=matrix, core=config.core.enabled,
                     field_curve_current=curve[0], field_curve_field=curve[1],
                     field_curve_linkage=linkage)
