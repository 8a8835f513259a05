"""Step 3 of the paper: a rigid, flat, frictionless indenter (diameter 0.8 D) presses the pole.

The indenter is a rigid body: its height z_I is one more unknown and the force pressing it down
is the load. Contact with the top face is a penalty, node by node, for the nodes under the
indenter's face (current r < 0.4 D); frictionless, so it acts on u_z only:

    Pi = Pi_shell(u) + k/2 sum_i <z_i - z_I>_+^2 + F z_I

Tracing F by pseudo-arclength (``loading.trace_snap``), like the field and the pressure, passes
limit points of the force and of the travel alike. The blocking force is the largest F on the
path before the dot snaps (the force falls 10 % past a fold) or is pressed flat (the pole
reaches the clamp plane): the paper's "maximum of f, beyond which the shell undergoes
snap-through" (section 5.1). The
penalty k = 1e4 E t keeps the penetration near 1e-4 t; ten times softer moves the blocking
force by 0.005 % at t = 0.2 mm and 0.3 % at t = 0.1 mm.
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from dotfe.continuation import Problem, newton
from dotfe.loading import trace_snap, _tangent

INDENTER_DIAMETER_RATIO = 0.8   # paper sections 3.1 and 5.2
# A fold of the force after which it falls less than this and climbs again is the ring-contact
# transition inside the contact (the flattened cap buckles into a dimple), not the snap: the
# dot is still ON. The blocking force is the largest force before a fall of 10 %, or before
# the pole is pressed down to the clamp plane (the dot is then flat: erased).
SNAP_FORCE_DROP = 0.10
PENALTY = 1e4                   # contact stiffness per node, in units of E t


@dataclass
class IndentationResult:
    blocking_force: float        # N
    travel: np.ndarray           # indenter travel from first touch (m)
    force: np.ndarray            # indenter force (N)
    folds: list
    path: list                   # the PathPoints (shell dofs + indenter z, force)


class _Indenter:
    """Residual and tangent of shell + rigid indenter; the last dof is the indenter's z."""

    def __init__(self, fab, pressure):
        self.plate = fab.plate
        self.n = fab.model.ndofs
        self.shell = _tangent(fab.model, pressure=pressure)
        self.top = self.plate.top_face()
        self.radius = 0.5 * INDENTER_DIAMETER_RATIO * fab.design.diameter
        self.k = PENALTY * fab.material.youngs_modulus * fab.design.thickness

    def gaps(self, U):
        """Penetration of every top-face node under the indenter (<= 0 where not in contact)."""
        idx = self.top
        r = self.plate.locations[0, idx] + U[self.plate.r_dofs[idx]]
        z = self.plate.locations[1, idx] + U[self.plate.z_dofs[idx]]
        return np.where(r < self.radius, z - U[self.n], -np.inf)

    def tangent(self, U, force):
        r, K, _ = self.shell(U[: self.n], 0.0)
        g = self.gaps(U)
        act = g > 0
        zd = self.plate.z_dofs[self.top[act]]
        kg = self.k * g[act]
        R = np.append(r, force - kg.sum())
        R[zd] += kg
        m = len(zd)
        ones = np.ones(m)
        C = sp.coo_matrix((np.r_[self.k * ones, -self.k * ones, -self.k * ones, [self.k * m]],
                           (np.r_[zd, zd, np.full(m, self.n), [self.n]],
                            np.r_[zd, np.full(m, self.n), zd, [self.n]])),
                          shape=(self.n + 1, self.n + 1))
        K = sp.bmat([[K, None], [None, sp.csr_matrix((1, 1))]], format="csr") + C.tocsr()
        dR = np.zeros(self.n + 1)
        dR[self.n] = 1.0
        return R, K, dR


def blocking_force(fab, u_start, pressure=0.0):
    """Press the ON state ``u_start`` (equilibrated at ``pressure``) until it snaps."""
    ind = _Indenter(fab, pressure)
    t, E = fab.design.thickness, fab.material.youngs_modulus
    base = fab.clamped_problem(ind.shell)
    problem = Problem(ind.tangent, ind.n + 1, base.fixed, base.fixed0, None,
                      u_scale=t, lam_scale=E * t ** 2, force_scale=E * t ** 2)
    # first touch: a small force on the pole, equilibrated (the indenter needs a contact)
    z_top = ind.gaps(np.append(u_start, 0.0))
    touch = 1e-4 * E * t ** 2
    U0 = np.append(u_start, np.max(z_top) - touch / ind.k)
    U0, _ = newton(problem, U0, touch)
    snap = trace_snap(fab, problem, U0, touch, unload=SNAP_FORCE_DROP, ends_flat=True)
    z = np.array([p.u[ind.n] for p in snap.path])
    blocking = max(float(snap.loads.max()), max((f.load for f in snap.folds), default=0.0))
    return IndentationResult(blocking, z[0] - z, snap.loads, snap.folds, snap.path)
