"""Newton, load stepping and pseudo-arclength for the 3-D model, with a pluggable direct solver.

The same methods as ``dotfe.continuation`` (Keller's pseudo-arclength with a bordered solve by
two back-substitutions, adaptive steps, cut-backs), written against ``linsolve.LinearSolver``
because the axisymmetric module calls SuperLU directly. Held dofs stay in the system as
identity rows (``assembly``), so u, r and every solve live on all dofs.

A ``Path`` is ``tangent(u, lam) -> (r, K, dr/dlam)`` with r = 0 on held dofs, and
``impose(u, lam)`` setting the held values (and, for ``ramp.relax``, ``energy(u, lam)``).
"""
from dataclasses import dataclass, field

import numpy as np

from dotfe.solid3d.linsolve import LinearSolver


class PathFailure(RuntimeError):
    """A path could not be followed; the message says where and why."""


@dataclass
class Path:
    tangent: callable
    impose: callable
    u_scale: float                 # m: displacement scale of the metric and of convergence
    lam_scale: float               # load scale of the arclength metric
    force_scale: float             # N: residual scale of convergence
    solver: LinearSolver = field(default_factory=LinearSolver)
    u_tol: float = 1e-8
    r_tol: float = 1e-8
    max_iterations: int = 12
    energy: callable = None        # Pi(u, lam), J: where a method needs it (``ramp.relax``)

    def converged(self, du, r):
        return (np.max(np.abs(du)) <= self.u_tol * self.u_scale
                or np.max(np.abs(r)) <= self.r_tol * self.force_scale)


def newton(path, u, lam):
    """Solve r(u, lam) = 0 at fixed lam; returns (u, iterations, factorization). A step that
    inverts an element, or after two iterations raises the residual, is halved."""
    u = path.impose(u, lam)
    r, K, _ = path.tangent(u, lam)
    for it in range(1, path.max_iterations + 1):
        lu = path.solver.factorize(K)
        du = -lu.solve(r)
        if not np.all(np.isfinite(du)):
            raise FloatingPointError("singular tangent")
        if path.converged(du, r):
            return u + du, it, lu
        alpha, r0 = 1.0, np.linalg.norm(r)
        while True:
            try:
                trial = u + alpha * du
                r, K, _ = path.tangent(trial, lam)
                if it <= 2 or alpha < 0.1 or np.linalg.norm(r) < r0:
                    break
            except FloatingPointError:
                if alpha < 1e-3:
                    raise
            alpha *= 0.5
        u = trial
    raise FloatingPointError(f"no convergence in {path.max_iterations} Newton iterations")


def step_parameter(path, u, lam_from, lam_to, steps=10, first=None, min_fraction=1e-4,
                   on_step=None):
    """Natural-parameter stepping lam_from -> lam_to, secant predictor, cut-backs (as
    ``dotfe.continuation.step_parameter``); ``first`` caps the first step (a fraction)."""
    span = lam_to - lam_from
    h = 1.0 / steps if first is None else min(1.0 / steps, first)
    s, u_prev, s_prev = 0.0, None, None
    u = path.impose(u, lam_from)
    while s < 1.0 - 1e-12:
        h = min(h, 1.0 - s)
        guess = u if u_prev is None else u + (u - u_prev) * (h / (s - s_prev))
        try:
            u_new, its, _ = newton(path, guess, lam_from + (s + h) * span)
        except (FloatingPointError, RuntimeError) as err:
            h *= 0.5
            if h < min_fraction:
                raise PathFailure(f"stepping stalled at {lam_from + s * span:.6g}: {err}") from None
            continue
        u_prev, s_prev, u, s = u, s, u_new, s + h
        if on_step is not None:
            on_step(u, lam_from + s * span)
        if its <= 3:
            h *= 1.5
    return u


@dataclass
class PathPoint:
    u: np.ndarray
    lam: float
    tangent_lam: float              # d lam / ds: its sign change is a limit point
    negative_eigenvalues: int = None


@dataclass
class ArclengthOptions:
    ds: float = 0.1
    ds_min: float = 1e-4
    ds_max: float = 0.5
    max_steps: int = 200
    target_iterations: int = 4


class Arclength:
    """Pseudo-arclength continuation of a ``Path`` from a converged point.

    Metric: (RMS displacement / u_scale)^2 + (lam / lam_scale)^2, over the free dofs.
    """

    def __init__(self, path, free, opts=None):
        self.p = path
        self.free = free
        self.opts = opts or ArclengthOptions()
        self.w_u = 1.0 / (path.u_scale ** 2 * free.sum())
        self.w_l = 1.0 / path.lam_scale ** 2

    def _unit(self, tu, tl, previous, direction):
        n = np.sqrt(self.w_u * tu @ tu + self.w_l * tl * tl)
        tu, tl = tu / n, tl / n
        if previous is None:
            sign = direction
        else:
            sign = np.sign(self.w_u * tu @ previous[0] + self.w_l * tl * previous[1]) or 1.0
        return tu * sign, tl * sign

    def _corrector(self, u, lam, tu, tl, u_pred, lam_pred):
        for it in range(1, self.p.max_iterations + 1):
            r, K, r_lam = self.p.tangent(u, lam)
            g = self.w_u * tu @ (u - u_pred) + self.w_l * tl * (lam - lam_pred)
            lu = self.p.solver.factorize(K)
            a, b = lu.solve(np.column_stack([r, r_lam])).T
            c = self.w_u * tu
            dlam = (c @ a - g) / (self.w_l * tl - c @ b)
            du = -a - b * dlam
            if not (np.all(np.isfinite(du)) and np.isfinite(dlam)):
                raise FloatingPointError("singular bordered system")
            lam += dlam
            u = self.p.impose(u + du, lam)
            if self.p.converged(du, r) and abs(dlam) <= 10 * self.p.u_tol * self.p.lam_scale:
                return u, lam, it, lu, r_lam
        raise FloatingPointError("corrector did not converge")

    def trace(self, u0, lam0, stop, direction=1.0, on_point=None):
        """Follow the path from (u0, lam0) until ``stop(point, history)``; the PathPoints."""
        r, K, r_lam = self.p.tangent(u0, lam0)
        lu = self.p.solver.factorize(K)
        tu, tl = self._unit(-lu.solve(r_lam), 1.0, None, direction)
        history = [PathPoint(u0, lam0, tl, lu.negative_eigenvalues)]
        ds, u, lam = self.opts.ds, u0, lam0
        for _ in range(self.opts.max_steps):
            while True:
                u_pred, lam_pred = u + ds * tu, lam + ds * tl
                try:
                    u_new, lam_new, its, lu, r_lam = self._corrector(
                        self.p.impose(u_pred, lam_pred), lam_pred, tu, tl, u_pred, lam_pred)
                    break
                except (FloatingPointError, RuntimeError) as err:
                    ds *= 0.5
                    if ds < self.opts.ds_min:
                        raise PathFailure(f"path stalled at lam = {lam:.6g} after "
                                          f"{len(history)} points: {err}") from None
            tu, tl = self._unit(-lu.solve(r_lam), 1.0, (tu, tl), direction)
            u, lam = u_new, lam_new
            point = PathPoint(u, lam, tl, lu.negative_eigenvalues)
            history.append(point)
            if on_point is not None:
                on_point(point)
            if stop(point, history):
                return history
            if its <= self.opts.target_iterations - 1:
                ds = min(1.5 * ds, self.opts.ds_max)
            elif its > self.opts.target_iterations + 2:
                ds *= 0.6
        raise PathFailure(f"no end of path after {self.opts.max_steps} steps (lam = {lam:.6g})")
