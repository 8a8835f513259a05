"""The paper's protocol in 3-D (issue 16, stages 2 and 3): fabrication and the tilted field.

Against the axisymmetric model (radial-equivalent remanence: the same load for an
axisymmetric state), against exact symmetries (ON and OFF mirror images; the half model and
the full one), and against the axisymmetric fold. Fast tests on the coarsest O-grid (16 cells
around, 3 in the ring, 1 quadratic cell through t: 1,323 unknowns, seconds); the production
comparisons are marked slow.
"""
import numpy as np
import pytest

from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.solid3d.indenter import blocking_force
from dotfe.solid3d.mesh import Mesh3DSpec
from dotfe.solid3d.protocol import fabricate3d, mirror_state
from dotfe.solid3d.suction import critical_pressure, pressurize
from dotfe.solid3d.writing import field_path, field_ramp

DESIGN = DotDesign(thickness=0.2e-3, prestretch=0.15)
COARSE = Mesh3DSpec(16, 3, 1)
PRODUCTION = Mesh3DSpec(48, 10, 3)


@pytest.fixture(scope="module")
def coarse_dot():
    return fabricate3d(DESIGN, Material(), COARSE, "radial")


@pytest.fixture(scope="module")
def axisymmetric():
    """The axisymmetric model's fabricated dot on its production mesh (dotfe.fabrication)."""
    from dotfe.fabrication import fabricate
    return fabricate(DESIGN, Material(), MeshSpec())


def test_off_state_is_the_exact_mirror_of_on(coarse_dot):
    """The mesh maps onto itself under Z -> -Z, so the mirrored bump is an equilibrium of the
    same discrete system: its residual is as small as the converged bump's (no iteration)."""
    dot = coarse_dot
    scale = Material().youngs_modulus * DESIGN.thickness ** 2
    r_on, _ = dot.model.residual(dot.u_on, dot.fixed, with_tangent=False)
    r_off, _ = dot.model.residual(mirror_state(dot.mesh, dot.spec, dot.u_on), dot.fixed,
                                  with_tangent=False)
    assert np.max(np.abs(r_off)) < 1e-6 * scale
    assert np.max(np.abs(r_off)) < 10 * np.max(np.abs(r_on)) + 1e-12 * scale


def test_coarse_fabricated_height_near_the_axisymmetric_one(coarse_dot, axisymmetric):
    """One quadratic cell through t and 16 around: the mid-surface pole rise within 5 % of
    the axisymmetric production value (measured +4.4 %; 2 cells through t: -1.4 %; the
    production 3-D mesh: -0.6 %, ``test_production_fabricated_height_within_2_percent``)."""
    h3, _ = coarse_dot.heights()
    h2, _ = axisymmetric.heights()
    assert h3 == pytest.approx(h2, rel=0.05)


def test_ramp_and_arclength_find_the_same_first_limit_point(coarse_dot):
    """Two independent readings of the first fold of the writing path on the coarse mesh
    (radial remanence, 1 deg): the ramp's largest stable field (steps of 50 mT bisected to
    1 mT, so at most 1 mT below the fold) and the arclength path's limit point (a parabola
    through three points) agree to 1.5 mT. On this mesh
    that first fold is local (the flattened cap: the dot stays ON) and the ramp goes on to the
    snap, at a higher field, that ends in the dimple."""
    arc = field_path(coarse_dot, coarse_dot.u_on, tilt_deg=1.0, keep_states=False)
    ramp = field_ramp(coarse_dot, coarse_dot.u_on, tilt_deg=1.0, step=0.05, resolution=1e-3,
                      keep_states=False)
    assert ramp.jumps[0][0] == pytest.approx(arc.critical_field, abs=1.5e-3)
    assert ramp.snapped and ramp.pole_after < -0.5 * coarse_dot.heights()[0]
    assert ramp.critical_field > ramp.jumps[0][0]
    assert np.all(np.diff(ramp.fields) > 0) and np.all(np.diff(ramp.pole) < 0)


