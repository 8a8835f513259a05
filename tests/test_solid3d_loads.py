"""The 3-D model's chamber pressure and indenter (issue 16, stage 4): P_cr, B_c under suction, F.

Exact checks first (the pressure's work is dP times the enclosed volume; the volume's gradient
is the follower load int N n da where the face's edge is held; residuals are derivatives of
energies and tangents of residuals, by central differences), then the loads against the
axisymmetric model (``dotfe.loading``, ``dotfe.reading``: radial remanence, no tilt) at
t = 0.2 mm, lambda = 0.15. The fast ones run on the coarsest O-grid (16 x 3 x 1, 1,323
unknowns), whose errors are those of one quadratic cell through t and are stated with each
test; slow ones on 32 x 6 x 2; the issue's 2 % on the production mesh (48 x 10 x 3) is `long`.
"""
import numpy as np
import pytest

from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.solid3d.indenter import Indenter, blocking_force
from dotfe.solid3d.mesh import Mesh3DSpec, build_mesh
from dotfe.solid3d.model import Solid3D
from dotfe.solid3d.protocol import fabricate3d, held_dofs
from dotfe.solid3d.suction import critical_pressure, pressurize
from dotfe.solid3d.writing import field_ramp

A, T = 0.8e-3, 0.2e-3
DESIGN = DotDesign(thickness=0.2e-3, prestretch=0.15)
COARSE = Mesh3DSpec(16, 3, 1)
MEDIUM = Mesh3DSpec(32, 6, 2)
PRODUCTION = Mesh3DSpec(48, 10, 3)


def bumpy(mesh, scale):
    """A smooth displacement, zero at the edge R = A, of order ``scale``."""
    x, y, z = mesh.X.T / A
    w = 1 - x * x - y * y
    return scale * np.column_stack([np.sin(x + 2 * y) * w + 0.2 * z, np.cos(x * y) * w * y,
                                    w + 0.3 * x * w]).ravel()


@pytest.fixture(scope="module")
def tiny():
    """A small mesh with the dot's held dofs (edge, mirror plane), a 5 % strain state u and a
    random direction v (1 % of a, on the free dofs)."""
    mesh = build_mesh(Mesh3DSpec(16, 2, 1), A, T)
    model = Solid3D(mesh, Material(), "radial")
    fixed, _ = held_dofs(mesh, DotDesign(thickness=T))
    u = np.where(fixed, 0.0, bumpy(mesh, 0.05 * A))
    v = np.where(fixed, 0.0, 0.01 * A * np.random.default_rng(1).standard_normal(mesh.ndofs))
    return model, fixed, u, v


@pytest.mark.parametrize("half", [True, False])
def test_volume_of_a_lifted_plate_is_its_area_times_the_lift(half):
    """V is the volume between the bottom face and z = 0: a flat plate lifted by c (its bottom
    face then at c - t/2) encloses pi a^2 (c - t/2), half of it on the half model, to the arcs'
    quadratic approximation (1e-4 on 16 cells around)."""
    mesh = build_mesh(Mesh3DSpec(16, 3, 1, half=half), A, T)
    model = Solid3D(mesh, Material(), "radial")
    c = 0.7 * T
    u = np.tile([0.0, 0.0, c], mesh.nnodes)
    exact = np.pi * A ** 2 * (c - T / 2) * (0.5 if half else 1.0)
    assert model.volume(u) == pytest.approx(exact, rel=1e-4)


def test_pressure_residual_is_the_derivative_of_its_work_and_the_tangent_of_it(tiny):
    """r = dPi/du with Pi = strain energy - B^a . f - dP V(u), and K = dr/du, by central
    differences at h = 1e-4 of a 5 % strain state (errors O(h^2): below 1e-6 relative, a
    tolerance the pressure's share of r . v, at dP = -50 kPa, exceeds 1000 times); dV/du on
    its own against V's differences (1e-7)."""
    model, fixed, u, v = tiny
    B, dP, h = np.array([0.0, 0.0, -0.3]), -5e4, 1e-4
    r, K = model.residual(u, fixed, B, pressure=dP)
    dE = (model.energy(u + h * v, B, dP) - model.energy(u - h * v, B, dP)) / (2 * h)
    assert dE == pytest.approx(r @ v, rel=1e-6)
    g = model.bottom.gradient(u, fixed)
    dV = (model.volume(u + h * v) - model.volume(u - h * v)) / (2 * h)
    assert dV == pytest.approx(g @ v, rel=1e-7)
    assert abs(dP * g @ v) > 1e3 * 1e-6 * abs(r @ v)     # the pressure's share is resolved
    rp, _ = model.residual(u + h * v, fixed, B, False, dP)
    rm, _ = model.residual(u - h * v, fixed, B, False, dP)
    Kv = K @ v
    assert np.linalg.norm((rp - rm) / (2 * h) - Kv) < 1e-6 * np.linalg.norm(Kv)
    assert abs(K - K.T).max() < 1e-12 * abs(K).max()


