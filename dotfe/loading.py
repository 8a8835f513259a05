"""Steps 2 and 4 of the paper: snapping a dot by a uniform field or by pressure alone.

``critical_load`` follows the equilibrium path of a load (field or pressure) by pseudo-arclength
from a stable state until the pole has crossed the clamp plane, i.e. until the dot has snapped.
The critical load is the largest load on that path: the global limit point. Smaller local folds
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


def _tangent(model, field_sign=0.0, pressure_sign=0.0, pressure=0.0, field=0.0):
    """Residual with lam driving the field (field_sign != 0) or the pressure."""
    def tangent(u, lam):
        B = field + field_sign * lam
        P = pressure + pressure_sign * lam
        r, K = model.residual(u, field=B, pressure=P)
        r_lam = -field_sign * model.field_load
        if pressure_sign:
            g, _ = model.pressure_load(u, with_tangent=False)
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
    tracer = Tracer(problem, opts or TraceOptions(ds=0.1, ds_max=0.4))
    folds = []

    def snapped(point, history):
        if point.lam < -0.5 * scale:
            raise ContinuationFailure("the path turned back to negative load before snapping")
        if len(history) >= 3 and history[-2].tangent_lam > 0 >= point.tangent_lam:
            folds.append(_classify(fab, problem, history))
        if np.sign(fab.pole_deflection(point.u)) != np.sign(start):
            return True
        # past the snap the unstable branch only unloads; surface folds there are irrelevant
        glob = [f.load for f in folds if f.kind == "global"]
        return bool(glob) and point.lam < (1.0 - SNAP_UNLOAD) * glob[0]

    path = tracer.trace(u_start, 0.0, snapped, direction=1.0)
    glob = [f for f in folds if f.kind == "global"]
    if not glob:
        raise ContinuationFailure("the dot snapped without a limit point of the load")
    loads = np.array([p.lam for p in path])
    pole = np.array([fab.pole_deflection(p.u) for p in path])
    return SnapResult(glob[0].load, loads, pole, folds)


def _classify(fab, problem, history):
    """The fold just passed: its load (parabola through three points) and its kind."""
    j = max(range(len(history) - 3, len(history)), key=lambda i: history[i].lam)
    _, pr = critical_mode(problem, history[j].u, history[j].lam)
    kind = "local" if pr < LOCAL_MODE_PARTICIPATION else "global"
    return Fold(float(_vertex(history, j)), fab.pole_deflection(history[j].u), pr, kind)


def _vertex(path, j):
    """Maximum of the load near point j: parabola through it and its neighbours, in arclength."""
    if j == 0 or j == len(path) - 1:
        return path[j].lam
    lam = np.array([path[i].lam for i in (j - 1, j, j + 1)])
    du = [np.linalg.norm(path[i + 1].u - path[i].u) for i in (j - 1, j)]
    s = np.array([0.0, du[0], du[0] + du[1]])
    c = np.polyfit(s, lam, 2)
    if c[0] >= 0:
        return float(lam.max())
    return float(max(lam.max(), np.polyval(c, -c[1] / (2 * c[0]))))
