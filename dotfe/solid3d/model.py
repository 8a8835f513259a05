"""The dot's 3-D discrete energy: neo-Hookean solid plus Zhao et al.'s hard-magnetic term.

    Pi(u) = int W(F) dV - (1/mu0) int (F B^r) . B^a dV - dP V(u)

(the last term the follower pressure on the bottom face, ``pressure``).

The magnetic term (Zhao, Kim, Yuk, Wang and Zhao 2019) is linear in F, so for a uniform
applied field B^a it is a dead load: node a carries the force B^a g_a with
g_a = (1/mu0) int B^r_J dN_a/dX_J dV, one scalar per node whatever the field's direction.

The remanence B^r is either the paper's four quadrants (its equation 1: in quadrant k,
n_k = -cos(alpha + (k - 1) pi/2) e_x - sin(alpha + (k - 1) pi/2) e_y, alpha = 45 deg, i.e.
-(sign x, sign y) / sqrt 2, towards the centre along the diagonal) or the radial-inward
equivalent of the axisymmetric model, -(2 sqrt 2 / pi) B^r e_R (``dotfe.design.QUADRANT_TO_RADIAL``).
"""
import numpy as np

from dotfe.design import QUADRANT_TO_RADIAL
from dotfe.units import MU0
from dotfe.solid3d.assembly import CsrPattern, element_energy, element_loop
from dotfe.solid3d.element import GAUSS3, hex27_shape, reference_geometry, tensor_rule
from dotfe.solid3d.pressure import BottomFace

REMANENCE_PATTERNS = ("quadrant", "radial")


def remanence_at(Xq, quadrant, magnitude, pattern):
    """B^r (e, q, 3) at the quadrature points (reference coordinates Xq (e, q, 3))."""
    Br = np.zeros_like(Xq)
    if pattern == "quadrant":
        Br[..., :2] = -magnitude / np.sqrt(2.0) * quadrant[:, None, :]
    elif pattern == "radial":
        R = np.hypot(Xq[..., 0], Xq[..., 1])      # Gauss points never lie on the axis
        Br[..., :2] = -QUADRANT_TO_RADIAL * magnitude * Xq[..., :2] / R[..., None]
    else:
        raise ValueError(f"remanence must be one of {REMANENCE_PATTERNS}, got {pattern!r}")
    return Br


class Solid3D:
    """Residual and tangent of the plate on a ``Mesh3D`` for a ``dotfe.design.Material``."""

    def __init__(self, mesh, material, remanence="quadrant", upper=False):
        self.mesh = mesh
        self.material = material
        self.G, self.K = material.shear_modulus, material.bulk_modulus
        self.dNdX, self.dV, Xq = reference_geometry(mesh.X, mesh.elements)
        self.dofs = (3 * mesh.elements[:, :, None] + np.arange(3)).reshape(len(mesh.elements), -1)
        self.pattern = CsrPattern(self.dofs, mesh.ndofs, upper=upper)
        Br = remanence_at(Xq, mesh.quadrant, material.remanence, remanence)
        ga = np.einsum("eqaJ,eqJ,eq->ea", self.dNdX, Br, self.dV) / MU0
        self.node_field_weight = np.bincount(mesh.elements.ravel(), ga.ravel(),
                                             minlength=mesh.nnodes)
        self.remanence = remanence
        self.bottom = BottomFace(mesh, self.pattern)

    @property
    def ndofs(self):
        return self.mesh.ndofs

    def field_load(self, field):
        """Nodal forces of the applied field B^a (3-vector, T): B^a g_a at node a."""
        return np.outer(self.node_field_weight, np.asarray(field, float)).ravel()

    def body_load(self, force_density):
        """Consistent nodal forces of a uniform dead body force (3-vector, N/m^3)."""
        N, _ = hex27_shape(tensor_rule(GAUSS3, 3)[0])
        na = np.einsum("qa,eq->ea", N, self.dV)
        weight = np.bincount(self.mesh.elements.ravel(), na.ravel(), minlength=self.mesh.nnodes)
        return np.outer(weight, np.asarray(force_density, float)).ravel()

    def internal(self, u, fixed, with_tangent=True):
        """f_int (zero on held dofs) and the tangent (csr, identity rows and columns on held
        dofs; upper triangle only if the pattern is). ``fixed`` is a boolean mask over dofs."""
        u_e = np.ascontiguousarray(u[self.dofs].reshape(len(self.dofs), -1, 3))
        data = np.zeros(self.pattern.nnz if with_tangent else 0)
        f, min_det = element_loop(self.dNdX, self.dV, u_e, self.G, self.K, self.dofs, fixed,
                                  self.pattern.position, data, with_tangent)
        if min_det <= 0.0:
            raise FloatingPointError("element inverted (det F <= 0)")
        if not with_tangent:
            return f, None
        data[self.pattern.diagonal[fixed]] = 1.0
        return f, self.pattern.matrix(data)

    def residual(self, u, fixed, field=(0.0, 0.0, 0.0), with_tangent=True, pressure=0.0):
        """r = f_int - f_field - dP dV/du on the free dofs (0 on held ones), and the tangent."""
        r, K, _ = self.residual_and_volume_gradient(u, fixed, field, pressure, with_tangent,
                                                    need_gradient=False)
        return r, K

    def residual_and_volume_gradient(self, u, fixed, field=(0.0, 0.0, 0.0), pressure=0.0,
                                     with_tangent=True, need_gradient=True):
        """As ``residual``, plus dV/du (None unless needed or a pressure acts): a pressure
        continuation needs it as -dr/ddP (as ``dotfe.model``'s method of that name)."""
        f, K = self.internal(u, fixed, with_tangent)
        r = f - np.where(fixed, 0.0, self.field_load(field))
        g = None
        if pressure != 0.0 or need_gradient:
            g = self.bottom.gradient(u, fixed)
            r = r - pressure * g
            if with_tangent and pressure != 0.0:
                K = self.pattern.matrix(K.data - pressure * self.bottom.hessian_data(u, fixed))
        return r, K, g

    def volume(self, u):
        """The chamber volume V(u) under the bottom face (m^3, above z = 0; half of it on a
        half model)."""
        return self.bottom.volume(u)

    def energy(self, u, field=(0.0, 0.0, 0.0), pressure=0.0):
        """Pi(u): strain energy minus the field's and the pressure's work (J)."""
        u_e = np.ascontiguousarray(u[self.dofs].reshape(len(self.dofs), -1, 3))
        strain = element_energy(self.dNdX, self.dV, u_e, self.G, self.K)
        return strain - self.field_load(field) @ u - pressure * self.volume(u)
