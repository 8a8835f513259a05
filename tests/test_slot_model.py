"""The slot model's snap windows against the time-stepped line: a dot snaps for amplitudes in
[lower, upper) and, driven harder, rebounds over its barrier and falls back; the firmware then
refuses a pulse that would put a selected dot above the window."""
import dataclasses

import numpy as np
import pytest

from cell.dots import DotArray, DynamicsConfig, ScatterConfig
from cell.line import Line
from cell.pneumatics import ChamberConfig
from cell.pulses import Pulse
from cell.slot_model import SlotModel
from coils.model import Drive
from dotfe.design import DotDesign

DRIVE = Drive(voltage=24.0, resistance=5.4, inductance=35.6e-6, diode_drop=0.8)
WIDTH = 200e-6        # about 1.2 natural periods of this dot: it rebounds when driven hard


@pytest.fixture(scope="module")
def dots(small_surface):
    return DotArray.scattered(small_surface, DotDesign(thickness=0.25e-3, prestretch=0.16), 6,
                              ScatterConfig(0.0, 0.0), DynamicsConfig())


def _stepped_erases(dots, amplitude):
    k = np.eye(6) * amplitude / float(DRIVE.current(WIDTH, WIDTH))
    run = Line(dots, k, DRIVE, ChamberConfig()).simulate([Pulse(0, 1e-3, WIDTH, -1)], [], 6e-3,
                                                         np.ones(6, bool))
    return not run.final_on[0]


def test_the_snap_window_is_what_the_stepped_line_does(dots):
    """Below the window the dot holds, inside it snaps, just above it rebounds and holds: the
    time-stepped line agrees at each (the window's edges bisected to 1e-5 of B_c)."""
    th = SlotModel(Line(dots, np.eye(6), DRIVE, ChamberConfig()), WIDTH).thresholds(0.0)
    lower, upper = th.down[0], th.down_upper[0]
    assert np.isfinite(upper) and upper > lower
    assert not _stepped_erases(dots, 0.97 * lower)
    assert _stepped_erases(dots, 1.03 * lower)
    assert _stepped_erases(dots, 0.97 * upper)
    assert not _stepped_erases(dots, 1.03 * upper)


def test_the_firmware_refuses_a_pulse_that_makes_a_dot_rebound(dots):
    """Coils strong enough to pass the window's upper edge: no plan, and the error says why."""
    from controller.config import DeviceConfig
    from controller.firmware import Firmware
    from controller.scheduler import SchedulingError
    pcr = float(dots.critical_pressure.min())
    config = DeviceConfig()
    chamber = dataclasses.replace(config.cell.chamber, vacuum_gauge_pressure=-0.3 * pcr,
                                  supply_gauge_pressure=0.3 * pcr)
    config = dataclasses.replace(config, cell=dataclasses.replace(config.cell, chamber=chamber))
    probe = SlotModel(Line(dots, np.eye(6), DRIVE, chamber), config.coils.pulse.width)
    ceiling = min(np.min(probe.thresholds(-0.3 * pcr).down_upper),
                  np.min(probe.thresholds(0.3 * pcr).up_upper))
    assert np.isfinite(ceiling)
    line = Line(dots, np.eye(6) * 1.5 * ceiling / probe.peak_current, DRIVE, chamber)
    firmware = Firmware(line, SlotModel(line, config.coils.pulse.width), config)
    with pytest.raises(SchedulingError, match="rebounds"):
        firmware.plan(np.zeros(6, int), np.ones(6, bool))
