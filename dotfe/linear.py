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

Where a tangent is not positive definite, ``negative_eigenvalues`` counts how many of its
eigenvalues are negative: by Sylvester's law of inertia, the number of negative pivots of its
LDL^T (the Sturm-sequence count of structural stability codes). LAPACK has no banded symmetric
indefinite factorization, so this one is compiled here, without pivoting: exact in exact
arithmetic wherever no pivot vanishes, and checked against dense eigenvalues in ``tests``.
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

    def negative_eigenvalues(self, K):
        """How many eigenvalues of the free-dof block of K are negative (its inertia, from the
        pivots of a banded LDL^T); None where a pivot vanishes (the count is then not known).
        Layouts with border dofs are not counted (none of the Fourier modes' has any)."""
        if len(self.border):
            raise ValueError("inertia of a layout with border dofs is not implemented")
        ab, _, _ = self.upper_band(K.tocsr())
        count = _negative_pivots(ab, self.half_width)
        return None if count < 0 else int(count)

    def add_upper(self, ab, K):
        """Add the free-dof entries of csr K into the band ab (this layout's half-width, upper
        storage), which must hold them all; K may have no border entries."""
        w, nb = self.half_width, self.n_band
        none = np.zeros((nb, 0))
        if len(self.border):
            raise ValueError("adding into the band of a layout with border dofs is not implemented")
        widest = _scatter(K.indptr, K.indices, K.data, self.position, nb, w, False, ab, none,
                          np.zeros((0, 0)))
        if widest > w:
            raise ValueError(f"entries {widest} off the diagonal: outside the band ({w})")
        return ab

    def upper_band(self, K):
        """The free-dof block of csr K: its band in LAPACK's upper storage (``pbtrf``'s) and
        its border blocks K_be, K_ee. The half-width is the last matrix's, checked by the
        scatter (and the scatter redone where this matrix's differs)."""
        nb, ne = self.n_band, len(self.border)
        while True:
            w = self.half_width
            K_be, K_ee = np.zeros((nb, ne)), np.zeros((ne, ne))
            ab = np.zeros((w + 1, nb), order="F")        # LAPACK's layout: no copy
            widest = _scatter(K.indptr, K.indices, K.data, self.position, nb, w, False, ab,
                              K_be, K_ee)
            if widest == w:
                return ab, K_be, K_ee
            self.half_width = widest


def band_positive_definite(ab):
    """Whether the symmetric band matrix in LAPACK's upper storage ab is positive definite (its
    Cholesky, ``pbtrf``, in place)."""
    _, info = lapack.dpbtrf(ab, overwrite_ab=1)
    return info == 0


def band_negative_eigenvalues(ab):
    """How many eigenvalues of the symmetric band matrix in upper storage ab are negative (the
    pivots of its LDL^T, in place); None where a pivot vanishes."""
    count = _negative_pivots(ab, ab.shape[0] - 1)
    return None if count < 0 else int(count)


@numba.njit(cache=True)
def combine_in_powers(out, p, q, r, x):
    """out = (p + x q) + x^2 r entrywise (arrays of out's shape), in numpy's order for that
    expression: the same values to the last bit, in one pass instead of four."""
    xx = x * x
    for j in range(out.shape[1]):
        for i in range(out.shape[0]):
            out[i, j] = (p[i, j] + x * q[i, j]) + xx * r[i, j]
    return out


@numba.njit(cache=True)
def subtract_linear(out, c, a, b, x):
    """out -= c (a + x b) entrywise, in numpy's order for that expression."""
    for j in range(out.shape[1]):
        for i in range(out.shape[0]):
            out[i, j] = out[i, j] - c * (a[i, j] + x * b[i, j])
    return out


@numba.njit(cache=True)
def _negative_pivots(ab, w):
    """The number of negative pivots of the LDL^T (no pivoting) of the symmetric band matrix
    whose upper triangle ab holds (A[i, j] = ab[w + i - j, j], i <= j), factorized in place;
    -1 where a pivot is zero or not finite."""
    n = ab.shape[1]
    row = np.empty(w + 1)
    negative = 0
    for k in range(n):
        d = ab[w, k]
        if d == 0.0 or not np.isfinite(d):
            return -1
        if d < 0.0:
            negative += 1
        last = min(n - 1, k + w)
        for j in range(k + 1, last + 1):            # row k of the remaining matrix
            row[j - k] = ab[w + k - j, j]
        for j in range(k + 1, last + 1):            # A[i, j] -= A[k, i] A[k, j] / d, i <= j
            f = row[j - k] / d
            if f == 0.0:
                continue
            for i in range(k + 1, j + 1):
                ab[w + i - j, j] -= f * row[i - k]
    return negative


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
        ab, K_be, K_ee = layout.upper_band(K)
        w = self.w = layout.half_width
        factor, info = lapack.dpbtrf(ab, overwrite_ab=1)
        self.positive_definite = info == 0
        if self.positive_definite:
            self._band = ("cholesky", factor)
        elif sign_only:
            self._band = None            # nothing to solve with
            return
        else:
            ab = np.zeros((3 * w + 1, nb), order="F")
            _scatter(K.indptr, K.indices, K.data, layout.position, nb, w, True, ab,
                     np.zeros((nb, ne)), np.zeros((ne, ne)))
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
