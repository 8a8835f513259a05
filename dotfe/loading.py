"""Steps 2 and 4 of the paper: snapping a dot by a uniform field or by pressure alone.

``critical_load`` follows the equilibrium path of a load (field or pressure) by pseudo-arclength
from a stable state past the first global limit point of the load, the snap, until the load has
fallen 1 % below it on the unstable branch. That limit point is the critical load, located where
d lam/ds = 0 on states solved between path points (``Tracer.locate_fold``). Smaller local folds
(the most compressed face near the pole can fold the path a little before the snap) are passed by
the arclength method and told apart from the global snap by where their critical mode sits (see
``stability.mode_localization``); all folds found are returned with their kind.
"""
from dataclasses import dataclass, field

import numpy as np

from dotfe.continuation import ContinuationFailure, TraceOptions, Tracer, step_parameter
from dotfe.stability import critical_mode, LOCAL_MODE_PARTICIPATION

FIELD_SCALE = 0.1       # T, arclength metric scale of a field
PRESSURE_SCALE = 1e4    # Pa, arclength metric scale of a pressure
SNAP_UNLOAD = 0.01      # past a global fold, a 1 % fall of the load confirms the snap
FLAT_TOL = 1e-7         # a path that ends flat: its last point's pole, of the start's ...
FLAT_LOCATED = 1e-3     # ... and farther than this from the plane it was not located
SNAP_TRACE = TraceOptions(ds=0.1, ds_max=0.8, target_iterations=5)   # the load paths' steps


@dataclass
class Fold:
    load: float
    pole_deflection: float
    participation: float
    kind: str               # "global" (the snap) or "local"


@dataclass
class SnapResult:
    critical_load: float                  # SI: T or Pa, a magnitude
    loads: np.ndarray                     # the traced path: load magnitude ...
    pole: np.ndarray                      # ... and mid-surface pole deflection (m)
    folds: list = field(default_factory=list)
    path: list = field(default_factory=list, repr=False)   # the PathPoints traced
    tracer: object = field(default=None, repr=False)       # the path's Tracer: states between
                                                            # its points (``Tracer.point_at``)


def _tangent(model, field_sign=0.0, pressure_sign=0.0, pressure=0.0, field=0.0):
    """Residual with lam driving the field (field_sign != 0) or the pressure."""
    def tangent(u, lam, with_tangent=True):
        B = field + field_sign * lam
        P = pressure + pressure_sign * lam
        r, K, g = model.residual_and_volume_gradient(u, field=B, pressure=P,
                                                     with_tangent=with_tangent,
                                                     need_gradient=bool(pressure_sign))
        r_lam = -field_sign * model.field_load
        if pressure_sign:
            r_lam = r_lam - pressure_sign * g
        return r, K, r_lam
    return tangent


def pressurize(fab, u, pressure, steps=4):
    """Equilibrium of state u under pressure difference dP (Pa), stepped up from zero."""
    if pressure == 0.0:
        return u
    problem = fab.clamped_problem(_tangent(fab.model, pressure_sign=1.0))
    problem.lam_scale = PRESSURE_SCALE
    return step_parameter(problem, u, 0.0, pressure, steps=steps)


def critical_load(fab, u_start, load="field", pressure=0.0, opts=None):
    """Trace the snap of state ``u_start`` (ON or OFF); returns a SnapResult.

    load="field": a field pointing against the state (down on a bump, up on a dimple) grows at
    fixed pressure difference ``pressure``. load="pressure": the pressure difference grows
    against the state on its own (suction on a bump).
    """
    start = fab.pole_deflection(u_start)
    against = -np.sign(start)                     # the load direction that pushes the pole over
    if load == "field":
        tangent = _tangent(fab.model, field_sign=against, pressure=pressure)
        scale = FIELD_SCALE
    elif load == "pressure":
        tangent = _tangent(fab.model, pressure_sign=against)
        scale = PRESSURE_SCALE
    else:
        raise ValueError(f"unknown load {load!r}: expected 'field' or 'pressure'")
    problem = fab.clamped_problem(tangent)
    problem.lam_scale = scale
    return trace_snap(fab, problem, u_start, 0.0, opts)


