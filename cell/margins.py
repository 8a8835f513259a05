"""Does the half-select scheme work? Margins of the configured device.

Erase phase: the chamber at suction dP_e < 0, the coils of the dots to erase fire down; set
phase: the chamber at overpressure dP_s > 0, the coils of the dots to set fire up. In each phase

- a selected dot must switch: its own coil's field B_sel exceeds its B_c at that pressure;
  margin_selected = B_sel / max_i B_c,i - 1 over the scattered dots;
- every other dot must hold: the worst field any dot gets from the other coils fired in the
  same slot (the ``max_simultaneous_coils`` strongest crosstalk terms, all of the harmful
  sign), against its own B_c; margin_unselected = 1 - max_i B_x,i / B_c,i;
- the pressure alone must snap nothing: margin_pressure = 1 - |dP| / min_i P_cr,i.

Every threshold is the dot's effective one, the lower of the axisymmetric fold and the first
asymmetric onset on the same path (``dotfe.surface``); the margins against the folds alone are
reported beside them, so a margin that the asymmetric onsets take is seen as such.

These are static (quasi-static thresholds); ``cell.snap`` shows the dynamic side (a step field
overshoots and snaps a dot at a little less than its static B_c, a short pulse fails). The
write yield is the fraction of dots, over Monte Carlo lines drawn from the scatter, that switch
when selected and hold when not in both phases: statically, and time-stepped (a refresh played
on each line by the line simulator, ``stepped_yield``; the device works only if every dot does). The read window is the range of read
pressures where every ON dot's blocking force exceeds the finger's force and no OFF dot pops
up (dP < P_cr). The best operating point maximizes the worst of the margins over the two
pressures and the pulse amplitude (as a fraction of the full rail current).
"""
import dataclasses
from dataclasses import asdict, dataclass

import numpy as np

from cell.dots import DotArray, dot_name
from cell.pneumatics import switching_times
from cell.pulses import Pulse, pulse_field
from cell.snap import rest_position, run_from_rest
from cell.stepped_yield import stepped_write_yield

PRESSURE_POINTS = 37
AMPLITUDE_POINTS = 21
READ_POINTS = 91           # read pressures searched over [0, 0.9 min P_cr]


@dataclass
class PhaseMargins:
    unknown: int                       # dots whose B_c at this pressure the surface lacks
    pressure_kPa: float
    selected_field_mT: float
    max_critical_field_mT: float       # over the dots, at this pressure and direction
    worst_crosstalk_ratio: float       # max_i B_x,i / B_c,i
    selected: float
    unselected: float
    pressure: float
    worst_crosstalk_field_mT: float = None   # max_i B_x,i, the most any unselected dot gets

    @property
    def worst(self):
        values = (self.selected, self.unselected, self.pressure)
        return float("nan") if any(np.isnan(values)) else min(values)


def worst_crosstalk(crosstalk, simultaneous):
    """Per dot, the sum of the ``simultaneous - 1`` largest |K[i, j]| over the other coils
    (T/A): the most field a slot of that many coils can put on a dot it does not select."""
    off = np.abs(crosstalk - np.diag(np.diag(crosstalk)))
    k = max(simultaneous - 1, 0)
    if k == 0:
        return np.zeros(len(crosstalk))
    return np.sort(off, axis=1)[:, -k:].sum(axis=1)


