"""Configuration of the coils, their drive circuit and the power budget (the ``coils`` section).

Every field is an SI float (or int, bool, str) with a default; the ``unit`` in its metadata is
the unit users write at the edge, so ``inner_radius`` is the YAML key ``inner_radius_mm``.
Numbers from outside are cited where they are set; numbers without a citation are design
choices of this project (marked "design choice") that a user is expected to change.
"""
from dataclasses import dataclass, field

import math

from coils.wire import AWG_MAX, AWG_MIN

# The house rules of a configuration section, as ``dotfe.units`` states them for dotfe, cell
# and controller: coils may import none of those packages (the layers), so it keeps these few
# lines of its own. The device file's loader (``dotfe.units.section_from_mapping``, called by
# controller.config) reads the ``unit`` metadata the same way for every package.


def unit(name):
    """Field metadata: users write this field in ``name``."""
    return {"unit": name}


def check(obj, rules):
    """Raise ValueError naming the first field of ``obj`` that breaks its rule."""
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
    return (name, lambda v: 0 < v <= 1, "in (0, 1]")


@dataclass(frozen=True)
class CoilGeometry:
    """The solenoid under one dot. The coil's top face is at z = 0, the coil fills
    -length <= z <= 0 and inner_radius <= r <= outer_radius; the dot's clamped base is at
    z = gap_to_dot."""
    # 4 mm long, as the coil DESIGN.md ("Coil power") estimates; 2.4 mm wide, leaving 0.1 mm
    # between coils at the 2.5 mm dot pitch, around a 1.2 mm bore for the core: a design
    # choice made once the core's saturation was modelled (a 0.6 mm bore's core gave 208 mT
    # at the full pulse, too little: README, "The line in simulation").
    inner_radius: float = field(default=0.6e-3, metadata=unit("mm"))
    outer_radius: float = field(default=1.2e-3, metadata=unit("mm"))
    length: float = field(default=4.0e-3, metadata=unit("mm"))
    gap_to_dot: float = field(default=0.3e-3, metadata=unit("mm"))
    # AWG 40 (0.0799 mm copper, ASTM B258): a gauge that puts the 24 V rail near the current
    # the dot needs; the field per square-root watt hardly depends on it (DESIGN.md).
    wire_awg: int = 40
    # Copper area / winding cross-section. Design choice for a random-wound fine-wire coil;
    # the bound is hexagonal packing pi/(2 sqrt 3) = 0.907 of the insulated wire, about 0.72
    # of copper for AWG 40 grade 1 film (NEMA MW 1000 overall diameter 0.0897 mm).
    fill_factor: float = 0.55

    def __post_init__(self):
        check(self, [positive("inner_radius"), positive("outer_radius"),
                      positive("length"), non_negative("gap_to_dot"),
                      fraction("fill_factor"),
                      ("wire_awg", lambda v: AWG_MIN <= v <= AWG_MAX,
                       f"an AWG number from {AWG_MIN} to {AWG_MAX}")])
        if self.outer_radius <= self.inner_radius:
            raise ValueError(f"outer_radius: must exceed inner_radius "
                             f"({self.outer_radius!r} <= {self.inner_radius!r})")


@dataclass(frozen=True)
class CoreConfig:
    """An optional soft-magnetic core in the coil's bore, top flush with the coil's top face."""
    enabled: bool = True   # see default_device.yaml
    radius: float = field(default=0.58e-3, metadata=unit("mm"))   # 20 um of bobbin wall
    length: float = field(default=4.0e-3, metadata=unit("mm"))
    # Initial relative permeability and saturation polarization of annealed low-carbon iron:
    # mu_r about 200-2000 initial, J_s = 2.15 T for iron (Chikazumi, Physics of Ferromagnetism,
    # 2nd ed., table 3.1: 2.15 T at room temperature). 1000 is a mid value, a design choice.
    relative_permeability: float = 1000.0
    saturation_polarization: float = field(default=2.15, metadata=unit("T"))

    def __post_init__(self):
        check(self, [positive("radius"), positive("length"),
                      ("relative_permeability", lambda v: v >= 1, "at least 1"),
                      positive("saturation_polarization")])


