"""The design space: constraints read off the surface, and the smallest pneumatic assist."""
import json

import pytest

from cell.design_space import (MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN, design_space)
from controller.cli import main


@pytest.fixture(scope="module")
def space(small_surface):
    return design_space(small_surface)


def _effective(rec, key, level):
    """The record's effective threshold at a level, by hand: the fold, or the asymmetric onset
    where one comes first."""
    quantity = {"on_to_off": "critical_field_on_to_off", "off_to_on": "critical_field_off_to_on",
                "reading": "blocking_force"}[key]
    unit = "mN" if key == "reading" else "mT"
    fold = rec[f"{quantity}_{unit}"][level]
    mode = rec[f"asymmetric_mode_{key}"][level]
    return fold if mode == 0 else min(fold, rec[f"{quantity}_asymmetric_{unit}"][level])


def test_constraints_follow_the_surface_values(space, small_surface):
    """At dP = 0 (level 2 of 5), on the effective thresholds, and on the folds alone."""
    folds = design_space(small_surface, threshold="axisymmetric")
    for p, q in zip(space.points, folds.points):
        rec = small_surface.record(p.thickness_mm, p.prestretch)
        assert p.force_ok == (_effective(rec, "reading", 2) >= MIN_BLOCKING_FORCE_MN)
        field = max(_effective(rec, "on_to_off", 2), _effective(rec, "off_to_on", 2))
        assert p.field_ok == (field <= MAX_CRITICAL_FIELD_MT)
        fold = max(rec["critical_field_on_to_off_mT"][2], rec["critical_field_off_to_on_mT"][2])
        assert q.field_ok == (fold <= MAX_CRITICAL_FIELD_MT)
    assert any(p.critical_field_mT < q.critical_field_mT   # onsets bind somewhere at dP = 0
               for p, q in zip(space.points, folds.points))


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


def test_the_assist_meets_its_constraints_and_a_step_less_does_not(space, small_surface):
    """The reported assist levels of the test surface and of the shipped one (whose thin dots
    need an overpressure to read: the test surface's all read at dP = 0), read back against
    each surface's own values. Writing: at
    |dP| = write pressure B_c <= 500 mT both ways (suction for ON->OFF, overpressure for
    OFF->ON); reading: at dP = read pressure F >= 50 mN. One search step (0.005 P_cr) less fails
    (unless the level is 0, or the surface cannot say there: the search skips levels the FE did
    not compute, then the answer is only an upper bound). Tolerance: the answers are rounded to
    0.01 kPa, so 1e-6 T / 1e-6 N at the level itself."""
    from dotfe.surface import ResponseSurface, SurfaceRangeError
    b_max, f_min = MAX_CRITICAL_FIELD_MT * 1e-3, MIN_BLOCKING_FORCE_MN * 1e-3

    def write_field(dot, p):
        return max(dot.critical_field(-p, "on_to_off", threshold),
                   dot.critical_field(p, "off_to_on", threshold))

    shipped = ResponseSurface.load()
    checked = {"write": 0, "read": 0}
    # the shipped surface on the folds alone: its onsets at every level are not all recorded
    for surface, threshold, p in (
            [(small_surface, "effective", p) for p in space.points]
            + [(shipped, "axisymmetric", p)
               for p in design_space(shipped, threshold="axisymmetric").points]):
        if p.assist_kPa is None:
            continue
        assert p.assist_kPa == max(p.write_pressure_kPa, p.read_pressure_kPa)
        dot = surface.dot(p.thickness_mm, p.prestretch, p.diameter_mm)
        step = 0.005 * dot.critical_pressure
        # the answers are rounded to 0.01 kPa: one found at the last level, 0.9 P_cr, may be
        # rounded past it (and off the tables), by at most half a unit
        top = 0.9 * dot.critical_pressure
        assert max(p.write_pressure_kPa, p.read_pressure_kPa) * 1e3 <= top + 5.0 + 1e-9
        w, r = (min(x * 1e3, top) for x in (p.write_pressure_kPa, p.read_pressure_kPa))
        try:
            assert write_field(dot, w) <= b_max + 1e-6
            assert dot.blocking_force(r, threshold) >= f_min - 1e-6
        except SurfaceRangeError:
            continue        # a neighbour lacks the level: the search's answer is an upper bound
        for name, level, fails in (("write", w, lambda q: write_field(dot, q) > b_max),
                                   ("read", r, lambda q: dot.blocking_force(q, threshold) < f_min)):
            if level < step / 2:
                continue
            try:
                assert fails(level - step), (name, p.thickness_mm, p.prestretch, level)
            except SurfaceRangeError:
                continue
            checked[name] += 1
    assert checked["write"] >= 1 and checked["read"] >= 1, checked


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


def test_designs_past_the_3d_check_are_named_not_dropped(small_surface):
    """The 3-D model confirmed the effective B_c within 10 % up to a quadrant departure of
    0.30 t (``dotfe.design``). A design past it keeps its verdict (its B_c is an upper bound,
    so meeting B_c <= 500 mT still holds) and is marked; one with the departure unrecorded is
    unknown, not marked; the report counts the marked ones and names the feasible."""
    from cell.design_space import assess, design_report
    rec = dict(small_surface.record(0.2, 0.175))
    inside = assess(small_surface, {**rec, "quadrant_departure_over_thickness": 0.30})
    beyond = assess(small_surface, {**rec, "quadrant_departure_over_thickness": 0.31})
    unknown = assess(small_surface, {k: v for k, v in rec.items()
                                     if k != "quadrant_departure_over_thickness"})
    assert (inside.within_3d_validation, beyond.within_3d_validation,
            unknown.within_3d_validation) == (True, False, None)
    assert beyond.feasible_with_assist == inside.feasible_with_assist
    space = design_space(small_surface)
    space.points = [beyond, unknown]
    text = design_report(space)
    assert "0.3 t at the dP = 0 threshold): 1;" in text
    assert text.endswith("(0.2, 0.175)") == beyond.feasible_with_assist


def test_the_shipped_surface_marks_the_thin_plates_the_3d_model_disowns():
    """On the shipped file the 3-D model's four designs fall where its numbers put them:
    (0.1, 0.15), 1.45 t (3-D B_c 39 % below the onset) past the check, (0.175, 0.15) and
    (0.15, 0.175) inside it."""
    from dotfe.surface import ResponseSurface
    space = design_space(ResponseSurface.load())
    assert space.at(0.1, 0.15).within_3d_validation is False
    assert space.at(0.175, 0.15).within_3d_validation is True
    assert space.at(0.15, 0.175).within_3d_validation is True


@pytest.mark.parametrize("departure, verdict", [(0.148, "inside the range"), (0.30, "inside"),
                                                (1.455, "PAST the range"), (None, None)])
def test_dot_report_says_whether_the_3d_model_confirmed_the_design(departure, verdict):
    """``braille-sim dot`` prints the departure with its verdict against the same limit the
    design map applies; no departure computed, no line."""
    from dotfe.characterize import Characterization
    from dotfe.report import dot_report
    r = Characterization(0.175, 0.15, 1.45, 6, 29)
    r.azimuthal_modes, r.azimuthal_frequency_on_Hz, r.wrinkled = 2, [8e3, 1e4], False
    r.quadrant_departure_over_thickness = departure
    lines = [x for x in dot_report(r).splitlines() if "quadrant remanence" in x]
    assert (lines[0].split("), ")[1].startswith(verdict) if verdict else lines == [])
