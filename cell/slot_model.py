"""The outcome of a write slot without time stepping: per-dot dynamic thresholds.

In a slot every coil that fires gets the same pulse (the rail across it for the pulse width,
then the diodes' return), so the field at dot d is a_d s(t) with s(t) = I(t) / I_peak the
pulse's shape and a_d = sum_j K[d, j] p_j I_peak its amplitude. With the chamber pressure
constant over the slot (it moves over tens of ms, a slot lasts under 1 ms) and the dot at rest
when the slot begins, ``cell.snap`` then decides the dot's fate from a_d alone: it snaps when
a_d passes a threshold, its *dynamic* critical field for this pulse shape and pressure. That
threshold is found once per line and phase pressure, by bisection on the amplitude with the
same 1-DOF model ``Line.simulate`` integrates; afterwards a slot costs one matrix-vector
product. ``tests/test_slot_model.py`` checks it against ``Line.simulate`` on whole refreshes.

What it adds to the time-stepped line's assumptions: a dot is at rest when its slot begins
(slots are spaced by the pulse, the current's decay and the slot gap) and snapping grows
monotonically with the amplitude (checked by the bisection's bracket).
"""
from dataclasses import dataclass

import numpy as np

from cell.line import SETTLE_PERIODS

BISECTIONS = 18            # 3 B_c / 2^18: the threshold to 1e-5 of B_c
PRESSURE_NODE = 500.0      # Pa: B_c changes by ~0.5 % of itself over a node at -45 kPa
UPPER_BRACKET = 3.0        # amplitudes above 3 static B_c that still do not snap: never snaps


@dataclass(frozen=True)
class PhaseThresholds:
    """Dynamic critical fields (T, magnitudes) of every dot at one chamber pressure (Pa)."""
    pressure: float
    down: np.ndarray           # field toward OFF that snaps an ON dot (inf: none does)
    up: np.ndarray             # field toward ON that snaps an OFF dot


class SlotModel:
    """Dynamic thresholds of a line's dots for its pulse, cached per chamber pressure."""

    def __init__(self, line, width):
        self.line, self.width = line, float(width)
        drive = line.drive
        self.peak_current = float(drive.current(width, width))
        snap = line.dots.snap
        self.dt = snap.time_step()
        span = width + drive.decay_time(width) + SETTLE_PERIODS * 2 * np.pi / snap.omega.min()
        self.times = np.arange(int(np.ceil(span / self.dt)) + 1) * self.dt
        self.shape = drive.current(self.times, width) / self.peak_current
        self._cache = {}

    def thresholds(self, pressure):
        """The dots' dynamic critical fields at chamber pressure dP (Pa), both directions:
        linear between nodes every PRESSURE_NODE Pa (the chamber is never exactly at a level)."""
        key = ("at", round(float(pressure)))     # to 1 Pa: slots recur at the same pressures
        if key not in self._cache:
            self._cache[key] = self._interpolated(key[1])
        return self._cache[key]

    def _interpolated(self, pressure):
        x = float(pressure) / PRESSURE_NODE
        lo = np.floor(x)
        w = x - lo
        a = self._node(lo * PRESSURE_NODE)
        if w < 1e-9:
            return PhaseThresholds(float(pressure), a.down, a.up)
        b = self._node((lo + 1) * PRESSURE_NODE)
        mix = lambda u, v: np.where(np.isinf(u) | np.isinf(v), np.inf, (1 - w) * u + w * v)
        return PhaseThresholds(float(pressure), mix(a.down, b.down), mix(a.up, b.up))

    def prepare(self, low, high):
        """Compute every node that pressures in [low, high] (Pa) interpolate between."""
        for k in range(int(np.floor(low / PRESSURE_NODE)), int(np.ceil(high / PRESSURE_NODE)) + 1):
            self._node(k * PRESSURE_NODE)

    def _node(self, pressure):
        key = round(pressure)
        if key not in self._cache:
            self._cache[key] = PhaseThresholds(key, self._bisect(key, "on_to_off"),
                                               self._bisect(key, "off_to_on"))
        return self._cache[key]

    def _snaps(self, amplitude, pressure, direction):
        """Whether each dot snaps under a pulse of ``amplitude`` (T, >= 0, toward its snap)."""
        dots = self.line.dots
        b0 = dots.critical_field_at_rest
        beta_p = dots.pressure_drive(pressure)
        toward_off = 1.0 if direction == "on_to_off" else -1.0
        beta = beta_p + toward_off * np.outer(self.shape, amplitude / b0)
        side = np.full(len(dots), 0 if direction == "on_to_off" else 2)
        x0 = dots.snap.equilibrium(beta_p, side)
        x0 = np.where(np.isnan(x0), side, x0)
        _, x, _ = dots.snap.integrate(x0, np.zeros(len(dots)), beta, self.dt,
                                      record_every=len(self.times))
        return x > 1.0 if direction == "on_to_off" else x < 1.0

    def _bisect(self, pressure, direction):
        static = self.line.dots.critical_field(pressure, direction)
        if np.any(static == 0):
            raise ValueError(f"the chamber pressure {pressure / 1e3:g} kPa alone snaps some dots "
                             f"({direction}): no write threshold there")
        lo = np.zeros(len(static))
        hi = UPPER_BRACKET * np.nan_to_num(static, nan=np.nanmax(static))
        never = ~self._snaps(hi, pressure, direction)
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo + hi)
            snapped = self._snaps(mid, pressure, direction)
            hi, lo = np.where(snapped, mid, hi), np.where(snapped, lo, mid)
        return np.where(never, np.inf, hi)

    def amplitudes(self, coils, polarity):
        """Signed field amplitude (T, up positive) at every dot when ``coils`` fire together."""
        k = self.line.crosstalk
        return polarity * self.peak_current * k[:, list(coils)].sum(axis=1)

    def apply(self, on, coils, polarity, pressure):
        """The dot states after one slot: ``coils`` fire with ``polarity`` at ``pressure``."""
        th = self.thresholds(pressure)
        a = self.amplitudes(coils, polarity)
        on = np.array(on, bool)
        erased = on & (-a >= th.down)
        written = ~on & (a >= th.up)
        return (on & ~erased) | written
