"""Stability of an axisymmetric state against azimuthal Fourier modes n = 1, 2, ...

At an axisymmetric equilibrium u0 the perturbation

    du = a(R, Z) cos(n Theta) e_R + b(R, Z) sin(n Theta) e_Theta + c(R, Z) cos(n Theta) e_Z

has the displacement gradient (cylindrical, physical components)

    cos group:  rr = a_R, rz = a_Z, zr = c_R, zz = c_Z, tt = (a + n b) / R
    sin group:  rt = -(n a + b) / R, tr = b_R, tz = b_Z, zt = -n c / R

The axisymmetric F0 is even under Theta -> -Theta, so the tangent d2W/dF2 at F0 does not couple
the two groups: the cos group sees the axisymmetric 5 x 5 tangent of ``material``, the sin group
a 4 x 4 block, G J^(-2/3) delta + s d2J (s the same factor as in ``material``; d2J the second
derivative of det F, d2J/dF_iK dF_jL = eps_ijm eps_KLN F_mN). Theta integrates cos^2 and sin^2
to pi, so the second variation is

    K_n = pi int (B_c^T A_c B_c + B_s^T A_s B_s) R dR dZ  -  dP H_n

with H_n the second variation of the chamber volume under the bottom face (below). n = 0 is the
axisymmetric tangent itself (``tests/test_azimuthal.py`` checks they agree). The lowest eigenvalue
of K_n phi = omega^2 M_n phi on the free dofs (M_n the mode's mass) says whether the state
is stable against mode n, as a squared vibration frequency: negative is unstable.

The magnetic energy -(F B^r).B^a / mu0 is linear in F: it contributes to no second variation,
whatever the magnetization pattern. The paper's four-quadrant pattern is axisymmetric only on
average (``design.QUADRANT_TO_RADIAL``); its n = 4 harmonic is a first-order load on n = 4 modes,
an imperfection of the axisymmetric state that this check does not include: near an n = 4
instability the true state departs from axisymmetry before the eigenvalue reaches zero. The
indenter's contact enters through ``asymmetric.contact_stiffness``.
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from skfem import Basis, BilinearForm, ElementTriP2, ElementVector, FacetBasis

from dotfe import kinematics as kin
from dotfe.assembly import CsrPattern, quadratic_element_matrices
from dotfe.linear import (BandLayout, band_negative_eigenvalues, band_positive_definite,
                          combine_in_powers, subtract_linear)
from dotfe.material import stress_and_tangent
from dotfe.surface_file import REFERENCE_DENSITY   # the surface stores frequencies at it
from dotfe.mesh import INTORDER

# shift-invert just below zero, (2 pi 10 Hz)^2: the dots' modes lie at kHz, so the eigenvalue
# nearest the shift is the lowest one unless one is far below zero already
SHIFT = (2 * np.pi * 10.0) ** 2

# sin-group components as (row, column) of F in the (r, theta, z) basis
SIN_GROUP = ((0, 1), (1, 0), (1, 2), (2, 1))
_EPS = np.zeros((3, 3, 3))
_EPS[0, 1, 2] = _EPS[1, 2, 0] = _EPS[2, 0, 1] = 1.0
_EPS[0, 2, 1] = _EPS[2, 1, 0] = _EPS[1, 0, 2] = -1.0


def full_gradient(F5):
    """3 x 3 F (3, 3, ...) in the (r, theta, z) basis from the five axisymmetric components."""
    F = np.zeros((3, 3) + F5.shape[1:])
    F[0, 0], F[0, 2], F[2, 0], F[2, 2], F[1, 1] = F5[0], F5[1], F5[2], F5[3], F5[4]
    return F


def sin_group_tangent(F5, G, K):
    """d2W/dF2 (4, 4, ...) over the sin-group components at axisymmetric F0 (5, ...)."""
    F = full_gradient(F5)
    J = (F5[0] * F5[3] - F5[1] * F5[2]) * F5[4]
    I1 = np.sum(F5 * F5, axis=0)
    s = 0.5 * G * I1 * (-2.0 / 3.0) * J ** (-5.0 / 3.0) + K * (J - 1.0)
    d2J = np.einsum("ijm,KLN,mN...->iKjL...", _EPS, _EPS, F)
    A = np.empty((4, 4) + F5.shape[1:])
    for p, (i, k) in enumerate(SIN_GROUP):
        for q, (j, l) in enumerate(SIN_GROUP):
            A[p, q] = s * d2J[i, k, j, l] + (G * J ** (-2.0 / 3.0) if p == q else 0.0)
    return A


def _mode_gradients(basis, n):
    """B_c (5, nb, e, q) and B_s (4, nb, e, q) of the perturbation's local basis functions."""
    R = kin.radius(basis)
    nb = basis.Nbfun
    Bc, Bs = np.zeros((5, nb) + R.shape), np.zeros((4, nb) + R.shape)
    for i, (phi,) in enumerate(basis.basis):
        v, g = np.asarray(phi), phi.grad        # v (3, e, q): (a, b, c); g (3, 2, e, q)
        a, b, c = v
        Bc[:, i] = [g[0, 0], g[0, 1], g[2, 0], g[2, 1], (a + n * b) / R]
        Bs[:, i] = [-(n * a + b) / R, g[1, 0], g[1, 1], -n * c / R]
    return Bc, Bs


