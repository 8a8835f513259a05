"""Newton's method and pseudo-arclength continuation, small and visible.

A ``Problem`` is a residual r(u, lam) over all dofs with some dofs held: ``fixed`` are the held
dof indices and their values ``u_fixed(lam) = fixed0 + lam * fixed1`` (lam may move a boundary,
as in fabrication). ``tangent(u, lam)`` returns (r, K, dr/dlam) over all dofs.

``newton``'s last iteration only confirms convergence: its step is below the tolerance. Where
the step before it was small (``NewtonOptions.chord_step``), that iteration is tried first on
the factorization already made, with the residual alone (0.23 ms against 0.80 for the residual
with its tangent at the production mesh, and no factorization): where its step passes the same
test and has contracted quadratically the solve ends there, else the iteration is redone as
Newton's, from the same state. The solve ends in the same state (the chord's step differs from
Newton's by about chord_step of itself, under 1e-12 of u_scale) after the same iterations. The
continuation's corrector does not do this: its last factorization gives the path's tangent and
stability, and from one a step before the point they tilt the next step's plane by about
chord_step, which moved the path points by 1e-8 to 1e-5 of the load and, over the default
surface, changed where four thin plates' blocking-force paths stall and lost one design's F
(the closing note of 2026-12-24).

``newton`` solves at fixed lam. ``trace`` follows the curve r = 0 in (u, lam) by Keller's
pseudo-arclength method, which passes limit points of lam (the snap) and of any displacement, with
adaptive steps and cut-backs. A step that cannot converge at the smallest step is reported as a
``ContinuationFailure``: never a silently wrong number.
"""
import inspect
from dataclasses import dataclass, field

import numpy as np
from scipy.sparse.csgraph import reverse_cuthill_mckee

from dotfe.linear import BandLayout


class ContinuationFailure(RuntimeError):
    """A path could not be followed; the message says where and why."""


@dataclass
class Problem:
    tangent: callable                 # (u, lam) -> (r, K, dr_dlam) over all dofs
    ndofs: int
    fixed: np.ndarray                 # held dof indices
    fixed0: np.ndarray                # held values at lam = 0
    fixed1: np.ndarray = None         # d(held values)/dlam
    u_scale: float = 1.0              # displacement scale (m) of the arclength metric
    lam_scale: float = 1.0            # load scale of the arclength metric
    force_scale: float = 1.0          # residual scale (N) for convergence
    band_order: np.ndarray = None     # dofs in band order (``linear``); free dofs not in it
                                      # are its border; None: reverse Cuthill-McKee

    def __post_init__(self):
        self.free = np.setdiff1d(np.arange(self.ndofs), self.fixed)
        if self.fixed1 is None:
            self.fixed1 = np.zeros_like(self.fixed0)
        self._layout = None
        # a tangent that takes ``with_tangent`` returns (r, None, dr/dlam) when it is False
        self._residual_alone = (callable(self.tangent) and
                                "with_tangent" in inspect.signature(self.tangent).parameters)

    def impose(self, u, lam):
        u = u.copy()
        u[self.fixed] = self.fixed0 + lam * self.fixed1
        return u

    def linearized(self, u, lam):
        """Free-dof residual, the full-dof tangent K and the free-dof dr/dlam (the lifting of
        moving held dofs included); ``factorize(K)`` factorizes K's free-dof block."""
        r, K, r_lam = self.tangent(u, lam)
        if np.any(self.fixed1):
            r_lam = r_lam + K @ self._lift()
        return r[self.free], K, r_lam[self.free]

    def residual(self, u, lam):
        """The free-dof residual, without assembling the tangent where the problem can."""
        if self._residual_alone:
            return self.tangent(u, lam, with_tangent=False)[0][self.free]
        return self.linearized(u, lam)[0]

    def factorize(self, K):
        """``linear.Factorized`` of the free-dof block of the full-dof tangent K."""
        if self._layout is None:
            order = self.band_order
            if order is None:
                order = reverse_cuthill_mckee(K.tocsr(), symmetric_mode=True)
            self._layout = BandLayout(self.ndofs, self.free, order)
        return self._layout.factorize(K)

    def reduced(self, u, lam):
        """Free-dof residual, tangent (csc) and dr/dlam, for eigen-solves."""
        r, K, r_lam = self.linearized(u, lam)
        return r, K[self.free][:, self.free].tocsc(), r_lam

    def _lift(self):
        v = np.zeros(self.ndofs)
        v[self.fixed] = self.fixed1
        return v


