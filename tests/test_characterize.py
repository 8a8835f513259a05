"""The characterization's numbers do not depend on how its paths are stepped, nor on how many
processes run its steps."""
import dataclasses

import numpy as np
import pytest
import scipy.sparse as sp

from dotfe.asymmetric import path_stability
from dotfe.characterize import characterize
from dotfe.continuation import ContinuationFailure, Problem, TraceOptions, Tracer
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import fabricate
from dotfe.forked import can_fork
from dotfe.indenter_shape import SNAP_FORCE_DROP
from dotfe.loading import critical_load, trace_snap

COARSE = MeshSpec(4, 2.0)
FINE_STEPS = TraceOptions(ds=0.05, ds_max=0.2)                        # about 2.5x the points
LONG_STEPS = TraceOptions(ds=0.1, ds_max=1.6, target_iterations=6)


@pytest.fixture(scope="module")
def dot():
    return fabricate(DotDesign(thickness=0.2e-3), Material(), COARSE)


@pytest.mark.parametrize("load", ["field", "pressure"])
def test_the_fold_and_the_fourier_onset_are_located_whatever_the_step(dot, load):
    """The fold is located where d lam/ds = 0 and the n = 1 onset where its eigenvalue crosses
    zero, both on states solved between path points: two step settings that give the paths
    20 and 50 points agree to 1e-9. Read off the path points instead (the onset interpolated
    linearly between them, as before), the same two differ by over 1e-5."""
    snaps = [critical_load(dot, dot.u_on, load, opts=opts) for opts in (FINE_STEPS, LONG_STEPS)]
    assert len(snaps[0].path) > 2 * len(snaps[1].path)
    assert snaps[0].critical_load == pytest.approx(snaps[1].critical_load, rel=1e-9)
    located = [path_stability(dot, s, load, modes=(1,)) for s in snaps]
    assert located[0].mode == located[1].mode == 1
    assert located[0].load == pytest.approx(located[1].load, rel=1e-9)
    for s in snaps:
        s.tracer = None                     # no states between path points
    between = [path_stability(dot, s, load, modes=(1,)).load for s in snaps]
    assert abs(between[0] / between[1] - 1) > 1e-5


@pytest.mark.skipif(not can_fork(), reason="no fork on this platform")
def test_two_workers_give_the_one_worker_result():
    """The steps after fabrication on two forked processes: the same record, key for key, in
    the same order (the step times aside)."""
    runs = [characterize(DotDesign(thickness=0.2e-3), Material(), COARSE, pressures_kPa=[10.0],
                         azimuthal_modes=2, workers=w).to_dict() for w in (1, 2)]
    for r in runs:
        assert r.pop("seconds") and r.pop("wall_seconds") > 0
    assert runs[0] == runs[1]
    assert runs[0]["field_sweep_pressure_kPa"] == [10.0] and runs[0]["asymmetric_onsets"]


@pytest.mark.parametrize("workers", [1, 2])
def test_a_follow_up_gets_its_tasks_result_and_comes_after_the_tasks(workers):
    """``forked.run_tasks``' follow-ups (the reading path's check after its trace): each gets
    its own task's result, and the results come in the order of the tasks, then of the
    follow-ups' keys, however the workers took them."""
    from dotfe.forked import run_tasks
    tasks = [lambda: 10, lambda: 20, lambda: 30]
    out = run_tasks(tasks, workers, {2: lambda r: r + 3, 0: lambda r: r + 1})
    assert out == [10, 20, 30, 33, 11]


class _Pressed:
    """A stand-in for a pressed dot: the pole sits 1 above the clamp plane less the travel w
    (dof 0, three stiff dofs beside it), and the force that holds it is f(w) = w (2.2 - w),
    whose fold (w = 1.1, f = 1.21) lies past the plane (w = 1, f = 1.2)."""

    def pole_deflection(self, u):
        return 1.0 - u[0]

    @staticmethod
    def tangent(u, lam, with_tangent=True):
        r = np.r_[u[0] * (2.2 - u[0]) - lam, u[1:]]
        K = sp.diags(np.r_[2.2 - 2 * u[0], np.ones(3)]).tocsr() if with_tangent else None
        return r, K, np.r_[-1.0, np.zeros(3)]


@pytest.mark.parametrize("first, largest", [(0.5, 2.0), (0.9, 1.8)])
def test_a_path_that_ends_flat_takes_no_fold_beyond_the_clamp_plane(first, largest):
    """With ``ends_flat`` the path ends where the pole reaches the clamp plane, even where its
    last step went on past a fold: the force's largest value is the plane's f(1) = 1.2, not the
    fold's 1.21 beyond it (the analytic force law of ``_Pressed``; the plane located to
    ``FLAT_TOL``). With these two step settings the last step lands past the fold (w = 1.22
    and 1.11); before, the fold was located and inserted into the path, and F took its load (as
    at t = 0.05 mm, lambda = 0.15, 1.6 % above the force at the plane, where a change of the
    corrector moved the last step)."""
    snap = _press(first, largest)
    assert snap.path[-2].u[0] < 1.0 and snap.path[-1].u[0] == pytest.approx(1.0, abs=1e-7)
    assert max(p.lam for p in snap.path) == pytest.approx(1.2, rel=1e-6)
    assert not snap.folds                   # the one fold lies past the plane


def _press(first, largest):
    """``_Pressed`` traced as ``reading.blocking_force`` traces a dot, with these steps."""
    problem = Problem(_Pressed.tangent, 4, np.array([], int), np.array([]))
    steps = TraceOptions(ds=first, ds_max=largest, target_iterations=6)
    return trace_snap(_Pressed(), problem, np.zeros(4), 0.0, opts=steps, unload=SNAP_FORCE_DROP,
                      ends_flat=True)


def test_a_crossing_of_the_clamp_plane_not_located_is_a_failure(monkeypatch):
    """Where no state between the last two path points converges, the plane is not located;
    where the force still rises there, the force at the plane (F) is not known: the path fails,
    saying so, instead of ending at the nearer of the two points with a force short of the
    plane's. (Where the force falls all through the step, F is known and the path ends at the
    nearer point, as at t = 0.025 mm, lambda = 0.15 past its second fold, F 3.3419 mN.)"""
    def fails(self, *args, **kwargs):
        raise FloatingPointError("no state here")
    monkeypatch.setattr(Tracer, "_between", fails)
    with pytest.raises(ContinuationFailure, match="clamp plane was not located"):
        _press(0.5, 2.0)
