"""Self-inductance of a thick air-core coil from the exact mutual inductance of its loops.

For a winding of uniform current density, L = N^2 <M>, the mean of the coaxial mutual
inductance M(r1, r2, z1 - z2) over all pairs of points of the winding cross-section. The z
double integral folds into one over the separation u: int int f(z1 - z2) = 2 int_0^L (L - u) f(u)
du. M has a logarithmic singularity where the two points meet; the u integral is done on
panels that shrink geometrically towards u = 0, and the r integrals on two different
Gauss-Legendre sets so that no pair of radii coincides. What remains is a mild
(r1 - r2)^2 log|r1 - r2| kink that the Gauss sums integrate to better than 0.1 % (the test
checks this by doubling the points)."""
import numpy as np

from coils.field import coaxial_mutual_inductance, gauss_nodes


def _separation_nodes(length, levels=30, per_panel=8):
    """Nodes and weights on [0, length] on panels [L 2^-(k+1), L 2^-k], k < levels, plus the
    last [0, L 2^-levels]."""
    edges = np.concatenate([[0.0], length * 0.5 ** np.arange(levels, -1, -1)])
    nodes, weights = zip(*(gauss_nodes(lo, hi, per_panel) for lo, hi in zip(edges, edges[1:])))
    return np.concatenate(nodes), np.concatenate(weights)


def air_core_inductance(inner_radius, outer_radius, length, n_turns, n_radial=24):
    """L (H) of a thick solenoid of ``n_turns`` uniformly spread over its cross-section."""
    r1, w1 = gauss_nodes(inner_radius, outer_radius, n_radial)
    r2, w2 = gauss_nodes(inner_radius, outer_radius, n_radial + 1)
    u, wu = _separation_nodes(length)
    m = coaxial_mutual_inductance(r1[:, None, None], r2[None, :, None], u[None, None, :])
    folded = m @ (2.0 * (length - u) * wu)           # int int dz1 dz2 M, per radius pair
    mean_m = w1 @ folded @ w2 / ((outer_radius - inner_radius) * length) ** 2
    return n_turns ** 2 * mean_m