@dataclass
class NewtonOptions:
    max_iterations: int = 14
    u_tol: float = 1e-8               # relative to u_scale (the linear-solve noise floor is ~1e-11)
    r_tol: float = 1e-8               # relative to force_scale
    chord_step: float = 1e-4          # after a step this small (of u_scale), the next iteration
                                      # is tried on the same factorization (0: never) ...
    chord_contraction: float = 1e-2   # ... and ends the solve only where its step is this much
                                      # smaller than the last (quadratic convergence)


def _converged(problem, du, r, opts):
    return (np.max(np.abs(du)) <= opts.u_tol * problem.u_scale
            or np.max(np.abs(r)) <= opts.r_tol * problem.force_scale)


def newton(problem, u, lam, opts=NewtonOptions()):
    """Solve r(u, lam) = 0 at fixed lam from the guess u; returns (u, iterations).

    Backtracking: a step that would invert an element, or (after the first few iterations)
    raise the residual, is halved. The first catches guesses far from equilibrium, the second
    the two-cycles a contact edge or a nearly flat region can set up. After a small step the
    next iteration is first tried on the same factorization (``_chord_check``).
    """
    u = problem.impose(u, lam)
    r, K, _ = problem.linearized(u, lam)
    for it in range(1, opts.max_iterations + 1):
        lu = problem.factorize(K)
        du = -lu.solve(r)
        if not np.all(np.isfinite(du)):
            raise FloatingPointError("singular tangent")
        if _converged(problem, du, r, opts):
            u[problem.free] += du
            return u, it
        guard, r_norm = it > 2, np.linalg.norm(r)
        if it < opts.max_iterations and np.max(np.abs(du)) <= opts.chord_step * problem.u_scale:
            done = _chord_check(problem, u, lam, du, lu, r_norm, guard, opts)
            if done is not None:
                return done, it + 1
        u, r, K = _backtrack(problem, u, lam, du, r_norm, guard)
    raise FloatingPointError(f"no convergence in {opts.max_iterations} Newton iterations")


def _chord_check(problem, u, lam, du, lu, r_norm, guard, opts):
    """The converged state one full step du on from u, where the step after it, on the
    factorization ``lu``, passes the convergence test and is ``chord_contraction`` of du or
    less (where Newton converges only linearly, as at a degenerate root, the chord's step is
    not Newton's: not taken); else None (Newton's iteration follows from the same state:
    ``_backtrack`` takes the full step wherever this would)."""
    trial = u.copy()
    trial[problem.free] += du
    try:
        r = problem.residual(trial, lam)
    except FloatingPointError:
        return None
    if guard and not np.linalg.norm(r) < r_norm:
        return None
    step = -lu.solve(r)
    if not (np.all(np.isfinite(step)) and _converged(problem, step, r, opts)
            and np.max(np.abs(step)) <= opts.chord_contraction * np.max(np.abs(du))):
        return None
    trial[problem.free] += step
    return trial


def _backtrack(problem, u, lam, du, r_norm, guard):
    alpha = 1.0
    while True:
        trial = u.copy()
        trial[problem.free] += alpha * du
        try:
            r, K, _ = problem.linearized(trial, lam)
            if not guard or alpha < 0.1 or np.linalg.norm(r) < r_norm:
                return trial, r, K
        except FloatingPointError:
            if alpha < 1e-3:
                raise
        alpha *= 0.5


@dataclass
class PathPoint:
    u: np.ndarray
    lam: float
    tangent_lam: float                # d lam / ds: its sign change marks a limit point
    stable: bool = None               # the free-dof tangent is positive definite (from the
                                      # corrector's last factorization, within tolerance of u)
    tangent_u: np.ndarray = field(default=None, repr=False)   # free-dof part of the unit
                                      # path tangent: a step from this point starts along it


