"""Element loops of the elastic assembly, compiled by numba, and a reusable CSR pattern.

    F = I + B u^e,   f_i^e = sum_q dV_q B_ci P_c(F),   k_ij^e = sum_q dV_q B_ci A_cd(F) B_dj

(A = d2W/dF2 is symmetric, so is k). In numpy these were einsum contractions over (component,
function, element, point) and a COO to CSR conversion per Newton iteration: half the cost of a
solve step. Fused point by point they are about 3 times faster (benchmarks/bench_material.py),
and twice that again where the loops skip B's structural zeros.
"""
import numba
import numpy as np
import scipy.sparse as sp

from dotfe.kinematics import IDENTITY
from dotfe.material import _point


@numba.njit(cache=True)
def element_arrays(Bt, u_local, dV, G, K, with_tangent, rf, zf, position, nnz):
    """Element forces f (ne, nb), the tangent's CSR data (nnz,) and the smallest det F.

    Bt is the gradient operator laid out (element, point, component, function) so that each
    point's work reads contiguous memory; u_local is (element, function). A u_r function
    (local indices rf) enters only F_rr, F_rz and F_tt, a u_z function (zf) only F_zr and F_zz:
    the loops run over these entries of B alone, half of them (twice as fast). Each element's
    (u_r, u_r), (u_r, u_z) and (u_z, u_z) blocks are summed in small dense arrays and added
    into the data at ``position`` (``CsrPattern.position``, (ne, nb, nb)) in the order a
    bincount over the element matrices would add them: the same sums to the last bit, without
    the (ne, nb, nb) array (0.8 of the time of the loops that filled it).
    """
    ne, nq, nc, nb = Bt.shape
    nr, nz = len(rf), len(zf)
    f = np.zeros((ne, nb))
    data = np.zeros(nnz if with_tangent else 0)
    F, P, A, dJ = np.empty(nc), np.empty(nc), np.empty((nc, nc)), np.empty(nc)
    br, bz = np.empty((nr, 3)), np.empty((nz, 2))        # B's entries (rr, rz, tt), (zr, zz)
    ABr, ABz = np.empty((nc, nr)), np.empty((nc, nz))    # w A B on the u_r and u_z columns
    krr, krz, kzz = np.empty((nr, nr)), np.empty((nr, nz)), np.empty((nz, nz))
    ke = np.empty((nb, nb))
    min_det = np.inf
    for e in range(ne):
        krr[:, :] = 0.0
        krz[:, :] = 0.0
        kzz[:, :] = 0.0
        for q in range(nq):
            B = Bt[e, q]
            for a in range(nr):
                br[a, 0], br[a, 1], br[a, 2] = B[0, rf[a]], B[1, rf[a]], B[4, rf[a]]
            for a in range(nz):
                bz[a, 0], bz[a, 1] = B[2, zf[a]], B[3, zf[a]]
            for c in range(nc):
                F[c] = IDENTITY[c]
            for a in range(nr):
                v = u_local[e, rf[a]]
                F[0] += br[a, 0] * v
                F[1] += br[a, 1] * v
                F[4] += br[a, 2] * v
            for a in range(nz):
                v = u_local[e, zf[a]]
                F[2] += bz[a, 0] * v
                F[3] += bz[a, 1] * v
            det = (F[0] * F[3] - F[1] * F[2]) * F[4]
            min_det = min(min_det, det)
            if det <= 0.0:
                return f, data, min_det
            _point(F, G, K, P, A, with_tangent, dJ)
            w = dV[e, q]
            for a in range(nr):
                f[e, rf[a]] += (br[a, 0] * P[0] + br[a, 1] * P[1] + br[a, 2] * P[4]) * w
            for a in range(nz):
                f[e, zf[a]] += (bz[a, 0] * P[2] + bz[a, 1] * P[3]) * w
            if not with_tangent:
                continue
            for c in range(nc):
                a0, a1, a2, a3, a4 = A[c, 0] * w, A[c, 1] * w, A[c, 2] * w, A[c, 3] * w, A[c, 4] * w
                for b in range(nr):
                    ABr[c, b] = a0 * br[b, 0] + a1 * br[b, 1] + a4 * br[b, 2]
                for b in range(nz):
                    ABz[c, b] = a2 * bz[b, 0] + a3 * bz[b, 1]
            for a in range(nr):
                b0, b1, b4 = br[a, 0], br[a, 1], br[a, 2]
                for b in range(nr):
                    krr[a, b] += b0 * ABr[0, b] + b1 * ABr[1, b] + b4 * ABr[4, b]
                for b in range(nz):
                    krz[a, b] += b0 * ABz[0, b] + b1 * ABz[1, b] + b4 * ABz[4, b]
            for a in range(nz):
                b2, b3 = bz[a, 0], bz[a, 1]
                for b in range(nz):
                    kzz[a, b] += b2 * ABz[2, b] + b3 * ABz[3, b]
        if with_tangent:
            for a in range(nr):                  # the (u_z, u_r) block by symmetry
                for b in range(nr):
                    ke[rf[a], rf[b]] = krr[a, b]
                for b in range(nz):
                    ke[rf[a], zf[b]] = krz[a, b]
                    ke[zf[b], rf[a]] = krz[a, b]
            for a in range(nz):
                for b in range(nz):
                    ke[zf[a], zf[b]] = kzz[a, b]
            for i in range(nb):
                for j in range(nb):
                    data[position[e, i, j]] += ke[i, j]
    return f, data, min_det


