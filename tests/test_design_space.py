"""The design space: constraints read off the surface, and the smallest pneumatic assist."""
import json

import pytest

from cell.design_space import (MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN, design_space)
from controller.cli import main


@pytest.fixture(scope="module")
def space(small_surface):
    return design_space(small_surface)


def test_constraints_follow_the_surface_values(space, small_surface):
    for p in space.points:
        rec = small_surface.record(p.thickness_mm, p.prestretch)
        assert p.force_ok == (rec["blocking_force_mN"][2] >= MIN_BLOCKING_FORCE_MN)
        field = max(rec["critical_field_on_to_off_mT"][2], rec["critical_field_off_to_on_mT"][2])
        assert p.field_ok == (field <= MAX_CRITICAL_FIELD_MT)


def test_smallest_assist_works_and_a_smaller_one_does_not(space, small_surface):
    # the search is on a grid of dP / P_cr with step 0.005: just below the answer must fail
    checked = 0
    for p in space.points:
        if p.status != "done" or not p.write_pressure_kPa:
            continue
        dot = small_surface.dot(p.thickness_mm, p.prestretch)
        w = p.write_pressure_kPa * 1e3
        step = 0.005 * dot.critical_pressure
        assert dot.critical_field(-w, "on_to_off") <= MAX_CRITICAL_FIELD_MT * 1e-3 + 1e-6
        assert dot.critical_field(-(w - step), "on_to_off") > MAX_CRITICAL_FIELD_MT * 1e-3
        checked += 1
    assert checked >= 1


def test_the_assist_never_exceeds_the_critical_pressure(space):
    for p in space.points:
        if p.assist_kPa is not None:
            assert p.assist_kPa <= 0.9 * p.critical_pressure_kPa + 1e-9


def test_design_command_prints_the_map_and_writes_figures(small_surface, tmp_path, capsys):
    assert main(["design", "--surface", str(small_surface.path), "--plot", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "smallest |dP|" in out and "feasible at dP = 0" in out
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert len(pngs) == 4 and all((tmp_path / n).stat().st_size > 10_000 for n in pngs)


def test_design_json_matches_the_space(small_surface, space, capsys):
    assert main(["design", "--surface", str(small_surface.path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [d["feasible"] for d in data["designs"]] == [p.feasible for p in space.points]


def test_a_wrinkled_design_is_excluded(small_surface):
    """The build records the azimuthal check; a design marked wrinkled is neither feasible nor
    feasible with assist, whatever its axisymmetric numbers, and says why."""
    from cell.design_space import assess
    rec = dict(small_surface.record(0.2, 0.175))
    assert rec["wrinkled"] is False and len(rec["azimuthal_frequency_on_Hz"]) == 8
    smooth = assess(small_surface, rec)
    wrinkled = assess(small_surface, {**rec, "wrinkled": True})
    assert not wrinkled.feasible and not wrinkled.feasible_with_assist
    assert "smooth shell (it wrinkles)" in wrinkled.binding()
    assert "smooth shell (it wrinkles)" not in smooth.binding()
