"""The field a dot feels, and the crosstalk of a line of coils.

Why B_z, and with which weight. The hard-magnetic energy of the shell in an applied field B^a
is W = -(1/mu0) int (F B^r) . B^a dV (Zhao et al., JMPS 124, 2019). For the axisymmetric part
of the remanence, radial and pointing inwards, F B^r = -B^r lambda_R t, with t the unit
meridian tangent and lambda_R the meridional stretch, and lambda_R t dR = (dr, dz) along the
meridian. So the axial part of the work is (B^r h / mu0) int B_z(R) z'(R) 2 pi R dR (h the
shell's thickness), and the radial part, (B^r h / mu0) int B_R dr, is the same for the bump and
for its mirror image, the dimple, so it does not bias the snap between them. The equivalent
uniform field, the one doing the same work on the snap, is therefore

    B_eff = int B_z(R) w(R) R dR dphi / int w(R) R dR dphi,   w(R) = |z'(R)|,

B_z weighted by the slope of the shell over its footprint. For the slope we take the first
axisymmetric buckling mode of a clamped circular plate, z ~ J0(j11 R / a) - J0(j11), whose slope
is ~ J1(j11 R / a), j11 = 3.8317 the first zero of J1 (Timoshenko and Gere, Theory of Elastic
Stability, 2nd ed., sec. 9.4): zero at the pole and at the clamp, largest at R = 0.48 a. This is
``weighting="slope"``; ``weighting="area"`` is the plain mean over the disc, for comparison.

What it neglects: the net force and torque that a field gradient puts on the magnetized shell
(a uniform field exerts none); the variation of B over the shell's height (B is taken on the
dot's base plane, halfway between the bump and the dimple); B_R, whose work differs between the
two states only through that height variation; the true snap-through shape (the mode shape
stands in for it); the shell's own demagnetizing field; and, for a neighbour's coil, the
non-axisymmetric part of its field over the footprint, which does no work on an axisymmetric
snap (the weighted disc average keeps exactly the axisymmetric part).
"""
import numpy as np
from scipy.special import j1, jn_zeros

from coils.config import DOTS_PER_CELL
from coils.field import gauss_nodes

J11 = float(jn_zeros(1, 1)[0])  # 3.8317, first zero of J1


def footprint_quadrature(dot_radius, weighting="slope", n_radial=12, n_azimuth=32):
    """Points (x, y) relative to the dot centre and weights summing to 1 that turn an
    average over the footprint into a sum, for the given ``weighting``."""
    if weighting not in ("slope", "area"):
        raise ValueError(f"weighting: must be 'slope' or 'area', got {weighting!r}")
    r, wr = gauss_nodes(0.0, dot_radius, n_radial)
    radial = wr * r * (j1(J11 * r / dot_radius) if weighting == "slope" else 1.0)
    phi = 2.0 * np.pi * (np.arange(n_azimuth) + 0.5) / n_azimuth  # periodic: trapezoid rule
    x = (r[:, None] * np.cos(phi)[None, :]).ravel()
    y = (r[:, None] * np.sin(phi)[None, :]).ravel()
    w = np.repeat(radial, n_azimuth)
    return x, y, w / w.sum()


def effective_field(coil_field, distance, plane_z, dot_radius, weighting="slope",
                    current=1.0):
    """B_eff (T) at dots whose centres lie ``distance`` (m, array) from the coil's axis, on
    the plane z = ``plane_z``. ``coil_field(rho, z, current)`` returns (B_rho, B_z), as
    ``AirCoreCoil.field`` does; any axisymmetric field model with that call works."""
    distance = np.atleast_1d(np.asarray(distance, dtype=float))
    x, y, w = footprint_quadrature(dot_radius, weighting)
    rho = np.hypot(distance[:, None] + x[None, :], y[None, :])
    _, b_z = coil_field(rho, np.full_like(rho, plane_z), current)
    return b_z @ w


def line_dot_positions(layout):
    """(x, y) in m of every dot of a line, in cell order and braille dot order 1..6 within a
    cell (dots 1-3 the left column from the top, 4-6 the right)."""
    positions = []
    for cell in range(layout.cells_per_line):
        for column in range(2):
            for row in range(3):
                positions.append((cell * layout.cell_pitch + column * layout.dot_pitch,
                                  -row * layout.dot_pitch))
    return np.array(positions)


def crosstalk_matrix(coil_field, layout, plane_z, far_field=None):
    """K (T/A, n x n) with K[i, j] the effective field at dot i per ampere in coil j of one
    line; positive is up (+z, the direction that sets a dot) for a positive current. The
    diagonal is the own-dot field. Each distinct centre distance is evaluated once, the
    others with ``far_field`` if given (a cheaper model of the same coil: the footprint of
    another dot is far from the winding, where a coarse loop quadrature is exact enough)."""
    xy = line_dot_positions(layout)
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    keys = np.round(d, 9)  # nm: positions are sums of pitches, equal distances match exactly
    unique, inverse = np.unique(keys, return_inverse=True)
    radius = 0.5 * layout.dot_diameter
    values = np.empty_like(unique)
    values[0] = effective_field(coil_field, unique[:1], plane_z, radius, layout.weighting)[0]
    values[1:] = effective_field(far_field or coil_field, unique[1:], plane_z, radius,
                                 layout.weighting)
    return values[inverse].reshape(d.shape)


def neighbour_summary(matrix, layout):
    """Own-dot field and the field at the nearest neighbours, per ampere, for dot 1 of the
    middle cell (the one with the most neighbours): a plain dict with SI values."""
    cell = layout.cells_per_line // 2
    i = DOTS_PER_CELL * cell          # dot 1 of that cell
    xy = line_dot_positions(layout)
    d = np.hypot(*(xy - xy[i]).T)
    order = np.argsort(d)
    return {"own_T_per_A": float(matrix[i, i]),
            "neighbours": [(float(d[j]), float(matrix[j, i])) for j in order[1:6]]}
