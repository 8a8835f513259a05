"""The firmware on the shipped line: random texts refresh with every dot correct, the slot model
agrees with the time-stepped line, a power loss loses nothing that was shown and power-up
recovers, the duty limit and the settle timeout hold; crosstalk the scheduler guards against
does snap a dot when a plan ignores it."""
import dataclasses

import numpy as np
import pytest

from controller.display import Display, cells_to_dots
from controller.layout import pages
from controller.translate import translate

WORDS = "the quick brown fox jumps over a lazy dog while 42 Cats sing, 7 BIRDS fly!".split()


def _random_text(rng, words=8):
    return " ".join(rng.choice(WORDS, size=words))


def _lines(display, rng, count):
    out = []
    while len(out) < count:
        out += pages(translate(_random_text(rng)), display.cells_per_line)
    return out[:count]


def test_random_texts_refresh_with_every_dot_correct(new_display):
    """Stepped model (every pulse time-stepped): each refresh ends with every dot where it
    should be, and only the dots that differ were pulsed."""
    display, rng = new_display(), np.random.default_rng(11)
    for cells in _lines(display, rng, 4):
        before = display.on.copy()
        result = display.show_cells(cells)
        assert result.correct, result.wrong
        pulsed = {p.coil for p in result.record.pulses}
        assert pulsed == set(np.nonzero(before != result.target_on)[0].tolist())
        assert not result.finger_erased


def test_slot_model_agrees_with_the_stepped_line(new_display):
    """The same refreshes through both models end in the same dot states, and dot by dot the
    same thing happens: the slot model's windows (thresholds from the same snap dynamics,
    applied slot by slot) say which slot flips each dot; the time-stepped line, integrated
    independently, must snap exactly those dots, once each, in that direction, between the
    start of that slot and the start of the next (the one firmware record drives both)."""
    rng = np.random.default_rng(5)
    stepped, slots = new_display(), new_display()
    slot_model = stepped.slot_model
    checked = 0
    for cells in _lines(stepped, rng, 3):
        a, b = stepped.show_cells(cells, "stepped"), slots.show_cells(cells, "slots")
        assert np.array_equal(a.final_on, b.final_on)
        assert np.array_equal(a.final_on, a.target_on)
        starts = [t for t, *_ in a.record.slots] + [a.record.end]
        predicted, on = {}, a.initial_on.copy()
        for i, (t, polarity, coils, pressure) in enumerate(a.record.slots):
            after = slot_model.apply(on, coils, polarity, pressure)
            for d in np.nonzero(after != on)[0]:
                assert d not in predicted, f"slot model flips dot {d} twice"
                predicted[int(d)] = (i, "off_to_on" if after[d] else "on_to_off")
            on = after
        snapped = {}
        for when, d, direction, cause in a.run.snaps:
            assert d not in snapped, f"dot {d} snapped twice in the stepped line"
            snapped[d] = (when, direction, cause)
        assert set(snapped) == set(predicted)
        for d, (i, direction) in predicted.items():
            when, got, cause = snapped[d]
            assert (got, cause) == (direction, "field")
            assert starts[i] <= when < starts[i + 1], (d, when, starts[i], starts[i + 1])
            checked += 1
    assert checked >= 20            # the three lines change many dots


@pytest.mark.parametrize("phase, fraction", [("suction", 0.5), ("erase", 0.5), ("set", 0.3),
                                             ("set", 0.999)])
def test_power_loss_loses_nothing_shown_and_power_up_recovers(new_display, phase, fraction):
    """Cut the power inside a phase: dots the refresh was not changing keep their state (they
    are bistable and were never pulsed); after power-up every dot is correct, and the recovery
    pulses only dots the cut refresh was changing."""
    display = new_display()
    first = cells_to_dots(translate("ready when you are").cells, display.cells_per_line)
    second = cells_to_dots(translate("All set, 12 to go").cells, display.cells_per_line)
    assert display.refresh(first).correct
    probe = new_display()
    probe.refresh(first)
    phases = {name: (a, b) for name, a, b in probe.refresh(second).record.phases}
    a, b = phases[phase]
    cut = display.refresh(second, power_loss_at=a + fraction * (b - a))
    assert cut.record.interrupted_at is not None
    changing = first != second
    assert np.array_equal(cut.final_on[~changing], first[~changing])
    recovery = display.power_up()
    assert recovery.correct
    assert {p.coil for p in recovery.record.pulses} <= set(np.nonzero(changing)[0].tolist())
    assert display.power_up() is None            # nothing pending any more


