"""The 3-D model's building blocks (issue 16, stage 1): mesh, element, energy, tangent, solver.

Fast: coarse meshes, seconds. Every check is against an exact property (volume of the disk,
frame indifference, the energy's derivative, the axisymmetric equivalence of the quadrant
remanence) or an analytic solution (a clamped plate's deflection, Kirchhoff and Mindlin).
"""
import numpy as np
import pytest
import scipy.sparse as sp

from dotfe.design import DotDesign, Material
from dotfe.solid3d.linsolve import LinearSolver, pardiso_available
from dotfe.solid3d.element import reference_geometry
from dotfe.solid3d.mesh import Mesh3DSpec, build_mesh
from dotfe.solid3d.model import Solid3D
from dotfe.solid3d.protocol import held_dofs
from dotfe.solid3d.solver import Path, newton

A, T = 0.8e-3, 0.2e-3
TINY = Mesh3DSpec(around=8, radial=1, through=1)


def smooth_field(X, scale):
    """A smooth, non-trivial displacement of order ``scale``."""
    x, y, z = X.T / A
    return scale * np.column_stack([np.sin(x + 2 * y) * z * 3, x * y + 0.3 * z, np.cos(x - y)]).ravel()


@pytest.mark.parametrize("half", [True, False])
def test_mesh_fills_the_disk_without_degenerate_elements(half):
    """The O-grid's volume is pi a^2 t (half of it for the half model) to the arcs' quadratic
    approximation (below 1e-4 on 16 cells around), every Jacobian is positive, and no element
    is squashed at the axis (the smallest det J within 5x of the largest: a pie-slice mesh has
    det J -> 0 there)."""
    mesh = build_mesh(Mesh3DSpec(16, 3, 1, half=half), A, T)
    _, dV, _ = reference_geometry(mesh.X, mesh.elements)
    exact = np.pi * A ** 2 * T * (0.5 if half else 1.0)
    assert dV.sum() == pytest.approx(exact, rel=1e-4)
    jac = dV / dV.mean()
    assert jac.min() > 0 and jac.max() / jac.min() < 5.0 * 8   # 8 = ratio of the Gauss weights


def test_half_mesh_is_the_full_mesh_cut_at_y0():
    """The half model's nodes are the full model's with y >= 0 (the cut follows element
    faces: the x axis is a grid line of the O-grid)."""
    full = build_mesh(Mesh3DSpec(16, 3, 1, half=False), A, T)
    half = build_mesh(Mesh3DSpec(16, 3, 1, half=True), A, T)
    assert 2 * len(half.elements) == len(full.elements)
    n_sym = len(half.symmetry_nodes())
    assert 2 * half.nnodes - n_sym == full.nnodes


@pytest.mark.parametrize("remanence", ["quadrant", "radial"])
def test_residual_is_the_energy_gradient_and_tangent_its_hessian(remanence):
    """Central differences of Pi(u) (energy with np.linalg.det) and of r(u): errors O(h^2),
    below 1e-6 relative at h = 1e-4 of a 2 % strain state; the tangent is symmetric."""
    mesh = build_mesh(TINY, A, T)
    model = Solid3D(mesh, Material(), remanence)
    u = smooth_field(mesh.X, 0.02 * A)
    v = smooth_field(mesh.X[:, [1, 2, 0]], 0.02 * A)
    fixed = np.zeros(mesh.ndofs, bool)
    B = np.array([0.02, 0.0, -0.4])
    r, K = model.residual(u, fixed, B)
    h = 1e-4
    dE = (model.energy(u + h * v, B) - model.energy(u - h * v, B)) / (2 * h)
    assert dE == pytest.approx(r @ v, rel=1e-6)
    rp, _ = model.residual(u + h * v, fixed, B, with_tangent=False)
    rm, _ = model.residual(u - h * v, fixed, B, with_tangent=False)
    Kv = K @ v
    assert np.linalg.norm((rp - rm) / (2 * h) - Kv) < 1e-6 * np.linalg.norm(Kv)
    assert abs(K - K.T).max() < 1e-12 * abs(K).max()


def test_upper_pattern_holds_the_upper_triangle_and_held_dofs_are_identity_rows():
    mesh = build_mesh(TINY, A, T)
    u = smooth_field(mesh.X, 0.01 * A)
    fixed, _ = held_dofs(mesh, DotDesign(thickness=T))
    full = Solid3D(mesh, Material(), "radial").residual(u, fixed)[1]
    upper = Solid3D(mesh, Material(), "radial", upper=True).residual(u, fixed)[1]
    assert abs(sp.triu(full) - upper).max() < 1e-12 * abs(full).max()
    held = np.nonzero(fixed)[0]
    assert np.allclose(full[held].toarray(), np.eye(mesh.ndofs)[held])


def test_rigid_rotation_is_stress_free():
    """Frame indifference: u = (Q - I) X for a finite rotation Q gives no internal force."""
    mesh = build_mesh(TINY, A, T)
    c, s = np.cos(0.7), np.sin(0.7)
    Q = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    u = (mesh.X @ Q.T - mesh.X).ravel()
    f, _ = Solid3D(mesh, Material(), "radial").internal(u, np.zeros(mesh.ndofs, bool), False)
    scale = Material().youngs_modulus * T ** 2
    assert np.max(np.abs(f)) < 1e-9 * scale