@BilinearForm
def _volume_second_variation(du, v, w):
    """d2V of mode n: V = int z (x_S x x_Theta).e_z dS dTheta has the quadratic part
    pi int [z a'(a + n b) + z b'(n a + b) + c (r'(a + n b) + r a')] dS (' = d/dS along the
    bottom face, r, z, r' of the state; 2 pi and b = 0 for n = 0: ``model.volume_hessian``)."""
    n, r, z, dr = w.n_mode, w.r, w.z, w.dr
    t = np.array([-w.n[1], w.n[0]])              # along +R on the bottom face
    along = lambda g: t[0] * g[0] + t[1] * g[1]  # noqa: E731
    a1, b1, c1, a2, b2, c2 = du[0], du[1], du[2], v[0], v[1], v[2]
    da1, db1 = along(du.grad[0]), along(du.grad[1])
    da2, db2 = along(v.grad[0]), along(v.grad[1])
    value = (z * (da1 * a2 + a1 * da2) + n * z * (da1 * b2 + da2 * b1)
             + n * z * (db1 * a2 + db2 * a1) + z * (db1 * b2 + b1 * db2)
             + dr * (c1 * a2 + c2 * a1) + n * dr * (c1 * b2 + c2 * b1)
             + r * (c1 * da2 + c2 * da1))
    return (2.0 if n == 0 else 1.0) * np.pi * value


def _points_first(A):
    """A tangent (c, d, e, q) laid out (e, q, c, d), contiguous."""
    return np.ascontiguousarray(A.transpose(2, 3, 0, 1))


