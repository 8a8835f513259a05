"""The simulated display: a line, its firmware, and what it shows. The facade of the main job.

    display = Display.build()                       # the shipped device (about 20 s: coils, dots)
    result = display.show_cells(cells)              # one refresh, verified
    result.correct, result.refresh_time, result.energy

Each refresh: the firmware plans the slots from what it believes is shown, runs its state
machine against the chamber's pressure sensor, and the line simulator plays the valve commands
and pulses it produced. ``model="stepped"`` is ``cell.line.Line.simulate`` (every pulse time
stepped, the chamber integrated); ``model="slots"`` is ``cell.slot_model`` (the same snap model
reduced to per-dot dynamic thresholds, for long texts). The firmware's belief and the refresh in
progress survive a power loss (non-volatile memory); the dots keep their state (bistable).
"""
from dataclasses import dataclass, field

import numpy as np

from coils.config import DOTS_PER_CELL
from controller import scheduler
from controller.build_cache import cached_coil_model, device_key
from controller.firmware import Firmware
from controller.plant import ChamberPlant


def cells_to_dots(cells, n_cells):
    """ON state of every dot of a line from cell bitmasks (bit k-1 = dot k), blank-padded."""
    if len(cells) > n_cells:
        raise ValueError(f"{len(cells)} cells do not fit a line of {n_cells}")
    padded = list(cells) + [0] * (n_cells - len(cells))
    return np.array([(c >> k) & 1 for c in padded for k in range(DOTS_PER_CELL)], bool)


def dots_to_cells(on):
    on = np.asarray(on, bool).reshape(-1, DOTS_PER_CELL)
    return [int(sum(1 << k for k in range(DOTS_PER_CELL) if row[k])) for row in on]


@dataclass
class RefreshResult:
    """One refresh: its plan, what the firmware did, and what the line ended showing."""
    target_on: np.ndarray
    initial_on: np.ndarray
    final_on: np.ndarray
    plan: object                   # firmware.Plan
    record: object                 # firmware.Record
    energy: float                  # J drawn from the rail by the refresh's pulses
    peak_current_per_coil: float   # A
    finger_erased: list = field(default_factory=list)   # dots a reading finger presses flat
    run: object = None             # cell.line.LineRun (stepped model only)
    reading_note: str = None       # why the reading check could not be made, if it could not

    @property
    def wrong(self):
        return np.nonzero(self.final_on != self.target_on)[0].tolist()

    @property
    def correct(self):
        return not self.wrong and self.record.interrupted_at is None and not self.record.fault

    @property
    def refresh_time(self):
        return self.record.end

    @property
    def peak_current(self):
        return max((len(s[2]) for s in self.record.slots), default=0) * self.peak_current_per_coil