@dataclass(frozen=True)
class SupplyConfig:
    """The rail that feeds every H-bridge: an ideal source behind a resistance (a boost
    converter from the battery and its wiring), and a bulk capacitor (with its series
    resistance) that carries the pulses. Design choices: 4700 uF / 35 V is a stock
    electrolytic; 30 mohm its order of ESR."""
    voltage: float = field(default=24.0, metadata=unit("V"))
    source_resistance: float = field(default=0.5, metadata=unit("ohm"))
    bulk_capacitance: float = field(default=4700e-6, metadata=unit("uF"))
    bulk_esr: float = field(default=30e-3, metadata=unit("mohm"))

    def __post_init__(self):
        check(self, [positive("voltage"), positive("source_resistance"),
                      positive("bulk_capacitance"), positive("bulk_esr")])


@dataclass(frozen=True)
class BridgeConfig:
    """Four N-channel MOSFETs per coil with their body diodes (SPICE level-1 models).
    50 mohm on and 0.8 V diode drop at 1 A are typical of small logic-level dual MOSFETs in
    SO-8 (for example the Si4946 family datasheets: R_DS(on) 41-55 mohm at V_GS 10 V,
    V_SD about 0.8 V at 1.7 A), used as round numbers."""
    on_resistance: float = field(default=50e-3, metadata=unit("mohm"))
    threshold_voltage: float = field(default=2.0, metadata=unit("V"))
    gate_drive: float = field(default=10.0, metadata=unit("V"))
    diode_forward_voltage: float = field(default=0.8, metadata=unit("V"))  # at 1 A
    switching_time: float = field(default=100e-9, metadata=unit("us"))  # gate edge

    def __post_init__(self):
        check(self, [positive("on_resistance"), positive("threshold_voltage"),
                      positive("diode_forward_voltage"), positive("switching_time")])
        if self.gate_drive <= self.threshold_voltage:
            raise ValueError(f"gate_drive: must exceed threshold_voltage "
                             f"({self.gate_drive!r} <= {self.threshold_voltage!r})")


@dataclass(frozen=True)
class PulseConfig:
    """One write pulse. mode "voltage": the bridge holds the rail across the coil for
    ``width``; mode "current": a hysteretic chopper holds the coil current at
    ``current_setpoint`` within +-chopper_band/2 for ``width`` (as real coil drivers do)."""
    mode: str = "voltage"
    # "a snap needs well under a millisecond" (DESIGN.md, time scales): 200 us, design choice.
    width: float = field(default=200e-6, metadata=unit("us"))
    current_setpoint: float = field(default=3.0, metadata=unit("A"))
    chopper_band: float = field(default=0.3, metadata=unit("A"))
    # Dead time after each pulse before the next slot (current decay, dot settling).
    slot_gap: float = field(default=100e-6, metadata=unit("us"))

    def __post_init__(self):
        check(self, [("mode", lambda v: v in ("voltage", "current"), "'voltage' or 'current'"),
                      positive("width"), positive("current_setpoint"),
                      positive("chopper_band"), non_negative("slot_gap")])


DOTS_PER_CELL = 6    # a braille cell: 3 rows x 2 columns (LineLayoutConfig)


@dataclass(frozen=True)
class LineLayoutConfig:
    """Where the dots of one line sit. Cells of 3 rows x 2 columns (braille dots 1-3 in the
    left column from the top, 4-6 in the right): DOTS_PER_CELL dots, a line's dots in cell
    order."""
    # In-cell dot pitch 2.5 mm: the top of the 2.3-2.5 mm range (DESIGN.md); NLS Specification
    # 800 (Library of Congress, 2014) gives 2.34 mm, cell spacing 6.2 mm, line spacing 10 mm.
    dot_pitch: float = field(default=2.5e-3, metadata=unit("mm"))
    cell_pitch: float = field(default=6.2e-3, metadata=unit("mm"))
    line_pitch: float = field(default=10.0e-3, metadata=unit("mm"))
    cells_per_line: int = 40
    # Dot base diameter 1.45 mm (the paper, section 2; NLS 800: 1.44 mm).
    dot_diameter: float = field(default=1.45e-3, metadata=unit("mm"))
    # How B_z is weighted over the dot's footprint: "slope" (the buckling mode's slope, the
    # work-conjugate weight, see coils.effective) or "area" (plain average over the disc).
    weighting: str = "slope"

    def __post_init__(self):
        check(self, [positive("dot_pitch"), positive("cell_pitch"), positive("line_pitch"),
                      ("cells_per_line", lambda v: v >= 1, "at least 1"),
                      positive("dot_diameter"),
                      ("weighting", lambda v: v in ("slope", "area"), "'slope' or 'area'")])
        if self.cell_pitch < 2 * self.dot_pitch:
            raise ValueError(f"cell_pitch: must be at least two dot pitches, got "
                             f"{self.cell_pitch!r}")