@dataclass
class TraceOptions:
    ds: float = 0.05                  # first step, in the scaled metric
    ds_min: float = 1e-5
    ds_max: float = 0.5
    max_steps: int = 400
    target_iterations: int = 4
    newton: NewtonOptions = field(default_factory=NewtonOptions)


FOLD_LOAD_TOL = 1e-8     # a located fold's load: its estimated distance below the limit point,
                         # of the load's scale (1e-9 T of a field, 1e-4 Pa of a pressure)
BRACKET_WIDTH_TOL = 1e-9   # a located point's bracket, in the scaled arclength


class Tracer:
    """Pseudo-arclength continuation from a converged point (u0, lam0)."""

    def __init__(self, problem, opts=TraceOptions()):
        self.p = problem
        self.opts = opts
        nfree = len(problem.free)
        self.w_u = 1.0 / (problem.u_scale ** 2 * nfree)   # RMS displacement metric
        self.w_l = 1.0 / problem.lam_scale ** 2

    def _norm(self, tu, tl):
        return np.sqrt(self.w_u * tu @ tu + self.w_l * tl * tl)

    def tangent_at(self, u, lam, previous=None, direction=1.0, factorized=None):
        """Unit path tangent at (u, lam) and whether the tangent stiffness is positive definite
        there; ``factorized`` = (factors, dr/dlam) of the corrector's last iterate saves a
        factorization (the iterate is within the Newton tolerance of u)."""
        if factorized is None:
            _, K, r_lam = self.p.linearized(u, lam)
            lu = self.p.factorize(K)
        else:
            lu, r_lam = factorized
        tu = -lu.solve(r_lam)
        tl = 1.0
        n = self._norm(tu, tl)
        tu, tl = tu / n, tl / n
        if previous is not None:
            sign = np.sign(self.w_u * tu @ previous[0] + self.w_l * tl * previous[1]) or 1.0
        else:
            sign = direction
        return tu * sign, tl * sign, lu.positive_definite

    def _corrector(self, u, lam, tu, tl, u_pred_f, lam_pred):
        opts = self.opts.newton
        for it in range(1, opts.max_iterations + 1):
            r, K, r_lam = self.p.linearized(u, lam)
            g = self.w_u * tu @ (u[self.p.free] - u_pred_f) + self.w_l * tl * (lam - lam_pred)
            lu = self.p.factorize(K)
            a, b = lu.solve(np.column_stack([r, r_lam])).T
            c = self.w_u * tu
            dlam = (c @ a - g) / (self.w_l * tl - c @ b)
            du = -a - b * dlam
            if not (np.all(np.isfinite(du)) and np.isfinite(dlam)):
                raise FloatingPointError("singular bordered system")
            lam += dlam
            u = u.copy()
            u[self.p.free] += du
            u = self.p.impose(u, lam)
            if _converged(self.p, du, r, opts) and abs(dlam) <= opts.u_tol * self.p.lam_scale * 10:
                return u, lam, it, (lu, r_lam)
        raise FloatingPointError("corrector did not converge")

    def point_at(self, base, ds, guess=None):
        """The path point one step ds on from the PathPoint ``base``: predicted along its
        tangent (or from ``guess``, a (u, lam) nearer the path), corrected on the plane normal
        to the tangent at distance ds; returns (point, Newton iterations)."""
        free = self.p.free
        u_pred_f = base.u[free] + ds * base.tangent_u
        lam_pred = base.lam + ds * base.tangent_lam
        if guess is None:
            u0 = base.u.copy()
            u0[free] = u_pred_f
            lam0 = lam_pred
        else:
            u0, lam0 = guess
        u, lam, its, lu = self._corrector(self.p.impose(u0, lam0), lam0, base.tangent_u,
                                          base.tangent_lam, u_pred_f, lam_pred)
        tu, tl, stable = self.tangent_at(u, lam, previous=(base.tangent_u, base.tangent_lam),
                                         factorized=lu)
        return PathPoint(u, lam, tl, stable, tu), its

    def distance(self, base, point):
        """The step ds from ``base`` that ``point_at`` corrects onto ``point``'s plane."""
        du = point.u[self.p.free] - base.u[self.p.free]
        return self.w_u * base.tangent_u @ du + self.w_l * base.tangent_lam * (point.lam - base.lam)

    def bracket(self, lo, hi, value, done, max_points=12):
        """Narrow a sign change of ``value(point)`` between PathPoints lo and hi by regula
        falsi with Illinois' halving, on points ``point_at(lo, s)`` converges, until
        ``done(f, ends, a, b)`` (the new value; the bracket, ((point, value) on lo's side,
        (point, value) on hi's side), and its ends' s), ``max_points`` points, or a point that
        does not converge. Returns the bracket and the points solved."""
        ends = [(lo, value(lo)), (hi, value(hi))]
        a, b = 0.0, self.distance(lo, hi)
        fa, fb = ends[0][1], ends[1][1]
        solved, side = [], 0
        for _ in range(max_points):
            if fa == fb or b - a < BRACKET_WIDTH_TOL:
                break
            s = (a * fb - b * fa) / (fb - fa)
            try:
                point = self._between(lo, s, ends, a, b, first=not solved)
            except (FloatingPointError, RuntimeError, ValueError):
                break                    # the bracket so far stands
            solved.append(point)
            f = value(point)
            if (f > 0) == (ends[0][1] > 0):
                ends[0], a, fa = (point, f), s, f
                fb = fb / 2 if side == 1 else fb       # Illinois: the stale end's weight halved
                side = 1
            else:
                ends[1], b, fb = (point, f), s, f
                fa = fa / 2 if side == -1 else fa
                side = -1
            if f == 0 or done(f, ends, a, b):
                break
        return tuple(ends), solved

    def _between(self, lo, s, ends, a, b, first):
        """The point at s between a bracket's ends (at a and b): corrected from lo's tangent
        predictor the first time, after that from the state interpolated between the ends
        (closer once the bracket has narrowed), and from the predictor again if that fails."""
        if not first:
            w = (s - a) / (b - a)
            (pa, _), (pb, _) = ends
            try:
                return self.point_at(lo, s, ((1 - w) * pa.u + w * pb.u,
                                             (1 - w) * pa.lam + w * pb.lam))[0]
            except (FloatingPointError, RuntimeError, ValueError):
                pass
        return self.point_at(lo, s)[0]

    def locate_fold(self, lo, hi):
        """The limit point of lam between PathPoints lo (d lam/ds > 0) and hi (<= 0), the zero
        of d lam/ds. Near it lam(s) ~ lam* - k (s - s*)^2 / 2, so a point of slope f lies
        f^2 / 2k below it: converged once that is under FOLD_LOAD_TOL of the load's scale (or
        the bracket is narrower than BRACKET_WIDTH_TOL: a fold where the slope jumps, as
        when a contact ring closes). Returns the point of largest lam found."""
        tol = FOLD_LOAD_TOL * self.p.lam_scale

        def close_enough(f, ends, a, b):
            curvature = (ends[0][1] - ends[1][1]) / (b - a)
            return f * f / (2 * curvature) < tol

        _, solved = self.bracket(lo, hi, lambda p: p.tangent_lam, close_enough)
        return max([lo, hi] + solved, key=lambda p: p.lam)

    def trace(self, u0, lam0, stop, direction=1.0, on_point=None):
        """Follow the path from (u0, lam0) until ``stop(point, history)`` is true.

        ``direction`` is the sign of d lam/ds at the start. Returns the list of PathPoints
        (``stop`` may insert points into the history, e.g. a located fold).
        """
        tu, tl, stable = self.tangent_at(u0, lam0, direction=direction)
        point = PathPoint(u0, lam0, tl, stable, tu)
        history = [point]
        ds = self.opts.ds
        for _ in range(self.opts.max_steps):
            while True:
                try:
                    new, its = self.point_at(point, ds)
                    break
                except (FloatingPointError, RuntimeError, ValueError) as err:
                    ds *= 0.5
                    if ds < self.opts.ds_min:
                        raise ContinuationFailure(f"path stalled at lam = {point.lam:.6g} after "
                                                  f"{len(history)} points: {err}")
            point = new
            history.append(point)
            if on_point is not None:
                on_point(point)
            if stop(point, history):
                return history
            if its <= self.opts.target_iterations - 1:
                ds = min(ds * 1.5, self.opts.ds_max)
            elif its > self.opts.target_iterations + 2:
                ds *= 0.6
        raise ContinuationFailure(f"no end of path after {self.opts.max_steps} steps "
                                  f"(lam = {point.lam:.6g})")