def component_functions(B):
    """(rf, zf) for ``element_arrays``: the local functions of u_r (B zero in F_zr, F_zz) and of
    u_z (B zero in F_rr, F_rz, F_tt), from a gradient operator B (c, i, e, q)."""
    radial = np.all(B[[2, 3]] == 0.0, axis=(0, 2, 3))
    axial = np.all(B[[0, 1, 4]] == 0.0, axis=(0, 2, 3))
    if not np.all(radial ^ axial):
        raise ValueError("every local function must move u_r or u_z alone")
    return np.nonzero(radial)[0], np.nonzero(axial)[0]


class CsrPattern:
    """The sparsity of a (Nbfun, nelems) dof map, built once; element matrices are summed into
    its data with one bincount."""

    def __init__(self, element_dofs, ndofs):
        dofs = element_dofs.T                                   # (nelems, Nbfun)
        nb = dofs.shape[1]
        rows = np.repeat(dofs, nb, axis=1).ravel()               # k[e, i, j] -> row dofs[e, i]
        cols = np.tile(dofs, (1, nb)).ravel()                    # k[e, i, j] -> col dofs[e, j]
        key = rows.astype(np.int64) * ndofs + cols
        unique, self.position = np.unique(key, return_inverse=True)
        self.indices = (unique % ndofs).astype(np.int32)
        counts = np.bincount(unique // ndofs, minlength=ndofs)
        self.indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
        self.shape = (ndofs, ndofs)
        self.nnz = len(unique)
        self.element_position = self.position.reshape(dofs.shape[0], nb, nb)   # k[e, i, j]'s

    def matrix(self, k_local):
        """CSR matrix of element matrices k_local (nelems, Nbfun, Nbfun)."""
        return self.from_data(self.data(k_local))

    def data(self, k_local):
        """The CSR data (nnz,) of element matrices k_local: sums of matrices are sums of these."""
        return np.bincount(self.position, k_local.ravel(), minlength=self.nnz)

    def from_data(self, data):
        """CSR matrix of this pattern with the given data (nnz,)."""
        return sp.csr_matrix((data, self.indices.copy(), self.indptr.copy()), shape=self.shape)

    def embedding(self, other):
        """Where each stored entry of ``other`` (a pattern of the same shape whose entries are
        all stored here, e.g. a boundary's) sits in this pattern's data: ``other``'s data d
        is ``e = zeros(nnz); e[embedding] = d`` here."""
        n = self.shape[1]
        def keys(pattern):
            rows = np.repeat(np.arange(pattern.shape[0]), np.diff(pattern.indptr))
            return rows.astype(np.int64) * n + pattern.indices
        mine, theirs = keys(self), keys(other)
        where = np.searchsorted(mine, theirs)
        if np.any(where >= len(mine)) or np.any(mine[np.minimum(where, len(mine) - 1)] != theirs):
            raise ValueError("the other pattern has entries this one does not store")
        return where


@numba.njit(cache=True)
def quadratic_element_matrices(Bt, At, w, k):
    """Add k[e] += sum_q w[e, q] B[e, q]^T A[e, q] B[e, q] for Bt (e, q, c, i), At (e, q, c, d):
    the element matrices of a second variation int (B v)^T A (B u) dV. A vector element's
    function moves one component, so most of B is zero (the Fourier modes' B_c: 3 of 5 rows at
    most, B_n's part proportional to n: 1); the loops skip its zeros, summing the rest in the
    same order (the same matrices to the last bit), in 0.6-0.85 of the time (the default
    mesh's B_0, B_1 and B' of both groups: 1.0-1.5 against 1.4-1.8 ms)."""
    ne, nq, nc, nb = Bt.shape
    AB = np.empty((nc, nb))
    for e in range(ne):
        for q in range(nq):
            B, A, wq = Bt[e, q], At[e, q], w[e, q]
            AB[:, :] = 0.0
            for d in range(nc):
                for j in range(nb):
                    bdj = B[d, j]
                    if bdj != 0.0:
                        for c in range(nc):
                            AB[c, j] += (A[c, d] * wq) * bdj
            for c in range(nc):
                for i in range(nb):
                    b = B[c, i]
                    if b != 0.0:
                        for j in range(nb):
                            k[e, i, j] += b * AB[c, j]
    return k
