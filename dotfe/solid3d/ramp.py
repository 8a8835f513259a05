"""A load ramped in steps through a snap, the load any of the 3-D model's (field or pressure).

Each step is a Newton solve from the last stable state; a state is rejected where Newton fails
or, with ``check_stability``, the tangent has a negative eigenvalue (where the solver reports
the inertia: PARDISO). The bracket is bisected to ``resolution``, then the state at its top is
relaxed by damped pseudo-dynamics (``relax``) to where the pole lands. A jump that leaves the
dot on its side (a local fold: the flattened cap) is passed over and the ramp goes on from where
it landed. No ramp rate or damping enters the load found, and no corner of the path has to be
followed (which stalls arclength at a nearly perfect bifurcation: ``writing``'s docstring).
Factored out of ``writing.field_ramp`` so that the critical pressure (``suction``) is read the
same way as the critical field.

A ``Path`` here needs ``energy(u, lam)`` as well (``relax`` takes only downhill steps).
"""
from dataclasses import dataclass, field

import numpy as np

from dotfe.solid3d.solver import PathFailure, newton


class NoLanding(PathFailure):
    """The relaxation past a jump found no stable state to land in within its steps; ``u`` is
    where it had got to (``relax``)."""

    def __init__(self, message, u):
        super().__init__(message)
        self.u = u


@dataclass
class LoadRamp:
    critical_load: float              # SI: the load of the jump that takes the dot over
    loads: np.ndarray                 # accepted states: load (SI) ...
    pole: np.ndarray                  # ... pole mid-surface deflection (m)
    tilt_x: np.ndarray                # ... pole x displacement (m): the n = 1 mode's amplitude
    jumps: list                       # every jump: (load, pole before m, pole after m)
    snapped: bool                     # the last jump ended in the other state
    resolution: float                 # bracket width of each jump's load
    states: list = field(default_factory=list, repr=False)   # (before, after) the snap
    last_stable: tuple = field(default=None, repr=False)     # (load, u) below the last jump
    landed: bool = True               # the last jump's relaxation settled (else: pole after
                                      # = where it had got to)


def load_ramp(dot, path, u_start, step, resolution, max_load, max_jumps=4, keep_states=True,
              check_stability=True, relax_steps=300):
    """Ramp ``path``'s load from 0 at ``u_start`` until no state is found, jump by jump (up to
    ``max_jumps``); a ``LoadRamp``. Without ``check_stability`` only Newton's failure ends a
    segment: the path's own fold, past any bifurcation (what an axisymmetric model sees)."""
    pole_node = dot.mesh.pole("mid")
    side = np.sign(dot.pole_deflection(u_start))
    accepted, jumps, lam0, u0 = [], [], 0.0, u_start
    for _ in range(max_jumps):
        segment, lam_hi = ramp_segment(path, lam0, u0, step, resolution, max_load,
                                       check_stability)
        accepted += segment
        landed = True
        try:
            u_after = relax(dot, path, segment[-1][1], lam_hi, relax_steps)
        except NoLanding as err:
            u_after, landed = err.u, False
        jumps.append((segment[-1][0], float(segment[-1][1][3 * pole_node + 2]),
                      float(u_after[3 * pole_node + 2])))
        if not landed:
            break      # the load is bracketed; where the state goes is not known
        if np.sign(jumps[-1][2]) != side:
            break
        if abs(jumps[-1][2] - jumps[-1][1]) < 1e-3 * dot.design.thickness:
            break      # a symmetric state at a bifurcation the solver's inertia cannot see
        lam0, u0 = lam_hi, u_after
    return LoadRamp(jumps[-1][0], np.array([b for b, _ in accepted]),
                    np.array([u[3 * pole_node + 2] for _, u in accepted]),
                    np.array([u[3 * pole_node] for _, u in accepted]), jumps,
                    bool(landed and np.sign(jumps[-1][2]) != side), resolution,
                    [segment[-1][1], u_after] if keep_states else [], segment[-1], landed)


