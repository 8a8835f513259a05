"""Validation of the dot model against analytic results, conservation laws and symmetries."""
import numpy as np
import pytest
import scipy.sparse.linalg as spla

from dotfe.continuation import Problem, newton
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.loading import critical_load, pressurize
from dotfe.material import energy_density, stress_and_tangent
from dotfe.mesh import build_plate_mesh
from dotfe.model import DotModel
from dotfe.reading import blocking_force


def test_material_tangent_is_the_derivative_of_the_stress():
    # consistency of P = dW/dF and A = dP/dF by central differences (truncation ~1e-8)
    rng = np.random.default_rng(0)
    F = np.array([1, 0, 0, 1, 1.0])[:, None] + 0.2 * rng.standard_normal((5, 6))
    P, A = stress_and_tangent(F, 1.0, 100.0)
    h = 1e-6
    for a in range(5):
        dF = np.zeros_like(F)
        dF[a] = h
        P_fd = (energy_density(F + dF, 1.0, 100.0) - energy_density(F - dF, 1.0, 100.0)) / (2 * h)
        A_fd = (stress_and_tangent(F + dF, 1.0, 100.0)[0] - stress_and_tangent(F - dF, 1.0, 100.0)[0]) / (2 * h)
        assert np.allclose(P_fd, P[a], atol=1e-6)
        assert np.allclose(A_fd, A[:, a], atol=1e-6)


def _held(model, dofs, values):
    def tangent(u, lam):
        r, K = model.residual(u)
        return r, K, np.zeros_like(r)
    return Problem(tangent, model.ndofs, dofs, values, u_scale=1e-4, force_scale=1.0)


def test_uniform_radial_compression_of_a_flat_disk_matches_plane_stress():
    """Edge pushed in by eps a, faces free: u_r = -eps R, sigma_rr = sigma_tt = -E eps/(1-nu).

    Analytic small-strain solution; at eps = 1e-5 the geometric nonlinearity is O(eps), so 1 %
    is a loose bound (measured agreement 2.5e-5)."""
    design, mat = DotDesign(thickness=0.2e-3, prestretch=0.15), Material()
    model = DotModel(build_plate_mesh(design, MeshSpec(2, 2.0)), mat)
    plate = model.plate
    eps, a = 1e-5, design.plate_radius
    edge, axis = plate.edge_face(), plate.axis()
    mid_edge = edge[np.argmin(np.abs(plate.locations[1, edge]))]
    dofs = np.concatenate([plate.r_dofs[edge], plate.r_dofs[axis], [plate.z_dofs[mid_edge]]])
    vals = np.concatenate([-eps * a * np.ones(len(edge)), np.zeros(len(axis) + 1)])
    u, _ = newton(_held(model, dofs, vals), np.zeros(model.ndofs), 0.0)
    G, K = mat.shear_modulus, mat.bulk_modulus
    E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
    r, _ = model.residual(u)
    edge_force = -r[plate.r_dofs[edge]].sum()          # total inward push on the edge (N)
    analytic = E * eps / (1 - nu) * 2 * np.pi * a * design.thickness
    assert edge_force == pytest.approx(analytic, rel=0.01)
    R, Z = plate.locations
    assert np.allclose(u[plate.r_dofs], -eps * R, atol=1e-3 * eps * a)
    thickening = 2 * nu / (1 - nu) * eps   # eps_zz of plane stress
    assert np.allclose(u[plate.z_dofs], thickening * Z, atol=1e-3 * eps * design.thickness)
    # the crease guide reads the smallest principal stretch: here radial = hoop = 1 - eps
    from dotfe.stability import min_pole_stretch
    assert min_pole_stretch(model, u) == pytest.approx(1 - eps, abs=1e-3 * eps)


