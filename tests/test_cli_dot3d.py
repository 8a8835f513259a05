"""``braille-sim dot3d``: the 3-D model from the command line (the model's physics is checked in
tests/test_solid3d*.py; here, that the command runs it as asked and reports it)."""
import json

import pytest

from controller.cli import main


def test_dot3d_snaps_a_coarse_dot_below_the_axisymmetric_fold(capsys):
    """On the coarsest O-grid (16 x 3 x 1: 1,323 unknowns, about 10 s) at t = 0.2 mm,
    lambda = 0.15, radial remanence, 1 degree tilt: the dot snaps through to the dimple at a
    field below the axisymmetric fold (691.9 mT on the production mesh, issue 16; the 3-D
    path has every mode the axisymmetric one has, so it may only lose stability earlier),
    with the height within 5 % of the axisymmetric 0.4502 mm (mid-surface). Pressure and
    indenter skipped here (their wiring: the next test; their physics:
    tests/test_solid3d_loads.py)."""
    code = main(["dot3d", "--thickness-mm", "0.2", "--prestretch", "0.15", "--mesh-3d", "16",
                 "3", "1", "--remanence", "radial", "--solver", "superlu", "--no-pressure",
                 "--no-indenter", "--json"])
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    assert code == 0 and out["snapped"] and out["unknowns"] == 1323
    assert "... fabrication (3-D)" in captured.err           # progress on stderr, --json too
    assert 0 < out["critical_field_mT"] < 691.9
    assert out["height_mid_mm"] == pytest.approx(0.4502, rel=0.05)
    assert out["critical_pressure_kPa"] is None and out["blocking_force_mN"] is None


def test_dot3d_passes_the_load_options_and_prints_every_load(monkeypatch, capsys):
    """The options reach ``characterize3d`` as asked, and the table shows P_cr (with the
    path's fold), the assisted B_c at its dP, F and a step's note; the 3-D FE is replaced by a
    stand-in returning known numbers (the FE itself: tests/test_solid3d_loads.py)."""
    from dotfe.solid3d import characterize as ch
    seen = {}

    def fake(design, material, spec, **kwargs):
        seen.update(kwargs)
        return ch.Characterization3D(
            0.2, 0.15, 1.45, "16 around", 1323, "superlu", "radial", 1.0, 0.45, 0.42, 600.0,
            [], True, 10, 1.0, critical_pressure_kPa=80.25, pressure_fold_kPa=84.5,
            assist_pressure_kPa=-12.5, critical_field_assisted_mT=350.0, assisted_snapped=True,
            blocking_force_mN=59.75, step_seconds={"fabrication": 1.0},
            notes=["a note from a step"])
    monkeypatch.setattr(ch, "characterize3d", fake)
    assert main(["dot3d", "--assist-pressure-kPa", "-12.5", "--no-indenter"]) == 0
    table = capsys.readouterr().out
    assert seen["assist_pressure_kPa"] == -12.5 and seen["pressure"] and not seen["indenter"]
    for text in ("80.25 kPa", "fold of the path 84.50 kPa", "dP=-12.50 kPa)  350.0 mT",
                 "59.75 mN", "note: a note from a step"):
        assert text in table
    assert main(["dot3d", "--no-pressure", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert not seen["pressure"] and seen["indenter"] and out["blocking_force_mN"] == 59.75
    assert seen["writing"]


def test_dot3d_without_the_writing_runs_p_cr_alone(monkeypatch, capsys):
    """``--no-writing --no-indenter``: fabrication and the suction ramp only: no field is
    ramped (neither at dP = 0 nor under the assist) and the indenter is not pressed, P_cr and
    its fold are reported, and the table says what was not computed. Fabrication and the
    ramps are stand-ins that record their calls (the 3-D P_cr itself:
    ``tests/test_solid3d_protocol.py``, ``tests/test_solid3d_loads.py``)."""
    from types import SimpleNamespace
    from dotfe.solid3d import characterize as ch
    called = []

    def ramp(name, result=None):
        def run(*args, **kwargs):
            called.append(name)
            if result is None:
                raise AssertionError(f"{name} ran")
            return result
        return run
    suction = SimpleNamespace(critical_pressure=83.2e3, fold_pressure=85.0e3, landed=True,
                              snapped=True, jumps=[(83.2e3, 4.5e-4, -4.9e-4)])
    dot = SimpleNamespace(heights=lambda: (4.5e-4, 4.2e-4), model=SimpleNamespace(ndofs=1323),
                          solver=SimpleNamespace(backend="superlu"), u_on=None)
    monkeypatch.setattr(ch, "fabricate3d", ramp("fabrication", dot))
    monkeypatch.setattr(ch, "critical_pressure", ramp("suction", suction))
    monkeypatch.setattr(ch, "field_ramp", ramp("field"))
    monkeypatch.setattr(ch, "blocking_force", ramp("indenter"))
    code = main(["dot3d", "--thickness-mm", "0.2", "--prestretch", "0.15", "--mesh-3d", "16",
                 "3", "1", "--solver", "superlu", "--no-writing", "--no-indenter", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and called == ["fabrication", "suction"]
    assert "writing" not in out["step_seconds"]
    assert out["critical_field_mT"] is None and out["snapped"] is None
    assert out["critical_field_assisted_mT"] is None and out["assist_pressure_kPa"] is None
    assert (out["critical_pressure_kPa"], out["pressure_fold_kPa"]) == (83.2, 85.0)
    assert out["unknowns"] == 1323 and out["height_mid_mm"] == pytest.approx(0.45)
    text = ch.table(ch.Characterization3D(**out))
    assert "critical field ON->OFF (dP=0)      not computed" in text
    assert "83.20 kPa   (fold of the path 85.00 kPa)" in text


@pytest.mark.parametrize("argv, message", [
    (["--tilt-deg", "30"], "--tilt-deg must lie in"),
    (["--mesh-3d", "12", "3", "1"], "around must be a multiple of 8"),
    (["--mesh-3d", "16", "0", "1"], "radial must be a positive integer"),
    (["--assist-pressure-kPa", "30"], "--assist-pressure-kPa must be negative"),
    (["--assist-pressure-kPa", "-30", "--no-pressure"], "contradict each other"),
    (["--assist-pressure-kPa", "-30", "--no-writing"], "--no-writing contradict")])
def test_dot3d_refuses_a_bad_mesh_or_tilt_in_one_line(argv, message, capsys):
    assert main(["dot3d", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_dot_json_still_reports_progress_on_stderr(monkeypatch, capsys):
    """`dot --json` keeps stdout for the JSON and reports its steps on stderr (issue 19: a long
    step is never silent); the FE is replaced by one that reports a step and then fails."""
    import dotfe

    def characterize(*args, progress=None, **kwargs):
        progress("fabrication")
        raise ValueError("stopped here by the test")
    monkeypatch.setattr(dotfe, "characterize", characterize)
    assert main(["dot", "--json"]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and "... fabrication" in captured.err
    assert "stopped here by the test" in captured.err
