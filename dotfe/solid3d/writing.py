"""Step 2 of the paper in 3-D: the field ramped, slightly tilted, and followed through the snap.

The field B^a = B (sin theta e_x - cos theta e_z) (ON -> OFF; mirrored for OFF -> ON) grows
from zero, tilted by theta in the x-z plane ("a slight misalignment of 1 deg", paper section
5.2). The path is followed by pseudo-arclength, not by a damped dynamic step: the snap is the
path's limit point of B, which arclength passes and locates by the sign change of dB/ds (a
parabola through the three points about it), the same definition as the axisymmetric model's
fold, deterministic and independent of a damping or a ramp rate, which would shift a
dynamically read jump. The paper reads B_c from "the magnetic-field increment at which the
displacement of the shell pole exhibited a sudden jump": past the limit point the pole jumps
at that field, so the two coincide up to the increment. Along the path the tangent's inertia
(PARDISO) marks where the state first loses stability: for a perfect (untilted) plate that is
the bifurcation onto the n = 1 mode, which arclength would step over on the symmetric branch.
"""
from dataclasses import dataclass, field

import numpy as np

from dotfe.solid3d.ramp import load_ramp
from dotfe.solid3d.solver import Arclength, ArclengthOptions, Path

FIELD_SCALE = 0.1        # T: the arclength metric's field scale (as ``dotfe.loading``)
SNAP_UNLOAD = 0.01       # past the fold, a 1 % fall of the field confirms the snap


def field_direction(tilt_deg, against):
    """Unit applied-field direction: along ``against`` e_z (the way that pushes the pole over),
    tilted by ``tilt_deg`` towards +x."""
    th = np.radians(tilt_deg)
    return np.array([np.sin(th), 0.0, against * np.cos(th)])


@dataclass
class Snap3D:
    critical_field: float             # T, the limit point of the field (the snap)
    tilt_deg: float
    fields: np.ndarray                # the traced path: field magnitude (T) ...
    pole: np.ndarray                  # ... pole mid-surface deflection (m)
    tilt_x: np.ndarray                # ... pole x displacement (m): the n = 1 mode's amplitude
    negative_eigenvalues: list        # ... tangent's negative eigenvalues (None: not known)
    first_unstable_field: float = None   # T: first point with a negative eigenvalue
    states: list = field(default_factory=list, repr=False)   # (before, after) the snap


def field_path(dot, u_start, tilt_deg=1.0, opts=None, keep_states=True):
    """Trace the field from state ``u_start`` (ON or OFF) past the snap; a ``Snap3D``."""
    against = -np.sign(dot.pole_deflection(u_start))
    e = field_direction(tilt_deg, against)
    path, fixed = _field_path(dot, e), dot.fixed
    tracer = Arclength(path, ~fixed, opts or ArclengthOptions(ds=0.1, ds_max=0.4))
    start = dot.pole_deflection(u_start)

    def stop(point, history):
        peak = max(p.lam for p in history)
        past_fold = any(a.tangent_lam > 0 >= b.tangent_lam for a, b in zip(history, history[1:]))
        if past_fold and point.lam < (1 - SNAP_UNLOAD) * peak:
            return True
        if dot.pole_deflection(point.u) * np.sign(start) < -0.9 * abs(start):
            return True      # over to the other state without a fold of B
        return False
    history = tracer.trace(u_start, 0.0, stop)
    return _snap_result(dot, history, tilt_deg, keep_states)


def _fold(history):
    """The first limit point of lam: parabola through the largest point and its neighbours."""
    j = next((i for i in range(1, len(history))
              if history[i - 1].tangent_lam > 0 >= history[i].tangent_lam), None)
    if j is None:
        return None, None
    k = max(range(max(j - 1, 1), min(j + 1, len(history) - 2) + 1), key=lambda i: history[i].lam)
    lam = np.array([history[i].lam for i in (k - 1, k, k + 1)])
    du = [np.linalg.norm(history[i + 1].u - history[i].u) for i in (k - 1, k)]
    s = np.array([0.0, du[0], du[0] + du[1]])
    c = np.polyfit(s, lam, 2)
    vertex = lam.max() if c[0] >= 0 else max(lam.max(), np.polyval(c, -c[1] / (2 * c[0])))
    return float(vertex), k


