"""What the figures draw (not their pixels): each plotting function returns the values it drew,
held here against the characterization, the surface, the refreshes and the configuration."""
import numpy as np
import pytest

from coils import spice
from dotfe.design import MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN

PNG = b"\x89PNG\r\n\x1a\n"


def _dot(**changes):
    """A characterization with a made-up writing path: a local fold at 300 mT on the way to
    the snap at 600 mT (pole height falling from 0.45 mm), and a reading path to 60 mN."""
    from dotfe.characterize import Characterization
    r = Characterization(0.2, 0.15, 1.45, 4, 26, height_mid_mm=0.45, height_top_mm=0.47,
                         critical_pressure_kPa=40.0, critical_field_mT=600.0,
                         blocking_force_mN=60.0, critical_field_asymmetric_mT=550.0)
    r.profile_r_mm, r.profile_z_mm = [0.0, 0.3, 0.7], [0.45, 0.25, 0.0]
    r.field_path_pole_mm = [0.45, 0.42, 0.40, 0.35, 0.30, 0.28]
    r.field_path_field_mT = [0.0, 200.0, 300.0, 500.0, 600.0, 580.0]
    r.indentation_travel_mm, r.indentation_force_mN = [0.0, 0.1, 0.2, 0.25], [0, 40, 60, 55]
    r.folds = [{"step": "pressure", "load": 40e3, "kind": "global"},
               {"step": "field", "load": 0.6, "kind": "global"},
               {"step": "field", "load": 0.3, "kind": "local"},
               {"step": "indentation", "load": 0.06, "kind": "global"}]
    for k, v in changes.items():
        setattr(r, k, v)
    return r


def test_the_dot_figure_marks_its_folds_and_limits(tmp_path):
    """The writing panel's x axis is the pole's height (the path's own coordinate, not a
    deflection); the snap's fold sits at the path's peak, the local fold where the path
    reaches its load, the reading fold at the force's peak; the limits are the braille
    ones (``dotfe.design``). Without a sweep, three panels."""
    from dotfe.report import plot_dot
    path, v = plot_dot(_dot(), tmp_path)
    assert path.read_bytes()[:8] == PNG and len(v["panels"]) == 3 and v["sweep"] is None
    assert v["xlabel"][1] == "pole height, mid-surface (mm)"
    assert v["writing_folds"] == [(0.30, 600.0, "global"), (0.40, 300.0, "local")]
    assert v["reading_folds"] == [(0.2, 60, "global")]
    assert (v["field_limit_mT"], v["force_limit_mN"]) == (MAX_CRITICAL_FIELD_MT,
                                                          MIN_BLOCKING_FORCE_MN)
    assert v["writing_onset_mT"] == 550.0


def test_the_dot_figure_shows_the_sweep(tmp_path):
    """With --sweep: two more panels, B_c and F against dP with the dP = 0 values in place,
    and the asymmetric onsets found along the swept writing paths."""
    from dotfe.report import plot_dot
    r = _dot(field_sweep_pressure_kPa=[-20.0, 20.0], field_sweep_critical_field_mT=[300., 900.],
             force_sweep_pressure_kPa=[20.0], force_sweep_blocking_force_mN=[80.0],
             asymmetric_onsets=[{"path": "writing", "pressure_kPa": 20.0, "mode": 1,
                                 "load": 800.0},
                                {"path": "writing", "pressure_kPa": -20.0, "mode": 0,
                                 "load": None}])
    _, v = plot_dot(r, tmp_path)
    assert len(v["panels"]) == 5
    assert v["sweep"]["field"] == ([-20.0, 0.0, 20.0], [300.0, 600.0, 900.0])
    assert v["sweep"]["force"] == ([0.0, 20.0], [60.0, 80.0])
    assert v["sweep"]["onsets"]["writing"] == [(20.0, 800.0)]


