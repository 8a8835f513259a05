"""Mesh convergence of the production mesh (slow: `make test` runs it; plain pytest and
`make test-fast` skip it, by the `-m 'not slow'` in pyproject.toml).

The production mesh (6 P2 elements through t, aspect ratio 1) against its refinement (every
element split in two both ways: 12 through t), at the default design t = 0.2 mm, lambda = 0.15.
Measured on this machine (closing note of issue 2): h changes 0.06 %, B_c 1.5 %, F 0.35 %,
under the issue's 2 %. (With 4 through t, B_c changed 2.2 % on refining: why the production
mesh has 6.)

Two levels understate the error where convergence is slow, and through t it is: the fold
with 4 / 6 / 8 / 12 elements is 701.9 / 691.9 / 686.8 / 681.5 mT and the first Fourier onset
568.0 / 550.75 / 543.8 / 538.2 mT (2026-12-20), which a three-point Richardson fit puts at
669.3 (order 0.9) and 532.4 mT (order 1.7): the production mesh is 3.4 % above both limits
(README, "Through the thickness"). This test holds the two-level bound.
"""
import pytest

from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import fabricate
from dotfe.loading import critical_load
from dotfe.reading import blocking_force


def _numbers(spec):
    fab = fabricate(DotDesign(thickness=0.2e-3), Material(), spec)
    return (fab.heights()[0], critical_load(fab, fab.u_on, "field").critical_load,
            blocking_force(fab, fab.u_on).blocking_force)


@pytest.mark.slow
def test_production_mesh_is_converged():
    h0, b0, f0 = _numbers(MeshSpec())
    h1, b1, f1 = _numbers(MeshSpec().refined())
    assert h0 == pytest.approx(h1, rel=0.02)
    assert f0 == pytest.approx(f1, rel=0.02)
    assert b0 == pytest.approx(b1, rel=0.02)
    assert b0 > b1                              # coarse meshes are too stiff: B_c falls on refining
