"""Nearly incompressible neo-Hookean solid, written for the five axisymmetric components of F.

    W(F) = G/2 (J^(-2/3) I1 - 3) + K/2 (J - 1)^2,   I1 = F : F,   J = det F

(the ABAQUS form the paper uses: C10 = G/2, D1 = 2/K). ``first_piola`` gives P = dW/dF and
``tangent`` gives A = d2W/dF2 in the component order (rr, rz, zr, zz, tt) of ``kinematics``. The
kernel runs point by point under numba: it was the largest cost of an assembly in plain numpy.
"""
import numba
import numpy as np


@numba.njit(cache=True, fastmath=False)
def _point(f, G, K, P, A, with_tangent, dJ):
    """P and (``with_tangent``) A at one point of F components f; dJ (5,) is scratch (dJ/dF
    on return): a per-point array allocated here cost a tenth of an assembly."""
    frr, frz, fzr, fzz, ftt = f[0], f[1], f[2], f[3], f[4]
    det2 = frr * fzz - frz * fzr
    J = det2 * ftt
    I1 = frr * frr + frz * frz + fzr * fzr + fzz * fzz + ftt * ftt
    dJ[0], dJ[1], dJ[2], dJ[3], dJ[4] = fzz * ftt, -fzr * ftt, -frz * ftt, frr * ftt, det2
    Jm23 = J ** (-2.0 / 3.0)
    # W_iso = G/2 (a I1 - 3) with a = J^(-2/3); da = -2/3 J^(-5/3) dJ
    c_da = -2.0 / 3.0 * Jm23 / J
    for a in range(5):
        P[a] = G * Jm23 * f[a] + 0.5 * G * I1 * c_da * dJ[a] + K * (J - 1.0) * dJ[a]
    if not with_tangent:
        return
    # d2a = 10/9 J^(-8/3) dJ dJ - 2/3 J^(-5/3) d2J
    c_dd = 10.0 / 9.0 * Jm23 / (J * J)
    for a in range(5):
        for b in range(5):
            A[a, b] = (0.5 * G * (2.0 * c_da * (f[a] * dJ[b] + dJ[a] * f[b])
                                  + I1 * c_dd * dJ[a] * dJ[b])
                       + K * dJ[a] * dJ[b])
        A[a, a] += G * Jm23
    # second derivatives of J: entries (rr,zz)=ftt, (rz,zr)=-ftt, (rr,tt)=fzz, (zz,tt)=frr,
    # (rz,tt)=-fzr, (zr,tt)=-frz
    s = 0.5 * G * I1 * c_da + K * (J - 1.0)
    pairs = ((0, 3, ftt), (1, 2, -ftt), (0, 4, fzz), (3, 4, frr), (1, 4, -fzr), (2, 4, -frz))
    for a, b, v in pairs:
        A[a, b] += s * v
        A[b, a] += s * v


@numba.njit(cache=True)
def _kernel(F, G, K, with_tangent):
    n = F.shape[1]
    P = np.empty((5, n))
    A = np.empty((5, 5, n))
    p = np.empty(5)
    a = np.empty((5, 5))
    dJ = np.empty(5)
    for k in range(n):
        _point(F[:, k].copy(), G, K, p, a, with_tangent, dJ)
        P[:, k] = p
        if with_tangent:
            A[:, :, k] = a
    return P, A


def stress_and_tangent(F, G, K, with_tangent=True):
    """P (5, ...) and A (5, 5, ...) at every point of F (5, ...)."""
    shape = F.shape[1:]
    P, A = _kernel(np.ascontiguousarray(F.reshape(5, -1)), float(G), float(K), with_tangent)
    return P.reshape((5,) + shape), A.reshape((5, 5) + shape)


def energy_density(F, G, K):
    J = (F[0] * F[3] - F[1] * F[2]) * F[4]
    I1 = np.sum(F * F, axis=0)
    return 0.5 * G * (J ** (-2.0 / 3.0) * I1 - 3.0) + 0.5 * K * (J - 1.0) ** 2
