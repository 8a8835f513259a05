"""A line in simulation: dots snap only above their threshold and for long enough pulses,
crosstalk too strong snaps a neighbour, a finger erases a weak dot, suction alone snaps at P_cr.

One cell (6 dots) of one design on the coarse test surface, without scatter; the coils are a
test matrix (own field k0 per ampere, k1 at every other dot) so that each case is set exactly.
"""
import dataclasses

import numpy as np
import pytest

from cell.dots import DotArray, DynamicsConfig, ScatterConfig
from cell.line import Drive, Line, Pulse
from cell.pneumatics import ChamberConfig
from dotfe.design import DotDesign

DRIVE = Drive(voltage=24.0, resistance=5.4, inductance=35.6e-6, diode_drop=0.8)
I_MAX = DRIVE.voltage / DRIVE.resistance


@pytest.fixture(scope="module")
def dots(small_surface):
    design = DotDesign(thickness=0.25e-3, prestretch=0.16)
    return DotArray.scattered(small_surface, design, 6, ScatterConfig(0.0, 0.0), DynamicsConfig())


def _line(dots, own_fraction, neighbour_fraction=0.0, chamber=ChamberConfig()):
    """Coils whose steady pulse gives ``own_fraction`` of B_c at the own dot."""
    b_c = dots.critical_field(0.0)[0]
    k0 = own_fraction * b_c / I_MAX
    k = np.full((6, 6), neighbour_fraction * k0)
    np.fill_diagonal(k, k0)
    return Line(dots, k, DRIVE, chamber)


def _erase(line, width=300e-6, coil=0):
    run = line.simulate([Pulse(coil, 1e-3, width, -1)], [], 5e-3, np.ones(6, bool))
    return run


def test_a_dot_snaps_only_above_its_threshold(dots):
    below, above = _erase(_line(dots, 0.6)), _erase(_line(dots, 1.3))
    assert below.final_on[0] and not above.final_on[0]
    assert [s[1:3] for s in above.snaps] == [(0, "on_to_off")]
    # the other dots felt nothing and hold
    assert above.final_on[1:].all()


def test_a_pulse_too_short_fails_to_write(dots):
    line = _line(dots, 1.3)
    period = 2 * np.pi / dots.snap.omega[0]
    assert _erase(line, width=0.05 * period).final_on[0]
    assert not _erase(line, width=3 * period).final_on[0]


def test_strong_crosstalk_snaps_a_neighbour(dots):
    weak, strong = _line(dots, 1.3, 0.05), _line(dots, 1.3, 0.9)
    assert _erase(weak).final_on[1:].all()
    assert not _erase(strong).final_on[1:].any()


def test_a_finger_erases_a_dot_whose_blocking_force_is_too_low(dots):
    line = _line(dots, 1.0)
    force = dots.blocking_force(np.zeros(6))[0]
    on = np.ones(6, bool)
    assert len(line.read(on, 0.0, 0.9 * force)) == 0
    assert list(line.read(on, 0.0, 1.1 * force)) == list(range(6))
    # an OFF dot cannot be erased
    assert list(line.read(np.r_[False, on[1:]], 0.0, 1.1 * force)) == list(range(1, 6))


def test_suction_beyond_the_critical_pressure_snaps_every_on_dot(dots):
    pcr = dots.critical_pressure[0]
    deep = dataclasses.replace(ChamberConfig(), vacuum_gauge_pressure=-1.2 * pcr)
    shallow = dataclasses.replace(ChamberConfig(), vacuum_gauge_pressure=-0.8 * pcr)
    valves = [(0.0, "vacuum", True)]
    run = _line(dots, 0.1, chamber=deep).simulate([], valves, 0.5, np.ones(6, bool))
    assert not run.final_on.any()
    t_snap = run.snaps[0][0]
    assert run.chamber.pressure_at(t_snap) - deep.atmosphere_pressure == pytest.approx(-pcr, rel=0.02)
    run = _line(dots, 0.1, chamber=shallow).simulate([], valves, 0.5, np.ones(6, bool))
    assert run.final_on.all()


def test_the_run_reports_states_currents_and_fields_over_time(dots):
    line = _line(dots, 1.3, 0.02)
    run = _erase(line)
    t_snap = run.snaps[0][0]
    assert run.states_at(t_snap - 1e-6)[0] and not run.states_at(t_snap)[0]
    i = run.coil_currents([0.5e-3, 1.1e-3, 1.3e-3])
    assert i[0, 0] == 0.0 and i[2, 0] < i[1, 0] < 0.0       # the erase pulse rises (down)
    assert np.all(i[:, 1:] == 0.0)
    b = run.dot_fields([1.3e-3])[0]
    assert b[0] == pytest.approx(line.crosstalk[0, 0] * i[2, 0])
    assert b[1] == pytest.approx(line.crosstalk[1, 0] * i[2, 0])
