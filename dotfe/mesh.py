"""The plate's (r, z) section: a structured P2 triangle mesh and the dof sets the steps need.

The plate occupies 0 <= R <= a0 (a0 the plate radius before it is pushed in) and
-t/2 <= Z <= t/2. The optional imperfection lifts the reference mid-surface by
w0 (1 + cos(pi R / a0)) / 2, a smooth bump that picks the buckling direction.
"""
from dataclasses import dataclass

import numpy as np
from skfem import Basis, ElementTriP2, ElementVector, FacetBasis, MeshTri

INTORDER = 4  # exact for the P2 mass matrix; six points per triangle


@dataclass
class PlateMesh:
    mesh: MeshTri
    basis: Basis
    bottom: FacetBasis        # the face the chamber pressure acts on
    r_dofs: np.ndarray        # dof index of u_r at each dof location
    z_dofs: np.ndarray
    locations: np.ndarray     # (2, n) reference (R, Z) of each dof location, flat plate
    thickness: float
    plate_radius: float

    @property
    def ndofs(self):
        return self.basis.N

    def _where(self, mask):
        return np.nonzero(mask)[0]

    def top_face(self):
        """Location indices on the top face Z = t/2 (where the finger presses)."""
        return self._where(np.isclose(self.locations[1], self.thickness / 2, atol=1e-6 * self.thickness))

    def edge_face(self):
        """The clamped edge face R = a0."""
        return self._where(np.isclose(self.locations[0], self.plate_radius, atol=1e-6 * self.thickness))

    def axis(self):
        return self._where(np.abs(self.locations[0]) < 1e-6 * self.thickness)

    def pole(self, face="mid"):
        """Location index on the axis at the top, bottom or (nearest) mid-surface."""
        axis = self.axis()
        target = {"top": self.thickness / 2, "bottom": -self.thickness / 2, "mid": 0.0}[face]
        return axis[np.argmin(np.abs(self.locations[1, axis] - target))]

    def mirror_permutation(self):
        """For each location, the index of its mirror image (R, -Z); the mesh is mirror-symmetric."""
        R, Z = self.locations
        key = np.round(np.c_[R, Z] / self.thickness * 1e6).astype(np.int64)
        lookup = {tuple(k): i for i, k in enumerate(key)}
        return np.array([lookup[(k[0], -k[1])] for k in key])


def imperfection_shape(R, plate_radius):
    """Unit-amplitude smooth bump, 1 at the pole and 0 with zero slope at the edge."""
    return 0.5 * (1.0 + np.cos(np.pi * R / plate_radius))


def mirrored_tensor_mesh(r, z):
    """Tensor-product triangle mesh whose diagonals mirror about Z = 0 (z symmetric, even cells).

    A plain tensor mesh has every diagonal the same way, so a state and its mirror image would
    live on different triangulations; here the mesh maps onto itself under Z -> -Z.
    """
    nr, nz = len(r) - 1, len(z) - 1
    R, Z = np.meshgrid(r, z, indexing="ij")
    p = np.vstack([R.ravel(), Z.ravel()])
    node = lambda i, j: i * (nz + 1) + j  # noqa: E731
    tris = []
    for i in range(nr):
        for j in range(nz):
            a, b, c, d = node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)
            if j < nz // 2:
                tris += [(a, b, c), (a, c, d)]
            else:
                tris += [(a, b, d), (b, c, d)]
    # row-major, as skfem keeps it (it would copy a transposed array and log a warning)
    return MeshTri(p, np.ascontiguousarray(np.array(tris, dtype=np.int64).T))


def build_plate_mesh(design, spec, imperfection=0.0):
    """Mesh of the flat plate; ``imperfection`` (m) lifts its mid-surface at the pole."""
    nz = spec.elements_through_thickness
    nr = spec.elements_along_radius(design)
    a0, t = design.plate_radius, design.thickness
    mesh = mirrored_tensor_mesh(np.linspace(0.0, a0, nr + 1), np.linspace(-t / 2, t / 2, nz + 1))
    element = ElementVector(ElementTriP2())
    flat_basis = Basis(mesh, element, intorder=INTORDER)
    r_dofs = np.concatenate([flat_basis.nodal_dofs[0], flat_basis.facet_dofs[0]])
    z_dofs = np.concatenate([flat_basis.nodal_dofs[1], flat_basis.facet_dofs[1]])
    locations = flat_basis.doflocs[:, r_dofs]
    # facet numbering depends on topology only, so the flat mesh finds the bottom face
    bottom_facets = mesh.facets_satisfying(lambda x: np.isclose(x[1], -t / 2, atol=1e-9 * t))
    if imperfection:
        p = mesh.p.copy()
        p[1] += imperfection * imperfection_shape(p[0], a0)
        mesh = MeshTri(p, mesh.t)
    basis = Basis(mesh, element, intorder=INTORDER)
    bottom = FacetBasis(mesh, element, facets=bottom_facets, intorder=INTORDER)
    return PlateMesh(mesh, basis, bottom, r_dofs, z_dofs, locations, t, a0)