@dataclass(frozen=True)
class PowerLimitsConfig:
    """Limits the power budget checks (design choices of the device)."""
    max_simultaneous_coils: int = 4
    max_supply_current: float = field(default=5.0, metadata=unit("A"))
    max_rail_droop: float = field(default=2.0, metadata=unit("V"))
    # 40 K rise above ambient keeps class-130 magnet wire (IEC 60317) far below its rating
    # from a 40 degC ambient; design choice.
    max_coil_temperature_rise: float = field(default=40.0, metadata=unit("K"))
    min_battery_life: float = field(default=8 * 3600.0, metadata=unit("h"))

    def __post_init__(self):
        check(self, [("max_simultaneous_coils", lambda v: v >= 1, "at least 1"),
                      positive("max_supply_current"), positive("max_rail_droop"),
                      positive("max_coil_temperature_rise"), positive("min_battery_life")])


@dataclass(frozen=True)
class BatteryConfig:
    """A single Li-ion cell (3.7 V nominal, IEC 61960) behind a boost converter to the rail."""
    capacity: float = field(default=3000 * 3.6, metadata=unit("mAh"))
    voltage: float = field(default=3.7, metadata=unit("V"))
    converter_efficiency: float = 0.85  # design choice, typical boost converter
    # Electronics other than the coils (controller, gate drivers): design choice.
    baseline_power: float = field(default=50e-3, metadata=unit("mW"))

    def __post_init__(self):
        check(self, [positive("capacity"), positive("voltage"),
                      fraction("converter_efficiency"), non_negative("baseline_power")])


@dataclass(frozen=True)
class SessionConfig:
    """A reading session: how often lines are refreshed and for how long."""
    lines_per_minute: float = 6.0  # design choice: a 40-cell line every 10 s
    duration: float = field(default=4 * 3600.0, metadata=unit("h"))
    # Thermal resistance coil -> ambient, for the steady rise under continuous refresh.
    # Design choice (order of a small wound part on a board; no datasheet for this coil).
    thermal_resistance_K_per_W: float = 150.0

    def __post_init__(self):
        check(self, [non_negative("lines_per_minute"), positive("duration"),
                      positive("thermal_resistance_K_per_W")])


@dataclass(frozen=True)
class CoilSystemConfig:
    """The whole ``coils`` section of the device configuration."""
    coil: CoilGeometry = field(default_factory=CoilGeometry)
    core: CoreConfig = field(default_factory=CoreConfig)
    supply: SupplyConfig = field(default_factory=SupplyConfig)
    bridge: BridgeConfig = field(default_factory=BridgeConfig)
    pulse: PulseConfig = field(default_factory=PulseConfig)
    layout: LineLayoutConfig = field(default_factory=LineLayoutConfig)
    limits: PowerLimitsConfig = field(default_factory=PowerLimitsConfig)
    battery: BatteryConfig = field(default_factory=BatteryConfig)
    session: SessionConfig = field(default_factory=SessionConfig)
    # The field a dot needs to snap, used when neither --critical-field-mT nor a response
    # surface gives one: a placeholder. The paper's zero-pressure fields reach the 500 mT
    # limit (fig. 3b) and suction lowers them by up to 50 % (section 3.3); 100 mT assumes a
    # thin, well-assisted dot. Design choice, to be replaced by the response surface.
    critical_field: float = field(default=0.100, metadata=unit("mT"))

    def __post_init__(self):
        check(self, [positive("critical_field")])
        if self.core.enabled and self.core.radius > self.coil.inner_radius:
            raise ValueError(f"core.radius: {self.core.radius!r} exceeds the coil's "
                             f"inner_radius {self.coil.inner_radius!r}")

