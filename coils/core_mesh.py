"""The core model's mesh: quadratic triangles on a tensor grid in (r, z) whose lines follow
the coil, core and dot-plane edges and grow geometrically outwards, to a far boundary
RADIUS_FACTOR coil lengths away (the dipole field there is ~1e-4 of the near field); and
point evaluation on it, which the grid makes a lookup."""
import numpy as np
from scipy.sparse import coo_matrix
from skfem import MeshTri

RADIUS_FACTOR = 8.0


def _graded(breaks, fine, far, growth=1.25):
    """Sorted coordinates: spacing ``fine`` between ``breaks``, growing to ``far``."""
    pts = []
    for lo, hi in zip(breaks, breaks[1:]):
        n = max(2, int(np.ceil((hi - lo) / fine)))
        pts.append(np.linspace(lo, hi, n + 1)[:-1])
    pts.append([breaks[-1]])
    x, step = breaks[-1], fine
    while x < far:
        step *= growth
        x += step
        pts.append([x])
    return np.concatenate(pts)


def core_mesh(config, fine=50e-6):
    g, c = config.coil, config.core
    far = RADIUS_FACTOR * max(g.length, g.outer_radius)
    r_breaks = sorted({0.0, c.radius, g.inner_radius, g.outer_radius,
                       g.outer_radius + 2.5e-3})
    r = _graded(r_breaks, fine, far)
    top = [0.0, g.gap_to_dot, g.gap_to_dot + 1e-3]
    z_up = _graded(top, fine, far)
    z_down = -_graded(sorted({0.0, c.length, g.length, g.length + 1e-3}), fine, far)[::-1]
    return MeshTri.init_tensor(r, np.unique(np.concatenate([z_down, z_up])))


class TensorProbes:
    """Point-evaluation matrices of a basis on a ``core_mesh``. scikit-fem's ``probes``
    searches the five elements of nearest centroid and, where a point is in none of them
    (the graded grid's long cells), every element; on a tensor grid the cell holding a point
    is two ``searchsorted`` and its two triangles are the only candidates. The matrices are
    kept by point set: solutions on one mesh share them (a product is a millisecond)."""

    def __init__(self, basis):
        mesh = basis.mesh
        self.basis, self._kept = basis, {}
        self.r, self.z = np.unique(mesh.p[0]), np.unique(mesh.p[1])
        centroid = mesh.p[:, mesh.t].mean(axis=1)
        cell = self._cells(centroid)
        order = np.argsort(cell, kind="stable")
        if not np.array_equal(np.bincount(cell, minlength=(len(self.r) - 1) * (len(self.z) - 1)),
                              np.full((len(self.r) - 1) * (len(self.z) - 1), 2)):
            raise ValueError("not a tensor mesh of two triangles a cell")
        self.triangles = order.reshape(-1, 2)       # the two triangles of each cell

    def _cells(self, points):
        i = np.clip(np.searchsorted(self.r, points[0], side="right") - 1, 0, len(self.r) - 2)
        j = np.clip(np.searchsorted(self.z, points[1], side="right") - 1, 0, len(self.z) - 2)
        return i * (len(self.z) - 1) + j

    def elements(self, points):
        """The element holding each point (2, n) of the mesh."""
        candidates = self.triangles[self._cells(points)]          # (n, 2)
        local = self.basis.mapping.invF(points[:, :, None], tind=candidates[:, 0])[:, :, 0]
        eps = 1e-12
        inside = (local[0] >= -eps) & (local[1] >= -eps) & (local[0] + local[1] <= 1 + eps)
        return np.where(inside, candidates[:, 0], candidates[:, 1])

    def matrix(self, points):
        """The (n, N) matrix of the basis functions' values at ``points`` (2, n), as
        ``skfem``'s ``Basis.probes`` builds it."""
        key = points.tobytes()
        if key not in self._kept:
            self._kept[key] = self._build(points)
        return self._kept[key]

    def _build(self, points):
        basis = self.basis
        cells = self.elements(points)
        local = basis.mapping.invF(points[:, :, None], tind=cells)
        phis = np.array([basis.elem.gbasis(basis.mapping, local, k, tind=cells)[0]
                         for k in range(basis.Nbfun)]).ravel()
        rows = np.tile(np.arange(points.shape[1]), basis.Nbfun)
        cols = basis.element_dofs[:, cells].ravel()
        return coo_matrix((phis, (rows, cols)), shape=(points.shape[1], basis.N)).tocsr()