def test_the_design_map_gives_wrinkled_and_failed_designs_their_own_categories():
    """On the shipped surface: (0.375 mm, 0.2) wrinkles yet its axisymmetric numbers meet
    every limit (it was drawn as meeting all three); it is now "wrinkles" and in no "meets"
    set. A plate that does not buckle (0.2 mm, 0.05) is "not bistable"; a solver stall
    (0.025 mm, 0.175: the indentation's path) is "FE failed". Each design has at most one
    category."""
    from cell.design_plots import design_map_values, map_category
    from cell.design_space import design_space
    from dotfe.surface import ResponseSurface
    space = design_space(ResponseSurface.load())
    v = design_map_values(space)
    wrinkled = space.at(0.375, 0.2)
    assert wrinkled.wrinkled and wrinkled.field_ok and wrinkled.height_ok
    assert map_category(wrinkled).startswith("wrinkles")
    assert all((0.2, 0.375) not in pts for pts in v["meets"].values())
    assert map_category(space.at(0.2, 0.05)).startswith("not bistable")
    assert map_category(space.at(0.025, 0.175)) == "FE failed"
    placed = [p for pts in v["categories"].values() for p in pts]
    assert len(placed) == len(set(placed))
    failed = [p for p in space.points if p.status == "failed"]
    assert len(v["categories"]["FE failed"]) + len(
        v["categories"]["not bistable (no second state)"]) == len(failed)


def test_the_timeline_draws_a_panel_a_refresh_and_a_summary_past_six(new_display, tmp_path):
    """Two time-stepped refreshes: two columns of panels. Eight slot-model refreshes: the
    summary, one bar each, whose phases add up to each refresh's time and whose energy is
    the refresh's."""
    from controller.timeline_plot import MAX_PANELS, plot_timeline
    display = new_display()
    n = len(display.on)
    alternate = np.arange(n) % 2 == 0
    stepped = [display.refresh(alternate & (np.arange(n) < 24), "stepped"),
               display.refresh(~alternate & (np.arange(n) < 24), "stepped")]
    path, drawn = plot_timeline(stepped, display, tmp_path / "two.png")
    assert path.read_bytes()[:8] == PNG
    assert drawn["view"] == "panels" and drawn["panels"] == 2
    many = [display.refresh(np.arange(n) % (k + 2) == 0, "slots") for k in range(8)]
    assert len(many) > MAX_PANELS
    _, drawn = plot_timeline(many, display, tmp_path / "eight.png")
    assert drawn["view"] == "summary" and drawn["bars"] == 8
    total = np.sum([drawn["phase_ms"][p] for p in drawn["phase_ms"]], axis=0)
    assert total == pytest.approx([r.refresh_time * 1e3 for r in many], abs=1e-9)
    assert drawn["energy_mJ"] == pytest.approx([r.energy * 1e3 for r in many])


@pytest.mark.needs_library("ngspice", spice.ngspice_missing_reason())   # tests/conftest.py
def test_the_rail_plot_draws_the_configured_droop_limit(tmp_path):
    """The limit line is the configured max_rail_droop below the largest group's rail start,
    and the rail it drew stays above it (the budget's droop passes); the field panel uses the
    coil's field curve (an air coil's: linear)."""
    import dataclasses as dc
    from coils.drive import PulseLibrary
    from coils.plots import write_pulse_plots
    from coils.power import power_budget_with_runs
    from controller.config import load_config
    coils = load_config().coils
    air = dc.replace(coils, core=dc.replace(coils.core, enabled=False))
    budget, runs = power_budget_with_runs(air, 0.05, PulseLibrary(tmp_path / "lib"))
    paths, rail = write_pulse_plots(tmp_path / "figs", budget, runs)
    assert [p.name for p in paths] == ["coil_pulse.png", "coil_rail.png"]
    assert rail["droop_limit_V"] == air.limits.max_rail_droop
    assert rail["lowest_allowed_V"] == pytest.approx(rail["rail_start_V"]
                                                     - air.limits.max_rail_droop)
    assert rail["rail_min_V"] > rail["lowest_allowed_V"]
    assert rail["rail_start_V"] - rail["rail_min_V"] == pytest.approx(
        budget["line"]["rail_droop_V"])
