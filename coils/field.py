"""Magnetic field of an air-core coil from sums of exact current-loop fields.

A single circular loop of radius a at height z0 carrying current I has, at (rho, z), the field
(Simpson, Lane, Immer, Youngquist, "Simple analytic expressions for the magnetic field of a
circular current loop", NASA TM 2001-210037; Jackson, Classical Electrodynamics, 3rd ed., 5.5)

    alpha^2 = a^2 + rho^2 + dz^2 - 2 a rho,  beta^2 = a^2 + rho^2 + dz^2 + 2 a rho,
    m = k^2 = 1 - alpha^2 / beta^2,          C = mu0 I / pi,
    B_rho = C dz / (2 alpha^2 beta rho) [(a^2 + rho^2 + dz^2) E(m) - alpha^2 K(m)],
    B_z   = C      / (2 alpha^2 beta)     [(a^2 - rho^2 - dz^2) E(m) + alpha^2 K(m)],

with K, E the complete elliptic integrals of parameter m (scipy.special.ellipk, ellipe).
A thick coil of uniform current density is the integral of such loops over its winding
cross-section; that integral is done here by Gauss-Legendre quadrature, which converges
exponentially for any point outside the winding (the integrand is analytic there).
"""
import numpy as np
from scipy.special import ellipe, ellipk

# H/m, the exact pre-2019 value (the SI 2019 one differs by 5e-10 relative); the same number as
# dotfe.units.MU0, written here because coils imports nothing of dotfe (the layers)
MU0 = 4e-7 * np.pi

_AXIS = 1e-12       # m: points closer to the axis than this are treated as on it


def loop_field(a, z0, rho, z, current=1.0):
    """(B_rho, B_z) in tesla of loop(s) of radius ``a`` at height ``z0`` at points (rho, z).
    All arguments broadcast against each other."""
    a, z0, rho, z = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, z0, rho, z)))
    dz = z - z0
    s = a * a + rho * rho + dz * dz
    alpha2 = s - 2.0 * a * rho
    beta2 = s + 2.0 * a * rho
    beta = np.sqrt(beta2)
    m = 1.0 - alpha2 / beta2
    k_m, e_m = ellipk(m), ellipe(m)
    c = MU0 * current / np.pi
    b_z = c / (2.0 * alpha2 * beta) * ((a * a - rho * rho - dz * dz) * e_m + alpha2 * k_m)
    off_axis = rho > _AXIS
    safe_rho = np.where(off_axis, rho, 1.0)
    b_rho = np.where(off_axis,
                     c * dz / (2.0 * alpha2 * beta * safe_rho) * (s * e_m - alpha2 * k_m), 0.0)
    return b_rho, b_z


def loop_vector_potential(a, z0, rho, z, current=1.0):
    """A_phi (T m) of loop(s) of radius ``a`` at height ``z0`` (Jackson 5.37):
    A = mu0 I / (pi k) sqrt(a / rho) [(1 - m/2) K(m) - E(m)], m = 4 a rho / ((a + rho)^2 + dz^2)."""
    a, z0, rho, z = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, z0, rho, z)))
    rho = np.maximum(rho, _AXIS)
    m = 4.0 * a * rho / ((a + rho) ** 2 + (z - z0) ** 2)
    k = np.sqrt(m)
    return MU0 * current / (np.pi * k) * np.sqrt(a / rho) * ((1 - m / 2) * ellipk(m) - ellipe(m))


def coaxial_mutual_inductance(a, b, d):
    """Mutual inductance (H) of coaxial loops of radii a, b a distance d apart (Maxwell):
    M = mu0 sqrt(a b) [(2 - m) K(m) - 2 E(m)] / sqrt(m), m = 4 a b / ((a + b)^2 + d^2)."""
    m = 4.0 * a * b / ((a + b) ** 2 + d * d)
    return MU0 * np.sqrt(a * b) * ((2.0 - m) * ellipk(m) - 2.0 * ellipe(m)) / np.sqrt(m)


def gauss_nodes(lo, hi, n):
    """Gauss-Legendre nodes and weights on [lo, hi]."""
    x, w = np.polynomial.legendre.leggauss(n)
    half = 0.5 * (hi - lo)
    return lo + half * (x + 1.0), half * w


