"""The 27-node triquadratic hexahedron: shape functions, Gauss rules and reference geometry.

Local node (i, j, k), each in {0, 1, 2} at xi = -1, 0, 1, is number i + 3 j + 9 k (``mesh``).
Full 3 x 3 x 3 Gauss integration. Quadratic elements are the non-locking choice here: in a thin
plate at K = 100 G an 8-node brick with full integration locks in shear and volume, a 27-node
one does not (``tests/test_solid3d.py`` checks a clamped plate's deflection against plate
theory).
"""
import numpy as np

GAUSS3 = (np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)]), np.array([5.0, 8.0, 5.0]) / 9.0)
GAUSS2 = (np.array([-1.0, 1.0]) / np.sqrt(3.0), np.array([1.0, 1.0]))


def lagrange2(x):
    """Quadratic Lagrange polynomials on {-1, 0, 1} and their derivatives at points x."""
    L = np.stack([0.5 * x * (x - 1), 1 - x * x, 0.5 * x * (x + 1)])
    dL = np.stack([x - 0.5, -2 * x, x + 0.5])
    return L, dL


def hex27_shape(points):
    """N (q, 27) and dN/dxi (q, 27, 3) at reference points (q, 3)."""
    L = [lagrange2(points[:, d]) for d in range(3)]
    q = len(points)
    N = np.empty((q, 27))
    dN = np.empty((q, 27, 3))
    for k in range(3):
        for j in range(3):
            for i in range(3):
                a = i + 3 * j + 9 * k
                Li, Lj, Lk = L[0][0][i], L[1][0][j], L[2][0][k]
                N[:, a] = Li * Lj * Lk
                dN[:, a, 0] = L[0][1][i] * Lj * Lk
                dN[:, a, 1] = Li * L[1][1][j] * Lk
                dN[:, a, 2] = Li * Lj * L[2][1][k]
    return N, dN


def quad9_shape(points):
    """N (q, 9) and dN/dxi (q, 9, 2) of the 9-node face (local i + 3 j) at points (q, 2)."""
    L = [lagrange2(points[:, d]) for d in range(2)]
    N = np.empty((len(points), 9))
    dN = np.empty((len(points), 9, 2))
    for j in range(3):
        for i in range(3):
            N[:, i + 3 * j] = L[0][0][i] * L[1][0][j]
            dN[:, i + 3 * j, 0] = L[0][1][i] * L[1][0][j]
            dN[:, i + 3 * j, 1] = L[0][0][i] * L[1][1][j]
    return N, dN


def tensor_rule(rule, dim):
    x, w = rule
    grids = np.meshgrid(*([x] * dim), indexing="ij")
    weights = np.meshgrid(*([w] * dim), indexing="ij")
    # first coordinate fastest, as the local node numbering
    pts = np.column_stack([g.transpose(*range(dim)[::-1]).ravel() for g in grids])
    wts = np.prod([g.transpose(*range(dim)[::-1]).ravel() for g in weights], axis=0)
    return pts, wts


def reference_geometry(X, elements, rule=GAUSS3):
    """Per element and Gauss point: dN/dX (e, q, 27, 3), dV = w det J (e, q), and the
    quadrature points' reference coordinates (e, q, 3)."""
    pts, wts = tensor_rule(rule, 3)
    N, dN = hex27_shape(pts)
    Xe = X[elements]                                   # (e, 27, 3)
    J = np.einsum("eaI,qad->eqId", Xe, dN)             # dX_I / dxi_d
    det = np.linalg.det(J)
    if np.any(det <= 0):
        raise ValueError("mesh has an inverted or degenerate element (det J <= 0)")
    Jinv = np.linalg.inv(J)                            # dxi_d / dX_I
    dNdX = np.einsum("qad,eqdI->eqaI", dN, Jinv)
    Xq = np.einsum("qa,eaI->eqI", N, Xe)
    return np.ascontiguousarray(dNdX), det * wts[None, :], Xq
