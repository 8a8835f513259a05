"""A line's dots: scatter reproducible with a seed, thresholds equal to the surface's."""
import numpy as np
import pytest

from cell.dots import DotArray, DynamicsConfig, ScatterConfig
from dotfe.design import DotDesign

DESIGN = DotDesign(thickness=0.25e-3, prestretch=0.16)


def _line(surface, seed, n=12, std=0.004e-3):
    return DotArray.scattered(surface, DESIGN, n, ScatterConfig(std, 0.002, seed), DynamicsConfig())


def test_scatter_is_reproducible_with_a_seed(small_surface):
    a, b, c = _line(small_surface, 7), _line(small_surface, 7), _line(small_surface, 8)
    assert np.array_equal(a.thickness, b.thickness)
    assert np.array_equal(a.critical_field(0.0), b.critical_field(0.0))
    assert not np.array_equal(a.thickness, c.thickness)
    # the thresholds scatter as the designs do
    assert np.ptp(a.critical_field(0.0)) > 0


def test_without_scatter_every_dot_is_the_surface_design(small_surface):
    line = DotArray.scattered(small_surface, DESIGN, 3, ScatterConfig(0.0, 0.0), DynamicsConfig())
    dot = small_surface.dot(0.25, 0.16)
    for p in (-0.5, -0.2, 0.0, 0.3):
        dp = p * dot.critical_pressure
        assert line.critical_field(dp) == pytest.approx([dot.critical_field(dp)] * 3, rel=1e-12)
        assert line.critical_field(dp, "off_to_on") == pytest.approx(
            [dot.critical_field(dp, "off_to_on")] * 3, rel=1e-12)
    assert line.blocking_force(0.0) == pytest.approx([dot.blocking_force(0.0)] * 3, rel=1e-12)


def test_pressure_alone_snaps_at_each_dots_own_critical_pressure(small_surface):
    line = _line(small_surface, 3)
    pcr = line.critical_pressure
    on = np.ones(len(line), bool)
    below = line.pressure_snaps(-0.99 * pcr, on)
    at = line.pressure_snaps(-1.0 * pcr, on)
    assert not below.any() and at.all()
    # a common chamber pressure between the weakest and the strongest dot snaps only some
    mid = -np.median(pcr)
    snapped = line.pressure_snaps(np.full(len(line), mid), on)
    assert snapped.any() and not snapped.all()
    assert np.array_equal(snapped, pcr <= -mid)


def test_a_design_outside_the_surface_is_a_clear_error(small_surface):
    far = DotDesign(thickness=0.5e-3, prestretch=0.16)
    with pytest.raises(ValueError, match="outside what the surface can answer"):
        DotArray.scattered(small_surface, far, 2, ScatterConfig(), DynamicsConfig())
