"""The effective field a dot feels and the crosstalk matrix of a line."""
import numpy as np
import pytest

from coils.config import CoilSystemConfig
from coils.effective import (crosstalk_matrix, effective_field, footprint_quadrature,
                             line_dot_positions)
from coils.field import AirCoreCoil
from coils.geometry import coil_properties

CONFIG = CoilSystemConfig()


@pytest.fixture(scope="module")
def coil():
    return AirCoreCoil.from_geometry(CONFIG.coil, coil_properties(CONFIG.coil).turns)


@pytest.mark.parametrize("weighting", ["slope", "area"])
def test_uniform_field_is_its_own_effective_field(weighting):
    """Weights sum to one, so a uniform B_z of 0.2 T gives B_eff = 0.2 T to rounding."""
    uniform = lambda rho, z, current: (0 * rho, 0 * rho + 0.2 * current)  # noqa: E731
    assert effective_field(uniform, [0.0, 3e-3], 0.3e-3, 0.725e-3, weighting) == \
        pytest.approx([0.2, 0.2], rel=1e-12)


def test_area_weighting_of_a_quadratic_field_is_exact():
    """B_z = c rho^2 averaged over a disc of radius a is c a^2 / 2 (exact for the quadrature)."""
    quad = lambda rho, z, current: (0 * rho, rho ** 2)  # noqa: E731
    a = 0.725e-3
    assert effective_field(quad, [0.0], 0.0, a, "area")[0] == pytest.approx(a * a / 2, rel=1e-10)


def test_slope_weight_vanishes_at_pole_and_clamp():
    """The slope weight J1(j11 R / a) is zero at R = 0 and R = a and positive between."""
    x, y, w = footprint_quadrature(1.0, "slope", n_radial=40, n_azimuth=4)
    r = np.hypot(x, y)
    assert np.all(w > 0)
    per_area = w / r  # the R dR factor removed
    assert per_area[np.argmin(r)] < 0.1 * per_area.max()
    assert per_area[np.argmax(r)] < 0.1 * per_area.max()


def test_crosstalk_matrix_is_symmetric_with_own_field_on_the_diagonal(coil):
    """Identical coils: K[i, j] = K[j, i]; the diagonal is the own-dot field everywhere;
    neighbours at 2.5 mm see the return flux, i.e. the opposite sign, under 1 % of it."""
    layout = CONFIG.layout.__class__(cells_per_line=3)
    matrix = crosstalk_matrix(coil.field, layout, CONFIG.coil.gap_to_dot, coil.coarse().field)
    assert np.allclose(matrix, matrix.T, rtol=0, atol=1e-15)
    own = matrix[0, 0]
    assert np.allclose(np.diag(matrix), own)
    xy = line_dot_positions(layout)
    d = np.hypot(*(xy - xy[0]).T)
    nearest = matrix[np.isclose(d, layout.dot_pitch), 0]
    assert own > 0 and np.all(nearest < 0) and np.all(np.abs(nearest) < 0.01 * own)


def test_own_dot_field_close_to_axis_value(coil):
    """Over a 1.45 mm footprint the field falls off from the axis: B_eff lies between the
    axis value and the value at the rim (a sanity bracket)."""
    plane = CONFIG.coil.gap_to_dot
    _, axis = coil.field(np.array([0.0]), np.array([plane]))
    _, rim = coil.field(np.array([0.725e-3]), np.array([plane]))
    own = effective_field(coil.field, [0.0], plane, 0.725e-3, "slope")[0]
    assert rim[0] < own < axis[0]
