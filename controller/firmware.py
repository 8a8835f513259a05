"""The firmware model: what the display's microcontroller runs to refresh a line.

A deterministic state machine on a fixed tick. It cannot sense dots; it knows what it believes
the line shows (kept in non-volatile memory with the refresh in progress), reads the chamber's
pressure sensor, and drives the valves and the coils' H-bridges:

    SUCTION   vacuum valve open until the sensor reads the erase level (settled)   [if any erase]
    ERASE     the erase slots, one every slot period, field down (ON -> OFF)
    PRESSURE  supply valve open until the sensor reads the read level (settled)   [if erased]
    SET       the set slots, field up (OFF -> ON), at the read level (checked by the sensor)
    SETTLE    the dots ring down (``Line.settle_time``), then READ: the line is shown

A settle is declared when ``settle_samples`` consecutive sensor samples lie within
``settle_band`` of the level; a chamber that does not settle within ``settle_timeout`` is a
fault (the refresh stops with the valves closed). Every time is a multiple of the tick. A coil
fires again only after its cool-down (the duty limit of coil heating): a slot waits for it.
"""
import math
from dataclasses import dataclass, field

import numpy as np

from cell.pulses import Pulse
from coils.model import slot_period
from coils.power import pulses_energy
from dotfe.units import check, unit
from controller import scheduler
from controller.plant import sensor_reading


@dataclass(frozen=True)
class FirmwareConfig:
    """The firmware's timing and guards; all design choices of this model."""
    tick: float = field(default=50e-6, metadata=unit("us"))          # a 20 kHz control loop
    sensor_period: float = field(default=1e-3, metadata=unit("ms"))  # a 1 kHz pressure sensor
    sensor_resolution: float = field(default=100.0, metadata=unit("kPa"))
    settle_band: float = field(default=1e3, metadata=unit("kPa"))    # as `margins` switching
    settle_samples: int = 3
    settle_timeout: float = field(default=0.5, metadata=unit("s"))
    crosstalk_guard: float = 0.5   # an unselected dot may get this fraction of the smallest B_c
    field_guard: float = 0.0       # a selected dot gets the largest B_c times (1 + this)

    def __post_init__(self):
        check(self, [("tick", lambda v: v > 0, "positive"),
                      ("sensor_period", lambda v: v >= self.tick, "at least one tick"),
                      ("sensor_resolution", lambda v: v > 0, "positive"),
                      ("settle_band", lambda v: v > self.sensor_resolution,
                       "wider than the sensor resolution"),
                      ("settle_samples", lambda v: v >= 1, "at least 1"),
                      ("settle_timeout", lambda v: v > self.sensor_period, "above a sample"),
                      ("crosstalk_guard", lambda v: 0 < v < 1, "in (0, 1)"),
                      ("field_guard", lambda v: v >= 0, "non-negative")])


@dataclass(frozen=True)
class Plan:
    """The slots of one refresh (dot indices per slot) and the naive plan's slot counts."""
    erase: list
    set: list
    naive_slots: int

    @property
    def slots(self):
        return len(self.erase) + len(self.set)


@dataclass
class Record:
    """What the firmware did in one refresh, in the refresh's own time (s from its start)."""
    phases: list = field(default_factory=list)       # (name, start, end)
    slots: list = field(default_factory=list)        # (t, polarity, dots, chamber dP Pa)
    pulses: list = field(default_factory=list)       # cell.pulses.Pulse
    samples: list = field(default_factory=list)      # (t, sensor reading Pa)
    valves: list = field(default_factory=list)       # (t, valve, open)
    end: float = 0.0
    fault: str = None
    interrupted_at: float = None


class PowerLost(Exception):
    """Raised inside the state machine at the tick the power goes."""


