"""The effective thresholds (the lower of the axisymmetric fold and the first asymmetric onset)
carried from the surface through the line and the firmware's guards.

On the coarse test surface the dot t = 0.2 mm, lambda = 0.15 writes asymmetrically (n = 1)
at dP = 0 well below its axisymmetric fold, and suction goes asymmetric before P_cr: the cases
below use it so that the two thresholds are far apart and a test on the wrong one fails.
"""
import numpy as np
import pytest

from cell.dots import DotArray, DynamicsConfig, ScatterConfig
from cell.line import Line
from cell.pneumatics import ChamberConfig
from cell.pulses import Pulse
from cell.snap import SnapModel, complete_path, onset_path, run_from_rest
from coils.model import Drive
from controller import scheduler
from controller.firmware import FirmwareConfig
from dotfe.design import DotDesign

DRIVE = Drive(voltage=24.0, resistance=5.4, inductance=35.6e-6, diode_drop=0.8)
I_MAX = DRIVE.voltage / DRIVE.resistance


@pytest.fixture(scope="module")
def dots(small_surface):
    design = DotDesign(thickness=0.2e-3, prestretch=0.15)
    return DotArray.scattered(small_surface, design, 3, ScatterConfig(0.0, 0.0), DynamicsConfig())


def test_the_surface_dot_reads_the_lower_threshold_and_names_it(small_surface):
    """At dP = 0 the record's onset against its fold, by hand; the effective values are the
    lower, and the response says which binds."""
    rec = small_surface.record(0.2, 0.15)
    dot = small_surface.dot(0.2, 0.15)
    onset = rec["critical_field_on_to_off_asymmetric_mT"][2] * 1e-3
    fold = rec["critical_field_on_to_off_mT"][2] * 1e-3
    assert rec["asymmetric_mode_on_to_off"][2] >= 1 and onset < 0.95 * fold
    assert dot.critical_field(0.0) == pytest.approx(onset, rel=1e-12)
    assert dot.critical_field(0.0, threshold="axisymmetric") == pytest.approx(fold, rel=1e-12)
    assert dot.binding(dot.critical_field(0.0), fold) == "asymmetric"
    assert dot.suction_threshold() == pytest.approx(
        rec["critical_pressure_asymmetric_kPa"] * 1e3, rel=1e-12)
    assert dot.suction_threshold("axisymmetric") == pytest.approx(
        rec["critical_pressure_kPa"] * 1e3, rel=1e-12)


def test_the_snap_path_is_cut_at_the_onset():
    """``onset_path``: the cut path ends where the axisymmetric one first reaches the ratio,
    its fold (its last point) is 1, and below the cut it is the old path over the ratio."""
    x = np.linspace(0.0, 0.6, 41)
    b = np.sin(np.pi * x / 0.8)              # rises to 1 at x = 0.4, then falls
    xc, bc = onset_path(x, b, 0.5)
    assert len(xc) == len(x)
    assert xc[-1] == pytest.approx(0.8 / np.pi * np.arcsin(0.5), abs=1e-3)
    assert bc.max() == pytest.approx(1.0, abs=1e-9) and bc[-1] == pytest.approx(1.0, abs=1e-9)
    inside = xc < xc[-1] - 0.02
    assert bc[inside] == pytest.approx(np.interp(xc[inside], x, b) / 0.5, abs=2e-3)
    assert onset_path(x, b, 1.0)[1] is b


def _line(dots, own_field):
    """One coil per dot, no crosstalk; a steady pulse gives ``own_field`` (T) at its dot."""
    return Line(dots, np.eye(len(dots)) * own_field / I_MAX, DRIVE, ChamberConfig())


def _slow_ramp_threshold(model):
    """The drive (units of the model's B_c(0)) at which a ramp over 200 natural periods
    (damping 0.2: quasi-static) takes dot 0 past its fold: the model's static threshold."""
    model = SnapModel(model.path_x[:1], model.path_b[:1], model.omega[:1], np.full(1, 0.2))
    duration = 200 * 2 * np.pi / model.omega[0]
    dt = model.time_step()
    t = np.arange(int(duration / dt)) * dt
    hist, _, _ = model.integrate([0.0], [0.0], (1.2 * t / duration)[:, None], dt)
    x_fold = model.path_x[0, np.argmax(model.path_b[0])]    # the dot leaves its well there
    return 1.2 * t[np.argmax(hist[:, 0] > x_fold + 0.02)] / duration


def _step_threshold(model, width):
    """The smallest step drive of ``width`` (s) that writes dot 0 (bisection, units of B_c(0))."""
    dt = model.time_step()
    t = np.arange(int((width + 12 * 2 * np.pi / model.omega[0]) / dt)) * dt
    lo, hi = 0.1, 4.0
    for _ in range(16):
        mid = 0.5 * (lo + hi)
        beta = np.where(t < width, mid, 0.0)[:, None]
        _, _, on = run_from_rest(model.subset([0]), beta, np.zeros(1), [True], dt)
        lo, hi = (lo, mid) if not on[0] else (mid, hi)
    return hi


