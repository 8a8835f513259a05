"""The outcome of a write slot without time stepping: per-dot dynamic thresholds.

In a slot every coil that fires gets the same pulse (the rail across it for the pulse width,
then the diodes' return), so the field at dot d is a_d s(t) with s(t) = I(t) / I_peak the
pulse's shape and a_d = sum_j K[d, j] p_j I_peak its amplitude. With the chamber pressure
constant over the slot (it moves over tens of ms, a slot lasts under 1 ms) and the dot at rest
when the slot begins, ``cell.snap`` then decides the dot's fate from a_d alone: it snaps when
a_d passes a threshold, its *dynamic* critical field for this pulse shape and pressure. That
threshold is found once per line and phase pressure, by bisection on the amplitude with the
same 1-DOF drive-and-integrate ``Line.simulate`` runs (``cell.snap.outcome_from_rest``, which
stops each dot once its side is decided);
afterwards a slot costs one matrix-vector product. ``tests/test_slot_model.py`` checks its
windows against ``Line.simulate``, and ``tests/test_firmware.py`` whole refreshes.

Snapping need not be monotone in the amplitude: an underdamped dot driven far past its
barrier by a strong pulse can rebound over it when the pulse ends and fall back. So each dot
gets a snap *window* [lower, upper): the amplitudes are scanned upward in steps of
SCAN_RATIO from SCAN_START to SCAN_END static B_c, the first snapping step and the first
failing step after it are refined by bisection. Amplitudes in the window snap the dot; upper is
inf when no failing amplitude was found up to SCAN_END. A second window above the first is not
looked for (the scan would see it only if it started below SCAN_END; it is then ignored).

What it adds to the time-stepped line's assumptions: a dot is at rest when its slot begins
(slots are spaced by the pulse, the current's decay and the slot gap).
"""
from dataclasses import dataclass

import numpy as np

from cell.snap import outcome_from_rest, start_position


BISECTIONS = 14            # a bracket of 12 % refined to 1e-5 of B_c
PRESSURE_NODE = 500.0      # Pa: B_c changes by ~0.5 % of itself over a node at -45 kPa
SCAN_START, SCAN_END, SCAN_RATIO = 0.5, 4.0, 1.12   # in static B_c: 19 amplitudes


@dataclass(frozen=True)
class PhaseThresholds:
    """Dynamic critical fields (T, magnitudes) of every dot at one chamber pressure (Pa)."""
    pressure: float
    down: np.ndarray           # field toward OFF that snaps an ON dot (inf: none does)
    up: np.ndarray             # field toward ON that snaps an OFF dot
    down_upper: np.ndarray = None   # ... and above which it rebounds (inf: none found)
    up_upper: np.ndarray = None


