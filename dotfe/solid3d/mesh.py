"""A structured mesh of the plate in 3-D: an O-grid disk of 27-node (triquadratic) hexahedra.

The disk of radius a is a central square of half-width ``core`` a (m x m cells) and four ring
blocks (m cells along the square's side, n_r out to the circle), each a linear blend between a
side of the square and a quarter of the circle: no element is degenerate at the axis, and the
x and y axes are grid lines (m even), so the quadrant remanence is constant on every element
and the half model y >= 0 is cut along element faces. The disk is extruded through the
thickness, n_t quadratic elements. All 27 nodes of a hex lie on the blend (the outer faces are
curved, isoparametric). Nodes are numbered layer by layer: node = layer * n_2d + p.

The reference imperfection lifts the whole section by w0 (1 + cos(pi R / a)) / 2, the shape of
the axisymmetric model (``dotfe.mesh.imperfection_shape``, copied here: that module's internals
belong to the axisymmetric solver).
"""
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree


@dataclass(frozen=True)
class Mesh3DSpec:
    """Cells of the O-grid: ``around`` = 4 m cells on the full circle (m even), ``radial`` cells
    in the ring, ``through`` quadratic cells through t; ``core`` is the square's half-width / a."""
    around: int = 32
    radial: int = 8
    through: int = 2
    core: float = 0.5
    half: bool = True
    imperfection_ratio: float = 0.01   # out-of-plane perturbation / t (paper section 5.2)

    def __post_init__(self):
        if not (isinstance(self.around, int) and self.around >= 8 and self.around % 8 == 0):
            raise ValueError(f"around must be a multiple of 8 (m = around / 4 even), got {self.around!r}")
        for name in ("radial", "through"):
            if not (isinstance(getattr(self, name), int) and getattr(self, name) >= 1):
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)!r}")
        if not 0.2 <= self.core <= 0.65:
            raise ValueError(f"core must lie in [0.2, 0.65] (square inside the circle), got {self.core!r}")


@dataclass
class Mesh3D:
    X: np.ndarray           # (n, 3) reference node coordinates (with the imperfection)
    X_flat: np.ndarray      # (n, 3) the same, flat plate
    elements: np.ndarray    # (ne, 27) node indices, tensor order (i fastest, then j, then k)
    quadrant: np.ndarray    # (ne, 2) sign of x and y of each element's centre
    radius: float
    thickness: float
    half: bool

    @property
    def nnodes(self):
        return len(self.X)

    @property
    def ndofs(self):
        return 3 * len(self.X)

    def _near(self, values, target, scale):
        return np.nonzero(np.abs(values - target) < 1e-6 * scale)[0]

    def edge_nodes(self):
        """Nodes on the edge face R = a (all Z)."""
        R = np.hypot(self.X_flat[:, 0], self.X_flat[:, 1])
        return self._near(R, self.radius, self.radius)

    def symmetry_nodes(self):
        """Nodes on the plane y = 0 (the half model's mirror plane)."""
        return self._near(self.X_flat[:, 1], 0.0, self.radius)

    def face_nodes(self, face):
        z = {"top": 0.5, "bottom": -0.5, "mid": 0.0}[face] * self.thickness
        return self._near(self.X_flat[:, 2], z, self.thickness)

    def pole(self, face="mid"):
        """The node on the axis at the given face."""
        on_axis = np.hypot(self.X_flat[:, 0], self.X_flat[:, 1]) < 1e-6 * self.radius
        z = {"top": 0.5, "bottom": -0.5, "mid": 0.0}[face] * self.thickness
        idx = np.nonzero(on_axis)[0]
        return int(idx[np.argmin(np.abs(self.X_flat[idx, 2] - z))])


def _core_block(m, s):
    xi = np.linspace(-1.0, 1.0, 2 * m + 1)
    x, y = np.meshgrid(s * xi, s * xi, indexing="ij")
    return np.stack([x, y], axis=-1)


