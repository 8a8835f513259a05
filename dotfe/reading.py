"""Step 3 of the paper: a rigid, flat, frictionless indenter (diameter 0.8 D) presses the pole.

The indenter's face is the plane z = z_I, lowered in displacement control. Contact is enforced
exactly, node by node on the top face, by an active set: an active node is held at z = z_I
(its u_r stays free: frictionless) and its reaction is the contact force; a node is released when
its reaction would pull the indenter, or when it slides out past the indenter's rim, and taken in
when it would penetrate. On P2 facets the nodal reactions of a flat contact are all compressive,
so the sign test is sound. The blocking force is the largest total force before the shell snaps.
"""
from dataclasses import dataclass

import numpy as np

from dotfe.continuation import ContinuationFailure, NewtonOptions, Problem, newton
from dotfe.loading import _tangent

INDENTER_DIAMETER_RATIO = 0.8   # paper sections 3.1 and 5.2
MAX_ACTIVE_SET_ITERATIONS = 12
MIN_POINTS_BEFORE_PATH_END = 10
# contact steps get the default Newton budget: a tighter one ends paths early at t = 0.1 mm
INDENTATION_NEWTON = NewtonOptions(max_iterations=14)


@dataclass
class IndentationResult:
    blocking_force: float        # N
    travel: np.ndarray           # indenter travel from first touch (m)
    force: np.ndarray            # total contact force (N)
    snapped: bool                # the force fell past its peak, or the path ended in a snap
    end: str                     # "peak": the force fell past a maximum; "path end": the
                                 # displacement-controlled path stops while the force still rises


class _Indenter:
    def __init__(self, fab, pressure):
        self.fab = fab
        self.plate = fab.plate
        self.pressure = pressure
        self.top = self.plate.top_face()
        self.radius = 0.5 * INDENTER_DIAMETER_RATIO * fab.design.diameter
        self.tangent = _tangent(fab.model, pressure=pressure)
        self.base = fab.clamped_problem(self.tangent)

    def current(self, u, idx):
        R, Z = self.plate.locations[:, idx]
        return R + u[self.plate.r_dofs[idx]], Z + u[self.plate.z_dofs[idx]]

    def problem(self, active, z_indenter):
        zd = self.plate.z_dofs[active]
        held = z_indenter - self.plate.locations[1, active]
        b = self.base
        return Problem(self.tangent, b.ndofs, np.concatenate([b.fixed, zd]),
                       np.concatenate([b.fixed0, held]), None, b.u_scale, 1.0, b.force_scale)

    def solve(self, u, active, z_indenter):
        """Equilibrium with the active set updated until it settles; returns (u, active, force).

        A node at the rim of the contact can flip between a tiny pull and a tiny penetration;
        tolerances on both (1e-4 of the force scale E t^2, 1e-5 t) and, should the set still
        cycle, the union (no penetration; the flipping node's pull is then below the tolerance
        of the cycle's other half) settle it.
        """
        t = self.fab.design.thickness
        f_tol = 1e-4 * self.base.force_scale
        seen = []
        for _ in range(MAX_ACTIVE_SET_ITERATIONS):
            u, _ = newton(self.problem(active, z_indenter), u, 0.0, INDENTATION_NEWTON)
            r, _, _ = self.tangent(u, 0.0)
            reaction = r[self.plate.z_dofs[active]]        # contact force on the shell (< 0: push)
            r_cur, z_cur = self.current(u, self.top)
            under = r_cur < self.radius
            penetrating = self.top[under & (z_cur > z_indenter + 1e-5 * t)]
            keep = active[reaction < f_tol]
            r_act, _ = self.current(u, keep)
            keep = keep[r_act < self.radius]
            new = np.union1d(keep, penetrating).astype(int)
            if np.array_equal(new, active):
                return u, active, float(-reaction.sum())
            if any(np.array_equal(new, s) for s in seen):
                union = np.union1d(new, active).astype(int)
                u, _ = newton(self.problem(union, z_indenter), u, 0.0)
                r, _, _ = self.tangent(u, 0.0)
                return u, union, float(-r[self.plate.z_dofs[union]].sum())
            seen.append(active)
            active = new
        raise FloatingPointError("contact active set did not settle")


def blocking_force(fab, u_start, pressure=0.0, max_points=600):
    """Indent the ON state ``u_start`` (already equilibrated at ``pressure``) until it snaps."""
    ind = _Indenter(fab, pressure)
    t = fab.design.thickness
    _, z_top = ind.current(u_start, ind.top)
    z0 = float(z_top.max())
    active = ind.top[np.argmax(z_top):np.argmax(z_top) + 1]
    u, travel, step = u_start.copy(), 0.0, 0.02 * t
    travels, forces = [0.0], [0.0]
    for _ in range(max_points):
        try:
            u_new, act_new, force = ind.solve(u, active, z0 - (travel + step))
        except (FloatingPointError, RuntimeError, ValueError) as err:
            step *= 0.5
            if step < 2e-3 * t:
                if _past_peak(forces) or len(forces) >= MIN_POINTS_BEFORE_PATH_END:
                    # No equilibrium a hair further on: the path turns back in travel (a snap
                    # under displacement control), as an experiment sees it. Mesh-independent
                    # at t = 0.1 mm (three meshes end within 3 % of one travel).
                    break
                raise ContinuationFailure(f"indentation stalled at travel {travel * 1e3:.4f} mm, "
                                          f"force {forces[-1] * 1e3:.2f} mN before any peak: {err}")
            continue
        u, active, travel = u_new, act_new, travel + step
        travels.append(travel)
        forces.append(force)
        if _past_peak(forces) or fab.pole_deflection(u) < 0:
            break
        step = min(step * 1.5, 0.15 * t)
    else:
        raise ContinuationFailure(f"no force peak within {max_points} indentation steps")
    end = "peak" if _past_peak(forces) else "path end"
    travels, forces = np.array(travels), np.array(forces)
    return IndentationResult(_peak(travels, forces), travels, forces, True, end)


def _past_peak(forces, drop=0.05):
    return len(forces) > 2 and forces[-1] < (1.0 - drop) * max(forces)


def _peak(travel, force):
    """Peak force refined by a parabola through the largest sample and its neighbours."""
    j = int(np.argmax(force))
    if 0 < j < len(force) - 1:
        c = np.polyfit(travel[j - 1:j + 2], force[j - 1:j + 2], 2)
        if c[0] < 0:
            return float(max(force[j], np.polyval(c, -c[1] / (2 * c[0]))))
    return float(force[j])