def test_a_dot_snaps_at_its_onset_not_at_its_fold(dots, small_surface):
    """Quasi-statically (a slow ramp) the dot snaps at its onset, within 2 %: the static
    threshold of the cut path is the effective B_c, far below the fold. A rectangular pulse in
    the line simulator writes from a field that settles as the pulse grows long (5 and 20
    natural periods agree to 1 %) at a step threshold below the static one: the underdamped
    dot (damping 0.1) overshoots. That step threshold is the same fraction of the static one,
    within 5 %, as it is on the same dot's uncut axisymmetric path (which snaps at the fold):
    the onset, not the fold, sets what a pulse must reach. (Measured: 0.778 of the onset
    against 0.808 of the fold, 3.7 % apart: past the onset the cut path falls straight to the
    flat state, a different barrier shape from the fold's.)"""
    onset = dots.critical_field(0.0)[0]
    fold = dots.critical_field(0.0, threshold="axisymmetric")[0]
    assert onset < 0.9 * fold
    assert _slow_ramp_threshold(dots.snap) == pytest.approx(1.0, abs=0.02)
    period = 2 * np.pi / dots.snap.omega[0]

    def writes(field, width):
        run = _line(dots, field).simulate([Pulse(0, 1e-3, width, -1)], [], 1e-3 + width + 3e-3,
                                          np.ones(len(dots), bool))
        return not run.final_on[0]

    smallest = []
    for width in (5 * period, 20 * period):
        lo, hi = 0.3 * onset, 3.0 * fold
        for _ in range(14):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if writes(mid, width) else (mid, hi)
        smallest.append(hi)
    assert smallest[1] == pytest.approx(smallest[0], rel=0.01)
    assert smallest[1] < onset
    dot = small_surface.dot(0.2, 0.15)
    uncut = SnapModel(*(np.array([v]) for v in complete_path(dot.path_travel, dot.path_field)),
                      dots.snap.omega[:1], dots.snap.zeta[:1])
    assert _slow_ramp_threshold(uncut) == pytest.approx(1.0, abs=0.02)   # the fold
    step_uncut = _step_threshold(uncut, 20 * period)
    assert smallest[1] / onset == pytest.approx(step_uncut, rel=0.05)
    assert writes(1.05 * smallest[1], 20 * period) and not writes(0.95 * smallest[1], 20 * period)


def test_suction_snaps_at_the_asymmetric_critical_pressure(dots):
    """An erase level between the effective and the axisymmetric P_cr snaps every ON dot by
    pressure alone: the erase level is judged on the asymmetric P_cr."""
    p_eff, p_axi = dots.critical_pressure_effective[0], dots.critical_pressure[0]
    assert p_eff < 0.97 * p_axi
    chamber = ChamberConfig(vacuum_gauge_pressure=-0.5 * (p_eff + p_axi))
    line = Line(dots, np.eye(len(dots)) * 0.1, DRIVE, chamber)
    run = line.simulate([], [(0.0, "vacuum", True)], 0.5, np.ones(len(dots), bool))
    assert not run.final_on.any() and {s[3] for s in run.snaps} == {"pressure"}


def test_the_scheduler_refuses_a_crosstalk_field_between_the_two_thresholds(dots):
    """Two selected dots with one unselected between them, each coil putting half of X on it:
    X lies between the crosstalk guard times the effective B_c and the guard times the
    axisymmetric one. On the effective thresholds (what the firmware's limits are made of)
    the two coils may not share a slot; on the folds they could."""
    guard = FirmwareConfig().crosstalk_guard
    effective = dots.critical_field(0.0, "on_to_off")
    fold = dots.critical_field(0.0, "on_to_off", "axisymmetric")
    x = guard * 0.5 * (effective.min() + fold.min())
    assert guard * effective.min() < x < guard * fold.min()
    unit = np.diag([3 * fold.max()] * 3)
    unit[1, 0] = unit[1, 2] = x / 2             # at dot 1 from coils 0 and 2 (polarity +1)
    belief = np.full(3, scheduler.ON)

    def limits(b_c):
        allow = np.full(3, guard * b_c.min())
        return scheduler.PhaseLimits(-1, float(fold.max()), allow, allow, 4)
    assert scheduler.pack([0, 2], unit, belief, limits(effective)) == [[0], [2]]
    assert sorted(map(sorted, scheduler.pack([0, 2], unit, belief, limits(fold)))) == [[0, 2]]
    assert scheduler.check_slots([[0, 2]], unit, belief, limits(effective)) != []
