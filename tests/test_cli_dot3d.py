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
    with the height within 5 % of the axisymmetric 0.4502 mm (mid-surface)."""
    code = main(["dot3d", "--thickness-mm", "0.2", "--prestretch", "0.15", "--mesh-3d", "16",
                 "3", "1", "--remanence", "radial", "--solver", "superlu", "--json"])
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    assert code == 0 and out["snapped"] and out["unknowns"] == 1323
    assert "... fabrication (3-D)" in captured.err           # progress on stderr, --json too
    assert 0 < out["critical_field_mT"] < 691.9
    assert out["height_mid_mm"] == pytest.approx(0.4502, rel=0.05)


@pytest.mark.parametrize("argv, message", [
    (["--tilt-deg", "30"], "--tilt-deg must lie in"),
    (["--mesh-3d", "12", "3", "1"], "around must be a multiple of 8"),
    (["--mesh-3d", "16", "0", "1"], "radial must be a positive integer")])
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
