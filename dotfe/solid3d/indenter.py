"""Step 3 of the paper in 3-D: a rigid, flat, frictionless indenter (diameter 0.8 D) on the pole.

Displacement control: the indenter's height z_I = z_top - d is prescribed (d the travel from
first touch, the path's parameter) and the force is the sum of the contact forces. That is how
the paper drives it ("a rigid circular plate indenter that exerted controlled displacements",
section 5.2) and why it is the simple choice here: the force's peak, the blocking force, is
not a limit point of d, so plain Newton steps in d pass it; the tangent keeps the shell's
sparsity and stays symmetric (the axisymmetric model's force control, ``dotfe.reading``, needs
z_I as one more unknown coupled to every contact node and arclength through the peak).

Contact is a penalty on the top face's nodes under the indenter (current r < 0.4 D), acting on
u_z only (flat and frictionless), with ``dotfe.reading``'s smooth rim weight s(r) over the last
0.02 D and its penalty ramped in over the first 1e-3 t of penetration (so a node at the edge of
a contact ring can come and go without Newton cycling):

    Pi_c = sum_i k A_i s(r_i) H(z_i - z_I),    F = sum_i k A_i s(r_i) H'(z_i - z_I)

with A_i the node's share of the reference top face (int N_i dA; it halves itself on the half
model's mirror plane, so the half model carries half the force and F is doubled) and
k = 1e3 E / t a stiffness per area: penetration near 1e-4 to 1e-3 t, its error in F below 0.1 %.
The blocking force is the largest F before it has fallen 10 % (the dot snapping) or the pole
is pressed to the clamp plane (flat: erased), the paper's "maximum of f, beyond which the
shell undergoes snap-through" (section 5.1): the vertex of a parabola through the largest
sample and its neighbours.
"""
from dataclasses import dataclass

import numpy as np

from dotfe.indenter_shape import (CONTACT_RAMP_RATIO, INDENTER_DIAMETER_RATIO,
                                   RIM_WIDTH_RATIO, SNAP_FORCE_DROP, smooth_rim)
from dotfe.solid3d.element import GAUSS3, quad9_shape, tensor_rule
from dotfe.solid3d.ramp import relax
from dotfe.solid3d.solver import Path, newton

PENALTY = 1e3                   # contact stiffness per area, in units of E / t


def top_face_weights(mesh):
    """Nodes of the top face and their shares A_i of its reference area (m^2)."""
    last = mesh.elements[:, 18]
    top = np.abs(mesh.X_flat[last, 2] - 0.5 * mesh.thickness) < 1e-6 * mesh.thickness
    nodes = mesh.elements[top][:, 18:]
    pts, w = tensor_rule(GAUSS3, 2)
    N, dN = quad9_shape(pts)
    x = mesh.X_flat[nodes][:, :, :2]
    xs, xt = np.einsum("qa,fai->fqi", dN[:, :, 0], x), np.einsum("qa,fai->fqi", dN[:, :, 1], x)
    jz = np.abs(xs[..., 0] * xt[..., 1] - xt[..., 0] * xs[..., 1])
    area = np.bincount(nodes.ravel(), np.einsum("q,fq,qa->fa", w, jz, N).ravel(),
                       minlength=mesh.nnodes)
    ids = np.unique(nodes)
    return ids, area[ids]


def csr_positions(pattern, rows, cols):
    """Where entries (rows, cols) sit in a ``CsrPattern``'s data (-1: not in it)."""
    n = pattern.shape[0]
    row_of = np.repeat(np.arange(n, dtype=np.int64), np.diff(pattern.indptr))
    keys = row_of * n + pattern.indices
    k = rows.astype(np.int64) * n + cols
    pos = np.minimum(np.searchsorted(keys, k), len(keys) - 1)
    return np.where(keys[pos] == k, pos, -1)