def phase_margins(dots, crosstalk, current, pressure, direction, simultaneous,
                  threshold="effective"):
    """Margins of one phase at chamber pressure (Pa) and peak coil current (A: the
    chord-equivalent one that multiplies the crosstalk matrix, ``Drive.field_current``), against the
    dots' ``threshold``s: "effective" (the lower of the axisymmetric fold and the first
    asymmetric onset) or "axisymmetric" (the folds alone, for comparison)."""
    b_c = dots.critical_field(pressure, direction, threshold)
    p_cr = dots.critical_pressure if threshold == "axisymmetric" else \
        dots.critical_pressure_effective
    known = ~np.isnan(b_c)           # NaN: a pressure level the FE could not do, or beyond it
    own = np.abs(np.diag(crosstalk)) * current
    b_x = worst_crosstalk(crosstalk, simultaneous) * current
    b_x_mT = round(float(b_x.max()) * 1e3, 2)
    if not known.any():
        nan = float("nan")
        return PhaseMargins(len(b_c), round(pressure / 1e3, 3), round(float(own.min()) * 1e3, 2),
                            nan, nan, nan, nan, nan, b_x_mT)
    b_k = b_c[known]
    ratio = float(np.max(b_x[known] / np.where(b_k > 0, b_k, 1e-30)))
    return PhaseMargins(
        unknown=int((~known).sum()), pressure_kPa=round(pressure / 1e3, 3),
        selected_field_mT=round(float(own.min()) * 1e3, 2),
        max_critical_field_mT=round(float(b_k.max()) * 1e3, 2), worst_crosstalk_ratio=ratio,
        selected=float(own.min() / b_k.max() - 1.0), unselected=1.0 - ratio,
        pressure=float(1.0 - abs(pressure) / p_cr.min()),
        worst_crosstalk_field_mT=b_x_mT)


def write_yield(lines, crosstalk, current, erase_pressure, set_pressure, simultaneous):
    """Fraction of dots, over Monte Carlo ``lines`` (DotArrays), that switch when selected and
    hold when not, in both phases (static thresholds)."""
    good = total = 0
    b_x_unit = worst_crosstalk(crosstalk, simultaneous)
    own = np.abs(np.diag(crosstalk)) * current
    for dots in lines:
        ok = np.ones(len(dots), bool)
        for p, direction in ((erase_pressure, "on_to_off"), (set_pressure, "off_to_on")):
            b_c = dots.critical_field(p, direction)
            ok &= ~np.isnan(b_c)              # a dot whose threshold is unknown is not counted good
            b_c = np.nan_to_num(b_c, nan=np.inf)
            ok &= (own > b_c) & (b_x_unit * current < b_c)
            ok &= np.abs(p) < dots.critical_pressure_effective
        good += int(ok.sum())
        total += len(dots)
    return good / total


def read_pressures(dots):
    """The read pressures (Pa) the window is searched over: [0, 0.9 min P_cr], the surface's
    range, and below every dot's effective P_cr (an OFF dot pops up there)."""
    top = min(0.9 * dots.critical_pressure.min(),
              float(np.nextafter(dots.critical_pressure_effective.min(), 0)))
    return np.linspace(0.0, top, READ_POINTS)


def weakest_blocking_force(dots, pressures):
    """The smallest ON dot's blocking force (N) at each read pressure (Pa); NaN where the
    surface lacks some dot's force."""
    out = []
    for p in pressures:
        try:
            out.append(float(dots.blocking_force(np.full(len(dots), p)).min()))
        except ValueError:
            out.append(float("nan"))
    return np.array(out)


def read_window(dots, finger_force):
    """(lowest, highest) read dP (Pa) where every ON dot holds the finger and no OFF dot pops
    up, or None; searched over ``read_pressures``."""
    p = read_pressures(dots)
    with np.errstate(invalid="ignore"):
        good = p[weakest_blocking_force(dots, p) >= finger_force]    # NaN: not good
    return (float(good.min()), float(good.max())) if len(good) else None


