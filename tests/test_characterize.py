"""The characterization's numbers do not depend on how its paths are stepped, nor on how many
processes run its steps."""
import dataclasses

import pytest

from dotfe.asymmetric import path_stability
from dotfe.characterize import characterize
from dotfe.continuation import TraceOptions
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import fabricate
from dotfe.forked import can_fork
from dotfe.loading import critical_load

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
