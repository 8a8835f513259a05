"""The critical mode of a tangent and where it sits.

At a limit point the tangent stiffness has a zero eigenvalue; its eigenvector is the critical mode.
A global snap moves the whole shell; a local fold (the most compressed face folding near the pole)
or a surface crease moves a few elements at one face. The participation ratio

    PR = (sum phi_i^2)^2 / (n sum phi_i^4)

is about 1/2 for a mode spread over the shell and falls towards 1/n for a mode confined to a few
dofs; below ``LOCAL_MODE_PARTICIPATION`` a mode is called local.
"""
import numpy as np
import scipy.sparse.linalg as spla

LOCAL_MODE_PARTICIPATION = 0.05


def participation_ratio(phi):
    phi2 = phi * phi
    return float(phi2.sum() ** 2 / (len(phi) * (phi2 * phi2).sum()))


def critical_mode(problem, u, lam):
    """(eigenvalue nearest zero, participation ratio of its mode) of the free-dof tangent."""
    _, K, _ = problem.reduced(u, lam)
    K = 0.5 * (K + K.T)
    shift = -1e-6 * abs(K.diagonal()).mean()  # just below zero: a singular K is not inverted
    vals, vecs = spla.eigsh(K, k=1, sigma=shift, which="LM")
    return float(vals[0]), participation_ratio(vecs[:, 0])


def lowest_eigenvalue(problem, u, lam):
    return critical_mode(problem, u, lam)[0]
