"""How a failed FE step is retried: the one policy of ``characterize`` and ``surface_stability``.

A step that fails with numerical trouble (a continuation that stalls, a floating-point error, a
solver's RuntimeError) runs once more with careful options: finer continuation steps, more
Newton iterations (the indentation path excepted, ``CAREFUL_INDENTATION``). A step that
passes first time is untouched, so its numbers do not depend on the retry. A plate that makes
no bump or a surface instability is physics, an answer and not numerical trouble: finer steps
won't change it, so it is never retried.
"""
from dotfe.continuation import ContinuationFailure, TraceOptions
from dotfe.fabrication import NoBump
from dotfe.loading import SurfaceInstability

TROUBLE = (ContinuationFailure, FloatingPointError, RuntimeError)
ANSWERS = (NoBump, SurfaceInstability)

# the careful options: four times finer continuation, more Newton iterations
CAREFUL_FABRICATION = {"steps": 64, "newton_iterations": 40}
CAREFUL_TRACE = {"opts": TraceOptions(ds=0.025, ds_max=0.1, max_steps=1600)}
# The indentation path is not retried: over the shipped surface's 112 designs (built
# 2026-12-20) all 16 blocking-force paths that stalled stalled again on the careful retry, at
# the same force to 6 digits, after 3 times the points (the retries were more than half of a
# t = 0.025 mm design's time). The stalls are the contact's, not the step size's: at
# t = 0.025 mm the shell wraps the indenter's rim (a node at r = 0.578 of the rim's 0.58 mm
# penetrating 0.024 t, 24 ramps), at (0.1 mm, 0.2) an element inverts as the contact disk
# reaches r = 0.51 mm. The careful retry saved 3 steps there: 2 fabrications, 1 field path.
CAREFUL_INDENTATION = None


class StepFailed(Exception):
    """A step that failed for good: ``error``, the last attempt's exception, and ``first``, the
    first attempt's where a careful retry followed it (else None)."""

    def __init__(self, error, first=None):
        super().__init__(str(error) if first is None else f"{error} (and first: {first})")
        self.error, self.first = error, first


def run_step(fn, *args, careful=None, **kwargs):
    """(fn(*args, **kwargs), None); where that fails with numerical trouble and ``careful``
    (extra keyword arguments) is given, (the careful rerun's value, the first error). Trouble
    that is not retried, or that the rerun hits too, raises ``StepFailed``; other exceptions
    pass through as they are."""
    try:
        return fn(*args, **kwargs), None
    except TROUBLE as err:
        if careful is None or isinstance(err, ANSWERS):
            raise StepFailed(err) from err
        first = err
    try:
        return fn(*args, **{**kwargs, **careful}), first
    except TROUBLE as err:
        raise StepFailed(err, first) from err