def _limits(dots, thresholds, polarity, cfg, max_coils):
    """A phase's limits: a selected dot needs the largest dynamic B_c of the line for this
    pulse; an unselected dot is protected at a guard fraction of the smallest B_c, dynamic or
    static (several slots' kicks while it still rings act like a longer field, which the
    static threshold bounds)."""
    need_table = thresholds.up if polarity > 0 else thresholds.down
    upper = thresholds.up_upper if polarity > 0 else thresholds.down_upper
    static_down = np.nan_to_num(dots.critical_field(thresholds.pressure, "on_to_off"), nan=np.inf)
    static_up = np.nan_to_num(dots.critical_field(thresholds.pressure, "off_to_on"), nan=np.inf)
    n = len(need_table)
    low_down = min(float(np.min(thresholds.down)), float(np.min(static_down)))
    low_up = min(float(np.min(thresholds.up)), float(np.min(static_up)))
    return scheduler.PhaseLimits(
        polarity=polarity, need=float(np.max(need_table)) * (1 + cfg.field_guard),
        allow_down=np.full(n, cfg.crosstalk_guard * low_down),
        allow_up=np.full(n, cfg.crosstalk_guard * low_up), max_coils=max_coils,
        ceiling=float(np.min(upper)))


class Firmware:
    """The refresh logic of one line (the device's constants are read once, at build)."""

    def __init__(self, line, slot_model, device):
        self.cfg, self.line, self.slot_model = device.firmware, line, slot_model
        chamber, coils = device.cell.chamber, device.coils
        self.erase_level, self.read_level = chamber.vacuum_gauge_pressure, chamber.supply_gauge_pressure
        self.unit = line.crosstalk * slot_model.peak_field_current
        max_coils = coils.limits.max_simultaneous_coils
        self.erase_limits = self._band_limits(self.erase_level, -1, max_coils)
        self.set_limits = self._band_limits(self.read_level, +1, max_coils)
        width = slot_model.width
        self.slot_period = self._ticks(slot_period(width, coils.pulse.slot_gap, line.drive))
        self.dot_settle = self._ticks(line.settle_time)
        _, copper = line.drive.energy(width)
        # duty limit: a coil's steady rise, energy x rate x R_th, stays under the allowed rise
        self.cool_down = self._ticks(copper * coils.session.thermal_resistance_K_per_W
                                     / coils.limits.max_coil_temperature_rise)
        self.last_fired = np.full(len(line.dots), -np.inf)      # absolute device time (s)
        self._traces = {}        # sensor traces per chamber segment (the run kept alive by it)

    def _band_limits(self, level, polarity, max_coils):
        """The phase's limits over every pressure its slots can fire at: the level plus or
        minus the settle band and half the sensor's resolution (the worst of each)."""
        reach = self.cfg.settle_band + 0.5 * self.cfg.sensor_resolution
        self.slot_model.prepare(level - reach, level + reach)
        band = [_limits(self.line.dots, self.slot_model.thresholds(p), polarity, self.cfg,
                        max_coils) for p in np.linspace(level - reach, level + reach, 9)]
        return scheduler.PhaseLimits(
            polarity=polarity, need=max(b.need for b in band),
            allow_down=np.min([b.allow_down for b in band], axis=0),
            allow_up=np.min([b.allow_up for b in band], axis=0), max_coils=max_coils,
            ceiling=min(b.ceiling for b in band))

    def energy(self, pulses):
        """Energy (J) the coil pulses draw from the rail (a pulse cut by a power loss draws
        less), by the closed-form drive (``coils.power.pulses_energy``, as `power` prints it
        beside its SPICE figure)."""
        return pulses_energy(self.line.drive, [p.width for p in pulses])

    def _ticks(self, seconds):
        return math.ceil(seconds / self.cfg.tick - 1e-9) * self.cfg.tick

    def plan(self, belief, target_on):
        """Slots that take the line from what the firmware believes to ``target_on``."""
        belief, target = np.asarray(belief, int), np.asarray(target_on, bool)
        to_erase = np.nonzero(~target & (belief != scheduler.OFF))[0]
        to_set = np.nonzero(target & (belief != scheduler.ON))[0]
        erase = scheduler.pack(to_erase, self.unit, belief, self.erase_limits)
        after = belief.copy()
        after[to_erase] = scheduler.OFF
        set_ = scheduler.pack(to_set, self.unit, after, self.set_limits)
        return Plan(erase, set_, len(to_erase) + len(to_set))

    def execute(self, plan, plant, clock=0.0, power_loss_at=None):
        """Run the state machine through ``plan``; ``clock`` is the device time at its start."""
        record = Record()
        self._clock, self._plant, self._record, self._loss = clock, plant, record, power_loss_at
        try:
            t = 0.0
            if plan.erase:
                t = self._wait_for(t, "suction", "vacuum", self.erase_level)
                t = self._fire(t, "erase", plan.erase, -1)
                t = self._wait_for(t, "pressure", "supply", self.read_level)
            if plan.set:
                if not plan.erase:              # the chamber must sit at the read level
                    t = self._wait_for(t, "pressure", "supply", self.read_level)
                t = self._fire(t, "set", plan.set, +1)
            t = self._phase(t, "settle", t + self.dot_settle)
        except PowerLost as lost:
            for valve in ("supply", "vacuum", "vent"):
                plant.set_valve(lost.args[0], valve, False)     # normally-closed valves
            record.interrupted_at = lost.args[0]
            t = lost.args[0]
        except TimeoutError as err:
            for valve in ("supply", "vacuum", "vent"):
                plant.set_valve(err.args[1], valve, False)
            record.fault, t = err.args[0], err.args[1]
        record.end, record.valves = t, list(plant.commands)
        return record

    def _alive(self, t):
        if self._loss is not None and t >= self._loss:
            raise PowerLost(self._loss)

    def _phase(self, t0, name, t1):
        self._alive(t1)
        self._record.phases.append((name, t0, t1))
        return t1

    def _wait_for(self, t0, name, valve, level):
        """Open ``valve`` (closing the other source) and sample until settled at ``level``."""
        plant = self._plant
        other = "supply" if valve == "vacuum" else "vacuum"
        self._alive(t0)
        plant.set_valve(t0, other, False)
        plant.set_valve(t0, valve, True)
        trace, settled = self._settle_trace(plant, t0, level)
        for dt, reading in trace:
            self._alive(t0 + dt)
            self._record.samples.append((t0 + dt, reading))
        t = t0 + trace[-1][0]
        if not settled:
            raise TimeoutError(f"the chamber did not settle at {level / 1e3:g} kPa within "
                               f"{self.cfg.settle_timeout * 1e3:g} ms ({name})", t)
        self._record.phases.append((name, t0, t))
        return t

    def _settle_trace(self, plant, t0, level):
        """The sensor samples (s after t0, reading Pa) until ``settle_samples`` in a row lie in
        the band, and whether they did before the timeout. The chamber's segment from t0 is
        deterministic, so the trace is kept per segment: line after line repeats it."""
        cfg = self.cfg
        key = (id(plant.segment_run), round((t0 - plant.segment_start) * 1e8), level)
        if key not in self._traces:
            trace, inside, k = [], 0, 0
            while inside < cfg.settle_samples:
                dt = k * cfg.sensor_period
                if dt > cfg.settle_timeout:
                    break
                reading = sensor_reading(plant.gauge(t0 + dt), cfg.sensor_resolution)
                trace.append((dt, reading))
                inside = inside + 1 if abs(reading - level) <= cfg.settle_band else 0
                k += 1
            self._traces[key] = (trace, inside >= cfg.settle_samples, plant.segment_run)
        trace, settled, _ = self._traces[key]
        return trace, settled

    def _fire(self, t0, name, slots, polarity):
        """One slot per slot period; a slot whose coils have not cooled down waits for them."""
        t, width = t0, self.slot_model.width
        for dots in slots:
            ready = self._clock + t - self.last_fired[dots]
            if np.any(ready < self.cool_down):
                t = self._ticks(t + float(np.max(self.cool_down - ready)))
            self._alive(t)
            cut = width if self._loss is None else min(width, self._loss - t)
            self._record.pulses += [Pulse(int(d), t, cut, polarity) for d in dots]
            self._record.slots.append((t, polarity, list(dots), self._plant.gauge(t)))
            self.last_fired[dots] = self._clock + t
            if cut < width:                 # the power goes during this pulse: it is cut short
                raise PowerLost(self._loss)
            t += self.slot_period
        self._record.phases.append((name, t0, t))
        return t