def test_volume_gradient_is_the_follower_load_where_the_edge_is_held(tiny):
    """The pressure acts on the deformed face, normal to it: int N_a n da (integrated
    directly). On the free dofs dV/du is that follower load (to rounding, 1e-12 relative), and
    the follower load's finite-difference tangent there is the symmetric d2V/du2 (1e-6): so
    PARDISO's symmetric mode is exact. On the held edge they differ (the edge term of the
    variation), which is why the agreement is a property of these boundary conditions."""
    model, fixed, u, v = tiny
    free = ~fixed
    g = model.bottom.gradient(u, np.zeros_like(fixed))
    fl = model.bottom.follower_load(u)
    assert np.max(np.abs(g - fl)[free]) < 1e-12 * np.max(np.abs(fl))
    assert np.max(np.abs(g - fl)[fixed]) > 1e-3 * np.max(np.abs(fl))
    H = model.pattern.matrix(model.bottom.hessian_data(u, fixed))
    h = 1e-4
    dfl = (model.bottom.follower_load(u + h * v) - model.bottom.follower_load(u - h * v)) / (2 * h)
    assert np.linalg.norm((dfl - H @ v)[free]) < 1e-6 * np.linalg.norm(dfl[free])
    assert abs(H - H.T).max() < 1e-12 * abs(H).max()


def test_contact_forces_are_the_contact_energys_derivative_and_the_tangent_its_hessian(tiny):
    """The indenter's penalty: nodal forces = dPi_c/du (central differences, 1e-6), tangent =
    d(forces)/du (1e-6; it includes the smooth rim's radial terms, exercised by placing the
    rim across the deformed face), and F = the sum of the z forces (doubled on the half model:
    each node's share of the face is halved on the mirror plane)."""
    model, fixed, u, v = tiny

    class Dot:
        design = DotDesign(thickness=T, diameter=1.4 * A)     # rim at r = 0.56 A
        material = Material()
    Dot.model, Dot.fixed, Dot.mesh = model, fixed, model.mesh
    ind = Indenter(Dot)
    z_i = ind.first_touch(u) - 0.2 * T
    E, f, data, _, force = ind.terms(u, z_i)
    x, r = ind.current(u)
    assert np.sum((x[:, 2] > z_i) & (r > ind.radius - ind.rim) & (r < ind.radius)) >= 2
    h = 1e-4
    dE = (ind.terms(u + h * v, z_i, False)[0] - ind.terms(u - h * v, z_i, False)[0]) / (2 * h)
    assert dE == pytest.approx(f @ v, rel=1e-6)
    Kc = model.pattern.matrix(data)
    df = (ind.terms(u + h * v, z_i, False)[1] - ind.terms(u - h * v, z_i, False)[1]) / (2 * h)
    assert np.linalg.norm(df - Kc @ v) < 1e-6 * np.linalg.norm(df)
    assert force == pytest.approx(2 * np.sum(f[2::3]), rel=1e-12) and force > 0


@pytest.fixture(scope="module")
def axisymmetric():
    """The axisymmetric model on its production mesh (6 x 26 P2; about 6 s): fabricated dot,
    P_cr (the fold of the suction path), F, and B_c ON -> OFF at dP = -0.45 P_cr."""
    from dotfe.fabrication import fabricate
    from dotfe.loading import critical_load, pressurize as pressurize_axi
    from dotfe.reading import blocking_force as blocking_force_axi
    fab = fabricate(DESIGN, Material(), MeshSpec())
    pcr = critical_load(fab, fab.u_on, "pressure").critical_load
    dP = -0.45 * pcr
    u = pressurize_axi(fab, fab.u_on, dP)
    return {"P_cr": pcr, "F": blocking_force_axi(fab, fab.u_on).blocking_force, "dP": dP,
            "B_c assisted": critical_load(fab, u, "field", dP).critical_load}