class Indenter:
    """Contact energy, forces and tangent of the flat indenter on a ``Dot3D``."""

    def __init__(self, dot):
        self.dot = dot
        d, E = dot.design, dot.material.youngs_modulus
        self.nodes, self.area = top_face_weights(dot.mesh)
        self.radius = 0.5 * INDENTER_DIAMETER_RATIO * d.diameter
        self.rim = RIM_WIDTH_RATIO * d.diameter
        self.delta = CONTACT_RAMP_RATIO * d.thickness
        self.k = PENALTY * E / d.thickness * self.area
        dofs = 3 * self.nodes[:, None] + np.arange(3)                      # (m, 3)
        self.dofs = dofs
        rows = np.repeat(dofs, 3, axis=1).reshape(-1, 3, 3)
        cols = np.tile(dofs, (1, 3)).reshape(-1, 3, 3)
        self.position = csr_positions(dot.model.pattern, rows, cols)
        self.keep = (self.position >= 0) & ~dot.fixed[rows] & ~dot.fixed[cols]
        self.symmetry_factor = 2.0 if dot.mesh.half else 1.0

    def current(self, u):
        x = self.dot.mesh.X[self.nodes] + u.reshape(-1, 3)[self.nodes]
        return x, np.hypot(x[:, 0], x[:, 1])

    def first_touch(self, u):
        """Height of the top face's highest node under the indenter (m)."""
        x, r = self.current(u)
        return float(x[r < self.radius, 2].max())

    def _rim(self, r):
        return smooth_rim(r, self.radius, self.rim)

    def _law(self, g):
        """H(g), h = H' and h' of the ramped penalty (per unit k), 0 for g <= 0."""
        d, g = self.delta, np.maximum(g, 0.0)
        lo = g < d
        H = np.where(lo, g ** 3 / (6 * d), g * g / 2 - d * g / 2 + d * d / 6)
        h = np.where(lo, g * g / (2 * d), g - d / 2)
        dh = np.where(lo, g / d, 1.0) * (g > 0)
        return H, h, dh

    def terms(self, u, z_indenter, with_tangent=True):
        """(energy J, nodal forces dPi_c/du (ndofs), CSR data of the tangent or None, the
        forces' derivative in the travel (ndofs, or None), F N)."""
        x, r = self.current(u)
        s, ds, d2s = self._rim(r)
        H, h, dh = self._law(x[:, 2] - z_indenter)
        k = self.k
        n = x[:, :2] / np.maximum(r, 1e-30)[:, None]
        f_node = np.zeros((len(self.nodes), 3))
        f_node[:, :2] = (k * ds * H)[:, None] * n
        f_node[:, 2] = k * s * h
        f = np.zeros(self.dot.model.ndofs)
        f[self.dofs.ravel()] = f_node.ravel()
        f[self.dot.fixed] = 0.0
        force = self.symmetry_factor * float(np.sum(k * s * h))
        data = df_travel = None
        if with_tangent:
            B = np.zeros((len(self.nodes), 3, 3))
            nn = n[:, :, None] * n[:, None, :]
            B[:, :2, :2] = (k * H)[:, None, None] * (d2s[:, None, None] * nn + (
                ds / np.maximum(r, 1e-30))[:, None, None] * (np.eye(2) - nn))
            B[:, :2, 2] = B[:, 2, :2] = (k * ds * h)[:, None] * n
            B[:, 2, 2] = k * s * dh
            data = np.bincount(self.position[self.keep], B[self.keep],
                               minlength=self.dot.model.pattern.nnz)
            df_travel = np.zeros(self.dot.model.ndofs)   # g = z - z_top + d: d/dd = d/dz
            df_travel[self.dofs.ravel()] = B[:, :, 2].ravel()
            df_travel[self.dot.fixed] = 0.0
        return float(np.sum(k * s * H)), f, data, df_travel, force


def indentation_path(dot, indenter, z_touch, pressure=0.0):
    """lam = the travel d from first touch (z_I = z_touch - d), at a fixed dP (Pa)."""
    model, fixed, held = dot.model, dot.fixed, dot.held

    def tangent(u, lam):
        r, K = model.residual(u, fixed, pressure=pressure)
        _, f, data, df, _ = indenter.terms(u, z_touch - lam)
        return r + f, model.pattern.matrix(K.data + data), df

    def impose(u, lam):
        u = u.copy()
        u[fixed] = held[fixed]
        return u

    def energy(u, lam):
        return model.energy(u, pressure=pressure) + indenter.terms(u, z_touch - lam, False)[0]
    t, E = dot.design.thickness, dot.material.youngs_modulus
    return Path(tangent, impose, u_scale=t, lam_scale=t, force_scale=E * t ** 2,
                solver=dot.solver, energy=energy)


