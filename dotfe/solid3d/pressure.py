"""Follower pressure on the plate's bottom face: the chamber volume V(u), its gradient and Hessian.

dP is the pressure under the plate minus above it (the axisymmetric model's convention,
``dotfe.model``): a positive dP inflates the bump, suction (dP < 0) helps ON -> OFF. Its work
is dP V(u), with V the volume between the deformed bottom face and the plane z = 0,

    V = int z (x_xi x x_eta) . e_z dxi deta       (over the bottom faces' 9-node quads)

whose gradient g = dV/du is the follower load dP g and whose Hessian H is its tangent (-dP H
in the residual's). That V generates the follower load, not only a load with the same
resultant, is the one fact used: its variation is int delta x . n da plus an edge term
int z (delta x x dx) . e_z, which vanishes where the face's edge is held (the clamped rim:
delta x = 0) and on the half model's mirror y = 0 (delta x and dx both in the x-z plane). So on
this plate the follower load is conservative, its tangent restricted to the free dofs is the
symmetric H exactly (``tests/test_solid3d_loads.py`` checks it against the directly integrated
load int N_a n da), and PARDISO's symmetric mode needs nothing more. 3 x 3 Gauss points
integrate the biquadratic face exactly (degree 5 per direction).
"""
import numpy as np

from dotfe.solid3d.element import GAUSS3, quad9_shape, tensor_rule


class BottomFace:
    """The bottom faces of a ``Mesh3D`` (local nodes 0-8 of the elements of the first layer),
    with the positions of their 27 x 27 dof blocks in a ``CsrPattern``."""

    def __init__(self, mesh, pattern):
        first = mesh.elements[:, 0]
        bottom = np.abs(mesh.X_flat[first, 2] + 0.5 * mesh.thickness) < 1e-6 * mesh.thickness
        self.elements = np.nonzero(bottom)[0]
        self.nodes = mesh.elements[self.elements, :9]                      # (f, 9)
        self.dofs = (3 * self.nodes[:, :, None] + np.arange(3)).reshape(len(self.nodes), 27)
        self.position = pattern.position[self.elements][:, :27, :27]
        self.X = mesh.X
        self.ndofs = mesh.ndofs
        self.nnz = pattern.nnz
        pts, self.w = tensor_rule(GAUSS3, 2)
        self.N, dN = quad9_shape(pts)
        self.dxi, self.deta = dN[:, :, 0], dN[:, :, 1]

    def _geometry(self, u):
        x = self.X[self.nodes] + u.reshape(-1, 3)[self.nodes]               # (f, 9, 3)
        xs = np.einsum("qa,fai->fqi", self.dxi, x)
        xt = np.einsum("qa,fai->fqi", self.deta, x)
        z = np.einsum("qa,fa->fq", self.N, x[:, :, 2])
        return xs, xt, z

    def volume(self, u):
        """V(u), m^3 (half of it on the half model)."""
        xs, xt, z = self._geometry(u)
        jz = xs[..., 0] * xt[..., 1] - xt[..., 0] * xs[..., 1]
        return float(np.einsum("q,fq,fq->", self.w, z, jz))

    def gradient(self, u, fixed):
        """dV/du on all dofs, zero on the held ones (the follower load per unit dP)."""
        xs, xt, z = self._geometry(u)
        wz = self.w * z
        jz = xs[..., 0] * xt[..., 1] - xt[..., 0] * xs[..., 1]
        g = np.empty((len(self.nodes), 9, 3))
        g[:, :, 0] = np.einsum("fq,qa->fa", wz * xt[..., 1], self.dxi) \
            - np.einsum("fq,qa->fa", wz * xs[..., 1], self.deta)
        g[:, :, 1] = np.einsum("fq,qa->fa", wz * xs[..., 0], self.deta) \
            - np.einsum("fq,qa->fa", wz * xt[..., 0], self.dxi)
        g[:, :, 2] = np.einsum("fq,qa->fa", self.w * jz, self.N)
        out = np.bincount(self.dofs.ravel(), g.ravel(), minlength=self.ndofs)
        out[fixed] = 0.0
        return out

    def hessian_blocks(self, u):
        """d2V/du2 per face, (f, 27, 27), local dof 3 a + i."""
        xs, xt, z = self._geometry(u)
        w, N, ds, dt = self.w, self.N, self.dxi, self.deta
        # d(J_z)/dx_b and d(J_z)/dy_b at each point; J_z does not depend on z
        djx = np.einsum("qb,fq->fqb", ds, xt[..., 1]) - np.einsum("qb,fq->fqb", dt, xs[..., 1])
        djy = np.einsum("qb,fq->fqb", dt, xs[..., 0]) - np.einsum("qb,fq->fqb", ds, xt[..., 0])
        zx = np.einsum("q,qa,fqb->fab", w, N, djx)        # d2V / dz_a dx_b
        zy = np.einsum("q,qa,fqb->fab", w, N, djy)        # d2V / dz_a dy_b
        cross = np.einsum("qa,qb->qab", ds, dt)
        xy = np.einsum("q,fq,qab->fab", w, z, cross - cross.transpose(0, 2, 1))  # dx_a dy_b
        H = np.zeros((len(self.nodes), 9, 3, 9, 3))
        H[:, :, 2, :, 0], H[:, :, 2, :, 1] = zx, zy
        H[:, :, 0, :, 2], H[:, :, 1, :, 2] = zx.transpose(0, 2, 1), zy.transpose(0, 2, 1)
        H[:, :, 0, :, 1], H[:, :, 1, :, 0] = xy, xy.transpose(0, 2, 1)
        return H.reshape(-1, 27, 27)

    def hessian_data(self, u, fixed):
        """d2V/du2 summed into the CSR data of the model's pattern (full or upper triangle),
        held rows and columns left out (as ``assembly.element_loop``)."""
        H = self.hessian_blocks(u)
        keep = (self.position >= 0) & ~fixed[self.dofs][:, :, None] & ~fixed[self.dofs][:, None, :]
        return np.bincount(self.position[keep], H[keep], minlength=self.nnz)

    def follower_load(self, u):
        """int N_a n da on the current face (n da = x_xi x x_eta dxi deta), integrated directly:
        the definition the volume's gradient is checked against."""
        xs, xt, _ = self._geometry(u)
        n = np.cross(xs, xt)                                               # (f, q, 3)
        fa = np.einsum("q,qa,fqi->fai", self.w, self.N, n)
        return np.bincount(self.dofs.ravel(), fa.ravel(), minlength=self.ndofs)
