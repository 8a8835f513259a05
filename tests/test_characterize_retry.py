"""A failed FE step is retried once, more carefully; physics outcomes are not retried
(``dotfe.retry``, the one policy of ``characterize`` and ``surface_stability``)."""
import pytest

from dotfe.characterize import Characterization, _Run
from dotfe.continuation import ContinuationFailure
from dotfe.loading import SurfaceInstability


def _result():
    return Characterization(0.2, 0.15, 1.45, 6, 26)


def test_a_failed_step_passes_on_the_careful_retry_and_says_so():
    res, calls = _result(), []

    def step(fine=False):
        calls.append(fine)
        if not fine:
            raise ContinuationFailure("path stalled")
        return 42

    assert _Run(res, None)("trace", step, careful={"fine": True}) == 42
    assert calls == [False, True] and res.failures == []
    assert res.retried == ["trace: path stalled"]


def test_a_step_that_passes_first_is_not_rerun():
    res, calls = _result(), []
    assert _Run(res, None)("trace", lambda fine=False: calls.append(fine) or 1,
                           careful={"fine": True}) == 1
    assert calls == [False] and res.retried == []


def test_a_surface_instability_is_recorded_not_retried():
    res, calls = _result(), []

    def step(fine=False):
        calls.append(fine)
        raise SurfaceInstability("face mode")

    assert _Run(res, None)("critical_field", step, careful={"fine": True}) is None
    assert calls == [False] and res.failures == ["critical_field: face mode"]


def test_both_reasons_are_kept_when_the_retry_fails_too():
    res = _result()

    def step(fine=False):
        raise ContinuationFailure("fine" if fine else "coarse")

    assert _Run(res, None)("trace", step, careful={"fine": True}) is None
    assert res.failures == ["trace: fine (and first: coarse)"]


def test_the_stability_check_retries_by_the_same_policy():
    from dotfe.surface_stability import _careful
    calls = []

    def stalls_once(fine=False):
        calls.append(fine)
        if not fine:
            raise ContinuationFailure("path stalled")
        return 42

    assert _careful(stalls_once, careful={"fine": True}) == 42 and calls == [False, True]

    def face_mode(fine=False):
        calls.append(fine)
        raise SurfaceInstability("face mode")

    calls.clear()
    with pytest.raises(SurfaceInstability, match="^face mode$"):
        _careful(face_mode, careful={"fine": True})
    assert calls == [False]

    def always(fine=False):
        raise ContinuationFailure("fine" if fine else "coarse")

    with pytest.raises(ContinuationFailure, match="^fine$"):   # the last attempt's own error
        _careful(always, careful={"fine": True})


def test_errors_that_are_not_numerical_trouble_pass_through():
    res = _result()

    def bad_input(fine=False):
        raise ValueError("not a design")

    with pytest.raises(ValueError):
        _Run(res, None)("fabrication", bad_input, careful={"fine": True})
    assert res.failures == [] and res.retried == []


@pytest.mark.parametrize("level_kPa", [None, 5.0])
def test_the_indentation_path_is_not_retried(monkeypatch, level_kPa):
    """``retry.CAREFUL_INDENTATION``: a stalled blocking-force path is recorded at its first
    stall (16 of 16 stalled again at the same force on the shipped surface's retries)."""
    import importlib
    import types
    # the module (the package exports the function of the same name)
    characterize = importlib.import_module("dotfe.characterize")
    calls = []

    def stalls(*args, **kwargs):
        calls.append(kwargs)
        raise ContinuationFailure("path stalled at lam = 0.0046")
    monkeypatch.setattr(characterize, "blocking_force", stalls)
    monkeypatch.setattr(characterize, "pressurize", lambda fab, u, p: u)
    monkeypatch.setattr(characterize, "critical_load", lambda *a, **k: None)
    fab = types.SimpleNamespace(u_on=object(), heights=lambda u=None: (0.4e-3, 0.38e-3))
    res = _result()
    if level_kPa is None:
        characterize._reading(fab, None, (), res, _Run(res, None))
        name = "blocking_force"
    else:
        characterize._pressure_level(fab, None, (), level_kPa, res, _Run(res, None))
        name = f"blocking_force at {level_kPa:g} kPa"
    assert calls == [{}]
    assert res.failures == [f"{name}: path stalled at lam = 0.0046"]