@dataclass
class Indentation3D:
    blocking_force: float            # N: the peak of the force
    travel: np.ndarray               # m, from first touch
    force: np.ndarray                # N (the whole dot's, also on the half model)
    pole: np.ndarray                 # m: mid-surface pole deflection
    negative_eigenvalues: list       # per state (None: the solver does not report them)
    ended: str                       # why the path ended
    jumps: int = 0                   # local snaps passed by relaxation (limit points of d)

    @property
    def first_unstable_force(self):
        """F at the first state with a negative eigenvalue (None: none, or not known)."""
        return next((f for f, n in zip(self.force, self.negative_eigenvalues) if n), None)


def blocking_force(dot, u_start, pressure=0.0, step_ratio=0.05, max_travel_ratio=4.0,
                   max_jumps=6):
    """Press the ON state ``u_start`` (equilibrated at ``pressure``, Pa) in travel steps of up
    to ``step_ratio`` t until the force has fallen 10 % past its peak or the pole is flat; an
    ``Indentation3D``. Where Newton finds no state even for a step of 1/16 of that, the path
    has a limit point in the travel (the flattened cap buckling into a ring contact, a local
    snap): the state is relaxed at the next travel (``ramp.relax``, downhill at fixed d) and
    the pressing goes on from where it landed (up to ``max_jumps`` times), as the paper's
    displacement-controlled indenter would."""
    ind = Indenter(dot)
    z0 = ind.first_touch(u_start)
    path = indentation_path(dot, ind, z0, pressure)
    t = dot.design.thickness
    h_max = step_ratio * t
    h, jumps, states, ended = h_max, 0, [(0.0, u_start, 0.0, 0)], None
    while ended is None:
        d = states[-1][0] + h
        jumped = False
        try:
            u, its, lu = newton(path, _predict(states, d), d)
            negative = lu.negative_eigenvalues
        except (FloatingPointError, RuntimeError):
            if h > h_max / 16:
                h *= 0.5
                continue
            if jumps == max_jumps:
                ended = f"stalled at travel {states[-1][0] * 1e3:.4f} mm"
                continue
            u, its, negative, jumped = relax(dot, path, states[-1][1], d), 0, None, True
            jumps += 1
        force = ind.terms(u, z0 - d, with_tangent=False)[4]
        states.append((d, u, force, negative))
        ended = _ended(dot, states, max_travel_ratio * t, jumped)
        h = h_max / 4 if jumped else (min(1.5 * h, h_max) if its <= 3 else h)
    travel = np.array([s[0] for s in states])
    force = np.array([s[2] for s in states])
    return Indentation3D(_peak(travel, force), travel, force,
                         np.array([dot.pole_deflection(s[1]) for s in states]),
                         [s[3] for s in states], ended, jumps)


def _ended(dot, states, max_travel, jumped):
    """Why the pressing ends after the last state, or None. The force's fall ends it only
    along the path (a Newton step that lowered it), not at a local snap the force climbs on
    from (the ring contact on a coarse mesh: 36 % lower, then on up to a higher peak)."""
    peak = max(s[2] for s in states)
    falling = not jumped and states[-1][2] < states[-2][2]
    if falling and states[-1][2] < (1 - SNAP_FORCE_DROP) * peak:
        return "the force fell 10 % past its peak"
    if dot.pole_deflection(states[-1][1]) <= 0:
        return "the pole pressed to the clamp plane"
    if states[-1][0] > max_travel:
        return f"no peak within a travel of {max_travel * 1e3:.3g} mm"
    return None


def _predict(states, d):
    if len(states) < 2:
        return states[-1][1]
    (d0, u0, *_), (d1, u1, *_) = states[-2], states[-1]
    return u1 + (u1 - u0) * (d - d1) / (d1 - d0)


def _peak(travel, force):
    """The largest force: a parabola's vertex through the largest sample and its neighbours."""
    j = int(np.argmax(force))
    if j == 0 or j == len(force) - 1:
        return float(force[j])
    c = np.polyfit(travel[j - 1:j + 2], force[j - 1:j + 2], 2)
    if c[0] >= 0:
        return float(force[j])
    return float(max(force[j], np.polyval(c, -c[1] / (2 * c[0]))))
