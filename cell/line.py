"""A line of cells in simulation: every dot with its own state, the chamber under them, the
coils under every dot, over time.

    line = Line.build(config)                                   # the shipped device
    run = line.simulate(pulses, valves, t_end)                  # time-stamped commands
    run.final_on, run.pressure, run.snaps

Fields: the effective field at dot i is sum_j K[i, j] I_j(t) with K the crosstalk matrix of
``coils`` (T/A, up positive: up sets a dot OFF -> ON). Currents: an H-bridge puts the rail
across the coil for the pulse width (I rises as V/R (1 - exp(-t/tau)), tau = L/R, R the coil's
plus two switches'), then the body diodes return it to the rail (L dI/dt = -(V + 2 V_d) - R I
until I = 0), as in ``coils.drive``'s circuit without its rail droop. Chamber: ``pneumatics``,
one chamber per line. Dots: ``snap.SnapModel`` while a pulse can move them, quasi-static
otherwise (the chamber moves over tens of ms, the dots ring at kHz): an ON dot snaps when
dP <= -P_cr, an OFF dot when dP >= P_cr.

What it neglects: the chamber volume the dots sweep when they snap (0.5 mm^3 a dot against
5000 mm^3: under 0.01 % of the pressure per dot), the rail droop during simultaneous pulses,
and the field of a coil on a dot while that dot moves (B is taken on the dot's base plane).
"""
from dataclasses import dataclass, field

import numpy as np

from cell import pneumatics
from cell.dots import DotArray

SETTLE_PERIODS = 12        # after a pulse, dots are followed this many natural periods
ACTIVE_FRACTION = 0.05     # dots feeling more than this fraction of their B_c are integrated


@dataclass(frozen=True)
class Pulse:
    """A write pulse: coil index, start (s), width (s), polarity +1 (up: set) or -1 (erase)."""
    coil: int
    start: float
    width: float
    polarity: int


@dataclass(frozen=True)
class Drive:
    """The electrical drive of every coil: rail voltage, resistance, inductance, diode drop."""
    voltage: float
    resistance: float
    inductance: float
    diode_drop: float

    @property
    def tau(self):
        return self.inductance / self.resistance

    def current(self, t, width):
        """I(t) (A) of a pulse starting at t = 0, polarity +1."""
        t = np.asarray(t, float)
        i_inf = self.voltage / self.resistance
        rise = i_inf * (1.0 - np.exp(-np.clip(t, 0, width) / self.tau))
        i_end = i_inf * (1.0 - np.exp(-width / self.tau))
        back = (self.voltage + 2 * self.diode_drop) / self.resistance
        after = np.maximum(-back + (i_end + back) * np.exp(-np.clip(t - width, 0, None) / self.tau),
                           0.0)
        return np.where(t < 0, 0.0, np.where(t <= width, rise, after))

    def decay_time(self, width):
        i_end = self.voltage / self.resistance * (1.0 - np.exp(-width / self.tau))
        back = (self.voltage + 2 * self.diode_drop) / self.resistance
        return self.tau * np.log((i_end + back) / back)


@dataclass
class LineRun:
    """What a simulated sequence did."""
    initial_on: np.ndarray
    final_on: np.ndarray
    snaps: list                       # (time s, dot, "on_to_off" | "off_to_on", cause)
    chamber: object                   # pneumatics.ChamberResult
    windows: list = field(default_factory=list)   # (t0, t1, dots integrated)
    pulses: list = field(default_factory=list)
    drive: Drive = None
    crosstalk: np.ndarray = None

    @property
    def pressure(self):
        return self.chamber.gauge

    def states_at(self, t):
        """ON (True) / OFF of every dot at time t (s), from the snap events."""
        on = self.initial_on.copy()
        for when, dot, direction, _ in sorted(self.snaps):
            if when <= t:
                on[dot] = direction == "off_to_on"
        return on

    def coil_currents(self, t):
        """Current (A) of every coil at times t (s): (len(t), n_coils)."""
        t = np.atleast_1d(np.asarray(t, float))
        out = np.zeros((len(t), len(self.initial_on)))
        for p in self.pulses:
            out[:, p.coil] += p.polarity * self.drive.current(t - p.start, p.width)
        return out

    def dot_fields(self, t):
        """Effective field (T, up positive) at every dot at times t (s)."""
        return self.coil_currents(t) @ self.crosstalk.T