@pytest.fixture(scope="module")
def coarse_dot():
    """16 x 3 x 2 (2 quadratic cells through t, 2,205 unknowns; 7 s), radial remanence."""
    return fabricate3d(DESIGN, Material(), Mesh3DSpec(16, 3, 2), "radial")


def test_coarse_critical_pressure_against_the_axisymmetric_fold(coarse_dot, axisymmetric):
    """P_cr by suction alone, no field: the 3-D path's fold (stability unchecked, the number
    the axisymmetric model returns) within 20 % of the axisymmetric production fold (72.68
    kPa). Measured +16 % (84.34 kPa): the coarse radial mesh is stiff under suction, as the
    axisymmetric model's own coarse mesh is (4 cells through t, aspect 2: 79.1 kPa, +8.8 %).
    The 3-D P_cr (first loss of stability, 80.38 kPa) comes no later than the fold."""
    ps = critical_pressure(coarse_dot, coarse_dot.u_on, keep_states=False)
    assert ps.fold_pressure == pytest.approx(axisymmetric["P_cr"], rel=0.20)
    assert ps.critical_pressure <= ps.fold_pressure + ps.resolution
    assert np.all(np.diff(ps.pole) < 0)          # suction lowers the bump, step by step


@pytest.fixture(scope="module")
def coarse_indentation(coarse_dot):
    """The coarse dot's blocking-force path (9 s): two tests read it."""
    return blocking_force(coarse_dot, coarse_dot.u_on)


def test_coarse_blocking_force_against_the_axisymmetric_one(coarse_indentation, axisymmetric):
    """The flat indenter (0.8 D) pressed on the pole until the force has fallen 10 %: the peak
    within 5 % of the axisymmetric production F (60.49 mN; measured 59.77 mN, -1.2 %; on
    32 x 6 x 2, -6 %, ``test_medium_blocking_force``), reached after the travel the axisymmetric
    model needs within 20 % (0.22 mm), along a path the inertia calls stable up to the peak."""
    ind = coarse_indentation
    assert ind.blocking_force == pytest.approx(axisymmetric["F"], rel=0.05)
    assert ind.ended == "the force fell 10 % past its peak"
    peak = int(np.argmax(ind.force))
    assert ind.travel[peak] == pytest.approx(0.217e-3, rel=0.2)
    if ind.negative_eigenvalues[1] is not None:                 # PARDISO reports inertia
        assert not any(ind.negative_eigenvalues[:peak + 1])


def test_coarse_assisted_critical_field_against_the_axisymmetric_fold(coarse_dot, axisymmetric):
    """B_c ON -> OFF (radial remanence, 1 deg tilt) at the axisymmetric dP = -0.45 P_cr
    (-32.70 kPa): below the axisymmetric fold at that dP (381.9 mT; the 3-D path has every
    axisymmetric mode and more, so it may only snap earlier) and within 10 % of it (measured
    375.6 mT, -1.6 %); the snap goes through to the dimple, and the suction has lowered the
    bump before the field acts (pole below its dP = 0 height)."""
    dP = axisymmetric["dP"]
    u = pressurize(coarse_dot, coarse_dot.u_on, dP)
    assert coarse_dot.pole_deflection(u) < coarse_dot.pole_deflection(coarse_dot.u_on) - 0.01 * T
    ramp = field_ramp(coarse_dot, u, 1.0, pressure=dP, keep_states=False)
    assert ramp.snapped
    assert ramp.critical_field < axisymmetric["B_c assisted"]
    assert ramp.critical_field == pytest.approx(axisymmetric["B_c assisted"], rel=0.10)


# long, not slow: 38 s with PARDISO but 248 s with SuperLU, which is what CI has (no MKL)
@pytest.mark.long
def test_medium_blocking_force_against_the_axisymmetric_one(axisymmetric):
    """On 32 x 6 x 2 (10,155 unknowns; about a minute) the blocking force within 10 % of the
    axisymmetric production F (60.49 mN): measured 56.83 mN, -6 % (the coarse 16 x 3 x 2:
    -1.2 %; the production 3-D mesh: ``test_production_blocking_force_within_2_percent``), along a smooth
    path (no local snap passed) that ends by the force's fall past the peak."""
    dot = fabricate3d(DESIGN, Material(), MEDIUM, "radial")
    ind = blocking_force(dot, dot.u_on)
    assert ind.blocking_force == pytest.approx(axisymmetric["F"], rel=0.10)
    assert ind.jumps == 0 and ind.ended == "the force fell 10 % past its peak"


