"""The free-dof tangent of a thin strip, factorized as a band.

Numbered through the thickness first (by reference R, then Z), the plate's P2 tangent is a band
of half-width w = 57 whatever the plate's length, so a banded Cholesky (LAPACK ``pbtrf``)
costs n w^2 flops: 0.56 ms against SuperLU's 2.8 ms (and 0.25 ms of free-dof slicing) on the
production mesh's 1,339 free dofs, 2.4 against 13 ms at t = 0.05 mm (5,239; 2-core x86_64
VM). Where Cholesky fails the tangent is not positive definite (past a fold, or a tangent with
a negative eigenvalue) and a banded LU with partial pivoting (``gbtrf``) takes over; whether
Cholesky succeeded is the stability test the fold checks need (a stable state's tangent is
positive definite) at no extra cost.

A few "border" dofs outside the band (the indenter's height, coupled to every node in contact)
are eliminated by their Schur complement S = K_ee - K_eb A^-1 K_be: K is positive definite iff
A and S are (Haynsworth's inertia additivity).

The tangents factorized here are symmetric (second derivatives of a potential; ``tests``
check it), so the band is read from the upper triangle.
"""
import numba
import numpy as np
from scipy.linalg import lapack


class BandLayout:
    """Where each dof of a problem goes: its place in the band (-1: held or border), the border
    dofs, and the map back to the problem's free-dof order. Built once per problem."""

    def __init__(self, ndofs, free, band_order=None):
        band_order = np.arange(ndofs) if band_order is None else np.asarray(band_order)
        is_free = np.zeros(ndofs, bool)
        is_free[free] = True
        banded = band_order[is_free[band_order]]
        in_band = np.zeros(ndofs, bool)
        in_band[banded] = True
        self.border = free[~in_band[free]]              # free dofs left out of the band
        self.position = np.full(ndofs, -1)
        self.position[banded] = np.arange(len(banded))
        self.position[self.border] = len(banded) + np.arange(len(self.border))
        self.n_band = len(banded)
        self.half_width = 0         # of the last matrix factorized (a mesh's does not change)
        # free[k] sits at combined place to_combined[k] (band places first, then the border)
        self.to_combined = self.position[free]

    def factorize(self, K):
        """``Factorized`` of the free-dof block of a full-dof csr matrix K."""
        return Factorized(self, K)

    def positive_definite(self, K):
        """Whether the free-dof block of K is positive definite: its banded Cholesky, and no LU
        where that fails (the sign of a stability check needs no eigen-solve)."""
        return Factorized(self, K, sign_only=True).positive_definite


@numba.njit(cache=True)
def _scatter(indptr, indices, data, position, nb, w, lu_storage, ab, K_be, K_ee):
    """Add a csr matrix's free-dof entries into LAPACK band storage ab (the upper triangle as
    ``pbtrf`` reads it, or the whole band with room for ``gbtrf``'s fill) and the border blocks.
    Returns the largest |i - j| of a band entry: where it is not w, entries outside the band were
    left out (or the band is wider than the matrix's) and the caller scatters again."""
    widest = 0
    for row in range(len(indptr) - 1):
        i = position[row]
        if i < 0:
            continue
        for k in range(indptr[row], indptr[row + 1]):
            j = position[indices[k]]
            if j < 0:
                continue
            if i < nb and j < nb:
                widest = max(widest, abs(i - j))
                if abs(i - j) > w:
                    continue
                if lu_storage:
                    ab[2 * w + i - j, j] += data[k]
                elif i <= j:
                    ab[w + i - j, j] += data[k]
            elif i < nb:
                K_be[i, j - nb] += data[k]
            elif j >= nb:
                K_ee[i - nb, j - nb] += data[k]
    return widest


class Factorized:
    """A factorization of the free-dof tangent; ``solve`` takes and returns vectors (or columns)
    in the problem's free-dof order. ``positive_definite`` says whether Cholesky succeeded;
    with ``sign_only`` a failed Cholesky is not followed by an LU (nothing to solve with)."""

    def __init__(self, layout, K, sign_only=False):
        self.layout = layout
        K = K.tocsr()
        nb, ne = layout.n_band, len(layout.border)
        self.nb, self.ne = nb, ne
        csr = (K.indptr, K.indices, K.data, layout.position, nb)
        # the band's half-width: the last matrix's, checked (and if need be redone) by the scatter
        w = layout.half_width
        while True:
            K_be, K_ee = np.zeros((nb, ne)), np.zeros((ne, ne))
            ab = np.zeros((w + 1, nb), order="F")        # LAPACK's layout: no copy
            widest = _scatter(*csr, w, False, ab, K_be, K_ee)
            if widest == w:
                break
            w = layout.half_width = widest
        self.w = w
        factor, info = lapack.dpbtrf(ab, overwrite_ab=1)
        self.positive_definite = info == 0
        if self.positive_definite:
            self._band = ("cholesky", factor)
        elif sign_only:
            self._band = None            # nothing to solve with
            return
        else:
            ab = np.zeros((3 * w + 1, nb), order="F")
            _scatter(*csr, w, True, ab, np.zeros((nb, ne)), np.zeros((ne, ne)))
            lu, piv, info = lapack.dgbtrf(ab, w, w, overwrite_ab=1)
            if info > 0:
                raise FloatingPointError("singular tangent")
            self._band = ("lu", lu, piv)
        if ne:
            self._border(K_be, K_ee)

    def _border(self, K_be, K_ee):
        """The Schur complement of the border dofs."""
        self.K_be = K_be
        self.Y = self._band_solve(K_be)                   # A^-1 K_be
        self.S = K_ee - K_be.T @ self.Y
        if self.positive_definite:
            self.positive_definite = bool(np.all(np.linalg.eigvalsh(self.S) > 0))

    def _band_solve(self, b):
        if self._band[0] == "cholesky":
            x, info = lapack.dpbtrs(self._band[1], b)
        else:
            x, info = lapack.dgbtrs(self._band[1], self.w, self.w, b, self._band[2])
        return x

    def solve(self, b):
        """K^-1 b on the free dofs, b (n,) or (n, k) in the problem's free-dof order."""
        b = np.asarray(b, dtype=float)
        to = self.layout.to_combined
        c = np.empty_like(b)
        c[to] = b
        x = np.empty_like(c)
        x[: self.nb] = self._band_solve(c[: self.nb])
        if self.ne:
            xe = np.linalg.solve(self.S, c[self.nb:] - self.K_be.T @ x[: self.nb])
            x[: self.nb] -= self.Y @ xe
            x[self.nb:] = xe
        return x[to]
