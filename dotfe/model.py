"""The dot's discrete energy: elastic, hard-magnetic and pressure terms on one plate mesh.

Residual and tangent of the total potential

    Pi(u) = int W(F) dV  -  B int (b_r / mu0) F_zr dV  -  dP V(u)

where the second term is Zhao et al.'s (2019) hard-magnetic energy -(1/mu0)(F B^r).B^a for a
uniform axial applied field B^a = B e_z and the radial-inward remanence B^r = -b_r e_R, with
b_r = (2 sqrt 2 / pi) B^r the exact axisymmetric equivalent of the paper's four-quadrant pattern
(see ``design.QUADRANT_TO_RADIAL``). It is linear in F, so in a total-Lagrangian model the field
is a dead load: a constant vector times B. Sign: field down (B < 0) favours du_z/dR > 0, the
dimple, so it writes ON to OFF. dP is the pressure under the plate minus above it; V(u) is the
volume under the bottom face, whose gradient is the follower pressure load and whose Hessian its
load stiffness.
"""
import numpy as np
from skfem import BilinearForm, LinearForm

from dotfe import kinematics as kin
from dotfe.assembly import (CsrPattern, component_functions, element_arrays,
                            quadratic_element_matrices)
from dotfe.units import MU0
from dotfe.material import energy_density


def _surface_position(w):
    """Current (r, z) and dr/dS on the bottom face, S the reference arclength along it."""
    x = w.x
    tangent = np.array([-w.n[1], w.n[0]])        # along +R on the bottom face
    grad_ur = w["u"].grad[0]
    r = x[0] + w["u"][0]
    z = x[1] + w["u"][1]
    dr = tangent[0] * (1.0 + grad_ur[0]) + tangent[1] * grad_ur[1]
    return r, z, dr, tangent


def _along(grad, tangent):
    return tangent[0] * grad[0] + tangent[1] * grad[1]


@LinearForm
def volume_gradient(v, w):
    """dV[v] for V = int 2 pi r z dr/dS dS (the chamber's volume change, up to a constant)."""
    r, z, dr, tangent = _surface_position(w)
    return 2 * np.pi * (z * dr * v[0] + r * dr * v[1]
                        + r * z * _along(v.grad[0], tangent))


@BilinearForm
def volume_hessian(du, v, w):
    """d2V[du, v]: the Hessian of 2 pi r z r' in (r, z, r') is 2 pi [[0, r', z], [r', 0, r], [z, r, 0]]."""
    r, z, dr, tangent = _surface_position(w)
    a = (du[0], du[1], _along(du.grad[0], tangent))
    b = (v[0], v[1], _along(v.grad[0], tangent))
    return 2 * np.pi * (dr * (a[0] * b[1] + a[1] * b[0]) + z * (a[0] * b[2] + a[2] * b[0])
                        + r * (a[1] * b[2] + a[2] * b[1]))


class BottomFace:
    """The pressure terms of ``volume_gradient`` and ``volume_hessian``, vectorized.

    Same integrands, evaluated with the facet basis tabulated once: the skfem forms above call
    the integrand once per pair of local basis functions, which made the pressure load cost six
    times an elastic assembly. ``tests`` check the two agree.
    """

    def __init__(self, facet_basis):
        fb = facet_basis
        tangent = np.array([-fb.normals[1], fb.normals[0]])
        phis = [phi for (phi,) in fb.basis]
        self.Phi = np.array([[np.asarray(p)[0] for p in phis], [np.asarray(p)[1] for p in phis],
                             [tangent[0] * p.grad[0, 0] + tangent[1] * p.grad[0, 1] for p in phis]])
        self.X = np.asarray(fb.global_coordinates())
        self.dr0 = tangent[0]
        self.w = 2 * np.pi * fb.dx
        self.dofs = fb.element_dofs
        self._Phi_t = np.ascontiguousarray(self.Phi.transpose(2, 3, 0, 1))   # (e, q, a, i)
        self.pattern = CsrPattern(self.dofs, fb.N)

    def volume(self, u):
        """V(u) = int 2 pi r z dr/dS dS: the volume between the bottom face and z = 0."""
        ue = u[self.dofs]
        ur, uz, dur = (np.einsum("ieq,ie->eq", self.Phi[c], ue) for c in range(3))
        r, z, dr = self.X[0] + ur, self.X[1] + uz, self.dr0 + dur
        return float(np.sum(r * z * dr * self.w))

    def load(self, u, with_tangent=True):
        n = len(u)
        ue = u[self.dofs]
        ur, uz, dur = (np.einsum("ieq,ie->eq", self.Phi[c], ue) for c in range(3))
        r, z, dr = self.X[0] + ur, self.X[1] + uz, self.dr0 + dur
        coef = np.array([z * dr, r * dr, r * z]) * self.w
        g = np.bincount(self.dofs.ravel(), np.einsum("cieq,ceq->ie", self.Phi, coef).ravel(),
                        minlength=n)
        if not with_tangent:
            return g, None
        zero = np.zeros_like(r)
        M = np.array([[zero, dr, z], [dr, zero, r], [z, r, zero]])
        nb = self._Phi_t.shape[3]
        He = quadratic_element_matrices(self._Phi_t, np.ascontiguousarray(M.transpose(2, 3, 0, 1)),
                                        self.w, np.zeros((len(self.w), nb, nb)))
        return g, self.pattern.matrix(He)


