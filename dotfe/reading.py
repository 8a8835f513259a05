"""Step 3 of the paper: a rigid, flat, frictionless indenter (diameter 0.8 D) presses the pole.

The indenter is a rigid body: its height z_I is one more unknown and the force pressing it down
is the load. Contact with the top face is a penalty, node by node, for the nodes under the
indenter's face (current r < 0.4 D, with a smooth rim weight s(r) over the last 0.02 D);
frictionless, so it acts on u_z only:

    Pi = Pi_shell(u) + k sum_i s(r_i) H(<z_i - z_I>_+) + F z_I,   H(g) -> g^2 / 2 past a ramp

Tracing F by pseudo-arclength (``loading.trace_snap``), like the field and the pressure, passes
limit points of the force and of the travel alike. The blocking force is the largest F on the
path before the dot snaps (the force falls 10 % past a fold) or is pressed flat (the pole
reaches the clamp plane): the paper's "maximum of f, beyond which the shell undergoes
snap-through" (section 5.1). The penalty k = 1e4 E t, ramped in over 1e-3 t of penetration,
keeps the penetration near 1e-4 t; the blocking force at t = 0.2 mm agrees with an exact
(Lagrange, active-set) contact under displacement control to 0.01 % (60.23 mN both).
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from dotfe.continuation import NewtonOptions, Problem, TraceOptions, Tracer, newton
from dotfe.indenter_shape import (CONTACT_RAMP_RATIO, INDENTER_DIAMETER_RATIO,
                                   RIM_WIDTH_RATIO, SNAP_FORCE_DROP, smooth_rim)
from dotfe.loading import trace_snap, _tangent

PENALTY = 1e4                   # contact stiffness per node, in units of E t
# each node that comes into contact costs the corrector a few iterations whatever the step, so
# the indentation path's steps aim at more of them than the load paths' (half the iterations)
READING_TRACE = TraceOptions(ds=0.1, ds_max=0.4, target_iterations=8)


@dataclass
class IndentationResult:
    blocking_force: float        # N
    travel: np.ndarray           # indenter travel from first touch (m)
    force: np.ndarray            # indenter force (N)
    folds: list
    path: list                   # the PathPoints (shell dofs + indenter z, force)
    tracer: object = None        # the path's Tracer (states between its points)


class _Indenter:
    """Residual and tangent of shell + rigid indenter; the last dof is the indenter's z."""

    def __init__(self, fab, pressure):
        self.plate = fab.plate
        self.n = fab.model.ndofs
        self.shell = _tangent(fab.model, pressure=pressure)
        self.top = self.plate.top_face()
        self.radius = 0.5 * INDENTER_DIAMETER_RATIO * fab.design.diameter
        self.k = PENALTY * fab.material.youngs_modulus * fab.design.thickness
        self.rim_width = RIM_WIDTH_RATIO * fab.design.diameter
        self.delta = CONTACT_RAMP_RATIO * fab.design.thickness

    def _rim(self, r):
        return smooth_rim(r, self.radius, self.rim_width)

    def current(self, U):
        idx = self.top
        r = self.plate.locations[0, idx] + U[self.plate.r_dofs[idx]]
        z = self.plate.locations[1, idx] + U[self.plate.z_dofs[idx]]
        return r, z

    def gaps(self, U):
        """Penetration of every top-face node under the indenter (<= 0 where not in contact)."""
        r, z = self.current(U)
        return np.where(r < self.radius, z - U[self.n], -np.inf)

    def _contact(self, g):
        """Force law k h(g) of a node, its slope h' and its energy k H(g) (dH = h): a penalty
        whose stiffness ramps up over the first ``delta`` of penetration instead of jumping on
        at g = 0, so a node at the edge of a contact ring can come and go without Newton
        cycling between the two stiffnesses."""
        d = self.delta
        lo = g < d
        h = np.where(lo, g * g / (2 * d), g - d / 2)
        dh = np.where(lo, g / d, 1.0)
        H = np.where(lo, g ** 3 / (6 * d), g * g / 2 - d * g / 2 + d * d / 6)
        return h, dh, H

    def tangent(self, U, force, with_tangent=True):
        """Shell plus contact energy k s(r_i) H(g_i), g_i = z_i - z_I > 0, plus F z_I."""
        r_shell, K, _ = self.shell(U[: self.n], 0.0, with_tangent)
        r, z = self.current(U)
        g = z - U[self.n]
        act = (g > 0) & (r < self.radius)
        s, ds, d2s = self._rim(r[act])
        h, dh, H = self._contact(g[act])
        rd, zd = self.plate.r_dofs[self.top[act]], self.plate.z_dofs[self.top[act]]
        k, n = self.k, self.n
        R = np.append(r_shell, force - np.sum(k * s * h))
        R[zd] += k * s * h
        R[rd] += k * ds * H
        dR = np.zeros(n + 1)
        dR[n] = 1.0
        if not with_tangent:
            return R, None, dR
        iz = np.full(len(zd), n)
        cols = np.r_[zd, iz, zd, iz, rd, zd, rd, iz, rd]
        rows = np.r_[zd, zd, iz, iz, rd, rd, zd, rd, iz]
        vals = np.r_[k * s * dh, -k * s * dh, -k * s * dh, k * s * dh, k * d2s * H,
                     k * ds * h, k * ds * h, -k * ds * h, -k * ds * h]
        C = sp.coo_matrix((vals, (rows, cols)), shape=(n + 1, n + 1)).tocsr()
        K = K.tocsr()          # one empty row and column more (bmat cost more than the rest)
        K = sp.csr_matrix((K.data, K.indices, np.append(K.indptr, K.indptr[-1])),
                          shape=(n + 1, n + 1)) + C
        return R, K, dR


