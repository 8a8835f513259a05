"""Element loops of the elastic assembly, compiled by numba, and a reusable CSR pattern.

    F = I + B u^e,   f_i^e = sum_q dV_q B_ci P_c(F),   k_ij^e = sum_q dV_q B_ci A_cd(F) B_dj

(A = d2W/dF2 is symmetric, so is k). In numpy these were einsum contractions over (component,
function, element, point) and a COO to CSR conversion per Newton iteration: half the cost of a
solve step. Fused point by point they are about 3 times faster (benchmarks/bench_material.py).
"""
import numba
import numpy as np
import scipy.sparse as sp

from dotfe.kinematics import IDENTITY
from dotfe.material import _point


@numba.njit(cache=True)
def element_arrays(Bt, u_local, dV, G, K, with_tangent):
    """Element forces f (ne, nb), tangents k (ne, nb, nb) and the smallest det F.

    Bt is the gradient operator laid out (element, point, component, function) so that each
    point's work reads contiguous memory; u_local is (element, function).
    """
    ne, nq, nc, nb = Bt.shape
    f = np.zeros((ne, nb))
    k = np.zeros((ne, nb, nb)) if with_tangent else np.zeros((0, nb, nb))
    F = np.empty(nc)
    P = np.empty(nc)
    A = np.empty((nc, nc))
    AB = np.empty((nc, nb))
    min_det = np.inf
    for e in range(ne):
        for q in range(nq):
            B = Bt[e, q]
            for c in range(nc):
                s = IDENTITY[c]
                for i in range(nb):
                    s += B[c, i] * u_local[e, i]
                F[c] = s
            det = (F[0] * F[3] - F[1] * F[2]) * F[4]
            min_det = min(min_det, det)
            if det <= 0.0:
                return f, k, min_det
            _point(F, G, K, P, A, with_tangent)
            w = dV[e, q]
            for i in range(nb):
                s = 0.0
                for c in range(nc):
                    s += B[c, i] * P[c]
                f[e, i] += s * w
            if not with_tangent:
                continue
            # inner loops run over the contiguous function index
            for c in range(nc):
                for j in range(nb):
                    AB[c, j] = 0.0
                for d in range(nc):
                    a = A[c, d] * w
                    for j in range(nb):
                        AB[c, j] += a * B[d, j]
            for i in range(nb):
                for c in range(nc):
                    b = B[c, i]
                    for j in range(i, nb):
                        k[e, i, j] += b * AB[c, j]
        if with_tangent:
            for i in range(nb):
                for j in range(i):
                    k[e, i, j] = k[e, j, i]
    return f, k, min_det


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

    def matrix(self, k_local):
        """CSR matrix of element matrices k_local (nelems, Nbfun, Nbfun)."""
        data = np.bincount(self.position, k_local.ravel(), minlength=self.nnz)
        return sp.csr_matrix((data, self.indices.copy(), self.indptr.copy()), shape=self.shape)