def trace_snap(fab, problem, u_start, lam_start, opts=None, unload=None, ends_flat=False):
    """Follow ``problem`` from a stable (u_start, lam_start) past its first global limit point.

    The common engine of the critical field, the critical pressure and the blocking force. The
    path ends once the load has fallen ``unload`` (default ``SNAP_UNLOAD``) below a global fold;
    with ``ends_flat`` it also ends, fold or not, when the pole reaches the clamp plane, at the
    plane (a fold the last step passed beyond it is not on the path).
    """
    unload = SNAP_UNLOAD if unload is None else unload
    start = fab.pole_deflection(u_start)
    scale = problem.lam_scale
    tracer = Tracer(problem, opts or SNAP_TRACE)
    folds = []
    watch = _SurfaceWatch(problem, scale)

    def snapped(point, history):
        # a step past the clamp plane ends the path at the plane, and only then is the step
        # looked at for a fold: one beyond the plane is not on the path (at t = 0.05 mm,
        # lambda = 0.15 a change of the corrector's steps took the last step past such a fold,
        # and F became its load, 1.6 % above the force at the plane)
        flat = ends_flat and fab.pole_deflection(point.u) * np.sign(start) <= 0
        if flat:
            point = history[-1] = _flat_point(fab, tracer, history[-2], point, start)
        if point.lam < lam_start - 0.5 * scale:
            raise ContinuationFailure("the path turned back to negative load before snapping")
        if len(history) >= 2 and history[-2].tangent_lam > 0 >= point.tangent_lam:
            fold = tracer.locate_fold(history[-2], point)
            if fold is not point and fold is not history[-2]:
                history.insert(len(history) - 1, fold)      # the path runs through it
            folds.append(_classify(fab, problem, fold))
        glob = [f.load for f in folds if f.kind == "global"]
        watch.check(point, bool(glob))
        # past the snap the unstable branch only unloads; surface folds there are irrelevant
        if flat or (glob and point.lam < (1.0 - unload) * max(p.lam for p in history)):
            return True
        # the pole may cross the clamp plane before the snap (large D/t): only a pole that has
        # gone most of the way to the mirror state without a global fold ends the search
        if fab.pole_deflection(point.u) * np.sign(start) < -0.9 * abs(start):
            raise ContinuationFailure("the dot went over to the other state without a snap "
                                      "(no limit point of the load: not bistable under this load)")
        return False

    path = tracer.trace(u_start, lam_start, snapped, direction=1.0)
    glob = [f for f in folds if f.kind == "global"]
    if not glob and not ends_flat:
        raise ContinuationFailure("the dot snapped without a limit point of the load")
    loads = np.array([p.lam for p in path])
    critical = glob[0].load if glob else float(loads.max())
    if watch.since is not None and watch.since < critical * (1 - watch.RECOVERY):
        raise SurfaceInstability(f"the snap at {critical:.6g} was reached on a branch "
                                 f"made unstable by a surface mode at {watch.since:.6g}")
    pole = np.array([fab.pole_deflection(p.u) for p in path])
    return SnapResult(critical, loads, pole, folds, path, tracer)


def _flat_point(fab, tracer, before, past, start):
    """The path's point where the pole reaches the clamp plane, between ``before`` and
    ``past``: located to FLAT_TOL of the starting deflection. Where the states solved between
    them come no nearer than FLAT_LOCATED, the nearer of them, if the load falls all through the
    step (d lam/ds <= 0 at both ends: the load at the plane lies below ``before``'s, so the
    path's largest load is known without it); else a ``ContinuationFailure`` (the load at the
    plane, which may be the blocking force, is not known)."""
    tol = FLAT_TOL * abs(start)
    ends, _ = tracer.bracket(before, past, lambda p: fab.pole_deflection(p.u) * np.sign(start),
                             lambda f, ends, a, b: abs(f) < tol)
    point, side = min(ends, key=lambda end: abs(end[1]))
    falling = before.tangent_lam <= 0 and past.tangent_lam <= 0
    if abs(side) > FLAT_LOCATED * abs(start) and not falling:
        raise ContinuationFailure(f"the pole's crossing of the clamp plane was not located (the "
                                  f"nearest state solved {abs(side) / abs(start):.2g} of the "
                                  f"rise from it, at load {point.lam:.6g})")
    return point


class SurfaceInstability(ContinuationFailure):
    """A mode confined to a few elements at a face went unstable before the snap: creasing of
    the most compressed face, an instability the model does not resolve (its wavelength is set
    by the mesh). The state past it is not the device's, so no number is returned."""


class _SurfaceWatch:
    """Watches the critical mode along a path for local instabilities before the global snap.

    Small local folds are passed (the path turns back and then on up again, restabilizing); a
    local instability that the path does not recover from within 2 % of the load, or a global
    fold reached while locally unstable, is a ``SurfaceInstability``.
    """
    RECOVERY = 0.02

    def __init__(self, problem, scale):
        self.problem, self.scale = problem, scale
        self.since = None      # load at which a local mode went unstable, until passed
        self.since_peak = 0.0
        self.peak = 0.0

    def check(self, point, past_global):
        if past_global:
            return
        # a positive definite tangent has no eigenvalue below zero: no eigen-solve needed
        if self.since is None and not point.stable:
            ev, pr = critical_mode(self.problem, point.u, point.lam)
            if ev < 0 and pr < LOCAL_MODE_PARTICIPATION:
                self.since, self.since_peak = point.lam, max(self.peak, point.lam)
        if self.since is not None and point.lam > (1 + 0.5 * self.RECOVERY) * self.since_peak:
            self.since = None      # the path climbed on past the local fold: passed
        self.peak = max(self.peak, point.lam)
        if self.since is not None and point.lam < (1 - self.RECOVERY) * self.peak:
            raise SurfaceInstability(
                f"surface instability of the most compressed face at load {self.since:.6g} "
                f"(critical mode confined to the face): outside what the model resolves; "
                f"no critical load is returned")


def _classify(fab, problem, fold):
    """A located fold (a PathPoint): its load and its kind, from where its critical mode sits."""
    _, pr = critical_mode(problem, fold.u, fold.lam)
    kind = "local" if pr < LOCAL_MODE_PARTICIPATION else "global"
    return Fold(float(fold.lam), fab.pole_deflection(fold.u), pr, kind)
