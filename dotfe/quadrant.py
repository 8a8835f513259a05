"""The four-quadrant remanence beyond its radial equivalent: its n = 4 harmonic as a load.

The paper's pattern (its equation 1; ``solid3d.model``) is B^r = -(B_r / sqrt 2)(sign x, sign y):
each quadrant magnetized along its diagonal, towards the centre. In polar components, with
phi = theta - pi/4 - k pi/2 in (-pi/4, pi/4) in quadrant k, B^r_R = -B_r cos(phi) and
B^r_Theta = B_r sin(phi): periodic in theta with period pi/2, so only harmonics n = 4m occur,

    B^r_R = -B_r [A_0 + sum_m (-1)^m A_m cos(4m theta)],   B^r_Theta = B_r sum_m (-1)^m B_m sin(4m theta)
    A_m = (4/pi) int cos(phi) cos(4m phi) dphi,            B_m = (4/pi) int sin(phi) sin(4m phi) dphi

over (-pi/4, pi/4): A_0 = 2 sqrt 2 / pi (``design.QUADRANT_TO_RADIAL``, all the axisymmetric
model keeps), A_1 = 4 sqrt 2 / (15 pi) = 0.120, B_1 = 16 sqrt 2 / (15 pi) = 0.480.

In a uniform axial field B^a = B_z e_z the magnetic energy -(1/mu0)(F B^r).B^a is linear in
F, a dead load; on the Fourier mode u_z = c(R, Z) cos(n theta), n = 4m (F_zR = c_R cos,
F_zTheta = -n c sin / R), its first variation is

    f_n[c] = (pi B_z B_r (-1)^m / mu0) int (A_m R c_R + n B_m c) dR dZ

(``harmonic_load``; the 3-D model's discrete load gives the same to 4e-6 on 48 x 10 cells,
``tests/test_quadrant.py``). It is a first-order load on mode n that the axisymmetric model
does not carry: at an axisymmetric state u0 the quadrant dot departs from it by
u_n = -K_n^-1 f_n to first order (``quadrant_response``). At t = 0.1 mm, lambda = 0.15 that
response is a third of the thickness (the largest |c| 0.33 t at 250 mT), and the 3-D dot with
the quadrants minus the one with the radial equivalent shows the same cos(4 theta) shape:
within 4 % of it at 50 mT and 16 % below it at 250 mT, where the response is no longer linear
(48 x 10 x 3 cells against the production axisymmetric mesh; 0 % against 4 elements through
t at 50 mT); at (0.175, 0.15) and (0.2, 0.15) 4-9 % below it from 100 to 500 mT, where it
reaches 0.11 and 0.08 t (``tests/test_quadrant.py`` checks a coarse mesh: marked long). There the 3-D dot with the quadrants loses its state at 269-280 mT, 36-37 % below
the one with the radial equivalent; at t = 0.2 mm, where the response stays under a tenth of t
at the threshold, the quadrants cost 0.8-0.9 %, and at (0.175, 0.15), 0.15 t, 1.7 % (README,
issue 16). So the size of u_n at the threshold says
where the radial equivalent, and every threshold the axisymmetric model gives, can be trusted.
"""
import numpy as np
import scipy.sparse.linalg as spla
from skfem import LinearForm

from dotfe.units import MU0


def harmonic_coefficients(m):
    """(A_m, B_m) of the quadrant pattern's harmonic 4m (closed form of the integrals above)."""
    if m == 0:
        return 2 * np.sqrt(2) / np.pi, 0.0
    lo, hi = 4 * m - 1, 4 * m + 1
    s_lo, s_hi = np.sin(lo * np.pi / 4), np.sin(hi * np.pi / 4)
    return (4 / np.pi) * (s_lo / lo + s_hi / hi), (4 / np.pi) * (s_lo / lo - s_hi / hi)


@LinearForm
def _load_shape(v, w):
    """A_m R c_R + n B_m c for the mode basis' c component (the dR dZ of the integral)."""
    return w.a_m * w.x[0] * v.grad[2][0] + w.n_mode * w.b_m * v[2]


def harmonic_load(fm, remanence, n=4):
    """f_n per unit axial field (N/T on the mode basis' dofs of ``fm``, a ``FourierModes``):
    the quadrant remanence's harmonic n = 4m (``remanence`` B_r in T) on the mode c cos(n theta)."""
    if n <= 0 or n % 4:
        raise ValueError(f"the quadrant pattern has harmonics n = 4, 8, 12, ... only, not {n}")
    m = n // 4
    a_m, b_m = harmonic_coefficients(m)
    shape = _load_shape.assemble(fm.basis, a_m=a_m, b_m=b_m, n_mode=float(n))
    return np.pi * remanence * (-1) ** m / MU0 * shape


def quadrant_response(fm, u0, field_z, remanence, n=4, pressure=0.0):
    """The first-order departure u_n = -K_n^-1 f_n (m, on the mode basis' dofs: a, b, c of
    cos, sin, cos(n theta)) of the quadrant dot from the axisymmetric state u0 in the axial
    field ``field_z`` (T, signed: negative points down) at the pressure difference
    ``pressure`` (Pa)."""
    Kr = fm.reduce(fm.stiffness(u0, n, pressure), n)
    free = fm.kept_dofs(n)
    f = field_z * harmonic_load(fm, remanence, n)[free]
    u = np.zeros(fm.basis.N)
    u[free] = -spla.spsolve(Kr.tocsc(), f)
    return u


def largest_axial(fm, u_mode):
    """The largest |c| (m) of a mode vector: the amplitude of its axial displacement."""
    return float(np.abs(u_mode[fm.axial_dofs()]).max())
