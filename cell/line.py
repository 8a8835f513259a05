"""A line of cells in simulation: every dot with its own state, the chambers under them, the
coils under every dot, over time.

    line = Line.build(config)                                   # the shipped device
    run = line.simulate(pulses, valves, t_end, initial_on)      # time-stamped commands
    run.final_on, run.pressure, run.snaps, run.dot_pressure(t)

Fields and currents: ``cell.pulses`` (the field of the coils' pulses at every dot) and
``coils.model.Drive`` (the H-bridge's current, without the rail droop). Chambers:
``pneumatics``, one under the line or one per cell (``CellConfig.chamber_layout``,
``cell.chambers``); a dot feels its own chamber. Dots: a dot is followed by
``snap.run_from_rest`` while a pulse can move it (from the start of a pulse whose field reaches
ACTIVE_FRACTION of its B_c to ``snap.SETTLE_PERIODS`` natural periods after the current has
decayed), quasi-statically otherwise (the chamber moves over tens of ms, the dots ring at kHz):
``dots.pressure_snaps`` (an ON dot snaps when dP <= -P_cr, an OFF dot when dP >= P_cr), looked
for on the chamber's output times (0.1 ms, and every command and ramp end). While a dot is
followed, the pressure's drive on it is evaluated at those times and linear in between (the
shipped chamber's time constant is 63 ms: the error is under 1 Pa; ramp ends are output times).

Swept volume: a snap ON -> OFF shrinks the dot's chamber by the dot's swept volume, OFF -> ON
enlarges it, over half the dot's natural period (``cell.chambers`` for the sign and the
duration). The snaps depend on the pressure and the pressure on the snaps, so ``simulate``
iterates to a fixed point: run the dots on the chambers without the snaps' volume, rerun the
chambers with the ramps of the snaps found and the dots on them, until the snaps (which dots,
which way, by what) are unchanged, at most MAX_PASSES runs of the dots. ``LineRun.passes``,
``converged`` and ``feedback_pressure_change`` (the largest pressure change the ramps made) say
how it went. One snap moves 0.4-0.5 mm^3 of the line chamber's 5000 mm^3: 1e-4 of its absolute
pressure, 6 Pa at -45 kPa. In the shipped line's full refresh (``benchmarks/bench_line.py``:
120 dots erased at -45 kPa, 120 set at +40 kPa) the snaps move the pressure by up to 0.51 kPa
(2.7 kPa with a chamber per cell), no snap changes, and 2 runs suffice; the second run is always
made, since a dot near its threshold may change with any pressure change (the runs cost 50 ms
each; a chamber per cell multiplies the chamber's cost by the number of cells).

What it neglects: the chamber's compliance (the dots bulge with dP; the swept volume is the
FE's at dP = 0), flow between the cells' chambers, the rail droop during simultaneous pulses,
and the field of a coil on a dot while that dot moves (B is taken on the dot's base plane).
"""
from dataclasses import dataclass, field

import numpy as np

from cell import chambers
from cell.dots import DotArray, pressure_snaps
from cell.pulses import coil_currents, dot_fields, pulse_field
from cell.snap import FLAT, run_from_rest
from coils.config import DOTS_PER_CELL
from coils.model import Drive, coil_model

ACTIVE_FRACTION = 0.05     # dots feeling more than this fraction of their B_c are followed
MAX_PASSES = 3             # runs of the dots in the swept-volume fixed point
RECORD_EVERY = 10          # a followed dot's snap instant to 10 steps (1/4 of its period)