class AirCoreCoil:
    """A thick solenoid of uniform current density: turns ``n_turns`` fill
    inner_radius <= r <= outer_radius, -length <= z <= 0 (top face at z = 0).

    ``n_radial`` x ``n_axial`` Gauss-Legendre loops stand for the winding; the defaults give
    better than 1e-6 relative accuracy for points 0.1 mm or more outside the winding of the
    default coil (tests/test_coils_field.py checks convergence)."""

    def __init__(self, inner_radius, outer_radius, length, n_turns, n_radial=16, n_axial=48):
        if not 0 < inner_radius < outer_radius:
            raise ValueError("inner_radius: must be positive and below outer_radius")
        if length <= 0 or n_turns < 1:
            raise ValueError("length: must be positive (and n_turns at least 1)")
        self.inner_radius, self.outer_radius = float(inner_radius), float(outer_radius)
        self.length, self.n_turns = float(length), int(n_turns)
        r, wr = gauss_nodes(inner_radius, outer_radius, n_radial)
        z, wz = gauss_nodes(-length, 0.0, n_axial)
        density = n_turns / ((outer_radius - inner_radius) * length)  # turns per m^2
        rr, zz = np.meshgrid(r, z, indexing="ij")
        self.loop_radius = rr.ravel()
        self.loop_z = zz.ravel()
        self.loop_turns = (np.outer(wr, wz) * density).ravel()  # turns each loop stands for

    @classmethod
    def from_geometry(cls, geometry, n_turns, **quadrature):
        return cls(geometry.inner_radius, geometry.outer_radius, geometry.length, n_turns,
                   **quadrature)

    def coarse(self, n_radial=8, n_axial=16):
        """The same coil with fewer loops: exact to about 1e-6 for points a millimetre or so
        outside the winding (the neighbours' footprints), at a twelfth of the cost."""
        return AirCoreCoil(self.inner_radius, self.outer_radius, self.length, self.n_turns,
                           n_radial, n_axial)

    def field(self, rho, z, current=1.0, chunk=4096):
        """(B_rho, B_z) in T at points (rho, z) (any matching shapes) for ``current`` A."""
        rho, z = np.broadcast_arrays(np.asarray(rho, float), np.asarray(z, float))
        flat_rho, flat_z = rho.ravel(), z.ravel()
        b_rho, b_z = np.empty_like(flat_rho), np.empty_like(flat_z)
        for start in range(0, flat_rho.size, chunk):  # bounded memory: chunk x loops
            sl = slice(start, start + chunk)
            br, bz = loop_field(self.loop_radius[None, :], self.loop_z[None, :],
                                flat_rho[sl, None], flat_z[sl, None])
            b_rho[sl] = br @ self.loop_turns * current
            b_z[sl] = bz @ self.loop_turns * current
        return b_rho.reshape(rho.shape), b_z.reshape(rho.shape)

    def vector_potential(self, rho, z, current=1.0):
        """A_phi in T m at points (rho, z)."""
        rho, z = np.broadcast_arrays(np.asarray(rho, float), np.asarray(z, float))
        a = loop_vector_potential(self.loop_radius[None, :], self.loop_z[None, :],
                                  rho.ravel()[:, None], z.ravel()[:, None])
        return (a @ self.loop_turns * current).reshape(rho.shape)


def thick_solenoid_axial_field(inner_radius, outer_radius, length, n_turns, z, current=1.0):
    """Closed-form B_z (T) on the axis of a thick solenoid of uniform current density
    (Montgomery, Solenoid Magnet Design, 1969, eq. 1-8; integrating the loop's axial field
    over r and z): with J = N I / ((r2 - r1) L) and u = z - z_end,
    B = mu0 J / 2 [u ln((r2 + sqrt(r2^2 + u^2)) / (r1 + sqrt(r1^2 + u^2)))] between the ends."""
    r1, r2 = inner_radius, outer_radius
    j = n_turns * current / ((r2 - r1) * length)
    z = np.asarray(z, dtype=float)

    def end_term(u):
        return u * np.log((r2 + np.hypot(r2, u)) / (r1 + np.hypot(r1, u)))

    return 0.5 * MU0 * j * (end_term(z + length) - end_term(z))


def biot_savart_polygon_field(loop_radius, loop_z, loop_turns, points, segments=720):
    """B (T, shape (P, 3)) at Cartesian ``points`` (P, 3) from every loop drawn as a closed
    polygon of straight segments, each by the exact straight-segment Biot-Savart law
    B = mu0 I / (4 pi) (l x r1) (|r1| + |r2|) / (|r1| |r2| (|r1| |r2| + r1 . r2)).
    A check of ``loop_field`` that shares none of its mathematics; the vertex radius is set so
    the polygon's area equals the circle's (first-order error in 1/segments^2 cancels)."""
    points = np.asarray(points, dtype=float)
    phi = np.linspace(0.0, 2.0 * np.pi, segments + 1)
    area_factor = np.sqrt(2.0 * np.pi / (segments * np.sin(2.0 * np.pi / segments)))
    out = np.zeros_like(points)
    for a, z0, w in zip(loop_radius, loop_z, loop_turns):
        ra = a * area_factor
        verts = np.stack([ra * np.cos(phi), ra * np.sin(phi), np.full_like(phi, z0)], axis=1)
        start, end = verts[:-1], verts[1:]
        r1 = points[:, None, :] - start[None]
        r2 = points[:, None, :] - end[None]
        n1, n2 = np.linalg.norm(r1, axis=2), np.linalg.norm(r2, axis=2)
        cross = np.cross(end - start, r1)
        factor = (n1 + n2) / (n1 * n2 * (n1 * n2 + np.einsum("psk,psk->ps", r1, r2)))
        out += w * MU0 / (4 * np.pi) * np.einsum("psk,ps->pk", cross, factor)
    return out
