"""Sparse direct solvers for the 3-D tangent, chosen by measurement (benchmarks/bench_solid3d.py).

- ``pardiso``: Intel MKL PARDISO, symmetric indefinite (mtype -2, upper triangle), METIS
  ordering once per sparsity pattern, then numerical refactorizations only; it also reports
  the tangent's inertia (the number of negative eigenvalues), which tells a stable state from
  an unstable one along a path. Through ``pypardiso``'s library loader (PyPI; MKL's wheels
  install about 1 GB, so it is an optional extra, not a default dependency).
- ``superlu``: scipy's SuperLU on the full matrix, COLAMD ordering (measured: on an 8,235-unknown
  tangent 3.5 s against 23 s with minimum degree on A^T + A). Always available, and 4 to 10
  times slower than PARDISO here.

``default_backend()`` takes PARDISO where it is installed.
"""
import ctypes

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

BACKENDS = ("pardiso", "superlu")


def pardiso_available():
    try:
        import pypardiso  # noqa: F401
    except ImportError:
        return False
    return True


def default_backend():
    return "pardiso" if pardiso_available() else "superlu"


def needs_upper(backend):
    """Whether the backend reads only the upper triangle of a symmetric matrix."""
    return backend == "pardiso"


class SuperLU:
    """Factorization by scipy's SuperLU; ``negative_eigenvalues`` is unknown (None)."""
    negative_eigenvalues = None

    def __init__(self, K, ordering="COLAMD"):
        self.lu = spla.splu(K.tocsc(), permc_spec=ordering)

    def solve(self, b):
        return self.lu.solve(np.asarray(b, float))


class _Pardiso:
    """One MKL PARDISO handle for one sparsity pattern: analysis once, refactorize per call."""

    def __init__(self):
        from pypardiso import PyPardisoSolver
        self._fn = PyPardisoSolver().libmkl.pardiso      # pypardiso finds MKL's mkl_rt
        i32p = ctypes.POINTER(ctypes.c_int32)
        self._fn.argtypes = [ctypes.POINTER(ctypes.c_int64)] + [i32p] * 5 + [ctypes.c_void_p] \
            + [i32p] * 6 + [ctypes.c_void_p] * 2 + [i32p]
        self._fn.restype = None
        self.pt = np.zeros(64, dtype=np.int64)
        self.iparm = np.zeros(64, dtype=np.int32)
        iparm = {0: 1, 1: 2, 7: 2, 9: 8, 10: 0, 12: 0, 17: -1, 20: 1, 34: 1}
        for k, v in iparm.items():  # user values, METIS, 2 refinements, 1e-8 pivot perturbation,
            self.iparm[k] = v       # Bunch-Kaufman, zero-based indices
        self.pattern = None
        self.matrix = None

    def _call(self, phase, A, b=None, x=None):
        err = ctypes.c_int32(0)
        i = lambda v: ctypes.byref(ctypes.c_int32(v))  # noqa: E731
        nrhs = 1 if b is None or b.ndim == 1 else b.shape[1]
        b = np.zeros(A.shape[0]) if b is None else b
        x = np.zeros_like(b) if x is None else x
        self._fn(self.pt.ctypes.data_as(ctypes.POINTER(ctypes.c_int64)), i(1), i(1), i(-2),
                 i(phase), i(A.shape[0]), A.data.ctypes.data,
                 A.indptr.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)),
                 A.indices.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)),
                 np.zeros(1, np.int32).ctypes.data_as(ctypes.POINTER(ctypes.c_int32)), i(nrhs),
                 self.iparm.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)), i(0),
                 b.ctypes.data, x.ctypes.data, ctypes.byref(err))
        if err.value != 0:
            raise FloatingPointError(f"PARDISO error {err.value} in phase {phase}")
        return x

    def factorize(self, A):
        key = (A.shape[0], A.nnz, A.indptr.ctypes.data, A.indices.ctypes.data)
        if self.pattern != key:
            self._call(11, A)
            self.pattern = key
        self.matrix = A          # PARDISO keeps pointers to it: keep it alive
        self._call(22, A)
        return self

    @property
    def negative_eigenvalues(self):
        return int(self.iparm[22])

    def solve(self, b):
        b = np.asfortranarray(b, dtype=float)
        return self._call(33, self.matrix, b, np.zeros_like(b))

    def release(self):
        if self.pattern is not None:
            self._call(-1, sp.csr_matrix((1, 1)))
            self.pattern = None


class LinearSolver:
    """Factorizes tangents of one pattern with the chosen backend: ``factorize(K).solve(b)``."""

    def __init__(self, backend=None):
        self.backend = backend or default_backend()
        if self.backend not in BACKENDS:
            raise ValueError(f"linear solver must be one of {BACKENDS}, got {self.backend!r}")
        if self.backend == "pardiso":
            if not pardiso_available():
                raise RuntimeError("the pardiso solver needs pypardiso and MKL: "
                                   "pip install pypardiso (about 1 GB)")
            self._pardiso = _Pardiso()

    def factorize(self, K):
        """Factorize a tangent from ``assembly`` (full, or its upper triangle: either works
        with either backend, converted if need be; the model's pattern should match)."""
        upper = getattr(K, "upper_triangle", False)
        if self.backend == "pardiso":
            K = K.tocsr() if upper else sp.triu(K, format="csr")
            K.indptr = K.indptr.astype(np.int32, copy=False)
            K.indices = K.indices.astype(np.int32, copy=False)
            return self._pardiso.factorize(K)
        return SuperLU(K + sp.triu(K, 1).T if upper else K)