def _ring_block(m, nr, s, a, quarter):
    """Side x = s of the square blended to the arc |phi| <= 45 deg, rotated by quarter * 90 deg."""
    eta = np.linspace(-1.0, 1.0, 2 * m + 1)
    rho = np.linspace(0.0, 1.0, 2 * nr + 1)
    inner = np.stack([np.full_like(eta, s), s * eta], axis=-1)
    outer = a * np.stack([np.cos(eta * np.pi / 4), np.sin(eta * np.pi / 4)], axis=-1)
    pts = (1 - rho[:, None, None]) * inner[None] + rho[:, None, None] * outer[None]   # (rho, eta, 2)
    c, sn = np.cos(quarter * np.pi / 2), np.sin(quarter * np.pi / 2)
    rot = np.array([[c, -sn], [sn, c]])
    return pts @ rot.T


def _quads(block, offset):
    """9-node quads (tensor order) of a (2p+1, 2q+1) block of points numbered from offset."""
    n1, n2 = block.shape[0], block.shape[1]
    ids = offset + np.arange(n1 * n2).reshape(n1, n2)
    quads = []
    for i in range(0, n1 - 1, 2):
        for j in range(0, n2 - 1, 2):
            quads.append(ids[i:i + 3, j:j + 3].T.ravel())   # local i (first axis) fastest
    return quads


def disk_quads(spec, a):
    """2-D O-grid of the full disk: points (n, 2) and 9-node quads (nq, 9), counter-clockwise."""
    m = spec.around // 4
    s = spec.core * a
    blocks = [_core_block(m, s)] + [_ring_block(m, spec.radial, s, a, k) for k in range(4)]
    points, quads, offset = [], [], 0
    for b in blocks:
        points.append(b.reshape(-1, 2))
        quads += _quads(b, offset)
        offset += b.shape[0] * b.shape[1]
    points = np.concatenate(points)
    quads = np.array(quads)
    # merge the blocks' shared points
    tree = cKDTree(points)
    pairs = tree.query_pairs(1e-9 * a, output_type="ndarray")
    rep = np.arange(len(points))
    for i, j in sorted(map(tuple, np.sort(pairs, axis=1)), key=lambda p: p[1]):
        rep[j] = rep[i]
    rep = rep[rep]
    used, new = np.unique(rep, return_inverse=True)
    points, quads = points[used], new[quads]
    # orientation: positive area from the corner nodes (0, 2, 8, 6)
    p = points[quads[:, [0, 2, 8, 6]]]
    d1, d2 = p[:, 2] - p[:, 0], p[:, 3] - p[:, 1]
    flip = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0] < 0
    quads[flip] = quads[flip].reshape(-1, 3, 3)[:, :, ::-1].reshape(-1, 9)
    return points, quads


def imperfection_shape(R, plate_radius):
    """Unit bump, 1 at the pole and 0 with zero slope at the edge (as ``dotfe.mesh``)."""
    return 0.5 * (1.0 + np.cos(np.pi * R / plate_radius))


def build_mesh(spec, plate_radius, thickness, imperfection=0.0):
    """The plate (half y >= 0 if ``spec.half``) as 27-node hexes; ``imperfection`` in m."""
    a, t = plate_radius, thickness
    pts, quads = disk_quads(spec, a)
    if spec.half:
        keep_q = np.all(pts[quads, 1] > -1e-9 * a, axis=1)
        quads = quads[keep_q]
        used, new = np.unique(quads, return_inverse=True)
        pts, quads = pts[used], new.reshape(quads.shape)
    n2 = len(pts)
    nl = 2 * spec.through + 1
    z = np.linspace(-t / 2, t / 2, nl)
    X = np.column_stack([np.tile(pts, (nl, 1)), np.repeat(z, n2)])
    elements = []
    for k in range(0, nl - 1, 2):
        layers = [quads + (k + d) * n2 for d in range(3)]
        elements.append(np.concatenate(layers, axis=1))
    elements = np.concatenate(elements)
    centre = pts[quads].mean(axis=1)
    quadrant = np.tile(np.sign(np.where(np.abs(centre) < 1e-9 * a, 1.0, centre)), (spec.through, 1))
    X_imp = X.copy()
    X_imp[:, 2] += imperfection * imperfection_shape(np.hypot(X[:, 0], X[:, 1]), a)
    return Mesh3D(X_imp, X, elements, quadrant, a, t, spec.half)