def indentation_problem(fab, pressure=0.0):
    """The shell and the rigid indenter at chamber pressure ``pressure``: (``_Indenter``, its
    ``Problem``), the force the path's load."""
    ind = _Indenter(fab, pressure)
    t, E = fab.design.thickness, fab.material.youngs_modulus
    base = fab.clamped_problem(ind.shell)
    # the indenter's height, coupled to every node in contact, is the band's border
    problem = Problem(ind.tangent, ind.n + 1, base.fixed, base.fixed0, None,
                      u_scale=t, lam_scale=E * t ** 2, force_scale=E * t ** 2,
                      band_order=fab.model.band_order)
    return ind, problem


def indentation_tracer(fab, pressure=0.0, opts=None):
    """The ``Tracer`` a ``blocking_force`` path was traced with (it holds no state of the
    path): states between its points, in a process that has the path but not its tracer."""
    return Tracer(indentation_problem(fab, pressure)[1], opts or READING_TRACE)


def blocking_force(fab, u_start, pressure=0.0, opts=None):
    """Press the ON state ``u_start`` (equilibrated at ``pressure``) until it snaps; ``opts``
    (TraceOptions) for the continuation."""
    ind, problem = indentation_problem(fab, pressure)
    t, E = fab.design.thickness, fab.material.youngs_modulus
    # first touch: a small force on the pole, equilibrated (the indenter needs a contact)
    z_top = ind.gaps(np.append(u_start, 0.0))
    touch = 1e-4 * E * t ** 2
    g0 = np.sqrt(2 * ind.delta * touch / ind.k)      # the pole's penetration on the ramp
    U0 = np.append(u_start, np.max(z_top) - g0)
    # on the ramp the first contact is a degenerate (g^2) root: Newton converges linearly there
    U0, _ = newton(problem, U0, touch, NewtonOptions(max_iterations=60))
    snap = trace_snap(fab, problem, U0, touch, opts=opts or READING_TRACE, unload=SNAP_FORCE_DROP,
                      ends_flat=True)
    z = np.array([p.u[ind.n] for p in snap.path])
    blocking = max(float(snap.loads.max()), max((f.load for f in snap.folds), default=0.0))
    return IndentationResult(blocking, z[0] - z, snap.loads, snap.folds, snap.path,
                             snap.tracer)