def test_buckling_onset_of_a_clamped_thin_plate_matches_classical_theory():
    """N_cr = 14.68 D_flex / a^2 (clamped circular plate, Timoshenko and Gere) at t/D = 0.02.

    The flat plate is compressed until the tangent's lowest eigenvalue crosses zero. Thin-plate
    theory neglects transverse shear (t/a = 0.04 here: under 1 %); the FE comes out 3.5 % stiff
    (two P2 elements through t of a nearly incompressible plate), inside the issue's 5 %."""
    design = DotDesign(thickness=0.029e-3, prestretch=0.01, diameter=1.45e-3)
    mat = Material()
    model = DotModel(build_plate_mesh(design, MeshSpec(2, 2.0)), mat)
    plate = model.plate
    edge, axis = plate.edge_face(), plate.axis()
    a = design.plate_radius
    dofs = np.concatenate([plate.r_dofs[edge], plate.z_dofs[edge], plate.r_dofs[axis]])

    def state(strain):
        vals = np.concatenate([-strain * a * np.ones(len(edge)), np.zeros(len(edge) + len(axis))])
        prob = _held(model, dofs, vals)
        u, _ = newton(prob, np.zeros(model.ndofs), 0.0)
        _, Kff, _ = prob.reduced(u, 0.0)
        lowest = spla.eigsh(Kff, k=1, sigma=-1e-3, which="LM")[0][0]
        return u, lowest

    lo, hi = 1e-5, 5e-3
    for _ in range(30):   # bisection on the sign of the lowest eigenvalue
        mid = np.sqrt(lo * hi)
        lo, hi = (mid, hi) if state(mid)[1] > 0 else (lo, mid)
    u, _ = state(lo)
    r, _ = model.residual(u)
    N_fe = -r[plate.r_dofs[edge]].sum() / (2 * np.pi * (a + u[plate.r_dofs[edge]].mean()))
    G, K = mat.shear_modulus, mat.bulk_modulus
    E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
    D_flex = E * design.thickness ** 3 / (12 * (1 - nu ** 2))
    assert N_fe == pytest.approx(14.68 * D_flex / a ** 2, rel=0.05)


def test_on_and_off_states_snap_at_the_same_field(default_dot):
    """Mirror symmetry z -> -z at dP = 0: B_c(ON->OFF, field down) = B_c(OFF->ON, field up).

    The mesh is its own mirror image, so only solver tolerance (and the fold refinement) differ."""
    on = critical_load(default_dot, default_dot.u_on, "field").critical_load
    off = critical_load(default_dot, default_dot.u_off, "field").critical_load
    assert off == pytest.approx(on, rel=1e-3)
    assert 0.2 < on < 2.0   # T: a snap, not a numerical artefact


def test_pressure_mirror_symmetry_and_monotonic_assist(default_dot):
    """B_c^{OFF->ON}(dP) = B_c^{ON->OFF}(-dP) up to which face the pressure acts on, and suction
    lowers the ON->OFF field. The face difference moves the load by ~t/h of the shell's area
    change; 5 % covers it at |dP| = 30 kPa (measured difference 0.5 %)."""
    dp = 30e3
    down = critical_load(default_dot, pressurize(default_dot, default_dot.u_on, -dp), "field", -dp)
    up = critical_load(default_dot, pressurize(default_dot, default_dot.u_off, dp), "field", dp)
    zero = critical_load(default_dot, default_dot.u_on, "field").critical_load
    assert up.critical_load == pytest.approx(down.critical_load, rel=0.05)
    assert down.critical_load < 0.9 * zero


