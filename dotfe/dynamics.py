"""Inertia of the dot: the consistent mass matrix and the natural frequency of a state.

    M_ij = rho int phi_i . phi_j dV,   dV = 2 pi R dR dZ (``kinematics.volume_weight``)

The lowest axisymmetric vibration of the ON state, K phi = omega^2 M phi with K the clamped
tangent at dP = 0 and no field, sets the time scale of a snap: ``cell`` reduces the snap to one
degree of freedom along the FE's equilibrium path, with this frequency and a damping ratio. It
is computed at the reference density and scales as sqrt(rho_ref / rho) (K does not depend on
rho), so the density stays a parameter of the device.
"""
import numpy as np
import scipy.sparse.linalg as spla

from dotfe import kinematics as kin
from dotfe.surface_file import REFERENCE_DENSITY   # the surface stores frequencies at it
from dotfe.assembly import CsrPattern
from dotfe.loading import _tangent



def mass_matrix(model, density=REFERENCE_DENSITY):
    """Consistent mass matrix (csr) of the plate's (r, z) section, solid of revolution."""
    basis = model.plate.basis
    phi = np.array([np.asarray(p[0]) for p in basis.basis])     # (Nbfun, 2, nelems, nqp)
    dV = kin.volume_weight(basis)
    m_local = density * np.einsum("iceq,jceq,eq->eij", phi, phi, dV)
    return CsrPattern(model.dofs, model.ndofs).matrix(np.ascontiguousarray(m_local))


def natural_frequency(fab, u=None, density=REFERENCE_DENSITY):
    """Lowest vibration frequency (Hz) of the clamped dot about the equilibrium u (default ON)."""
    u = fab.u_on if u is None else u
    problem = fab.clamped_problem(_tangent(fab.model))
    _, K, _ = problem.reduced(u, 0.0)
    free = problem.free
    M = mass_matrix(fab.model, density)[free][:, free].tocsc()
    K = 0.5 * (K + K.T)
    vals = spla.eigsh(K, k=1, M=M, sigma=0.0, which="LM", return_eigenvectors=False)
    return float(np.sqrt(max(vals[0], 0.0)) / (2 * np.pi))
