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



# Creasing of a neo-Hookean surface under plane-strain compression sets in at a stretch of about
# 0.65 (Hong, Zhao and Suo, Appl. Phys. Lett. 95, 111901, 2009), well before Biot's linear
# wrinkling at 0.54: a crease is a large-amplitude, short-wavelength instability that no mesh
# here resolves. The half-space, plane-strain value is a guide for a bent plate, not a bound.
CREASE_STRETCH = 0.65
POLE_REGION = 0.25     # the pole region: R < 0.25 a0, where the concave face is most compressed


def min_pole_stretch(model, u):
    """Smallest principal stretch at the quadrature points of the pole region (R < a0 / 4)."""
    F = model.deformation_gradient(u)
    near = model.R < POLE_REGION * model.plate.plate_radius
    a = F[0] ** 2 + F[2] ** 2            # C = F^T F in the (r, z) block, and the hoop C_tt
    b = F[0] * F[1] + F[2] * F[3]
    d = F[1] ** 2 + F[3] ** 2
    c_min = 0.5 * (a + d) - np.sqrt(0.25 * (a - d) ** 2 + b * b)
    return float(np.sqrt(min(c_min[near].min(), (F[4][near] ** 2).min())))