def test_pressure_load_is_the_gradient_of_the_enclosed_volume(default_dot):
    """Closed-volume potential: dV/du and d2V/du2 agree with central differences of V."""
    model = default_dot.model
    u = default_dot.u_on
    rng = np.random.default_rng(2)
    du = 1e-9 * rng.standard_normal(model.ndofs)
    g, H = model.pressure_load(u)
    g1, _ = model.pressure_load(u + du)
    g0, _ = model.pressure_load(u - du)
    assert np.linalg.norm((g1 - g0) / 2 - H @ du) < 1e-6 * np.linalg.norm(H @ du)
    # a rigid lift dz of the whole bottom face changes V by (pi r_edge^2) dz
    lift = np.zeros(model.ndofs)
    lift[model.plate.z_dofs] = 1.0
    r_edge = default_dot.design.clamp_radius
    g0, _ = model.pressure_load(u)
    assert g0 @ lift == pytest.approx(np.pi * r_edge ** 2, rel=1e-9)
    # the vectorized face operator computes exactly what the skfem forms define
    gf, Hf = model.pressure_load_by_forms(u)
    assert np.allclose(g, gf, rtol=1e-12, atol=1e-12 * np.abs(gf).max())
    assert abs(H - Hf).max() <= 1e-12 * abs(Hf).max()


def test_indentation_forces_balance(default_dot):
    """Equilibrium of the whole shell in z (no pressure): along the indentation path the
    indenter force equals the clamp's vertical reaction (to the Newton tolerance, 1e-6 here),
    and the blocking force is a limit point: the force falls after it."""
    fab = default_dot
    res = blocking_force(fab, fab.u_on)
    edge_z = fab.plate.z_dofs[fab.plate.edge_face()]
    for point in res.path[1::4]:
        r, _ = fab.model.residual(point.u[:fab.model.ndofs])
        assert r[edge_z].sum() == pytest.approx(point.lam, rel=1e-6)   # the clamp pushes up
    assert res.force[-1] < res.blocking_force == pytest.approx(res.force.max(), rel=1e-3)
    assert [f.kind for f in res.folds][:1] == ["global"]
    assert 0.02 < res.blocking_force < 0.2   # N, same order as the paper's Fig. 3c at t = 0.2 mm


def test_field_work_equals_stored_energy_along_the_writing_path(default_dot):
    """Energy conservation on the equilibrium path: d(E_el) = B f . du, so
    E_el(end) - E_el(start) = int B f . du (trapezoid rule; 2 % for the step sizes used)."""
    fab = default_dot
    snap = critical_load(fab, fab.u_on, "field")
    # re-trace to get the states: cheap at this mesh
    from dotfe.continuation import TraceOptions, Tracer
    from dotfe.loading import _tangent
    problem = fab.clamped_problem(_tangent(fab.model, field_sign=-1.0))
    problem.lam_scale = 0.1
    path = Tracer(problem, TraceOptions(ds=0.05, ds_max=0.1)).trace(
        fab.u_on, 0.0, lambda p, h: p.lam > 0.8 * snap.critical_load)
    f = -fab.model.field_load   # field down: the load vector is -f per tesla
    work = sum(0.5 * (a.lam + b.lam) * f @ (b.u - a.u) for a, b in zip(path, path[1:]))
    stored = fab.model.energy(path[-1].u) - fab.model.energy(path[0].u)
    assert stored == pytest.approx(work, rel=0.02)


def test_dimensionless_results_are_scale_free():
    """Similarity: at fixed D/t and lambda, h/t and B_c do not depend on the size of the dot
    (elastic and magnetic energies both scale as L^3; the meshes are similar). Exact up to
    solver tolerance, so 1e-6; a unit slip or an absolute tolerance would break it."""
    results = []
    for scale in (1.0, 10.0):
        d = DotDesign(thickness=0.2e-3 * scale, prestretch=0.15, diameter=1.45e-3 * scale)
        from dotfe.fabrication import fabricate
        fab = fabricate(d, Material(), MeshSpec(2, 2.0))
        bc = critical_load(fab, fab.u_on, "field").critical_load
        results.append((fab.heights()[0] / d.thickness, bc))
    assert results[1][0] == pytest.approx(results[0][0], rel=1e-6)
    assert results[1][1] == pytest.approx(results[0][1], rel=1e-6)
