"""Compiled element loops of the 3-D hyperelastic solid, and the sparse pattern they fill.

    F = I + sum_a u_a (x) dN_a/dX,   f_ai = sum_q dV P_iJ dN_a/dX_J,
    k_ai,bk = sum_q dV dN_a/dX_J A_iJkL dN_b/dX_L

with W(F) = G/2 (J^(-2/3) I1 - 3) + K/2 (J - 1)^2, the law of the axisymmetric model
(``dotfe.material``: the same P and A written for all nine components of F, with
dJ/dF = cof F and d2J/dF_iJ dF_kL = eps_ikm eps_JLN F_mN). Held dofs are eliminated in the
loop: their rows and columns are left out and their diagonal set to one, so the solver sees one
square system and no submatrix is ever extracted. numba, ``cache=True``: the first call
compiles (about 10 s), later processes load the cache.
"""
import numba
import numpy as np
import scipy.sparse as sp


@numba.njit(cache=True)
def point_stress(F, G, K, P, A, with_tangent):
    """P (9) and A (9, 9) = d2W/dF2, index 3 i + J, at one point; returns det F."""
    C = np.empty(9)      # cofactor dJ/dF
    C[0] = F[4] * F[8] - F[5] * F[7]
    C[1] = F[5] * F[6] - F[3] * F[8]
    C[2] = F[3] * F[7] - F[4] * F[6]
    C[3] = F[2] * F[7] - F[1] * F[8]
    C[4] = F[0] * F[8] - F[2] * F[6]
    C[5] = F[1] * F[6] - F[0] * F[7]
    C[6] = F[1] * F[5] - F[2] * F[4]
    C[7] = F[2] * F[3] - F[0] * F[5]
    C[8] = F[0] * F[4] - F[1] * F[3]
    J = F[0] * C[0] + F[1] * C[1] + F[2] * C[2]
    if J <= 0.0:
        return J
    I1 = 0.0
    for c in range(9):
        I1 += F[c] * F[c]
    Jm23 = J ** (-2.0 / 3.0)
    c_da = -2.0 / 3.0 * Jm23 / J
    s = 0.5 * G * I1 * c_da + K * (J - 1.0)
    for c in range(9):
        P[c] = G * Jm23 * F[c] + s * C[c]
    if not with_tangent:
        return J
    c_dd = 10.0 / 9.0 * Jm23 / (J * J)
    for a in range(9):
        for b in range(9):
            A[a, b] = (G * c_da * (F[a] * C[b] + C[a] * F[b])
                       + (0.5 * G * I1 * c_dd + K) * C[a] * C[b])
        A[a, a] += G * Jm23
    # s d2J: d cof(F)_iJ / dF_kL = eps_ikm eps_JLN F_mN
    for i in range(3):
        for k in range(3):
            if k == i:
                continue
            m = 3 - i - k
            e1 = 0.5 * (i - k) * (k - m) * (m - i)       # Levi-Civita symbol
            for Jj in range(3):
                for L in range(3):
                    if L == Jj:
                        continue
                    N = 3 - Jj - L
                    e2 = 0.5 * (Jj - L) * (L - N) * (N - Jj)
                    A[3 * i + Jj, 3 * k + L] += s * e1 * e2 * F[3 * m + N]
    return J