class FourierModes:
    """Second variations K_n of a ``DotModel``'s energy at axisymmetric states."""

    def __init__(self, model):
        self.model = model
        plate = model.plate
        element = ElementVector(ElementTriP2(), 3)
        self.basis = Basis(plate.mesh, element, intorder=INTORDER)
        self.bottom = FacetBasis(plate.mesh, element, facets=plate.bottom.find,
                                 intorder=INTORDER)
        self._dV = kin.volume_weight(self.basis) / (2.0 * np.pi)   # R dR dZ
        self._nodes = self.basis.doflocs
        self._mass, self._reduced_mass, self._gradients, self._transforms = {}, {}, {}, {}
        self._kept, self._layouts = {}, {}
        self._pattern = CsrPattern(self.basis.element_dofs, self.basis.N)
        self._facet_pattern = CsrPattern(self.bottom.element_dofs, self.basis.N)
        self._facet_values = None
        self._last_state = (None, None)
        self._last_powers = (None, None)
        self._last_volume = (None, None)
        self._facet_in_pattern = None       # where the bottom face's entries sit in K_n's
        self._per_n = None                  # B' = B_1 - B_0, the part of B_n proportional to n
        self._last_reduced = (None, {})     # the last state's K_n, by (n, pressure)
        self._last_bands = (None, {})       # the last state's P, Q, S, H^0, H^1 as bands

    def _state(self, u0):
        """The axisymmetric F0 at the quadrature points and its two tangents (those of the last
        state asked for are kept: a path is checked for every n at the same points)."""
        key = u0.tobytes()
        if self._last_state[0] != key:
            F5 = self.model.deformation_gradient(u0)
            G, K = self.model.G, self.model.K
            tangents = stress_and_tangent(F5, G, K)[1], sin_group_tangent(F5, G, K)
            self._last_state = (key, tuple(_points_first(A) for A in tangents))
        return self._last_state[1]

    def stiffness(self, u0, n, pressure=0.0):
        """K_n (csr, 3-component dofs a, b, c) at state u0 (the axisymmetric dofs). B_n is
        linear in n (B_n = B_0 + n B'), so for n >= 1 the element matrices are P + n Q + n^2 S,
        the three computed once per state (``stiffness_by_mode`` assembles one n directly)."""
        if n == 0:
            return self.stiffness_by_mode(u0, 0, pressure)
        P, Q, S = self._in_powers_of_n(u0)
        data = P + n * Q + (n * n) * S                   # all on the pattern's data: no csr sums
        if pressure:
            H0, H1 = self._volume_hessian_in_powers_of_n(u0, embedded=True)
            data -= pressure * (H0 + n * H1)
        return self._pattern.from_data(data)

    def stiffness_by_mode(self, u0, n, pressure=0.0):
        """K_n assembled from mode n's own B_n (the definition ``stiffness`` expands in n)."""
        ke = self._element_matrices(u0, *self._mode_gradients(n), n)
        return self._minus_pressure(self._pattern.matrix(ke), u0, n, pressure)

    def _minus_pressure(self, Kn, u0, n, pressure):
        """K_n - dP H_n (the chamber pressure's second variation), where dP is not zero."""
        return Kn - pressure * self._volume_hessian(u0, n) if pressure else Kn

    def _mode_gradients(self, n):
        if n not in self._gradients:
            # laid out (element, point, component, function) for the compiled element loop
            self._gradients[n] = tuple(np.ascontiguousarray(B.transpose(2, 3, 0, 1))
                                       for B in _mode_gradients(self.basis, n))
        return self._gradients[n]

    def _element_matrices(self, u0, Bc, Bs, n):
        """pi int (B_c^T A_c B_c + B_s^T A_s B_s) R dR dZ per element (2 pi and B_c alone for
        n = 0), for the state's tangents."""
        Ac, As = self._state(u0)
        weight = (2.0 if n == 0 else 1.0) * np.pi * self._dV
        ke = np.zeros((Bc.shape[0], Bc.shape[3], Bc.shape[3]))
        quadratic_element_matrices(Bc, Ac, weight, ke)
        if n:
            quadratic_element_matrices(Bs, As, weight, ke)
        return ke

    def _in_powers_of_n(self, u0):
        """(P, Q, S) with K_n = P + n Q + n^2 S (n >= 1), as the pattern's data, those of the
        last state kept: with B' = B_1 - B_0, P is B_0's, S is B''s, and Q = K_1 - P - S."""
        key = u0.tobytes()
        if self._last_powers[0] != key:
            B0, B1 = self._mode_gradients(0), self._mode_gradients(1)
            if self._per_n is None:                     # B', the same for every state
                self._per_n = tuple(np.ascontiguousarray(b1 - b0) for b0, b1 in zip(B0, B1))
            dB = self._per_n
            P = self._element_matrices(u0, *B0, 1)        # B_0 with n >= 1's weight and groups
            S = self._element_matrices(u0, *dB, 1)
            Q = self._element_matrices(u0, *B1, 1) - P - S
            self._last_powers = (key, tuple(self._pattern.data(ke) for ke in (P, Q, S)))
        return self._last_powers[1]

    def from_axisymmetric(self, component):
        """For each dof of the model's (r, z) basis component 0 (r) or 1 (z), the matching a or
        c dof of the mode basis (same node or facet): index array over the model's dofs."""
        two = self.model.plate.basis
        out = np.full(two.N, -1)
        for src, dst in ((two.nodal_dofs, self.basis.nodal_dofs),
                         (two.facet_dofs, self.basis.facet_dofs)):
            out[src[component]] = dst[2 * component]
        return out

    def _assemble(self, local):
        """csr from element matrices (nb, nb, e)."""
        return self._pattern.matrix(np.ascontiguousarray(local.transpose(2, 0, 1)))

    def _bottom_state(self, u0):
        """r, z, dr/dS of the state on the bottom face, at the facet quadrature points."""
        plate, fb = self.model.plate, self.bottom
        u2 = plate.bottom.interpolate(u0)
        x = np.asarray(fb.global_coordinates())
        t = np.array([-fb.normals[1], fb.normals[0]])
        dr = t[0] * (1.0 + u2.grad[0][0]) + t[1] * u2.grad[0][1]
        return x[0] + u2[0], x[1] + u2[1], dr

    def volume_hessian_by_form(self, u0, n):
        """H_n by the skfem form ``_volume_second_variation`` (the readable definition)."""
        r, z, dr = self._bottom_state(u0)
        return _volume_second_variation.assemble(self.bottom, n_mode=n, r=r, z=z, dr=dr)

    def _volume_hessian(self, u0, n):
        """H_n as ``volume_hessian_by_form``, from its parts in powers of n (csr)."""
        H0, H1 = self._volume_hessian_in_powers_of_n(u0)
        return self._facet_pattern.from_data((2.0 if n == 0 else 1.0) * (H0 + n * H1))

    def _volume_hessian_in_powers_of_n(self, u0, embedded=False):
        """(H^0, H^1) with H_n = c_n (H^0 + n H^1), c_0 = 2 and c_n = 1 for n >= 1, as data of
        the bottom face's pattern or (``embedded``) of K_n's; those of the last state kept.
        By the compiled element loop: the form's value is v_i^T M v_j with v = (a, b, c, a',
        b') of a basis function and M = M^0 + n M^1 symmetric (5 x 5), read off term by term;
        the form called per pair of basis functions took 13 ms a matrix."""
        key = u0.tobytes()
        if self._last_volume[0] != key:
            parts = [self._facet_pattern.data(he) for he in self._volume_element_matrices(u0)]
            if self._facet_in_pattern is None:
                self._facet_in_pattern = self._pattern.embedding(self._facet_pattern)
            inside = []
            for h in parts:
                e = np.zeros(self._pattern.nnz)
                e[self._facet_in_pattern] = h
                inside.append(e)
            self._last_volume = (key, (tuple(parts), tuple(inside)))
        return self._last_volume[1][1 if embedded else 0]

    def _volume_element_matrices(self, u0):
        """The bottom face's element matrices of H^0 and H^1 (``_volume_hessian_in_powers_of_n``)."""
        r, z, dr = self._bottom_state(u0)
        if self._facet_values is None:
            fb = self.bottom
            t = np.array([-fb.normals[1], fb.normals[0]])
            along = lambda g: t[0] * g[0] + t[1] * g[1]  # noqa: E731
            V = np.array([[np.asarray(phi)[0], np.asarray(phi)[1], np.asarray(phi)[2],
                           along(phi.grad[0]), along(phi.grad[1])] for (phi,) in fb.basis])
            self._facet_values = np.ascontiguousarray(V.transpose(2, 3, 1, 0))  # (f, q, p, i)
        o = np.zeros_like(r)
        #      a   b   c   a'  b'
        M0 = [[o, o, dr, z, o],        # a
              [o, o, o, o, z],         # b
              [dr, o, o, r, o],        # c
              [z, o, r, o, o],         # a'
              [o, z, o, o, o]]         # b'
        M1 = [[o, o, o, o, z],         # a      (times n)
              [o, o, dr, z, o],        # b
              [o, dr, o, o, o],        # c
              [o, z, o, o, o],         # a'
              [z, o, o, o, o]]         # b'
        weight = np.pi * self.bottom.dx
        nb = self._facet_values.shape[3]
        return [quadratic_element_matrices(
                    self._facet_values, np.ascontiguousarray(np.array(M).transpose(2, 3, 0, 1)),
                    weight, np.zeros((len(weight), nb, nb))) for M in (M0, M1)]

    def held_dofs(self, n):
        """Edge face clamped (a = b = c = 0); on the axis the regularity of mode n: n = 0 a = 0
        (and b held everywhere); n = 1 c = 0 and a = -b (imposed by ``reduce``); n >= 2
        a = b = c = 0."""
        nd = self.basis.nodal_dofs, self.basis.facet_dofs
        comp = [np.concatenate([nd[0][k], nd[1][k]]) for k in range(3)]
        loc = [self._nodes[:, c] for c in comp]
        edge = [c[np.isclose(l[0], self.model.plate.plate_radius)] for c, l in zip(comp, loc)]
        axis = [c[np.isclose(l[0], 0.0)] for c, l in zip(comp, loc)]
        held = list(edge)
        if n == 0:            # b would be a torsion, not part of the axisymmetric problem
            held += [axis[0], comp[1]]
        elif n == 1:
            held += [axis[2]]
        else:
            held += axis
        return np.unique(np.concatenate(held)), axis

    def reduce(self, Kn, n):
        """K_n on the free dofs, with n = 1's axis condition a = -b as a change of variables."""
        T = self._transform(n)
        if n != 1:          # T only picks the free dofs: the same matrix, without the products
            keep = self._kept[n]
            return Kn.tocsr()[keep][:, keep].tocsc()
        return (T.T @ Kn @ T).tocsc()

    def kept_dofs(self, n):
        """The dofs of the mode basis that ``reduce`` keeps for mode n >= 2 (all but the held
        ones, in order); n = 1 also moves b onto a at the axis (``reduce``)."""
        if n == 1:
            raise ValueError("mode 1's reduced dofs are not a subset: use reduce's transform")
        self._transform(n)
        return self._kept[n]

    def axial_dofs(self):
        """The mode basis' c dofs (the axial displacement's), nodal and on facets."""
        return np.concatenate([self.basis.nodal_dofs[2], self.basis.facet_dofs[2]])

    def _transform(self, n):
        """The free-dof map T of mode n (u = T u_free), built once per n."""
        if n in self._transforms:
            return self._transforms[n]
        held, axis = self.held_dofs(n)
        N = self.basis.N
        rows, cols, vals = [np.arange(N)], [np.arange(N)], [np.ones(N)]     # the identity ...
        drop = set(held.tolist())
        if n == 1:          # ... and b on the axis is -a there: its column moves onto a's
            a_axis = axis[0][np.argsort(self._nodes[1, axis[0]])]
            b_axis = axis[1][np.argsort(self._nodes[1, axis[1]])]
            rows.append(b_axis)
            cols.append(a_axis)
            vals.append(-np.ones(len(b_axis)))
            drop.update(int(ib) for ib in b_axis)
        keep = np.array(sorted(set(range(N)) - drop))
        self._kept[n] = keep                       # the dof each free dof is
        T = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                          shape=(N, N))
        self._transforms[n] = T[:, keep]
        return self._transforms[n]

    def mass(self, n, density=REFERENCE_DENSITY):
        """Mode n's consistent mass, rho int (a^2 cos^2 + b^2 sin^2 + c^2 cos^2) dV (csr)."""
        key = (n == 0, density)               # the same matrix for every n >= 1
        if key not in self._mass:
            phi = np.array([np.asarray(p[0]) for p in self.basis.basis])   # (nb, 3, e, q)
            weight = (2.0 if n == 0 else 1.0) * np.pi * self._dV * density
            me = np.einsum("iceq,jceq,eq->ije", phi, phi, weight)
            self._mass[key] = self._assemble(me)
        return self._mass[key]

    def lowest_eigenvalue(self, u0, n, pressure=0.0, extra=None):
        """The omega^2 (rad^2/s^2, at the reference density) of K_n phi = omega^2 M_n phi on the
        free dofs nearest -SHIFT: the squared frequency of mode n's slowest vibration, < 0 if
        unstable; the lowest one unless another lies far below zero (a mode confined to a few
        elements, which ``stiffness_positive_definite`` sees). ``extra``: a matrix added to K_n
        (the indenter's contact, ``asymmetric``)."""
        return self.lowest_mode(u0, n, pressure, extra, vector=False)

    def lowest_mode(self, u0, n, pressure=0.0, extra=None, vector=True):
        """``lowest_eigenvalue`` and its mode shape on the free dofs: (omega^2, phi)."""
        Kr = self._reduced_stiffness(u0, n, pressure, extra)
        if n not in self._reduced_mass:
            self._reduced_mass[n] = self.reduce(self.mass(n), n)
        Mr = self._reduced_mass[n]
        # shift-invert with (K + SHIFT M)^-1 from a banded factorization (``linear``)
        shifted = self._band_layout(n).factorize(Kr + SHIFT * Mr)
        inverse = spla.LinearOperator(Kr.shape, matvec=shifted.solve, dtype=float)
        # six Lanczos vectors, not ARPACK's default 20: fewer solves, the same eigenvalue
        found = spla.eigsh(Kr, k=1, M=Mr, sigma=-SHIFT, which="LM", OPinv=inverse, ncv=6,
                           return_eigenvectors=vector)
        return (float(found[0][0]), found[1][:, 0]) if vector else float(found[0])

    def stiffness_positive_definite(self, u0, n, pressure=0.0, extra=None):
        """Whether K_n (plus ``extra``) is positive definite at u0, i.e. every omega^2 of mode n
        is > 0 (M_n is positive definite: Sylvester's inertia): one banded Cholesky, no
        eigen-solve. Where it is not, the omega^2 below zero may lie far below the one
        ``lowest_eigenvalue`` finds."""
        return self._on_band(u0, n, pressure, extra, BandLayout.positive_definite,
                             band_positive_definite)

    def stiffness_negative_eigenvalues(self, u0, n, pressure=0.0, extra=None):
        """How many omega^2 of mode n are negative at u0 (K_n plus ``extra``: the inertia of
        its banded LDL^T, ``linear``); None where a pivot vanishes. A mode of the concave face
        far below zero counts as one: a shell mode going unstable past it adds one more."""
        return self._on_band(u0, n, pressure, extra, BandLayout.negative_eigenvalues,
                             band_negative_eigenvalues)

    def _on_band(self, u0, n, pressure, extra, test, band_test):
        """test(layout, K) of mode n's free-dof K_n (plus ``extra``) at u0, or for n >= 2
        band_test(ab) of its band, combined from the state's parts (``_band``)."""
        if n == 1:              # the axis condition a = -b is a change of variables
            return test(self._band_layout(n), self._reduced_stiffness(u0, n, pressure, extra))
        return band_test(self._band(u0, n, pressure, extra))

    def _band(self, u0, n, pressure=0.0, extra=None):
        """The band (upper storage) of K_n - dP H_n (plus ``extra``) on mode n >= 2's free dofs:
        P + n Q + n^2 S and H^0 + n H^1 scattered once per state (``_bands_in_powers_of_n``)
        and combined per n, entry by entry as ``stiffness`` combines their data, so the band
        is the one its csr would scatter into, to the last bit (a fifth of the time)."""
        layout = self._band_layout(2, full=True)      # n >= 2 hold the same dofs
        P, Q, S, H0, H1 = self._bands_in_powers_of_n(u0, layout, with_pressure=bool(pressure))
        ab = combine_in_powers(np.empty_like(P, order="F"), P, Q, S, float(n))
        if pressure:
            subtract_linear(ab, float(pressure), H0, H1, float(n))
        if extra is not None:
            layout.add_upper(ab, extra.tocsr())
        return ab

    def _bands_in_powers_of_n(self, u0, layout, with_pressure):
        """(P, Q, S, H^0, H^1) of ``_in_powers_of_n`` and ``_volume_hessian_in_powers_of_n``
        as bands of ``layout`` (H^0, H^1 only ``with_pressure``, else None); those of the last
        state kept."""
        key = u0.tobytes()
        state, bands = self._last_bands
        if state != key:
            bands = {}
            self._last_bands = (key, bands)

        def band(data):
            return layout.upper_band(self._pattern.from_data(data))[0]
        if "P" not in bands:
            bands.update(zip("PQS", map(band, self._in_powers_of_n(u0))))
        if with_pressure and "H0" not in bands:
            H0, H1 = self._volume_hessian_in_powers_of_n(u0, embedded=True)
            bands.update(H0=band(H0), H1=band(H1))
        return bands["P"], bands["Q"], bands["S"], bands.get("H0"), bands.get("H1")

    def _reduced_stiffness(self, u0, n, pressure, extra):
        """K_n (plus ``extra``) on the free dofs, symmetrized; those of the last state are kept
        (a sign check is followed by the eigen-solve at the same state, and the ON state's
        frequencies by its face-mode check)."""
        state, kept = self._last_reduced
        if state != u0.tobytes():
            state, kept = u0.tobytes(), {}
            self._last_reduced = (state, kept)
        kept_extra, Kr = kept.get((n, pressure), (None, None))
        if Kr is None or kept_extra is not extra:
            Kn = self.stiffness(u0, n, pressure)
            Kr = self.reduce(Kn if extra is None else Kn + extra, n)
            Kr = 0.5 * (Kr + Kr.T)
            # ``extra`` itself is kept, so the identity test cannot match a later matrix
            kept[(n, pressure)] = (extra, Kr)
        return Kr

    def _band_layout(self, n, full=False):
        """Mode n's free dofs numbered through the thickness first (by R, then Z): of the
        reduced K_n, or (``full``, n >= 2) of the whole K_n with its held dofs left out (the
        same band, the same order)."""
        if (n, full) not in self._layouts:
            self._transform(n)
            kept = self._kept[n]
            R, Z = self._nodes
            if full:
                layout = BandLayout(self.basis.N, kept, np.lexsort((Z, R)))
            else:
                layout = BandLayout(len(kept), np.arange(len(kept)),
                                    np.lexsort((Z[kept], R[kept])))
            self._layouts[(n, full)] = layout
        return self._layouts[(n, full)]

    def lowest_frequency(self, u0, n, pressure=0.0):
        """Signed lowest frequency (Hz): negative for an unstable mode (its growth rate)."""
        w2 = self.lowest_eigenvalue(u0, n, pressure)
        return float(np.sign(w2) * np.sqrt(abs(w2)) / (2 * np.pi))