@dataclass
class Margins:
    erase: PhaseMargins
    set: PhaseMargins
    amplitude: float                   # fraction of the full rail current
    peak_current_A: float
    write_yield: float
    read_window_kPa: tuple
    best: dict                          # the operating point that maximizes the worst margin
    binding: str
    min_pulse_width_us: float = None
    to_suction_ms: float = None         # chamber: read (overpressure) level -> suction
    to_overpressure_ms: float = None    # chamber: suction -> overpressure (set and read) level
    min_critical_pressure_kPa: float = None   # the smallest effective P_cr of the line's dots
    # the same margins against the axisymmetric folds alone (an upper bound where an
    # asymmetric onset comes first): how much the asymmetric onsets take
    erase_axisymmetric: PhaseMargins = None
    set_axisymmetric: PhaseMargins = None
    min_critical_pressure_axisymmetric_kPa: float = None
    # the yield time-stepped: a refresh played on each Monte Carlo line (``stepped_yield``)
    write_yield_stepped: float = None
    stepped_failures: list = None       # (line, dot, what went wrong), the first few

    @property
    def works(self):
        """Every dot's thresholds known and every static margin positive, and a read window."""
        known = self.erase.unknown == 0 and self.set.unknown == 0
        return (known and self.erase.worst > 0 and self.set.worst > 0
                and self.read_window_kPa is not None
                and self.write_yield_stepped in (None, 1.0))

    def to_dict(self):
        d = asdict(self)
        d.update(works=self.works, erase_worst=self.erase.worst, set_worst=self.set.worst)
        return d


def _binding(erase, set_, window, yields=None):
    for phase, m in (("erase", erase), ("set", set_)):
        if m.unknown:
            return (f"{phase}: {m.unknown} dots' thresholds are unknown at {m.pressure_kPa:g} kPa "
                    "(the surface lacks that level), so the device cannot be shown to work")
    names = [("erase: a selected dot does not switch", erase.selected),
             ("erase: crosstalk snaps an unselected dot", erase.unselected),
             ("erase: suction alone snaps dots", erase.pressure),
             ("set: a selected dot does not switch", set_.selected),
             ("set: crosstalk snaps an unselected dot", set_.unselected),
             ("set: overpressure alone snaps dots", set_.pressure)]
    name, value = min(names, key=lambda kv: kv[1])
    if window is None and value > 0:
        return "read: no pressure gives every ON dot the finger's force"
    if value > 0 and yields is not None and yields.stepped < 1.0:
        line, dot, why = yields.stepped_failures[0]
        return (f"write yield: {yields.stepped_failure_count} dots fail in the time-stepped "
                f"Monte Carlo refreshes (first: line {line + 1}, {dot_name(dot)} {why})")
    return name


def _score(m):
    """Worst margin, with a pressure where some dot's threshold is unknown ranked last."""
    return -np.inf if np.isnan(m.worst) or m.unknown else m.worst


def best_operating_point(dots, crosstalk, full_current, simultaneous, field_current=None):
    """Erase and set pressures and the amplitude (of the current) that maximize the worst
    static margin; ``field_current``: the drive's chord-equivalent current (saturation)."""
    field_current = field_current or (lambda i: i)
    pcr = dots.critical_pressure_effective.min()
    pressures = np.linspace(0.0, 0.95, PRESSURE_POINTS) * pcr
    best = None
    for amplitude in np.linspace(0.05, 1.0, AMPLITUDE_POINTS):
        current = float(field_current(amplitude * full_current))
        erase = max((phase_margins(dots, crosstalk, current, -p, "on_to_off", simultaneous)
                     for p in pressures), key=_score)
        set_ = max((phase_margins(dots, crosstalk, current, p, "off_to_on", simultaneous)
                    for p in pressures), key=_score)
        worst = min(erase.worst, set_.worst)
        if np.isnan(worst):
            continue
        if best is None or worst > best["worst_margin"]:
            best = {"worst_margin": worst, "amplitude": float(amplitude),
                    "erase_pressure_kPa": erase.pressure_kPa, "set_pressure_kPa": set_.pressure_kPa}
    return best