def _snap_result(dot, history, tilt_deg, keep_states):
    fold, k = _fold(history)
    lam = np.array([p.lam for p in history])
    pole_node = dot.mesh.pole("mid")
    neg = [p.negative_eigenvalues for p in history]
    unstable = next((p.lam for p in history if p.negative_eigenvalues), None)
    states = []
    if keep_states and k is not None:
        states = [history[k].u, history[-1].u]
    return Snap3D(fold if fold is not None else float(lam.max()), tilt_deg, lam,
                  np.array([p.u[3 * pole_node + 2] for p in history]),
                  np.array([p.u[3 * pole_node] for p in history]), neg, unstable, states)


@dataclass
class Ramp3D:
    critical_field: float             # T: the field of the jump that takes the dot over
    tilt_deg: float
    fields: np.ndarray                # accepted (stable) states: field (T) ...
    pole: np.ndarray                  # ... pole mid-surface deflection (m)
    tilt_x: np.ndarray                # ... pole x displacement (m)
    jumps: list                       # every jump: (field T, pole before m, pole after m)
    snapped: bool                     # the last jump ended in the other state
    resolution: float                 # T: bracket width of each jump's field
    states: list = field(default_factory=list, repr=False)   # (before, after) the snap
    landed: bool = True               # the relaxation past the last jump settled

    @property
    def pole_after(self):
        return self.jumps[-1][2]


def field_ramp(dot, u_start, tilt_deg=1.0, step=0.02, resolution=5e-4, max_field=2.0,
               max_jumps=4, keep_states=True, pressure=0.0):
    """Ramp the tilted field in steps (``ramp.load_ramp``: each a Newton solve from the last
    stable state, until no stable state is found: Newton fails, or the tangent has a negative
    eigenvalue where the solver reports inertia), at a fixed pressure difference ``pressure``
    (Pa; ``u_start`` equilibrated at it, ``suction.pressurize``). The bracket is bisected to
    ``resolution`` (T), then the state is
    relaxed at the upper end by damped pseudo-dynamics (``relax``) to where the pole jumps. A
    jump that leaves the dot on its side (a local fold: the flattened cap) is passed and the
    ramp goes on from where it landed, up to ``max_jumps``. B_c is the field of the jump that
    takes the dot over: the fold of its path or its loss of stability at a bifurcation,
    whichever comes first (at zero tilt with the radial remanence the state stays exactly
    axisymmetric; the relaxation leaves the bifurcation by a push along its critical mode
    where the solver reports inertia, and with SuperLU cannot: the ramp then ends there,
    ``snapped`` False, its B_c the loss of stability), reproducibly (no ramp rate or damping
    enters it, and no corner of the path has to be followed, which stalls arclength at a
    nearly perfect bifurcation)."""
    against = -np.sign(dot.pole_deflection(u_start))
    path = _field_path(dot, field_direction(tilt_deg, against), pressure)
    r = load_ramp(dot, path, u_start, step, resolution, max_field, max_jumps, keep_states)
    return Ramp3D(r.critical_load, tilt_deg, r.loads, r.pole, r.tilt_x, r.jumps, r.snapped,
                  r.resolution, r.states, r.landed)


def _field_path(dot, e, pressure=0.0):
    """lam = |B^a| along the unit direction e, at a fixed pressure difference (Pa)."""
    model, fixed, held = dot.model, dot.fixed, dot.held
    load = np.where(fixed, 0.0, model.field_load(e))

    def tangent(u, lam):
        r, K = model.residual(u, fixed, lam * e, pressure=pressure)
        return r, K, -load

    def impose(u, lam):
        u = u.copy()
        u[fixed] = held[fixed]
        return u
    t, E = dot.design.thickness, dot.material.youngs_modulus
    path = Path(tangent, impose, u_scale=t, lam_scale=FIELD_SCALE, force_scale=E * t ** 2,
                solver=dot.solver)
    path.energy = lambda u, lam: model.energy(u, lam * e, pressure)   # for ``ramp.relax``
    return path