class Line:
    """Dots, coils and chamber of one line."""

    def __init__(self, dots, crosstalk, drive, chamber):
        if crosstalk.shape != (len(dots), len(dots)):
            raise ValueError(f"crosstalk matrix {crosstalk.shape} does not fit {len(dots)} dots")
        self.dots, self.crosstalk, self.drive, self.chamber = dots, crosstalk, drive, chamber
        self.surface = None

    @classmethod
    def build(cls, config, surface=None):
        """The line of a ``DeviceConfig``: scattered dots from the (shipped) surface, the
        coils' crosstalk and drive, the chamber."""
        from cell.surface import ResponseSurface
        from coils.model import coil_model
        surface = surface or ResponseSurface.load()
        coils = coil_model(config.coils)
        n = 6 * config.coils.layout.cells_per_line
        dots = DotArray.scattered(surface, config.dot, n, config.cell.scatter,
                                  config.cell.dynamics)
        bridge = config.coils.bridge
        drive = Drive(config.coils.supply.voltage, coils.resistance + 2 * bridge.on_resistance,
                      coils.inductance, bridge.diode_forward_voltage)
        line = cls(dots, coils.crosstalk, drive, config.cell.chamber)
        line.surface = surface
        return line

    def simulate(self, pulses, valves, t_end, initial_on, initial_gauge=0.0):
        """Run time-stamped ``pulses`` (Pulse) and ``valves`` ((t, valve, open)) to ``t_end``."""
        on = np.array(initial_on, bool)
        if on.shape != (len(self.dots),):
            raise ValueError(f"initial_on needs {len(self.dots)} dot states, got {on.shape}")
        for p in pulses:
            if not 0 <= p.coil < len(self.dots) or p.polarity not in (1, -1) or p.width <= 0:
                raise ValueError(f"bad pulse {p}: coil index, polarity +-1, positive width")
        windows = _windows(sorted(pulses, key=lambda p: p.start), self.drive,
                           SETTLE_PERIODS * 2 * np.pi / self.dots.snap.omega.min())
        t_end = max([t_end] + [w[1] for w in windows])     # every pulse is followed to its end
        chamber = pneumatics.simulate(self.chamber, list(valves), t_end,
                                      initial_gauge=initial_gauge, output_step=1e-4)
        run = LineRun(on.copy(), on, [], chamber, pulses=list(pulses), drive=self.drive,
                      crosstalk=self.crosstalk)
        t_prev = 0.0
        for t0, t1, group in windows:
            self._quasi_static(run, t_prev, t0)
            self._window(run, t0, t1, group)
            t_prev = t1
        self._quasi_static(run, t_prev, t_end)
        return run

    def _quasi_static(self, run, t0, t1):
        """Pressure-only snaps between pulse windows, on the chamber's output times."""
        t = run.chamber.t
        for k in np.nonzero((t >= t0) & (t < t1))[0]:
            snapped = self.dots.pressure_snaps(run.chamber.gauge[k], run.final_on)
            for d in np.nonzero(snapped)[0]:
                direction = "on_to_off" if run.final_on[d] else "off_to_on"
                run.final_on[d] = not run.final_on[d]
                run.snaps.append((float(t[k]), int(d), direction, "pressure"))

    def _window(self, run, t0, t1, group):
        snap = self.dots.snap
        dt = snap.time_step()
        t = t0 + np.arange(int(np.ceil((t1 - t0) / dt)) + 1) * dt
        b0 = self.dots.critical_field_at_rest
        i_peak = self.drive.voltage / self.drive.resistance
        # the dots a pulse can move at all (its field bound above a fraction of their B_c)
        reach = [np.nonzero(np.abs(self.crosstalk[:, p.coil]) * i_peak
                            > ACTIVE_FRACTION * b0)[0] for p in group]
        active = np.unique(np.concatenate(reach)) if reach else np.zeros(0, int)
        run.windows.append((t0, t1, active.tolist()))
        if not len(active):
            return
        column = {d: k for k, d in enumerate(active)}
        field = np.zeros((len(t), len(active)))                # T, up positive
        for p, rows in zip(group, reach):
            i0 = int((p.start - t0) / dt)
            i1 = min(len(t), int((p.start + p.width + self.drive.decay_time(p.width) - t0) / dt) + 2)
            cols = [column[d] for d in rows]
            current = p.polarity * self.drive.current(t[i0:i1] - p.start, p.width)
            field[i0:i1, cols] += np.outer(current, self.crosstalk[rows, p.coil])
        # the chamber moves over tens of ms: its pressure is constant over a window of ~1 ms
        dp = float(run.chamber.pressure_at(t0)) - self.chamber.atmosphere_pressure
        beta_p = self.dots.pressure_drive(dp)[active]
        beta = -field / b0[active] + beta_p
        on = run.final_on[active]
        sub = snap.subset(active)
        side = np.where(on, 0, 2)
        x0 = sub.equilibrium(beta_p, side)
        x0 = np.where(np.isnan(x0), side, x0)          # (a pressure snap is handled outside)
        every = 10
        hist, x, _ = sub.integrate(x0, np.zeros(len(active)), beta, dt, record_every=every)
        now_on = x < 1.0
        for k, (d, was, is_on) in enumerate(zip(active, on, now_on)):
            if was != is_on:
                crossed = np.nonzero((hist[:, k] < 1.0) == is_on)[0]
                when = t[min(len(t) - 1, every * int(crossed[0]))] if len(crossed) else t1
                run.final_on[d] = is_on
                run.snaps.append((float(when), int(d), "off_to_on" if is_on else "on_to_off",
                                  "field"))

    def read(self, on, read_pressure, finger_force):
        """Dots an ON-state finger press of ``finger_force`` (N) erases at ``read_pressure``."""
        force = self.dots.blocking_force(np.full(len(self.dots), float(read_pressure)))
        return np.nonzero(np.asarray(on, bool) & (force < finger_force))[0]


def _windows(pulses, drive, settle):
    """Group pulses whose activity (pulse, current decay, settling) overlaps."""
    out = []
    for p in pulses:
        end = p.start + p.width + drive.decay_time(p.width) + settle
        if out and p.start <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], end), out[-1][2] + [p])
        else:
            out.append((p.start, end, [p]))
    return out
