"""The one-degree-of-freedom snap: its linearization, its static threshold, and pulse widths."""
import numpy as np
import pytest

from cell.snap import SnapModel, complete_path, outcome_from_rest, run_from_rest

DENSITY = 2400.0


@pytest.fixture(scope="module")
def model(small_surface):
    dot = small_surface.dot(0.25, 0.16)
    return SnapModel.from_responses([dot], density=DENSITY, damping_ratio=0.0)


def _run(model, beta_of_t, duration, zeta=None):
    if zeta is not None:
        model = SnapModel(model.path_x, model.path_b, model.omega, np.full(1, zeta))
    dt = model.time_step()
    t = np.arange(int(duration / dt)) * dt
    hist, x, v = model.integrate([0.0], [0.0], beta_of_t(t)[:, None], dt)
    return t, hist[:, 0], x[0]


def test_completed_path_is_odd_about_the_flat_state():
    x, b = complete_path(np.linspace(0, 0.4, 9), np.sin(np.linspace(0, 2.0, 9)))
    assert x[0] == 0 and x[-1] == 2 and np.all(np.diff(x) > 0)
    assert np.allclose(np.interp(2 - x, x, b), -b, atol=1e-12)
    assert np.interp(1.0, x, b) == pytest.approx(0.0, abs=1e-12)


def test_small_oscillation_is_the_fe_natural_frequency(model):
    # linearization at ON: a small step drive oscillates at omega_0 (undamped); zero crossings
    # of x - x_mean over 20 periods give the frequency to the integrator's accuracy (< 0.5 %)
    t, x, _ = _run(model, lambda t: np.full_like(t, 0.01), 20 * 2 * np.pi / model.omega[0])
    y = x - 0.5 * (x.max() + x.min())
    up = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    period = np.diff(t[up]).mean()
    assert 2 * np.pi / period == pytest.approx(model.omega[0], rel=5e-3)


def test_slow_ramp_snaps_at_the_static_critical_field(model):
    # quasi-static loading (ramp over 400 natural periods, damped) snaps where the FE path
    # folds: at beta = 1, i.e. B = B_c, within 2 % (the inertial lag falls with the ramp rate:
    # 2.1, 1.2 and 0.6 % over 200, 400 and 800 periods on the test surface)
    periods = 400 * 2 * np.pi / model.omega[0]
    t, x, _ = _run(model, lambda t: 1.2 * t / periods, periods, zeta=0.2)
    beta_at_snap = 1.2 * t[np.argmax(x > 1.0)] / periods
    assert beta_at_snap == pytest.approx(1.0, abs=0.02)


def test_a_drive_below_threshold_applied_slowly_never_snaps(model):
    periods = 100 * 2 * np.pi / model.omega[0]
    ramp = lambda t: 0.95 * np.minimum(t / (0.5 * periods), 1.0)   # noqa: E731
    _, x, x_end = _run(model, ramp, periods, zeta=0.2)
    assert x.max() < 1.0 and x_end < 1.0


def test_a_pulse_too_short_fails_to_write_and_a_long_one_writes(model):
    period = 2 * np.pi / model.omega[0]
    def pulse(width):
        return lambda t: np.where(t < width, 1.3, 0.0)
    _, _, short = _run(model, pulse(0.05 * period), 20 * period, zeta=0.1)
    _, _, long = _run(model, pulse(3 * period), 20 * period, zeta=0.1)
    assert short < 1.0 < long


