"""Field of the air-core coil: the loop sums against closed forms and a direct Biot-Savart sum."""
import numpy as np
import pytest

from coils.config import CoilGeometry
from coils.field import (MU0, AirCoreCoil, biot_savart_polygon_field, loop_field,
                         loop_vector_potential, thick_solenoid_axial_field)
from coils.geometry import coil_properties

GEOMETRY = CoilGeometry()
TURNS = coil_properties(GEOMETRY).turns


def default_coil(**quadrature):
    return AirCoreCoil.from_geometry(GEOMETRY, TURNS, **quadrature)


def test_loop_on_axis_matches_closed_form():
    """B_z = mu0 I a^2 / (2 (a^2 + z^2)^1.5) on a loop's axis; exact to rounding (1e-12)."""
    a, z = 1e-3, np.array([0.0, 0.5e-3, 3e-3, -2e-3])
    _, b_z = loop_field(a, 0.0, np.zeros_like(z), z)
    assert np.allclose(b_z, MU0 * a * a / (2 * (a * a + z * z) ** 1.5), rtol=1e-12)


def test_loop_far_field_is_a_dipole():
    """At 200 loop radii the field is the dipole's to (a/r)^2 = 2.5e-5; 1e-4 asserted."""
    a, r = 1e-3, 0.2
    theta = np.array([0.3, 0.9, 1.4])
    rho, z = r * np.sin(theta), r * np.cos(theta)
    b_rho, b_z = loop_field(a, 0.0, rho, z)
    m = np.pi * a * a
    scale = MU0 * m / (4 * np.pi * r ** 3)
    dip_rho = scale * 3 * np.sin(theta) * np.cos(theta)
    dip_z = scale * (3 * np.cos(theta) ** 2 - 1)
    assert np.allclose(b_rho, dip_rho, rtol=1e-4)
    assert np.allclose(b_z, dip_z, rtol=1e-4)


def test_coil_on_axis_matches_thick_solenoid_closed_form():
    """Loop sum against the closed-form thick-solenoid axial field, inside and outside the
    coil, including the dot's plane; the issue asks < 0.5 %, the quadrature gives ~1e-7."""
    z = np.array([GEOMETRY.gap_to_dot, 1e-3, 0.0, -0.5e-3, -2e-3, -3.9e-3, -6e-3])
    _, b_z = default_coil().field(np.zeros_like(z), z)
    exact = thick_solenoid_axial_field(GEOMETRY.inner_radius, GEOMETRY.outer_radius,
                                       GEOMETRY.length, TURNS, z)
    assert np.max(np.abs(b_z / exact - 1)) < 5e-3
    assert np.max(np.abs(b_z / exact - 1)) < 1e-5  # what it really achieves


def test_coil_off_axis_matches_direct_biot_savart():
    """Same loops, drawn as 720-gon wires and summed by the straight-segment Biot-Savart law:
    agreement to 1e-4 of the local field (polygon error ~ (2 pi / 720)^2 / 6 after the area
    correction, below 1e-5)."""
    coil = default_coil(n_radial=3, n_axial=4)
    rho = np.array([0.4e-3, 1.0e-3, 1.5e-3, 2.5e-3, 0.2e-3])
    z = np.array([0.3e-3, 0.5e-3, -1.0e-3, 0.3e-3, -2.0e-3])
    b_rho, b_z = coil.field(rho, z)
    points = np.stack([rho, np.zeros_like(rho), z], axis=1)
    direct = biot_savart_polygon_field(coil.loop_radius, coil.loop_z, coil.loop_turns, points)
    magnitude = np.hypot(b_rho, b_z)
    assert np.max(np.abs(direct[:, 0] - b_rho) / magnitude) < 1e-4
    assert np.max(np.abs(direct[:, 2] - b_z) / magnitude) < 1e-4
    assert np.max(np.abs(direct[:, 1]) / magnitude) < 1e-9  # no azimuthal field


def test_quadrature_converged_at_dot_plane():
    """Doubling the loops changes the field over the dot plane by less than 1e-6 relative."""
    rho = np.linspace(0, 3e-3, 13)
    z = np.full_like(rho, GEOMETRY.gap_to_dot)
    coarse = np.hypot(*default_coil().field(rho, z))
    fine = np.hypot(*default_coil(n_radial=32, n_axial=96).field(rho, z))
    assert np.max(np.abs(coarse - fine) / np.max(fine)) < 1e-6


@pytest.mark.parametrize("point", [(0.5e-3, 0.4e-3), (1.6e-3, -1.0e-3)])
def test_field_is_the_curl_of_the_vector_potential(point):
    """B_rho = -dA/dz, B_z = (1/rho) d(rho A)/drho by central differences (h = 1 um):
    truncation ~ (h / 0.3 mm)^2, 1e-4 asserted."""
    coil, h = default_coil(), 1e-6
    rho, z = point
    b_rho, b_z = coil.field(np.array([rho]), np.array([z]))
    a = lambda r, zz: coil.vector_potential(np.array([r]), np.array([zz]))[0]  # noqa: E731
    d_az = (a(rho, z + h) - a(rho, z - h)) / (2 * h)
    d_rho_a = ((rho + h) * a(rho + h, z) - (rho - h) * a(rho - h, z)) / (2 * h)
    scale = np.hypot(b_rho[0], b_z[0])
    assert abs(-d_az - b_rho[0]) / scale < 1e-4
    assert abs(d_rho_a / rho - b_z[0]) / scale < 1e-4