class SlotModel:
    """Dynamic thresholds of a line's dots for its pulse, cached per chamber pressure."""

    def __init__(self, line, width):
        self.line, self.width = line, float(width)
        drive = line.drive
        self.peak_current = float(drive.current(width, width))         # A, drawn
        self.peak_field_current = float(drive.field_current(self.peak_current))  # A, chord
        snap = line.dots.snap
        self.dt = snap.time_step()
        span = width + drive.decay_time(width) + line.settle_time
        self.times = np.arange(int(np.ceil(span / self.dt)) + 1) * self.dt
        self.shape = drive.field_drive(self.times, width) / self.peak_field_current
        self._cache = {}
        self._starts = {}          # (pressure, ON) -> the dots' rest positions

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
            return PhaseThresholds(float(pressure), a.down, a.up, a.down_upper, a.up_upper)
        b = self._node((lo + 1) * PRESSURE_NODE)
        def mix(u, v, upper=False):
            # lower edges: inf if either node never snaps; upper edges: the finite one, if any
            both = np.where(np.isinf(u) | np.isinf(v), np.inf, (1 - w) * u + w * v)
            if not upper:
                return both
            return np.where(np.isinf(u), v, np.where(np.isinf(v), u, both))
        return PhaseThresholds(float(pressure), mix(a.down, b.down), mix(a.up, b.up),
                               mix(a.down_upper, b.down_upper, True),
                               mix(a.up_upper, b.up_upper, True))

    def prepare(self, low, high):
        """Compute every node that pressures in [low, high] (Pa) interpolate between."""
        for k in range(int(np.floor(low / PRESSURE_NODE)), int(np.ceil(high / PRESSURE_NODE)) + 1):
            self._node(k * PRESSURE_NODE)

    def _node(self, pressure):
        key = round(pressure)
        if key not in self._cache:
            down, down_upper = self._window(key, "on_to_off")
            up, up_upper = self._window(key, "off_to_on")
            self._cache[key] = PhaseThresholds(key, down, up, down_upper, up_upper)
        return self._cache[key]

    def node_arrays(self):
        """Every computed pressure node as plain arrays (the device build cache stores them):
        ``pressure`` (k,) Pa, and ``down``, ``up``, ``down_upper``, ``up_upper`` (k, n_dots)."""
        nodes = [self._cache[k] for k in sorted(k for k in self._cache if not isinstance(k, tuple))]
        out = {"pressure": np.array([n.pressure for n in nodes], float)}
        for name in ("down", "up", "down_upper", "up_upper"):
            out[name] = np.array([getattr(n, name) for n in nodes], float).reshape(
                len(nodes), len(self.line.dots))
        return out

    def add_node_arrays(self, arrays):
        """Take nodes computed before (``node_arrays`` of the same line and pulse)."""
        n = len(self.line.dots)
        for k, p in enumerate(np.asarray(arrays["pressure"], float)):
            rows = [np.asarray(arrays[name][k], float) for name in ("down", "up", "down_upper",
                                                                      "up_upper")]
            if any(r.shape != (n,) for r in rows):
                raise ValueError(f"slot windows for {rows[0].shape} dots, the line has {n}")
            self._cache[round(float(p))] = PhaseThresholds(round(float(p)), *rows)

    @property
    def node_count(self):
        return sum(not isinstance(k, tuple) for k in self._cache)

    def _snaps(self, amplitude, pressure, direction):
        """Whether each dot snaps under a pulse of ``amplitude`` (T, >= 0, toward its snap)."""
        dots = self.line.dots
        b0 = dots.critical_field_at_rest
        beta_p = dots.pressure_drive(pressure)
        on = direction == "on_to_off"
        toward_off = 1.0 if on else -1.0
        beta_field = toward_off * np.outer(self.shape, amplitude / b0)
        start = self._starts.get((pressure, on))
        if start is None:
            start = self._starts[pressure, on] = start_position(dots.snap, beta_p,
                                                               np.full(len(dots), on))
        now_on = outcome_from_rest(dots.snap, beta_field, beta_p, np.full(len(dots), on),
                                   self.dt, start)
        return now_on != on

    def _window(self, pressure, direction):
        """(lower, upper) of each dot's snap window (T): scan, then bisect both edges."""
        static = self.line.dots.critical_field(pressure, direction)
        if np.any(static == 0):
            raise ValueError(f"the chamber pressure {pressure / 1e3:g} kPa alone snaps some dots "
                             f"({direction}): no write threshold there")
        unit = np.nan_to_num(static, nan=np.nanmax(static))
        factors = SCAN_START * SCAN_RATIO ** np.arange(
            int(np.ceil(np.log(SCAN_END / SCAN_START) / np.log(SCAN_RATIO))) + 1)
        snapped = np.array([self._snaps(f * unit, pressure, direction) for f in factors])
        first = np.where(snapped.any(axis=0), snapped.argmax(axis=0), -1)
        after = np.where(np.arange(len(factors))[:, None] > first[None, :], ~snapped, False)
        fall = np.where((first >= 0) & after.any(axis=0), after.argmax(axis=0), -1)
        lower = self._edge(pressure, direction, unit, factors, first, rising=True)
        upper = self._edge(pressure, direction, unit, factors, fall, rising=False)
        return lower, upper

    def _edge(self, pressure, direction, unit, factors, index, rising):
        """Bisect between scan steps index - 1 and index (inf where index < 0; the scan's
        start where the dot already snaps at the first step)."""
        found = index >= 0
        if not found.any():            # no dot has this edge: nothing to bisect
            return np.full(len(index), np.inf)
        k = np.maximum(index, 0)
        hi = factors[k] * unit
        lo = np.where(k > 0, factors[np.maximum(k - 1, 0)], 0.0) * unit
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo + hi)
            snaps = self._snaps(mid, pressure, direction)
            beyond = snaps if rising else ~snaps           # mid is past the edge
            hi, lo = np.where(beyond, mid, hi), np.where(beyond, lo, mid)
        return np.where(found, hi, np.inf)

    def amplitudes(self, coils, polarity):
        """Signed field amplitude (T, up positive) at every dot when ``coils`` fire together."""
        k = self.line.crosstalk
        return polarity * self.peak_field_current * k[:, list(coils)].sum(axis=1)

    def apply(self, on, coils, polarity, pressure):
        """The dot states after one slot: ``coils`` fire with ``polarity`` at ``pressure``."""
        th = self.thresholds(pressure)
        a = self.amplitudes(coils, polarity)
        on = np.array(on, bool)
        erased = on & (-a >= th.down) & (-a < th.down_upper)
        written = ~on & (a >= th.up) & (a < th.up_upper)
        return (on & ~erased) | written
