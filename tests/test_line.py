"""A line in simulation: dots snap only above their threshold and for long enough pulses,
crosstalk too strong snaps a neighbour, a finger erases a weak dot, suction alone snaps at P_cr;
the dots' swept volume fed back into the chamber; a chamber per cell.

One cell (6 dots, three for the per-cell chambers) of one design on the coarse test surface,
without scatter; the coils are a test matrix (own field k0 per ampere, k1 at every other dot)
so that each case is set exactly.
"""
import dataclasses

import numpy as np
import pytest
from scipy.optimize import brentq

from cell.dots import DotArray, DynamicsConfig, ScatterConfig
from cell.line import Line
from cell.pneumatics import ChamberConfig, simulate
from cell.pulses import Pulse
from cell.valves import ValveConfig
from coils.model import Drive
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
    """At the effective P_cr: on the test surface suction goes asymmetric first."""
    pcr = dots.critical_pressure_effective[0]
    assert pcr < 0.99 * dots.critical_pressure[0]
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


# ---------------------------------------------------------------- the swept volume fed back

def _closed_line(dots, chamber, own_field):
    """Coils without crosstalk whose steady pulse puts ``own_field`` (T) on their own dot."""
    return Line(dots, own_field / I_MAX * np.eye(len(dots)), DRIVE, chamber)


@pytest.mark.parametrize("n", [1.0, 1.4])
def test_snaps_in_a_closed_chamber_follow_the_polytrope(dots, n):
    """All valves closed, three dots erased (ON -> OFF, each shrinks the chamber by its swept
    volume): the gas mass stays what it was (no orifice is open: to 1e-12 relative) and the
    final pressure is the polytrope's p0 (V0 / (V0 - 3 V_s))^n (Boyle for n = 1, the adiabat for
    n = 1.4) within 1e-6 relative. The feedback moves no threshold here, so the snaps of the
    second run equal the first's (2 runs) and its pressure change is p_end - p0."""
    chamber = ChamberConfig(polytropic_exponent=n)
    line = _closed_line(dots, chamber, 1.3 * dots.critical_field(0.0)[0])
    pulses = [Pulse(c, 1e-3, 300e-6, -1) for c in (0, 2, 4)]
    run = line.simulate(pulses, [], 5e-3, np.ones(6, bool))
    assert list(run.final_on) == [False, True, False, True, False, True]
    v0, p0 = chamber.base_volume, chamber.atmosphere_pressure
    v_end = v0 - dots.swept_volume[[0, 2, 4]].sum()
    assert run.chamber.volume[-1] == pytest.approx(v_end, rel=1e-12)
    assert np.max(np.abs(run.chamber.mass / run.chamber.mass[0] - 1)) < 1e-12
    p_end = p0 * (v0 / v_end) ** n
    assert run.chamber.pressure[-1] == pytest.approx(p_end, rel=1e-6)
    assert (run.passes, run.converged) == (2, True)
    assert run.feedback_pressure_change == pytest.approx(p_end - p0, rel=1e-6)
    bare = line.simulate(pulses, [], 5e-3, np.ones(6, bool), swept_volume=False)
    assert bare.passes == 1 and bare.chamber.pressure[-1] == p0


@pytest.fixture(scope="module")
def two_levels(small_surface):
    """Dots 0-2 of lambda 0.15, dots 3-5 of lambda 0.16 (t = 0.25 mm): two effective P_cr
    about 23 kPa apart on the test surface (34 and 57 kPa; its corner (0.3, 0.15) wrinkles,
    which pulls the first down)."""
    return DotArray.from_surface(small_surface, [0.25e-3] * 6, [0.15] * 3 + [0.16] * 3,
                                 1.45e-3, DynamicsConfig())


def test_the_feedback_changes_which_dots_snap_and_is_iterated(two_levels):
    """A 30 mm^3 chamber fills toward +90 kPa (its valve scaled to keep the line chamber's 63 ms
    time constant) and is closed where, without the feedback, it reaches 0.8 kPa above the
    higher effective P_cr: every OFF dot has popped up by then. With it, dots 0-2 rising at
    their P_cr enlarge the chamber by 3 V_s (4 %), the fill lags, the chamber closes below dots
    3-5's P_cr and they stay OFF. The second run finds that, the third confirms it (3 runs).
    The largest pressure change is Boyle's step p (1 - V / (V + 3 V_s)) at p = P_cr(0-2),
    within 1.5 % (the valve's inflow during the 82 us ramp, larger the further the chamber is
    below the supply, and the 0.1 ms grid the snap is found on: 1.0 % at 34 kPa, measured).
    """
    dots = two_levels
    p_low, p_high = dots.critical_pressure_effective[[0, 3]]
    assert p_high - p_low > 5e3          # the two levels are apart by more than Boyle's step
    v = 30e-9
    chamber = ChamberConfig(base_volume=v, supply_gauge_pressure=90e3,
                            supply_valve=ValveConfig(conductance=0.08e-8 * v / 5000e-9))
    fill = simulate(chamber, [(0.0, "supply", True)], 0.5)
    level = p_high + 0.8e3
    t_close = brentq(lambda t: fill.pressure_at(t) - fill.atmosphere - level, 0.0, 0.5)
    line = Line(dots, 0.1 * np.eye(6), DRIVE, chamber)
    valves = [(0.0, "supply", True), (t_close, "supply", False)]
    bare = line.simulate([], valves, 0.5, np.zeros(6, bool), swept_volume=False)
    assert bare.final_on.all() and bare.pressure[-1] == pytest.approx(level, rel=1e-6)
    run = line.simulate([], valves, 0.5, np.zeros(6, bool))
    assert list(run.final_on) == [True] * 3 + [False] * 3
    assert (run.passes, run.converged) == (3, True)
    assert run.pressure[-1] < p_high - 2e3
    p_snap = chamber.atmosphere_pressure + p_low
    swept = 3 * dots.swept_volume[0]
    assert run.feedback_pressure_change == pytest.approx(p_snap * swept / (v + swept), rel=0.015)