class DotModel:
    """Assembles residual and tangent on one ``PlateMesh`` for a given material."""

    def __init__(self, plate, material):
        self.plate = plate
        self.material = material
        basis = plate.basis
        self.B = kin.gradient_operator(basis)
        self._Bt = np.ascontiguousarray(self.B.transpose(2, 3, 0, 1))   # (e, q, c, i)
        self._functions = component_functions(self.B)
        self.R = kin.radius(basis)          # reference radius at the quadrature points
        self.dV = kin.volume_weight(basis)
        self.dofs = basis.element_dofs                      # (Nbfun, nelems)
        self._pattern = CsrPattern(self.dofs, plate.ndofs)
        self.G = material.shear_modulus
        self.K = material.bulk_modulus
        self.field_load = self._field_load()
        self.bottom = BottomFace(plate.bottom)
        self._bottom_in_pattern = None      # where the bottom face's entries sit in K's data
        self.band_order = self._band_order()

    @property
    def ndofs(self):
        return self.plate.ndofs

    def _band_order(self):
        """The dofs numbered through the thickness first (by R, then Z; u_r before u_z): the
        tangent is then a band of half-width 57 (6 cells through t) whatever the plate's length
        (``linear``)."""
        R, Z = self.plate.locations
        by_location = np.lexsort((Z, R))
        return np.column_stack([self.plate.r_dofs[by_location],
                                self.plate.z_dofs[by_location]]).ravel()

    def deformation_gradient(self, u):
        return kin.deformation_gradient(self.B, u[self.dofs])

    def internal(self, u, with_tangent=True):
        """Internal force f_int(u) and its tangent (csr) or None."""
        u_local = np.ascontiguousarray(u[self.dofs].T)
        pattern = self._pattern
        f_local, data, min_det = element_arrays(self._Bt, u_local, self.dV, self.G, self.K,
                                                with_tangent, *self._functions,
                                                pattern.element_position, pattern.nnz)
        if min_det <= 0.0:
            raise FloatingPointError("element inverted (det F <= 0)")
        f = np.bincount(self.dofs.T.ravel(), f_local.ravel(), minlength=self.ndofs)
        if not with_tangent:
            return f, None
        return f, pattern.from_data(data)

    def _field_load(self):
        """f with residual contribution -B f: f_i = -int (b_r / mu0) dPhi_z,i/dR dV."""
        b_r = self.material.radial_remanence
        f_local = -np.einsum("ieq,eq->ie", self.B[2], self.dV) * b_r / MU0
        return np.bincount(self.dofs.ravel(), f_local.ravel(), minlength=self.ndofs)

    def pressure_load(self, u, with_tangent=True):
        """dV/du and d2V/du2 on the bottom face."""
        return self.bottom.load(u, with_tangent)

    def pressure_load_by_forms(self, u, with_tangent=True):
        """The same by the skfem forms (the readable definition; slower)."""
        bottom = self.plate.bottom
        w = {"u": bottom.interpolate(u)}
        g = volume_gradient.assemble(bottom, **w)
        H = volume_hessian.assemble(bottom, **w) if with_tangent else None
        return g, H

    def energy(self, u):
        """Elastic strain energy (J), for energy-based checks."""
        return float(np.sum(energy_density(self.deformation_gradient(u), self.G, self.K) * self.dV))

    def residual(self, u, field=0.0, pressure=0.0, with_tangent=True):
        """Residual r(u) = f_int - B f_field - dP dV/du, and its tangent."""
        r, K, _ = self.residual_and_volume_gradient(u, field, pressure, with_tangent,
                                                    need_gradient=False)
        return r, K

    def residual_and_volume_gradient(self, u, field=0.0, pressure=0.0, with_tangent=True,
                                     need_gradient=True):
        """As ``residual``, plus dV/du (None unless needed or a pressure acts): a pressure
        continuation needs it as dr/ddP, and it is assembled once for both."""
        f, K = self.internal(u, with_tangent)
        r = f - field * self.field_load
        g = None
        if pressure != 0.0 or need_gradient:
            g, H = self.pressure_load(u, with_tangent)
            r = r - pressure * g
            if with_tangent:
                K = self._minus_pressure(K, pressure, H)
        return r, K, g

    def _minus_pressure(self, K, pressure, H):
        """K - pressure H for the fresh tangent K and the bottom face's H, whose entries K
        stores: subtracted in place where they sit, and K's zeros dropped, as scipy's
        difference of the two does (the same matrix to the last bit, without a new pattern)."""
        if self._bottom_in_pattern is None:
            self._bottom_in_pattern = self._pattern.embedding(self.bottom.pattern)
        K.data[self._bottom_in_pattern] -= pressure * H.data
        K.eliminate_zeros()
        return K