class Display:
    """A line and its firmware, and the state of both between refreshes."""

    def __init__(self, config, line, slot_model):
        self.config, self.line, self.slot_model = config, line, slot_model
        self.firmware = Firmware(line, slot_model, config)
        n = len(line.dots)
        self.on = np.zeros(n, bool)                    # what the dots physically are
        self.belief = np.full(n, scheduler.OFF)        # what the firmware believes (NVM)
        self.pending = None                            # NVM: the target of a refresh in progress
        self.clock = 0.0                               # device time (s)
        self.gauge = 0.0                               # chamber pressure between refreshes (Pa)
        self._chamber_cache = {}
        self._weak = None                              # dots a finger presses flat when ON

    @classmethod
    def build(cls, config=None, surface=None, progress=None, cache=None):
        """The display of a ``DeviceConfig`` (default: the shipped device) with dots from a
        ``ResponseSurface`` (default: the shipped one). What the build costs (the coils' FE,
        the dots' dynamic windows) comes from the device build cache (``cache``: a
        ``controller.build_cache.BuildCache``; default the user's) when it was built before."""
        from cell.line import Line
        from cell.slot_model import SlotModel
        from controller.build_cache import BuildCache
        from controller.config import load_config
        from dotfe.surface import ResponseSurface
        config = config or load_config()
        surface = surface or ResponseSurface.load()
        say = progress if progress is not None else (lambda text: None)
        cache = cache if cache is not None else BuildCache(say=say)
        key = device_key(config, surface.checksum)
        coils = cached_coil_model(cache, config)
        line = Line.build(config, surface, coils)
        slot_model = SlotModel(line, config.coils.pulse.width)
        windows = cache.load(key, "slot_windows")
        if windows is not None:
            try:
                slot_model.add_node_arrays(windows)
            except (KeyError, ValueError):
                say("cache entry slot_windows does not fit this line: rebuilding it")
        known = slot_model.node_count
        if not known:
            say("building the dots' dynamic thresholds for the write pulse (once for this "
                "device; cached)" if cache.enabled else "building the dots' dynamic "
                "thresholds for the write pulse (--no-cache)")
        display = cls(config, line, slot_model)      # the firmware asks for its nodes
        if slot_model.node_count != known:
            cache.save(key, "slot_windows", slot_model.node_arrays())
        return display

    @property
    def cells_per_line(self):
        return len(self.line.dots) // DOTS_PER_CELL

    def show_cells(self, cells, model="stepped", power_loss_at=None):
        """Refresh the line to show ``cells`` (bitmasks, padded with blanks)."""
        return self.refresh(cells_to_dots(cells, self.cells_per_line), model, power_loss_at)

    def refresh(self, target_on, model="stepped", power_loss_at=None):
        if model not in ("stepped", "slots"):
            raise ValueError(f"model must be 'stepped' or 'slots', not {model!r}")
        if power_loss_at is not None and not power_loss_at >= 0:
            raise ValueError(f"the power loss time must be >= 0 s, got {power_loss_at!r}")
        target = np.asarray(target_on, bool)
        plan = self.firmware.plan(self.belief, target)
        self.pending = target.copy()                   # journaled before anything moves
        plant = ChamberPlant(self.config.cell.chamber, self.config.firmware.settle_timeout,
                             self.gauge, self._chamber_cache)
        record = self.firmware.execute(plan, plant, self.clock, power_loss_at)
        initial = self.on.copy()
        run = None
        if record.interrupted_at is not None:
            model = "stepped"          # a pulse cut short is beyond the slot model's windows
        if model == "stepped":
            run = self.line.simulate(record.pulses, record.valves, max(record.end, 1e-6),
                                     initial, initial_gauge=self.gauge)
            final = run.final_on          # after a power loss too: the cut pulse decays, dots settle
        else:
            final = self._play_slots(record, plant, initial)
        self.on, self.gauge = np.array(final, bool), plant.gauge(record.end)
        self.clock += record.end
        if record.interrupted_at is None and not record.fault:
            self.belief = np.where(target, scheduler.ON, scheduler.OFF)
            self.pending = None
        else:                                          # what was being changed is unknown now
            changed = (self.belief != np.where(target, scheduler.ON, scheduler.OFF))
            self.belief = np.where(changed, scheduler.UNKNOWN, self.belief)
        erased, note = self._reading_check()
        return RefreshResult(target, initial, self.on.copy(), plan, record,
                             self.firmware.energy(record.pulses), self.slot_model.peak_current,
                             erased, run, note)

    def _reading_check(self):
        """ON dots a reading finger presses flat at the read level, or the reason it cannot
        be told (the surface lacks the blocking force there)."""
        if self._weak is None:       # the dots' blocking force at the read level is fixed
            read = self.config.cell.chamber.supply_gauge_pressure
            try:
                self._weak = self.line.read(np.ones(len(self.on), bool), read,
                                            self.config.cell.reading.finger_force)
            except ValueError as err:
                self._weak = f"reading check not possible: {err}"
        if isinstance(self._weak, str):
            return [], self._weak
        return [int(d) for d in self._weak if self.on[d]], None

    def _play_slots(self, record, plant, on):
        for t, polarity, dots, pressure in record.slots:
            on = self.slot_model.apply(on, dots, polarity, pressure)
        return on

    def power_up(self, model="stepped"):
        """After a power loss: rewrite what may be wrong (the refresh that was in progress), or
        nothing. Returns the recovery refresh, or None when no refresh was in progress."""
        if self.pending is None:
            return None
        return self.refresh(self.pending, model)