def step_parameter(problem, u, lam_from, lam_to, steps=10, min_fraction=1e-4, opts=NewtonOptions(),
                   first=None, bifurcation=None):
    """Natural-parameter stepping lam_from -> lam_to with secant predictor and cut-backs.

    ``first`` (a fraction of the span) caps the first step: a path that bifurcates early must be
    entered in small steps, or Newton lands on another branch. A step grows by half after one
    that took at most 3 Newton iterations.

    ``bifurcation`` (a fraction of the span: where the caller knows the path bifurcates, as
    fabrication's buckling onset) starts the path along its tangent (``equilibrium_rate``) and
    caps the steps at an eighth of it (and at 1 / steps) up to twice it; past that, on the
    branch taken, a step grows after 4 iterations too: 4 is the usual count of a close guess
    (three corrections and the one that shows convergence), so without it a step would never
    grow there. Where the span ends within two bifurcations the whole path is near it, and only
    the first step is capped, at half of it: at fabrication's thick plates the tangent start
    and the larger steps changed two heights by 0.3-0.7 % and made three more designs need the
    careful retry.
    """
    if bifurcation is not None and 2 * bifurcation >= 1.0:
        first, bifurcation = 0.5 * bifurcation, None
    span = lam_to - lam_from
    h = 1.0 / steps if first is None else min(1.0 / steps, first)
    s, u_prev, s_prev = 0.0, None, None
    u = problem.impose(u, lam_from)
    rate, smooth_from, cap = None, np.inf, np.inf
    if bifurcation is not None:
        rate = equilibrium_rate(problem, u, lam_from)
        smooth_from, cap = 2 * bifurcation, min(bifurcation / 8, 1.0 / steps)
    while s < 1.0 - 1e-12:
        h = min(h, 1.0 - s, cap if s < smooth_from else np.inf)
        if u_prev is not None:
            guess = u + (u - u_prev) * (h / (s - s_prev))
        else:
            guess = u if rate is None else u + rate * (h * span)
        try:
            u_new, its = newton(problem, guess, lam_from + (s + h) * span, opts)
        except (FloatingPointError, RuntimeError, ValueError) as err:
            h *= 0.5
            if h < min_fraction:
                raise ContinuationFailure(
                    f"stepping stalled at {lam_from + s * span:.6g} (towards {lam_to:.6g}): {err}")
            continue
        u_prev, s_prev, u, s = u, s, u_new, s + h
        if its <= 3 or (its == 4 and s >= smooth_from):
            h *= 1.5
    return u


def equilibrium_rate(problem, u, lam):
    """du/dlam along the equilibrium path at a converged (u, lam): K_ff v_f = -dr/dlam, the held
    dofs moving at their rate; zero where the tangent is singular. Without it the first step of
    a push moves only the held dofs: an edge pushed in with the plate left where it was
    distorts the edge elements (det F 0.4 at the default design), and Newton took 30 halved
    iterations to recover."""
    _, K, r_lam = problem.linearized(u, lam)
    rate = np.zeros(problem.ndofs)
    rate[problem.fixed] = problem.fixed1
    try:
        v = -problem.factorize(K).solve(r_lam)
    except FloatingPointError:
        return np.zeros(problem.ndofs)
    if not np.all(np.isfinite(v)):
        return np.zeros(problem.ndofs)
    rate[problem.free] = v
    return rate