@dataclass
class LineRun:
    """What a simulated sequence did."""
    initial_on: np.ndarray
    final_on: np.ndarray
    snaps: list                       # (time s, dot, "on_to_off" | "off_to_on", cause)
    chamber: object                   # pneumatics.ChamberResult of the first chamber
    windows: list = field(default_factory=list)   # (t0, t1, dots followed over it dynamically)
    pulses: list = field(default_factory=list)
    drive: Drive = None
    crosstalk: np.ndarray = None
    chambers: list = None             # a ChamberResult per chamber (one for layout "line")
    chamber_of: np.ndarray = None     # the chamber of every dot
    passes: int = 1                   # runs of the dots the swept-volume fixed point took
    converged: bool = True            # the last run's snaps are those the chambers were run with
    feedback_pressure_change: float = 0.0   # Pa, the largest change the snaps' volume made

    @property
    def pressure(self):
        return self.chamber.gauge

    def dot_pressure(self, t):
        """dP (Pa) every dot feels (its chamber's) at time t (s): (n_dots,) for a number,
        (len(t), n_dots) for an array."""
        results = self.chambers or [self.chamber]
        of = np.zeros(len(self.initial_on), int) if self.chamber_of is None else self.chamber_of
        times = np.atleast_1d(np.asarray(t, float))
        gauge = {}
        for r in {id(r): r for r in results}.values():
            gauge[id(r)] = [r.pressure_at(x) - r.atmosphere for x in times]
        out = np.array([gauge[id(results[c])] for c in of]).T
        return out[0] if np.ndim(t) == 0 else out

    def states_at(self, t):
        """ON (True) / OFF of every dot at time t (s), from the snap events."""
        return self.states_over(np.array([t]))[0]

    def states_over(self, times):
        """ON / OFF of every dot at each of the increasing ``times`` (s): (len, n_dots)."""
        out = np.empty((len(times), len(self.initial_on)), bool)
        on, events, k = self.initial_on.copy(), sorted(self.snaps), 0
        for j, t in enumerate(times):
            while k < len(events) and events[k][0] <= t:
                on[events[k][1]] = events[k][2] == "off_to_on"
                k += 1
            out[j] = on
        return out

    def coil_currents(self, t):
        """Current (A) of every coil at times t (s): (len(t), n_coils)."""
        return coil_currents(self.drive, self.pulses, len(self.initial_on), t)

    def dot_fields(self, t):
        """Effective field (T, up positive) at every dot at times t (s)."""
        return dot_fields(self.drive, self.pulses, self.crosstalk, t)


