"""The chamber as the firmware sees it: valve commands in, a sampled pressure sensor out.

The chamber is ``cell.pneumatics``: each change of the valves starts a new segment from the
pressure of that instant, integrated over the firmware's settle timeout. Segments are cached by
(open valves, starting pressure to 1 Pa): a display refreshing line after line repeats the same
few transitions, and 1 Pa is far below the sensor's resolution.
"""
import math

from cell import pneumatics


class ChamberPlant:
    """One line chamber under firmware control (SI: s, Pa gauge)."""

    def __init__(self, chamber, horizon, initial_gauge=0.0, cache=None):
        self.chamber, self.horizon = chamber, float(horizon)
        self.open = frozenset()
        self.commands = []                     # (t, valve, open) as the line simulator takes
        self._cache = {} if cache is None else cache
        self._memo = self._cache.setdefault("pressure at age", {})
        self._segment = (0.0, self._run(initial_gauge))

    def _run(self, gauge):
        key = (self.open, round(gauge))
        if key not in self._cache:
            self._cache[key] = pneumatics.simulate(self.chamber,
                                                   [(0.0, v, True) for v in self.open],
                                                   self.horizon, initial_gauge=round(gauge))
        return self._cache[key]

    @property
    def segment_run(self):
        """The chamber run of the present valve state (cached: the same object each time)."""
        return self._segment[1]

    @property
    def segment_start(self):
        return self._segment[0]

    def gauge(self, t):
        """Chamber pressure (Pa gauge) at t (s): the open valves' segment from its start."""
        t0, run = self._segment
        age = t - t0
        if age > self.horizon:        # valves held longer than the horizon: restart from here
            self._segment = (t, self._run(self.gauge(t0 + self.horizon)))
            return self.gauge(t)
        # the firmware samples on its tick: the same ages recur refresh after refresh
        memo = self._memo.setdefault(id(run), {})
        key = round(age * 1e8)
        if key not in memo:
            memo[key] = run.pressure_at(max(age, 0.0)) - self.chamber.atmosphere_pressure
        return memo[key]

    def set_valve(self, t, valve, is_open):
        if (valve in self.open) == is_open:
            return
        g = self.gauge(t)
        self.open = self.open | {valve} if is_open else self.open - {valve}
        self.commands.append((t, valve, is_open))
        self._segment = (t, self._run(g))


def sensor_reading(gauge, resolution):
    """The pressure sensor: the gauge pressure quantized to its resolution (Pa)."""
    return resolution * math.floor(gauge / resolution + 0.5)