def test_a_coil_waits_for_its_cool_down(new_display):
    """Set, erase and set one dot again at once: its coil never fires twice within the duty
    limit's cool-down (energy x R_th / allowed rise)."""
    display = new_display()
    on, off = np.zeros(240, bool), np.zeros(240, bool)
    on[0] = True
    times = []
    for target in (on, off, on):
        result = display.refresh(target)
        times += [display.clock - result.refresh_time + p.start for p in result.record.pulses]
        assert result.correct
    assert np.min(np.diff(times)) >= display.firmware.cool_down - 1e-12
    assert display.firmware.cool_down > 0.01          # the limit is a real constraint here


def test_a_chamber_that_does_not_settle_is_a_fault(shipped_line):
    """Valves 100x too small: the sensor never reads the level in time; the refresh stops with
    the fault named, the valves closed, and the display does not claim success."""
    config, line, slot_model = shipped_line
    chamber = config.cell.chamber
    tiny = dataclasses.replace(chamber.supply_valve, conductance=chamber.supply_valve.conductance / 100)
    slow = dataclasses.replace(config, cell=dataclasses.replace(
        config.cell, chamber=dataclasses.replace(chamber, supply_valve=tiny)))
    display = Display(slow, line, slot_model)
    result = display.show_cells(translate("ab").cells)
    assert result.record.fault and "did not settle" in result.record.fault
    assert not result.correct
    assert result.record.valves[-1][2] is False


def test_ignoring_crosstalk_snaps_a_dot_the_scheduler_protects(small_surface):
    """A 6-dot line whose coils give 1.4 x the largest dynamic B_c at their own dot and 30 % of
    that at every other dot: four coils fired together put 1.7 B_c on a dot that must hold and
    snap it (the time-stepped line says so); the scheduler's plan keeps each dot under the
    guard (0.5 B_c: one coil at a time here) and every dot ends correct."""
    from cell.dots import DotArray, DynamicsConfig, ScatterConfig
    from cell.line import Line
    from cell.pulses import Pulse
    from coils.model import Drive
    from cell.slot_model import SlotModel
    from controller.config import DeviceConfig
    from controller.scheduler import check_slots
    from dotfe.design import DotDesign
    dots = DotArray.scattered(small_surface, DotDesign(thickness=0.25e-3, prestretch=0.16), 6,
                              ScatterConfig(0.0, 0.0), DynamicsConfig())
    pcr = float(dots.critical_pressure.min())
    config = DeviceConfig()
    chamber = dataclasses.replace(config.cell.chamber, vacuum_gauge_pressure=-0.3 * pcr,
                                  supply_gauge_pressure=0.3 * pcr)
    # a 1 ms pulse: long against this dot's 6 kHz ringing, so a pulse acts near its static B_c
    pulse = dataclasses.replace(config.coils.pulse, width=1e-3)
    config = dataclasses.replace(config, cell=dataclasses.replace(config.cell, chamber=chamber),
                                 coils=dataclasses.replace(config.coils, pulse=pulse))
    drive = Drive(voltage=24.0, resistance=5.4, inductance=35.6e-6, diode_drop=0.8)
    probe = SlotModel(Line(dots, np.eye(6), drive, chamber), config.coils.pulse.width)
    need = max(np.max(probe.thresholds(-0.3 * pcr).down), np.max(probe.thresholds(0.3 * pcr).up))
    own = 1.4 * need / probe.peak_current
    k = np.full((6, 6), 0.3 * own)
    np.fill_diagonal(k, own)
    line = Line(dots, k, drive, chamber)
    display = Display(config, line, SlotModel(line, config.coils.pulse.width))
    display.refresh(np.ones(6, bool))
    target = np.array([0, 0, 0, 0, 1, 1], bool)
    planned = display.refresh(target)
    assert planned.correct, (planned.wrong, planned.record.fault, planned.plan)
    assert max(len(s) for s in planned.plan.erase) < 4
    # the plan that ignores crosstalk: all four erase coils at once, at the erase level
    width = config.coils.pulse.width
    t = planned.record.slots[0][0]
    reckless = [Pulse(c, t, width, -1) for c in range(4)]
    run = line.simulate(reckless, planned.record.valves, planned.record.end, np.ones(6, bool),
                        initial_gauge=chamber.supply_gauge_pressure)
    assert not run.final_on[4:].any()                       # dots 5 and 6 wrongly erased
    assert check_slots([[0, 1, 2, 3]], display.firmware.unit, np.ones(6, int),
                       display.firmware.erase_limits) != []
