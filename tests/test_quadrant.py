"""The quadrant remanence's n = 4m harmonics (``dotfe.quadrant``) against their definitions.

- The closed-form coefficients A_m, B_m against the Fourier projection of the pattern itself,
  B^r = -(B_r / sqrt 2)(sign x, sign y), sampled around the circle (midpoint rule on 2^17
  points: the pattern jumps at the quadrant boundaries, so the rule is good to ~1e-5).
- The axisymmetric load f_4 against the 3-D model's discrete dead load (``solid3d.model``,
  node weights g_a with energy -B_z sum g_a u_z) on the same test field c(R) cos(4 theta):
  two discretizations of one integral, which agree to 4e-6 on 48 x 10 x 3 cells (the
  tolerance 1e-4 leaves room for the axisymmetric P2 interpolant of c).
- The first-order response against the 3-D dot's quadrant-minus-radial state on a coarse
  mesh (marked long: a 3-D fabrication, 25 s with PARDISO and 132 s with SuperLU, too long for
  the CI suite's 10 minutes); the production meshes' comparison is in ``dotfe/quadrant.py``'s
  docstring.
"""
import numpy as np
import pytest

from dotfe.azimuthal import FourierModes
from dotfe.design import DotDesign, MeshSpec
from dotfe.quadrant import harmonic_coefficients, harmonic_load, largest_axial, quadrant_response


def _pattern_harmonics(m, points=2 ** 17):
    th = (np.arange(points) + 0.5) / points * 2 * np.pi
    bx, by = -np.sign(np.cos(th)) / np.sqrt(2), -np.sign(np.sin(th)) / np.sqrt(2)
    b_r = bx * np.cos(th) + by * np.sin(th)
    b_t = -bx * np.sin(th) + by * np.cos(th)
    if m == 0:
        return -np.mean(b_r), np.mean(b_t)
    # B_R = -B_r [A_0 + (-1)^m A_m cos 4m theta], B_Theta = B_r (-1)^m B_m sin 4m theta
    a = -2 * np.mean(b_r * np.cos(4 * m * th)) * (-1) ** m
    b = 2 * np.mean(b_t * np.sin(4 * m * th)) * (-1) ** m
    return a, b


@pytest.mark.parametrize("m", [0, 1, 2, 3])
def test_the_harmonics_are_the_patterns_fourier_coefficients(m):
    a, b = harmonic_coefficients(m)
    a_num, b_num = _pattern_harmonics(m)
    assert a == pytest.approx(a_num, abs=1e-5) and b == pytest.approx(b_num, abs=1e-5)
    if m == 1:
        assert a == pytest.approx(4 * np.sqrt(2) / (15 * np.pi), rel=1e-14)
        assert b == pytest.approx(16 * np.sqrt(2) / (15 * np.pi), rel=1e-14)


def test_the_n4_load_is_the_3d_models_quadrant_load(default_dot):
    """Work of the load on c = (R/a)^4 (1 - R/a) cos(4 theta): the axisymmetric f_4 . c against
    the 3-D model's -sum g_a c(X_a) (its half model counted twice; the radial equivalent's
    share, which must vanish, is checked too)."""
    from dotfe.solid3d.mesh import Mesh3DSpec, build_mesh
    from dotfe.solid3d.model import Solid3D
    design, material = default_dot.design, default_dot.material
    a, t = design.plate_radius, design.thickness
    fm = FourierModes(default_dot.model)
    R = fm.basis.doflocs[0]
    c = np.zeros(fm.basis.N)
    axial = fm.axial_dofs()
    c[axial] = (R[axial] / a) ** 4 * (1 - R[axial] / a)
    axisymmetric = harmonic_load(fm, material.remanence) @ c
    mesh = build_mesh(Mesh3DSpec(around=48, radial=10, through=3), a, t)
    X = mesh.X
    R3, th = np.hypot(X[:, 0], X[:, 1]), np.arctan2(X[:, 1], X[:, 0])
    field = (R3 / a) ** 4 * (1 - R3 / a) * np.cos(4 * th)
    work = {p: -2 * Solid3D(mesh, material, p).node_field_weight @ field
            for p in ("quadrant", "radial")}
    assert axisymmetric == pytest.approx(work["quadrant"], rel=1e-4)
    assert abs(work["radial"]) < 1e-4 * abs(work["quadrant"])


def test_only_harmonics_of_four_are_loaded(default_dot):
    fm = FourierModes(default_dot.model)
    with pytest.raises(ValueError, match="n = 4, 8, 12"):
        harmonic_load(fm, 0.1689, n=3)