class Line:
    """Dots, coils and chambers of one line."""

    def __init__(self, dots, crosstalk, drive, chamber, chamber_layout="line"):
        if crosstalk.shape != (len(dots), len(dots)):
            raise ValueError(f"crosstalk matrix {crosstalk.shape} does not fit {len(dots)} dots")
        self.dots, self.crosstalk, self.drive, self.chamber = dots, crosstalk, drive, chamber
        self.chamber_layout = chamber_layout
        self.chamber_of = chambers.chamber_index(chamber_layout, len(dots))
        self.surface = None

    @classmethod
    def build(cls, config, surface=None, coils=None):
        """The line of a ``DeviceConfig``: scattered dots from the (shipped) surface, the
        coils' crosstalk and drive (``coils``: their ``coils.model.CoilModel`` if built
        before, else built here), the chambers."""
        from dotfe.surface import ResponseSurface
        surface = surface or ResponseSurface.load()
        coils = coils or coil_model(config.coils)
        n = DOTS_PER_CELL * config.coils.layout.cells_per_line
        dots = DotArray.scattered(surface, config.dot, n, config.cell.scatter,
                                  config.cell.dynamics)
        drive = Drive.of(config.coils, coils)
        line = cls(dots, coils.crosstalk, drive, config.cell.chamber, config.cell.chamber_layout)
        line.surface = surface
        return line

    @property
    def chamber_config(self):
        """The ChamberConfig of each of the line's chambers (the line's, or one cell's)."""
        n = int(self.chamber_of.max()) + 1
        return self.chamber if n == 1 else chambers.cell_chamber(self.chamber, n)

    def simulate(self, pulses, valves, t_end, initial_on, initial_gauge=0.0, swept_volume=True):
        """Run time-stamped ``pulses`` (Pulse) and ``valves`` ((t, valve, open) for every
        chamber, (t, valve, open, cell) for one cell's) to ``t_end`` (s); ``swept_volume``
        False leaves the snaps' volume out (one run of the dots)."""
        on = np.array(initial_on, bool)
        if on.shape != (len(self.dots),):
            raise ValueError(f"initial_on needs {len(self.dots)} dot states, got {on.shape}")
        for p in pulses:
            if not 0 <= p.coil < len(self.dots) or p.polarity not in (1, -1) or p.width <= 0:
                raise ValueError(f"bad pulse {p}: coil index, polarity +-1, positive width")
        followed = self._followed(pulses)
        t_end = max([t_end] + [w[1] for mine in followed for w in mine])   # pulses end inside
        n = int(self.chamber_of.max()) + 1
        commands = chambers.split_commands(valves, n, self.chamber_layout)

        def chambers_for(snaps):
            ramps = chambers.snap_ramps(snaps, self.dots, self.chamber_of, n)
            return chambers.simulate(self.chamber_config, commands, ramps, t_end, initial_gauge)

        base = current = chambers_for([])
        previous = None
        for passes in range(1, MAX_PASSES + 1):
            final_on, snaps = self._run_dots(current, followed, on)
            # run 1 saw no swept volume: it stands if nothing snapped; later runs saw the last's
            converged = not snaps if previous is None else _events(snaps) == _events(previous)
            if converged or not swept_volume or passes == MAX_PASSES:
                break
            current, previous = chambers_for(snaps), snaps
        converged = converged or not swept_volume        # without the feedback, nothing to iterate
        return LineRun(on, final_on, snaps, current[0], _window_list(followed), list(pulses),
                       self.drive, self.crosstalk, current, self.chamber_of, passes, converged,
                       chambers.largest_change(base, current))

    @property
    def settle_time(self):
        """How long the dots are followed after a pulse: ``SnapModel.settle_time``."""
        return self.dots.snap.settle_time()

    def _followed(self, pulses):
        """Per dot, the intervals (t0, t1, pulses) in which pulses can move it, overlapping
        ones merged: a pulse whose field bound reaches ACTIVE_FRACTION of the dot's B_c, from
        its start to ``settle_time`` after its current has decayed."""
        settle = self.settle_time
        reach = np.abs(self.crosstalk) * self.drive.field_current(self.drive.voltage
                                                                  / self.drive.resistance) \
            > ACTIVE_FRACTION * self.dots.critical_field_at_rest[:, None]
        out = [[] for _ in range(len(self.dots))]
        for p in sorted(pulses, key=lambda p: p.start):
            end = p.start + p.width + self.drive.decay_time(p.width) + settle
            for d in np.nonzero(reach[:, p.coil])[0]:
                mine = out[d]
                if mine and p.start <= mine[-1][1]:
                    mine[-1] = (mine[-1][0], max(mine[-1][1], end), mine[-1][2] + [p])
                else:
                    mine.append((p.start, end, [p]))
        return out

    def _run_dots(self, results, followed, initial_on):
        """One run of every dot through its chamber's pressure: (final states, snaps by time).
        Given the pressure the dots are independent, so each is run on its own time line."""
        drives = self._followed_drives(results, followed)
        on, snaps, gauges = initial_on.copy(), [], {}
        for d in range(len(self.dots)):
            r = results[self.chamber_of[d]]
            if id(r) not in gauges:                 # chambers with the same history share it
                gauges[id(r)] = r.gauge
            s = gauges[id(r)] / self.dots.critical_pressure_effective[d]
            t_prev = 0.0
            for (t0, t1, group), (times, beta_p) in zip(followed[d], drives[d]):
                on[d] = _pressure_snaps(d, r.t, s, on[d], t_prev, t0, snaps)
                on[d] = self._follow(d, t0, t1, group, times, beta_p, on[d], snaps)
                t_prev = t1
            on[d] = _pressure_snaps(d, r.t, s, on[d], t_prev, np.inf, snaps)
        return on, sorted(snaps)

    def _followed_drives(self, results, followed):
        """Per dot and followed interval, (times, the pressure's drive) at its chamber's output
        times inside the interval and at its ends. ``pressure_drive`` takes one pressure per dot,
        so the k-th sample of every dot is evaluated in one call."""
        times, gauges = [], []
        for d, mine in enumerate(followed):
            r = results[self.chamber_of[d]]
            ts = [np.unique(np.r_[t0, r.t[(r.t > t0) & (r.t < t1)], t1]) for t0, t1, _ in mine]
            times.append(ts)
            gauges.append(np.interp(np.concatenate(ts), r.t, r.gauge) if ts else np.zeros(0))
        table = np.zeros((max(map(len, gauges), default=0), len(self.dots)))
        for d, g in enumerate(gauges):
            table[:len(g), d] = g
        drive = np.array([self.dots.pressure_drive(row) for row in table])
        out = []
        for d, ts in enumerate(times):
            edges = np.cumsum([0] + [len(t) for t in ts])
            out.append([(t, drive[a:b, d]) for t, a, b in zip(ts, edges[:-1], edges[1:])])
        return out

    def _follow(self, d, t0, t1, group, times, beta_samples, on, snaps):
        """Dot d through the pulses ``group`` over [t0, t1] (``snap.run_from_rest``); its
        state."""
        dt = self.dots.snap.time_step()
        t = t0 + np.arange(int(np.ceil((t1 - t0) / dt)) + 1) * dt
        field = pulse_field(self.drive, group, self.crosstalk[d], t)      # T, up positive
        beta_p = np.interp(t, times, beta_samples)
        beta_field = -field / self.dots.critical_field_at_rest[d]
        hist, _, now_on = run_from_rest(self.dots.snap.subset([d]), beta_field[:, None],
                                        beta_p[:, None], [on], dt, record_every=RECORD_EVERY)
        now_on = bool(now_on[0])
        if now_on != on:
            crossed = np.nonzero((hist[:, 0] < FLAT) == now_on)[0]
            when = t[min(len(t) - 1, RECORD_EVERY * int(crossed[0]))] if len(crossed) else t1
            snaps.append((float(when), d, "off_to_on" if now_on else "on_to_off", "field"))
        return now_on

    def read(self, on, read_pressure, finger_force):
        """Dots an ON-state finger press of ``finger_force`` (N) erases at ``read_pressure``."""
        force = self.dots.blocking_force(np.full(len(self.dots), float(read_pressure)))
        return np.nonzero(np.asarray(on, bool) & (force < finger_force))[0]


def _pressure_snaps(d, t, s, on, a, b, snaps):
    """Quasi-static snaps of dot d (``dots.pressure_snaps``) on the output times t in [a, b),
    s = dP / P_cr there (the first time beyond the threshold, not interpolated: the snap's ramp
    starts there, so the next run of the fixed point sees the same pressure up to it); its
    state after them."""
    k, end = np.searchsorted(t, a), np.searchsorted(t, b)
    while k < end:
        beyond = pressure_snaps(s[k:end], on)
        i = int(np.argmax(beyond))
        if not beyond[i]:
            break
        k += i
        snaps.append((float(t[k]), d, "on_to_off" if on else "off_to_on", "pressure"))
        on = not on
    return on


def _events(snaps):
    """What the fixed point compares: every dot's snaps in order, without their instants."""
    return [(d, direction, cause) for _, d, direction, cause in
            sorted(snaps, key=lambda s: (s[1], s[0]))]


def _window_list(followed):
    """(t0, t1, dots) of the followed intervals, dots with the same interval together."""
    groups = {}
    for d, mine in enumerate(followed):
        for t0, t1, _ in mine:
            groups.setdefault((t0, t1), []).append(d)
    return [(t0, t1, dots) for (t0, t1), dots in sorted(groups.items())]