@numba.njit(cache=True)
def element_loop(dNdX, dV, u_e, G, K, dofs, fixed, position, data, with_tangent):
    """Internal forces (ndofs) and, with ``with_tangent``, the CSR data (summed into ``data``:
    entries with position < 0 are outside a triangular pattern). Returns (f, min det F)."""
    ne, nq, nn, _ = dNdX.shape
    nd = 3 * nn
    f = np.zeros(fixed.shape[0])
    F = np.empty(9)
    P = np.empty(9)
    A = np.empty((9, 9))
    GA = np.empty((nn, 3, 3, 3))
    fe = np.empty(nd)
    ke = np.empty((nd, nd))
    min_det = np.inf
    for e in range(ne):
        fe[:] = 0.0
        if with_tangent:
            ke[:, :] = 0.0
        for q in range(nq):
            g = dNdX[e, q]
            for i in range(3):
                for Jj in range(3):
                    v = 1.0 if i == Jj else 0.0
                    for a in range(nn):
                        v += u_e[e, a, i] * g[a, Jj]
                    F[3 * i + Jj] = v
            det = point_stress(F, G, K, P, A, with_tangent)
            min_det = min(min_det, det)
            if det <= 0.0:
                return f, min_det
            w = dV[e, q]
            for a in range(nn):
                for i in range(3):
                    fe[3 * a + i] += w * (P[3 * i] * g[a, 0] + P[3 * i + 1] * g[a, 1]
                                          + P[3 * i + 2] * g[a, 2])
            if not with_tangent:
                continue
            for a in range(nn):
                for i in range(3):
                    for k in range(3):
                        for L in range(3):
                            GA[a, i, k, L] = w * (g[a, 0] * A[3 * i, 3 * k + L]
                                                  + g[a, 1] * A[3 * i + 1, 3 * k + L]
                                                  + g[a, 2] * A[3 * i + 2, 3 * k + L])
            for a in range(nn):
                for b in range(a, nn):
                    for i in range(3):
                        for k in range(3):
                            ke[3 * a + i, 3 * b + k] += (GA[a, i, k, 0] * g[b, 0]
                                                         + GA[a, i, k, 1] * g[b, 1]
                                                         + GA[a, i, k, 2] * g[b, 2])
        for r in range(nd):
            gi = dofs[e, r]
            if not fixed[gi]:
                f[gi] += fe[r]
        if not with_tangent:
            continue
        for a in range(nn):
            for b in range(a + 1, nn):
                for i in range(3):
                    for k in range(3):
                        ke[3 * b + k, 3 * a + i] = ke[3 * a + i, 3 * b + k]
        for r in range(nd):
            gi = dofs[e, r]
            if fixed[gi]:
                continue
            for c in range(nd):
                p = position[e, r, c]
                if p >= 0 and not fixed[dofs[e, c]]:
                    data[p] += ke[r, c]
    return f, min_det


@numba.njit(cache=True)
def element_energy(dNdX, dV, u_e, G, K):
    """Strain energy sum_q dV W(F) (for checks of f = dPi/du)."""
    ne, nq, nn, _ = dNdX.shape
    total = 0.0
    F = np.empty((3, 3))
    for e in range(ne):
        for q in range(nq):
            g = dNdX[e, q]
            for i in range(3):
                for Jj in range(3):
                    v = 1.0 if i == Jj else 0.0
                    for a in range(nn):
                        v += u_e[e, a, i] * g[a, Jj]
                    F[i, Jj] = v
            J = np.linalg.det(F)
            I1 = np.sum(F * F)
            total += dV[e, q] * (0.5 * G * (J ** (-2.0 / 3.0) * I1 - 3.0)
                                 + 0.5 * K * (J - 1.0) ** 2)
    return total


class CsrPattern:
    """CSR sparsity of an element dof map (ne, nd), full or upper triangle (``upper``: what a
    symmetric solver reads); ``position[e, r, c]`` is where entry (r, c) of element e goes
    (-1 outside the triangle). Same idea as ``dotfe.assembly.CsrPattern``, scattered in the
    compiled loop instead of by bincount."""

    def __init__(self, dofs, ndofs, upper=False):
        ne, nd = dofs.shape
        rows = np.repeat(dofs, nd, axis=1).reshape(ne, nd, nd).astype(np.int64)
        cols = np.tile(dofs, (1, nd)).reshape(ne, nd, nd).astype(np.int64)
        keep = cols >= rows if upper else np.ones(rows.shape, bool)
        key = rows[keep] * ndofs + cols[keep]
        unique, inverse = np.unique(key, return_inverse=True)
        position = np.full(rows.shape, -1, dtype=np.int32 if len(unique) < 2 ** 31 else np.int64)
        position[keep] = inverse
        self.position = position
        self.indices = (unique % ndofs).astype(np.int32)
        counts = np.bincount(unique // ndofs, minlength=ndofs)
        self.indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
        self.diagonal = np.searchsorted(unique, np.arange(ndofs, dtype=np.int64) * (ndofs + 1))
        self.shape = (ndofs, ndofs)
        self.nnz = len(unique)
        self.upper = upper

    def matrix(self, data):
        K = sp.csr_matrix((data, self.indices, self.indptr), shape=self.shape)
        K.upper_triangle = self.upper       # read by ``linsolve``: which half it holds
        return K