@pytest.fixture(scope="module")
def half_and_full():
    """The coarse quadrant dot on the half model (y = 0 mirror) and on the full disk (6 and
    19 CPU s)."""
    return (fabricate3d(DESIGN, Material(), COARSE, "quadrant"),
            fabricate3d(DESIGN, Material(), Mesh3DSpec(16, 3, 1, half=False), "quadrant"))


@pytest.mark.slow
def test_half_and_full_models_agree(half_and_full):
    """The y = 0 mirror is a symmetry of the quadrant remanence, of a field tilted in the x-z
    plane, of the chamber pressure and of the centred indenter, so the half model is exact.
    On the coarse mesh both give the same fabricated height (to the solver tolerance, 1e-5),
    the same first jump of the field ramp at 1 deg tilt (the same bisection steps, to 1 uT),
    the same state under a suction of 50 kPa (its pole to 1e-6: the pressure on the
    mirror-plane nodes' half shares of the face) and the same force along the first 0.12 mm of
    the indentation (1e-6: the half model's doubled force and its mirror-plane nodes' half
    shares), past which the whole paths are compared in ``..._along_whole_paths`` (long: 95
    CPU s more). No field acts on the pressure and the indenter, so the remanence does not
    enter them and one pair of dots serves all four."""
    half, full = half_and_full
    assert full.heights()[0] == pytest.approx(half.heights()[0], rel=1e-5)
    b = [field_ramp(d, d.u_on, 1.0, keep_states=False, max_jumps=1).jumps for d in (half, full)]
    assert [j[0] for j in b[1]] == pytest.approx([j[0] for j in b[0]], abs=1e-6)
    pole = [d.pole_deflection(pressurize(d, d.u_on, -50e3)) for d in (half, full)]
    assert pole[1] == pytest.approx(pole[0], rel=1e-6)
    f = [blocking_force(d, d.u_on, max_travel_ratio=0.6) for d in (half, full)]
    assert len(f[0].force) > 5 and f[1].travel == pytest.approx(f[0].travel, abs=1e-12)
    assert f[1].force == pytest.approx(f[0].force, rel=1e-6)


@pytest.mark.long
def test_half_and_full_models_agree_along_whole_paths(half_and_full):
    """As ``test_half_and_full_models_agree``, along the whole paths: every jump of the field
    ramp (to 1 uT), the same P_cr to the bracket (two widths of 50 Pa, where Newton at the
    singular point may decide a probe differently; the full disk has the sin mode of each n
    the half lacks, with the same load) and the same blocking force (1e-6)."""
    half, full = half_and_full
    b_half = field_ramp(half, half.u_on, 1.0, keep_states=False).jumps
    b_full = field_ramp(full, full.u_on, 1.0, keep_states=False).jumps
    assert [j[0] for j in b_full] == pytest.approx([j[0] for j in b_half], abs=1e-6)
    p = [critical_pressure(d, d.u_on, fold=False, keep_states=False).critical_pressure
         for d in (half, full)]
    assert p[1] == pytest.approx(p[0], abs=2 * 50.0)
    f = [blocking_force(d, d.u_on).blocking_force for d in (half, full)]
    assert f[1] == pytest.approx(f[0], rel=1e-6)


@pytest.mark.long
def test_production_fabricated_height_within_2_percent(axisymmetric):
    """Issue 16's validation: the fabricated h at t = 0.2 mm, lambda = 0.15 within 2 % of the
    axisymmetric model's on the production meshes of both (measured -0.6 % mid-surface and
    top: 0.4474 and 0.4193 mm against 0.4502 and 0.4219 mm)."""
    dot = fabricate3d(DESIGN, Material(), PRODUCTION, "radial")
    for h3, h2 in zip(dot.heights(), axisymmetric.heights()):
        assert h3 == pytest.approx(h2, rel=0.02)