def min_pulse_width(dots, drive, own_field_per_ampere, pressure, direction="on_to_off",
                    lo=0.5e-6, hi=2e-3, iterations=24):
    """Shortest full-rail pulse (s) that snaps dot 0 at chamber pressure dP (Pa), or None.
    Bisection in the width: it takes a longer pulse to write whenever a shorter one does,
    which an underdamped dot that rebounds can break (``cell.slot_model``)."""
    snap = dots.snap.subset([0])
    b0 = dots.critical_field_at_rest[0]
    on = direction == "on_to_off"
    beta_p = dots.pressure_drive(pressure)[:1]
    if np.isnan(rest_position(snap, beta_p, [on])[0]):
        return 0.0                                         # the pressure alone snaps it
    dt = snap.time_step()
    settle = snap.settle_time()

    def writes(width):
        t = np.arange(int((width + drive.decay_time(width) + settle) / dt)) * dt
        pulse = Pulse(0, 0.0, width, -1 if on else 1)      # toward OFF is field down
        field = pulse_field(drive, [pulse], [own_field_per_ampere], t)
        _, _, now_on = run_from_rest(snap, (-field / b0)[:, None], beta_p, [on], dt)
        return now_on[0] != on

    if not writes(hi):
        return None
    for _ in range(iterations):
        mid = np.sqrt(lo * hi)
        lo, hi = (lo, mid) if writes(mid) else (mid, hi)
    return hi


@dataclass(frozen=True)
class MonteCarloYields:
    """The write yield over Monte Carlo lines: static thresholds, and time-stepped with the
    first few dots that failed (line, dot, why)."""
    static: float
    stepped: float
    stepped_failures: list             # the first ten
    stepped_failure_count: int


def monte_carlo_yields(line, config, monte_carlo_lines=20):
    """The ``MonteCarloYields`` of ``monte_carlo_lines`` lines drawn from the scatter (seeds
    after the line's own), with the line's coils, drive and chambers."""
    chamber, limits = config.cell.chamber, config.coils.limits
    scatter = config.cell.scatter
    lines = [DotArray.scattered(line.surface, config.dot, len(line.dots),
                                dataclasses.replace(scatter, seed=scatter.seed + 1000 + m),
                                config.cell.dynamics)
             for m in range(monte_carlo_lines)]
    field = float(line.drive.field_current(line.drive.voltage / line.drive.resistance))
    static = write_yield(lines, line.crosstalk, field, chamber.vacuum_gauge_pressure,
                         chamber.supply_gauge_pressure, limits.max_simultaneous_coils)
    stepped, failures = stepped_write_yield(line, lines, config)
    return MonteCarloYields(static, stepped, failures[:10], len(failures))


def device_margins(line, config, monte_carlo_lines=20, yields=None):
    """Margins of the device as configured (its chamber levels and full pulse amplitude);
    ``yields``: its ``MonteCarloYields`` if computed before, else computed here."""
    chamber, limits = config.cell.chamber, config.coils.limits
    full = line.drive.voltage / line.drive.resistance
    field = float(line.drive.field_current(full))     # the chord-equivalent (saturation)
    k = line.crosstalk
    phases = {threshold: [phase_margins(line.dots, k, field, level, direction,
                                        limits.max_simultaneous_coils, threshold)
                          for level, direction in ((chamber.vacuum_gauge_pressure, "on_to_off"),
                                                   (chamber.supply_gauge_pressure, "off_to_on"))]
              for threshold in ("effective", "axisymmetric")}
    erase, set_ = phases["effective"]
    yields = yields or monte_carlo_yields(line, config, monte_carlo_lines)
    window = read_window(line.dots, config.cell.reading.finger_force)
    best = best_operating_point(line.dots, k, full, limits.max_simultaneous_coils,
                                line.drive.field_current)
    width = min_pulse_width(line.dots, line.drive, abs(k[0, 0]), chamber.vacuum_gauge_pressure)
    switching = switching_times(chamber)
    return Margins(erase, set_, 1.0, full, yields.static,
                   None if window is None else tuple(round(p / 1e3, 2) for p in window),
                   best, _binding(erase, set_, window, yields),
                   None if width is None else round(width * 1e6, 2),
                   round(switching.to_suction * 1e3, 2), round(switching.to_overpressure * 1e3, 2),
                   round(float(line.dots.critical_pressure_effective.min()) / 1e3, 2),
                   *phases["axisymmetric"],
                   round(float(line.dots.critical_pressure.min()) / 1e3, 2),
                   yields.stepped, yields.stepped_failures)