def test_quadrant_remanence_does_the_radial_equivalents_work_on_axisymmetric_motion():
    """For an axisymmetric displacement u_z = f(R) the four quadrants' work in an axial field
    equals that of the radial remanence (2 sqrt 2 / pi) B^r (DESIGN.md, "Axisymmetric
    reduction"): exact in the continuum, here to the mesh's angular integration, which
    converges (the error falls with refinement around and stays below 1 %)."""
    errors = []
    for around in (16, 32):
        mesh = build_mesh(Mesh3DSpec(around, 4, 1), A, T)
        v = np.zeros((mesh.nnodes, 3))
        R = np.hypot(mesh.X[:, 0], mesh.X[:, 1])
        v[:, 2] = np.cos(0.5 * np.pi * R / A)
        works = [Solid3D(mesh, Material(), p).field_load([0, 0, 1]) @ v.ravel()
                 for p in ("quadrant", "radial")]
        errors.append(abs(works[0] / works[1] - 1))
    assert errors[1] < errors[0] and errors[1] < 0.01


def test_clamped_plate_converges_to_plate_theory_without_locking():
    """A clamped disk (a/t = 20, K = 100 G) under a small uniform load: the pole deflection
    against Kirchhoff's q a^4 / (64 D) (Timoshenko and Woinowsky-Krieger, section 62), Mindlin's
    shear correction +16 D / (kappa G t a^2) = +1.6 % here. A locking element stalls well below
    either; these 27-node hexes converge with the radial cells (3, 6, 12): errors 17, 6.4 and
    2.6 %, falling 2.5 to 2.7 times a refinement (asserted: over 2.2), to within 4 % of
    Kirchhoff on 12 cells (element aspect ratio 3 to 5 on the coarse meshes)."""
    a, t = 1e-3, 0.05e-3
    mat = Material()
    G, K = mat.shear_modulus, mat.bulk_modulus
    nu = (3 * K - 2 * G) / (2 * (3 * K + G))
    D = 2 * G * (1 + nu) * t ** 3 / (12 * (1 - nu ** 2))
    q = 1e-3 * t * 64 * D / a ** 4            # Kirchhoff deflection 1e-3 t: linear regime
    ratios = []
    for around, radial in ((16, 3), (32, 6), (32, 12)):
        mesh = build_mesh(Mesh3DSpec(around, radial, 1), a, t)
        model = Solid3D(mesh, mat, "radial", upper=True)
        fixed = np.zeros(mesh.ndofs, bool)
        fixed[3 * mesh.edge_nodes()[:, None] + np.arange(3)] = True
        fixed[3 * mesh.symmetry_nodes() + 1] = True
        load = np.where(fixed, 0.0, model.body_load([0.0, 0.0, -q / t]))

        def tangent(u, lam):
            r, Kt = model.residual(u, fixed)
            return r - load, Kt, None
        path = Path(tangent, lambda u, lam: np.where(fixed, 0.0, u), t, 1.0, mat.youngs_modulus * t ** 2,
                    LinearSolver())
        u, _, _ = newton(path, np.zeros(mesh.ndofs), 0.0)
        ratios.append(-u[3 * mesh.pole() + 2] / (q * a ** 4 / (64 * D)))
    errors = np.abs(1 - np.array(ratios))
    assert errors[0] / errors[1] > 2.2 and errors[1] / errors[2] > 2.2
    assert errors[2] < 0.04


@pytest.mark.skipif(not pardiso_available(), reason="pypardiso (optional) not installed")
def test_pardiso_and_superlu_solve_alike_and_pardiso_counts_negative_eigenvalues():
    """Both backends solve the same system to 1e-10; PARDISO's inertia matches the dense
    eigenvalues' count on a stressed state."""
    mesh = build_mesh(TINY, A, T)
    fixed, _ = held_dofs(mesh, DotDesign(thickness=T))
    u = np.where(fixed, 0.0, smooth_field(mesh.X, 0.05 * A))
    K_full = Solid3D(mesh, Material(), "radial").residual(u, fixed)[1]
    K_up = Solid3D(mesh, Material(), "radial", upper=True).residual(u, fixed)[1]
    b = np.random.default_rng(0).standard_normal(mesh.ndofs)
    x1 = LinearSolver("superlu").factorize(K_full).solve(b)
    lu = LinearSolver("pardiso").factorize(K_up)
    x2 = lu.solve(b)
    assert np.linalg.norm(x1 - x2) < 1e-10 * np.linalg.norm(x1)
    assert lu.negative_eigenvalues == int(np.sum(np.linalg.eigvalsh(K_full.toarray()) < 0))


def test_unknown_solver_and_remanence_are_refused_in_one_line():
    mesh = build_mesh(TINY, A, T)
    with pytest.raises(ValueError, match="remanence must be one of"):
        Solid3D(mesh, Material(), "uniform")
    with pytest.raises(ValueError, match="linear solver must be one of"):
        LinearSolver("cholmod")
    with pytest.raises(ValueError, match="multiple of 8"):
        Mesh3DSpec(around=12)
