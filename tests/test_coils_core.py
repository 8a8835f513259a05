"""The soft-magnetic core FE model (scikit-fem): with mu_r = 1 it must be the air-core coil."""
import dataclasses

import numpy as np
import pytest

from coils.config import CoilSystemConfig, CoreConfig
from coils.core_fe import reluctivity, solve_core
from coils.field import MU0, AirCoreCoil
from coils.geometry import coil_properties
from coils.inductance import air_core_inductance

CONFIG = CoilSystemConfig()


def with_core(**core):
    return dataclasses.replace(CONFIG, core=CoreConfig(enabled=True, **core))


def test_bh_law_limits():
    """Small B: nu = 1/(mu0 mu_r) to 1e-6; deep saturation: B - J_s ~ mu0 H (nu -> 1/mu0)."""
    nu, _ = reluctivity(np.array([1e-6]), 1000.0, 2.15)
    assert nu[0] == pytest.approx(1 / (MU0 * 1000), rel=1e-6)
    nu, _ = reluctivity(np.array([50.0]), 1000.0, 2.15)
    assert nu[0] == pytest.approx((50 - 2.15) / (50 * MU0), rel=1e-3)


def test_unit_permeability_core_is_the_air_core_coil():
    """mu_r = 1: FE field at the dot plane within 0.5 % of the exact loop sum where the field
    is large (axis, inside the footprint), 2 % at the 2.5 mm neighbour (a field 150 times
    smaller), and the inductance within 0.5 % of the exact value (measured 0.03 %)."""
    solution = solve_core(with_core(relative_permeability=1.0))
    g = CONFIG.coil
    coil = AirCoreCoil.from_geometry(g, coil_properties(g).turns)
    rho = np.array([0.0, 0.5e-3, 2.5e-3])
    z = np.full(3, g.gap_to_dot)
    _, fe = solution.field_per_ampere(rho, z)
    _, exact = coil.field(rho, z)
    assert np.allclose(fe[:2], exact[:2], rtol=5e-3)
    assert fe[2] == pytest.approx(exact[2], rel=0.02)
    l_exact = air_core_inductance(g.inner_radius, g.outer_radius, g.length,
                                  coil_properties(g).turns)
    assert solution.inductance == pytest.approx(l_exact, rel=5e-3)
    # points given as a 2-D array (the footprint quadrature of the crosstalk matrix) give the
    # same field as the same points flat (this once failed to broadcast)
    grid_rho, grid_z = np.meshgrid(np.linspace(0.1e-3, 3e-3, 4), [g.gap_to_dot, 2 * g.gap_to_dot])
    b_grid = solution.field_per_ampere(grid_rho, grid_z)
    b_flat = solution.field_per_ampere(grid_rho.ravel(), grid_z.ravel())
    for a, b in zip(b_grid, b_flat):
        assert a.shape == grid_rho.shape and np.array_equal(a.ravel(), b)


@pytest.mark.slow
def test_iron_core_raises_field_and_saturates():
    """An iron core multiplies the field per ampere at the dot (here about 5x); at a
    current that saturates the core the field per ampere drops."""
    g = CONFIG.coil
    _, air = AirCoreCoil.from_geometry(g, coil_properties(g).turns).field(
        np.array([0.0]), np.array([g.gap_to_dot]))
    low = solve_core(with_core(), current=1.0)
    high = solve_core(with_core(), current=30.0)
    _, b_low = low.field_per_ampere(np.array([0.0]), np.array([g.gap_to_dot]))
    _, b_high = high.field_per_ampere(np.array([0.0]), np.array([g.gap_to_dot]))
    assert b_low[0] > 2 * air[0]
    assert b_high[0] < b_low[0]


def _air_slope(config):
    """The air-core coil's effective field per ampere at its own dot (exact loop sums)."""
    from coils.effective import effective_field
    g, layout = config.coil, config.layout
    coil = AirCoreCoil.from_geometry(g, coil_properties(g).turns)
    return effective_field(coil.field, [0.0], g.gap_to_dot, layout.dot_diameter / 2,
                           layout.weighting)[0]


