"""Axisymmetric total-Lagrangian kinematics: the vocabulary the forms are written in.

A displacement u = (u_r(R, Z), u_z(R, Z)) of the reference section gives the deformation
gradient in the cylindrical basis

    F = [[1 + du_r/dR,  du_r/dZ,      0        ],
         [du_z/dR,      1 + du_z/dZ,  0        ],
         [0,            0,            1 + u_r/R]]

stored as its five non-zero components in the order (rr, rz, zr, zz, tt). The volume element of
the solid of revolution is 2 pi R dR dZ: defined here once, for every form that integrates over it.
"""
import numpy as np

IDENTITY = np.array([1.0, 0.0, 0.0, 1.0, 1.0])


def radius(basis):
    """Reference radius R at the quadrature points, shape (nelems, nqp)."""
    return np.asarray(basis.global_coordinates())[0]


def volume_weight(basis):
    """2 pi R times the quadrature weight and Jacobian: integrates over the solid of revolution."""
    return 2.0 * np.pi * radius(basis) * basis.dx


def gradient_operator(basis):
    """B[c, i, e, q]: component c of Grad v for local basis function i (F = I + B u_e).

    Constant in a total-Lagrangian model, so it is built once per mesh.
    """
    R = radius(basis)
    B = np.empty((5, basis.Nbfun) + R.shape)
    for i, (phi,) in enumerate(basis.basis):
        B[0, i] = phi.grad[0, 0]
        B[1, i] = phi.grad[0, 1]
        B[2, i] = phi.grad[1, 0]
        B[3, i] = phi.grad[1, 1]
        B[4, i] = np.asarray(phi)[0] / R   # hoop stretch: quadrature points never sit on the axis
    return B


def deformation_gradient(B, u_local):
    """F components (5, nelems, nqp) from element displacements u_local (Nbfun, nelems)."""
    return IDENTITY[:, None, None] + np.einsum("cieq,ie->ceq", B, u_local)