def ramp_segment(path, lam0, u0, step, resolution, max_load, check_stability=True):
    """Stable states from (lam0, u0) up to the first load without one: (states, that load)."""
    accepted = [(lam0, u0)]

    def stable_state(lam):
        try:
            u, _, lu = newton(path, _secant(accepted, lam), lam)
        except (FloatingPointError, RuntimeError):
            return None
        unstable = check_stability and lu.negative_eigenvalues
        return None if unstable else u                  # None (not known): stable

    lam_lo, lam_hi = lam0, None

    def probe(lam):
        """Narrow the bracket at lam: a stable state there raises its bottom, none its top."""
        nonlocal lam_lo, lam_hi
        u = stable_state(lam)
        if u is None:
            lam_hi = lam
        else:
            accepted.append((lam, u))
            lam_lo = lam
    while lam_hi is None:
        if lam_lo + step > max_load:
            raise PathFailure(f"no snap below a load of {max_load:.6g}")
        probe(lam_lo + step)
    while lam_hi - lam_lo > resolution:
        probe(0.5 * (lam_lo + lam_hi))
    accepted.sort(key=lambda p: p[0])
    return accepted, lam_hi


def _secant(accepted, lam):
    """Predictor: linear extrapolation through the two accepted states nearest below lam."""
    below = sorted((p for p in accepted if p[0] < lam), key=lambda p: p[0])
    if len(below) < 2:
        return below[-1][1]
    (b0, u0), (b1, u1) = below[-2], below[-1]
    return u1 + (u1 - u0) * (lam - b1) / (b1 - b0)


def relax(dot, path, u, lam, max_steps=300):
    """Where the snap lands: the energy at fixed load lam minimized from state u (past the
    fold, or unstable) by damped Newton steps (K + mu c) du = -r, c the tangent's mean
    diagonal, a uniform damping: an implicit Euler step of the overdamped dynamics
    c du/dt = -r with time step 1/mu. mu starts at 1; a step that lowers the energy
    ``path.energy`` is taken and mu falls 3 times, one that does not (or inverts an element)
    is refused and mu rises 4 times. Overdamped, so it ends in a stable state downhill of u
    (checked by the inertia where the solver reports it): the pole's jump the paper reads B_c
    from. A saddle it settles on (an exactly symmetric state at a bifurcation, which damped
    steps cannot leave: suction on a perfect plate) is left by a push of 0.05 t along its
    critical mode (``_soft_mode``), the lower-energy way. One factorization a step;
    ``NoLanding`` (with the state reached) after ``max_steps``."""
    t = dot.design.thickness
    free = ~dot.fixed
    diag = dot.model.pattern.diagonal[free]
    energy = lambda v: path.energy(v, lam)   # noqa: E731
    mu, pi = 1.0, energy(u)
    for _ in range(max_steps):
        r, K, _ = path.tangent(u, lam)
        stiffness = float(np.mean(K.data[diag]))
        K.data[diag] += mu * stiffness
        lu = path.solver.factorize(K)
        du = -lu.solve(r)
        if mu < 1e-6 and path.converged(du, r):
            K.data[diag] -= mu * stiffness      # the inertia of the undamped tangent: near a
            lu = path.solver.factorize(K)       # bifurcation mu c can hide its eigenvalue
            if not lu.negative_eigenvalues:
                return u + du
            u, mu = _push(u + du, _soft_mode(lu, free), 0.05 * t, energy), 1.0
            pi = energy(u)
            continue
        try:
            pi_new = energy(u + du)
            taken = pi_new < pi or (np.max(np.abs(du)) < 1e-6 * t and mu < 1e-3)
        except FloatingPointError:
            taken = False
        if taken:
            u, pi, mu = u + du, pi_new, mu / 3.0
        else:
            mu *= 4.0
    raise NoLanding(f"relaxation at load {lam:.6g} did not settle in {max_steps} steps", u)


def _soft_mode(lu, free, iterations=8):
    """The tangent's eigenvector nearest zero (the critical mode at a saddle near its
    bifurcation) by inverse iteration with the factorization at hand, on the free dofs."""
    v = np.where(free, np.random.default_rng(16).standard_normal(free.size), 0.0)
    for _ in range(iterations):
        v = np.where(free, lu.solve(v), 0.0)
        v /= np.linalg.norm(v)
    return v


def _push(u, mode, amplitude, energy):
    """u moved by ``amplitude`` (largest dof) along +mode or -mode, whichever is lower."""
    step = amplitude * mode / np.max(np.abs(mode))
    trials = []
    for sign in (1.0, -1.0):
        try:
            trials.append((energy(u + sign * step), sign))
        except FloatingPointError:
            continue
    if not trials:
        return u
    return u + min(trials)[1] * step