@pytest.fixture(scope="module")
def production_dot():
    return fabricate3d(DESIGN, Material(), PRODUCTION, "radial")


@pytest.mark.long
def test_production_blocking_force_within_2_percent(production_dot, axisymmetric):
    """Issue 16's validation of F on the production meshes of both models (3-D 48 x 10 x 3,
    27,405 unknowns, radial remanence, no field): within 2 % of the axisymmetric 60.49 mN.
    Measured 59.43 mN (-1.75 %), the peak at 0.21 mm of travel (axisymmetric 0.217 mm), no
    local snap, every state stable; 338 s with PARDISO at a load average of 5."""
    ind = blocking_force(production_dot, production_dot.u_on)
    assert ind.blocking_force == pytest.approx(axisymmetric["F"], rel=0.02)
    assert ind.jumps == 0 and ind.first_unstable_force is None


@pytest.mark.long
@pytest.mark.xfail(strict=True, reason="issue 16 stage 4: on 48 x 10 x 3 the suction path has no "
                   "state past 58.9 kPa (19 % below the axisymmetric fold 72.68 kPa), its "
                   "symmetric branch included; there the two softest modes are the global n = 1 "
                   "(eigenvalue 0.015) and one confined to the bottom face's pole node (0.021, "
                   "20 times larger on the bottom face than the top), which also stops 32 x 6 x 2 "
                   "at 36 kPa, while 32 x 6 x 3 folds at 75.0 kPa (+3.2 %): a discretization mode "
                   "at the pole, to be found before P_cr is trusted")
def test_production_critical_pressure_within_2_percent(production_dot, axisymmetric):
    """Issue 16's validation of P_cr on the production meshes: the suction path's fold
    (stability unchecked, the number the axisymmetric model returns) within 2 % of the
    axisymmetric 72.68 kPa. Measured: no state past 58.91 kPa (ramp 775 s)."""
    ps = critical_pressure(production_dot, production_dot.u_on, keep_states=False)
    assert ps.fold_pressure == pytest.approx(axisymmetric["P_cr"], rel=0.02)


@pytest.mark.long
def test_six_cells_through_t_critical_pressure_is_the_fourier_onset():
    """Issue 16's validation of P_cr, on 6 quadratic cells through t (48 x 10 x 6, 50,895
    unknowns, as the axisymmetric production mesh's 6 elements; the 3-cell mesh's face mode
    above is gone): the 3-D suction path's first loss of stability within 2 % of the
    axisymmetric model's effective P_cr (its Fourier onset, n = 1, 65.27 kPa), and the two
    folds (stability unchecked) within 3 %. Measured 2026-12-20: 64.31 kPa, snapping into
    the dimple (-1.5 %); the folds 70.56 against 72.68 kPa (-2.9 %; through t the
    axisymmetric fold itself moves 75.3, 72.7, 71.5, 70.2 kPa on 4, 6, 8, 12 elements).
    About 35 min with PARDISO on one core (fabrication 13, the suction ramp 20)."""
    from dotfe.characterize import characterize
    axi = characterize(DESIGN, Material(), MeshSpec(), azimuthal_modes=8)
    dot = fabricate3d(DESIGN, Material(), Mesh3DSpec(48, 10, 6), "quadrant")
    ps = critical_pressure(dot, dot.u_on, keep_states=False)
    assert ps.critical_pressure == pytest.approx(axi.critical_pressure_asymmetric_kPa * 1e3,
                                                 rel=0.02)
    assert ps.snapped
    assert ps.fold_pressure == pytest.approx(axi.critical_pressure_kPa * 1e3, rel=0.03)


def test_blocking_force_does_not_depend_on_the_penalty(coarse_dot, coarse_indentation,
                                                      monkeypatch):
    """The contact penalty (1e3 E / t per area) is stiff enough: ten times stiffer changes F
    by less than 0.1 % (measured 0.015 %) on the coarse mesh, so the penetration it allows is
    not part of the force."""
    from dotfe.solid3d import indenter
    f = coarse_indentation.blocking_force
    monkeypatch.setattr(indenter, "PENALTY", 10 * indenter.PENALTY)
    assert blocking_force(coarse_dot, coarse_dot.u_on).blocking_force == pytest.approx(f, rel=1e-3)