@pytest.mark.slow
def test_the_saturating_field_curve_bends_to_the_air_core_slope():
    """The own dot's field against the current (``coils.model.own_field_curve``, the core's
    FE at each current): below the chord's line and bending down (the core saturates), with an
    incremental slope that falls towards the air coil's as the core's polarization reaches
    J_s (a saturated core's incremental permeability is mu0; the slope may not fall below the
    air coil's: checked to 2 %); and interpolating a fresh FE solve between its points within
    2 %."""
    from coils.core_fe import own_field_curve
    from coils.effective import effective_field
    from coils.model import equivalent_current, own_field_curve as model_curve
    config = dataclasses.replace(with_core(), supply=dataclasses.replace(CONFIG.supply,
                                                                          voltage=200.0))
    r = coil_properties(config.coil).resistance
    currents, field = model_curve(config, r, 1.0)
    per_ampere = field[1:] / currents[1:]
    assert np.all(np.diff(per_ampere) < 0)                   # saturating all along
    slopes = np.diff(field) / np.diff(currents)
    assert np.all(np.diff(slopes[1:]) < 0)                   # concave past the knee
    air = _air_slope(config)
    assert slopes[-1] > 0.98 * air and slopes[-1] < 2.0 * air
    assert per_ampere[0] > 2 * air                           # the core counts at low current
    middle = 0.5 * (currents[3] + currents[4])
    fresh = own_field_curve(config, [middle])[0]
    unit = solve_core(config, current=1.0)
    chord = effective_field(unit.field_per_ampere, [0.0], config.coil.gap_to_dot,
                            config.layout.dot_diameter / 2, config.layout.weighting)[0]
    saturation = (currents, field / chord)
    assert chord * equivalent_current(saturation, middle) == pytest.approx(fresh, rel=0.02)


def test_an_air_coil_has_a_straight_field_curve():
    from coils.model import equivalent_current, own_field_curve
    air_coil = dataclasses.replace(CONFIG, core=CoreConfig(enabled=False))
    currents, field = own_field_curve(air_coil, 5.0, 0.025)
    assert field[-1] == pytest.approx(0.025 * currents[-1])
    assert equivalent_current((currents, field / 0.025), [-3.0, 2.0, 2 * currents[-1]]) == \
        pytest.approx([-3.0, 2.0, 2 * currents[-1]])


@pytest.fixture(scope="module")
def core_problem():
    from coils.core_fe import CoreProblem
    return CoreProblem(with_core())


def test_the_condensed_newton_step_is_the_full_tangents(core_problem):
    """``_CondensedTangent`` eliminates the linear region once and factorizes only the iron's
    Schur complement: block elimination is exact, so its step equals a direct solve of the
    whole tangent (air and iron assembled together) to rounding (1e-9 relative; measured
    ~1e-12), at a state deep in the knee (3 A from a 1 A potential, the iron part saturated)."""
    from scipy.sparse.linalg import splu
    from coils.core_fe import _CondensedTangent, _newton
    p = core_problem
    a = _newton(p, 1.0, p.basis.zeros(), 1e-8, 30) * 3.0
    state = p.iron_state(a)
    res = p.residual(a, 3.0, state)
    condensed = _CondensedTangent(p).solve(p.iron_tangent(state), res)
    k = (p.air_stiffness + p.iron_tangent(state)).tocsr()[p.free][:, p.free].tocsc()
    direct = np.zeros(p.basis.N)
    direct[p.free] = splu(k).solve(res[p.free])
    assert state[2].max() > 3 * state[2].min()    # the iron's reluctivity spans its knee
    assert np.linalg.norm(condensed - direct) < 1e-9 * np.linalg.norm(direct)


def test_tensor_probes_are_scikit_fems(core_problem):
    """Point evaluation by the grid lookup (``coils.core_mesh.TensorProbes``) equals
    scikit-fem's ``Basis.probes`` (1e-12 of the largest value), at random points and at
    points on the grid's lines and nodes, where two elements hold the point."""
    from coils.core_mesh import TensorProbes
    basis = core_problem.basis
    probes = TensorProbes(basis)
    rng = np.random.default_rng(3)
    r_lines, z_lines = probes.r[5:40:7], probes.z[50:60]
    points = np.hstack([
        np.vstack([rng.uniform(0, 4e-3, 60), rng.uniform(-4e-3, 2e-3, 60)]),
        np.vstack([np.repeat(r_lines, 2), rng.uniform(-1e-3, 1e-3, 2 * len(r_lines))]),
        np.vstack([rng.uniform(1e-4, 2e-3, len(z_lines)), z_lines]),
        np.vstack([r_lines[:5], z_lines[:5]])])
    values = rng.standard_normal(basis.N)
    ours = probes.matrix(points) @ values
    theirs = basis.probes(points) @ values
    assert np.max(np.abs(ours - theirs)) < 1e-12 * np.max(np.abs(theirs))