def test_the_departure_per_thickness_grows_as_the_plate_thins_like_a_bent_plate(default_dot):
    """Halving t at the ON state in 0.1 T: the load scales as t; a membrane's n = 4 stiffness
    as t would make the departure per thickness twice as large, a bent plate's as t^3 eight
    times. Measured 6.6 on this coarse mesh: mostly bending, as the t^3 argument for thin
    plates (README) assumes."""
    from dotfe.fabrication import fabricate
    fm = FourierModes(default_dot.model)
    br = default_dot.material.remanence
    thick = largest_axial(fm, quadrant_response(fm, default_dot.u_on, 0.1, br))
    thin_design = DotDesign(thickness=0.5 * default_dot.design.thickness,
                            prestretch=default_dot.design.prestretch,
                            diameter=default_dot.design.diameter)
    thin = fabricate(thin_design, default_dot.material, MeshSpec(4, 2.0))   # as default_dot
    fm_thin = FourierModes(thin.model)
    ratio = ((largest_axial(fm_thin, quadrant_response(fm_thin, thin.u_on, 0.1, br))
              / thin_design.thickness) / (thick / default_dot.design.thickness))
    assert 4 < ratio < 8


def _cos4_amplitude(X, uz, radii, width):
    """The cos(4 theta) coefficient of uz on the mid-surface nodes X (n, 3) in rings of the
    given width around each radius (the O-grid's nodes lie on no exact circle inside: a local
    fit a0 + a1 dR + (b0 + b1 dR) cos 4theta + c cos 8theta per ring, b0 returned)."""
    mid = np.isclose(X[:, 2], 0.0)
    R, th = np.hypot(X[:, 0], X[:, 1]), np.arctan2(X[:, 1], X[:, 0])
    out = []
    for r0 in radii:
        sel = mid & (np.abs(R - r0) < width / 2)
        dr, c4 = R[sel] - r0, np.cos(4 * th[sel])
        A = np.column_stack([np.ones_like(dr), dr, c4, c4 * dr, np.cos(8 * th[sel])])
        out.append(np.linalg.lstsq(A, uz[sel], rcond=None)[0][2])
    return np.array(out)


@pytest.mark.long      # 25 s with PARDISO, 132 s with SuperLU (CI's): `make test-long`
def test_the_3d_quadrant_dot_departs_as_the_first_order_response():
    """The default design on a coarse 3-D mesh (32 x 6 x 2, untilted field of 100 mT pointing
    down on the bump): the quadrant state minus the radial-equivalent one, Fourier-analysed
    around rings on the mid-surface, against the first-order n = 4 response of the
    axisymmetric model with the same 2 elements through t. Measured: the 3-D 0.2-6.4 % above it
    at R = 0.45-0.65 mm, where it is largest (on 48 x 10 x 3 against the production mesh: 4-9 % from 100 to 500
    mT at this design, 4 % at 50 mT at t = 0.1 mm; dotfe/quadrant.py). A wrong harmonic (the
    sin 4theta coefficient halved, as a slip once had it) gives about half of it."""
    from dotfe.fabrication import fabricate
    from dotfe.loading import _tangent
    from dotfe.continuation import newton
    from dotfe.solid3d.mesh import Mesh3DSpec
    from dotfe.solid3d.protocol import fabricate3d
    from dotfe.solid3d.solver import newton as newton3d
    from dotfe.solid3d.writing import _field_path, field_direction
    from dotfe.design import Material
    design, material, field = DotDesign(), Material(), 0.1
    dot = fabricate3d(design, material, Mesh3DSpec(around=32, radial=6, through=2), "quadrant")
    uz = []
    for pattern in ("quadrant", "radial"):
        d = dot if pattern == "quadrant" else dot.with_remanence("radial")
        path = _field_path(d, field_direction(0.0, -1.0))
        uz.append(newton3d(path, d.u_on, field)[0][2::3])
    radii = np.array([0.45, 0.5, 0.55, 0.6, 0.65]) * 1e-3
    three_d = _cos4_amplitude(dot.mesh.X, uz[0] - uz[1], radii, 0.05e-3)

    fab = fabricate(design, material, MeshSpec(2, 1.0))
    problem = fab.clamped_problem(_tangent(fab.model, field_sign=-1.0))
    u, _ = newton(problem, fab.u_on, field)
    fm = FourierModes(fab.model)
    c = quadrant_response(fm, u, -field, material.remanence)
    axial = fm.basis.nodal_dofs[2]
    R, Z = fm.basis.doflocs[:, axial]
    mid = np.isclose(Z, np.median(np.unique(Z)))
    order = np.argsort(R[mid])
    first_order = np.interp(radii, R[mid][order], c[axial][mid][order])
    assert np.all(np.sign(three_d) == np.sign(first_order))
    assert np.abs(three_d / first_order - 1).max() < 0.1