def test_undamped_motion_conserves_energy(model):
    # with zeta = 0 and a constant drive, kinetic + potential energy of the reduced model is
    # conserved by the (symplectic) integrator: measured 0.5 % of the well depth over ten
    # periods, most of it from taking the velocity as a finite difference of x; bound 1 %
    beta = 0.5
    dt = model.time_step()
    n = int(10 * 2 * np.pi / model.omega[0] / dt)
    x0, v0 = np.array([0.0]), np.array([0.0])
    hist, _, _ = model.integrate(x0.copy(), v0.copy(), np.full((n, 1), beta), dt)
    xs, bs, g = model.path_x[0], model.path_b[0], model.gain[0]
    grid = np.linspace(-0.2, 1.0, 4001)
    potential = np.concatenate([[0], np.cumsum(np.diff(grid) * 0.5 * (
        np.interp(grid[1:], xs, bs) + np.interp(grid[:-1], xs, bs)))]) * g
    potential -= np.interp(0.0, grid, potential)
    u = np.interp(hist[:, 0], grid, potential) - g * beta * hist[:, 0]
    v = np.gradient(hist[:, 0], dt)
    energy = 0.5 * v ** 2 + u
    depth = abs(u.min())
    assert np.ptp(energy[5:-5]) < 1e-2 * depth


def test_run_from_rest_starts_at_rest_and_mirrors_between_the_wells(model):
    """``run_from_rest``, the drive-and-integrate the line, the slot model and the margins
    share: (1) under the pressure's drive alone a dot starts at its static position and stays
    there (1e-9: the integrator's rounding); (2) the model is odd about the flat state, so an
    OFF dot under the negated drives (field and pressure) moves as 2 - x of the ON dot, to
    1e-9, and both snap (a 1.3 B_c pulse of 3 natural periods at beta_p = +-0.2)."""
    damped = SnapModel(model.path_x, model.path_b, model.omega, np.full(1, 0.1))
    dt = damped.time_step()
    n = int(20 * 2 * np.pi / damped.omega[0] / dt)
    beta_p = np.array([0.2])
    hist, _, on = run_from_rest(damped, np.zeros((n, 1)), beta_p, [True], dt)
    assert on[0] and np.ptp(hist[:, 0]) < 1e-9 and hist[0, 0] > 0
    pulse = np.where(np.arange(n) * dt < 3 * 2 * np.pi / damped.omega[0], 1.3, 0.0)[:, None]
    h_on, _, on_after = run_from_rest(damped, pulse, beta_p, [True], dt)
    h_off, _, off_after = run_from_rest(damped, -pulse, -beta_p, [False], dt)
    assert np.max(np.abs(h_off - (2.0 - h_on))) < 1e-9
    assert not on_after[0] and off_after[0]


@pytest.mark.parametrize("zeta", [0.02, 0.1, 0.4])
@pytest.mark.parametrize("on", [True, False])
def test_the_early_decided_outcome_is_the_full_runs(model, zeta, on):
    """``outcome_from_rest`` stops each dot once the energy argument decides its side; the
    slot model's bisections rely on it giving exactly ``run_from_rest``'s final states.
    Checked on 400 pulses around the dynamic threshold (0.5-2.5 B_c, 1 to 6 natural periods
    long, under a pressure drive of -0.3 to 0.3), where the dots that barely snap or barely
    fail and ring in the well are the hardest to decide: every outcome equal."""
    n = 400
    rng = np.random.default_rng(7)
    many = SnapModel(np.repeat(model.path_x, n, axis=0), np.repeat(model.path_b, n, axis=0),
                     np.repeat(model.omega, n), np.full(n, zeta))
    dt = many.time_step()
    period = 2 * np.pi / model.omega[0]
    t = np.arange(int(18 * period / dt)) * dt
    amplitude = np.linspace(0.5, 2.5, n)
    width = rng.uniform(1.0, 6.0, n) * period
    toward = 1.0 if on else -1.0
    beta_field = toward * np.where(t[:, None] < width[None, :], amplitude[None, :], 0.0)
    beta_p = toward * rng.uniform(-0.3, 0.3, n)
    state = np.full(n, on)
    _, _, full = run_from_rest(many, beta_field, beta_p, state, dt)
    early = outcome_from_rest(many, beta_field, beta_p, state, dt)
    assert 0 < np.count_nonzero(full != on) < n        # the scan spans the threshold
    assert np.array_equal(early, full)