# ---------------------------------------------------------------- a chamber per cell

@pytest.fixture(scope="module")
def three_cells(small_surface):
    design = DotDesign(thickness=0.25e-3, prestretch=0.16)
    return DotArray.scattered(small_surface, design, 18, ScatterConfig(0.0, 0.0),
                              DynamicsConfig())


def test_a_cell_chamber_sucked_alone_snaps_only_its_dots(three_cells):
    """Layout "cell": cell 1's chamber to -1.2 P_cr, the others closed at atmosphere. Only
    cell 1's dots (6-11) snap, by pressure alone, when their chamber passes -P_cr (within 2 %,
    the 0.1 ms output grid; P_cr the effective one), and dot_pressure gives every dot its own
    chamber's dP."""
    dots = three_cells
    pcr = dots.critical_pressure_effective[0]
    deep = dataclasses.replace(ChamberConfig(), vacuum_gauge_pressure=-1.2 * pcr)
    line = Line(dots, 0.1 * np.eye(18), DRIVE, deep, chamber_layout="cell")
    run = line.simulate([], [(0.0, "vacuum", True, 1)], 0.5, np.ones(18, bool))
    assert list(np.nonzero(~run.final_on)[0]) == list(range(6, 12))
    assert {s[1] for s in run.snaps} == set(range(6, 12))
    assert {s[3] for s in run.snaps} == {"pressure"}
    assert len(run.chambers) == 3 and run.chamber is run.chambers[0]
    t_snap = run.snaps[0][0]
    felt = run.dot_pressure(t_snap)
    assert felt.shape == (18,)
    assert felt[6:12] == pytest.approx(np.full(6, -pcr), rel=0.02)
    assert np.all(felt[:6] == 0.0) and np.all(felt[12:] == 0.0)
    assert run.chambers[1].volume[0] == pytest.approx(deep.base_volume / 3, rel=1e-12)


def test_line_and_cell_chambers_agree_under_the_same_commands(three_cells):
    """The same commands to every chamber: a cell's chamber has 1/3 of the volume and of every
    conductance and its dots sweep 1/3 of the line's volume, so it follows the same pressure.
    Erase pulses on dots 0, 6 and 12, suction to -1.2 P_cr, then overpressure to +1.2 P_cr:
    the same snaps at the same instants and the same dP at every dot within 1e-6 relative."""
    dots = three_cells
    pcr = dots.critical_pressure_effective[0]
    chamber = dataclasses.replace(ChamberConfig(), vacuum_gauge_pressure=-1.2 * pcr,
                                  supply_gauge_pressure=1.2 * pcr)
    k = 1.3 * dots.critical_field(0.0)[0] / I_MAX * np.eye(18)
    pulses = [Pulse(c, 1e-3, 300e-6, -1) for c in (0, 6, 12)]
    valves = [(0.0, "vacuum", True), (0.3, "vacuum", False), (0.3, "supply", True)]
    runs = [Line(dots, k, DRIVE, chamber, chamber_layout=layout).simulate(
        pulses, valves, 0.6, np.ones(18, bool)) for layout in ("line", "cell")]
    assert np.array_equal(runs[0].final_on, runs[1].final_on) and runs[0].final_on.all()
    assert [s[1:] for s in runs[0].snaps] == [s[1:] for s in runs[1].snaps]
    assert len(runs[0].snaps) == 36
    assert np.allclose([s[0] for s in runs[0].snaps], [s[0] for s in runs[1].snaps],
                       rtol=0, atol=1e-9)
    t = np.linspace(0.0, 0.6, 13)
    gauge = [r.dot_pressure(t) for r in runs]
    p_atm = chamber.atmosphere_pressure
    assert np.max(np.abs((gauge[1] + p_atm) / (gauge[0] + p_atm) - 1)) < 1e-6
    assert runs[0].feedback_pressure_change > 0


def test_bad_layouts_and_cell_commands_are_refused_in_one_line(dots, three_cells):
    from cell.config import CellConfig
    k = np.eye(18)
    cases = [(lambda: CellConfig(chamber_layout="row"), "chamber_layout"),
             (lambda: Line(dots, np.eye(6), DRIVE, ChamberConfig(), "rows"), "chamber_layout"),
             (lambda: Line(dots, np.eye(6), DRIVE, ChamberConfig()).simulate(
                 [], [(0.0, "vacuum", True, 0)], 0.01, np.ones(6, bool)), "chamber_layout"),
             (lambda: Line(three_cells, k, DRIVE, ChamberConfig(), "cell").simulate(
                 [], [(0.0, "vacuum", True, 3)], 0.01, np.ones(18, bool)), "cell index")]
    for make, name in cases:
        with pytest.raises(ValueError) as err:
            make()
        assert name in str(err.value) and "\n" not in str(err.value)
