"""Margins of the half-select scheme: the crosstalk bound, the margin's zero, the command and its
figures."""
import json

import numpy as np
import pytest
import yaml

from cell.dots import DotArray, DynamicsConfig, ScatterConfig
from cell.margins import phase_margins, worst_crosstalk
from controller.cli import main
from dotfe.design import DotDesign

K3 = np.array([[1.0, 0.3, -0.1], [0.3, 1.0, 0.2], [-0.1, 0.2, 1.0]])


@pytest.mark.parametrize("simultaneous, expected", [(1, [0, 0, 0]), (2, [0.3, 0.3, 0.2]),
                                                    (3, [0.4, 0.5, 0.3])])
def test_worst_crosstalk_sums_the_strongest_other_coils(simultaneous, expected):
    assert worst_crosstalk(K3, simultaneous) == pytest.approx(expected, abs=1e-15)


def test_selected_margin_is_zero_where_the_field_meets_the_largest_threshold(small_surface):
    dots = DotArray.scattered(small_surface, DotDesign(thickness=0.25e-3, prestretch=0.16), 3,
                              ScatterConfig(0.003e-3, 0.003, 5), DynamicsConfig())
    k = 0.1 * np.eye(3)
    b_max = dots.critical_field(0.0).max()
    m = phase_margins(dots, k, b_max / 0.1, 0.0, "on_to_off", 1)
    assert m.selected == pytest.approx(0.0, abs=1e-12) and m.unselected == 1.0
    assert phase_margins(dots, k, 1.01 * b_max / 0.1, 0.0, "on_to_off", 1).selected > 0


def _small_device(tmp_path, supply_voltage_V=None):
    """One cell of t = 0.25 mm, lambda = 0.16 dots (the test surface's grid) with scatter;
    ``supply_voltage_V`` replaces the 24 V rail."""
    cfg = {"dot": {"thickness_mm": 0.25, "prestretch": 0.16},
           "coils": {"layout": {"cells_per_line": 1}},
           "cell": {"scatter": {"thickness_std_mm": 0.002, "prestretch_std": 0.002}}}
    if supply_voltage_V is not None:
        cfg["coils"]["supply"] = {"voltage_V": supply_voltage_V}
    path = tmp_path / f"device_{supply_voltage_V}.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def test_margins_command_reports_both_phases_and_writes_figures(small_surface, tmp_path, capsys):
    """The report names both phases, the yield and a verdict; with --plot DIR it writes the two
    PNGs (magic bytes) and names them."""
    main(["margins", "--config", str(_small_device(tmp_path)), "--surface",
          str(small_surface.path), "--lines", "3", "--plot", str(tmp_path / "figs")])
    captured = capsys.readouterr()
    out = captured.out
    assert "erase at dP" in out and "set at dP" in out and "write yield" in out
    assert out.strip().splitlines()[-1].startswith("THE DEVICE")
    written = sorted((tmp_path / "figs").iterdir())
    assert [p.name for p in written] == ["margins_read.png", "margins_write.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f"wrote {p}" in captured.err
               for p in written)


def test_too_weak_a_field_fails_and_names_the_binding_constraint(small_surface, tmp_path,
                                                                capsys):
    """A 3 V rail in place of 24 V: the pulse current, and the field at the selected dot, fall
    about tenfold, below the largest B_c of the dots (checked on the JSON's own fields, not on
    the verdict), so the command must say the device does not work, exit 1, and name a selected
    dot that does not switch as the binding constraint."""
    config = str(_small_device(tmp_path, supply_voltage_V=3.0))
    code = main(["margins", "--config", config, "--surface", str(small_surface.path),
                 "--lines", "2", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 1
    weak = [phase for phase in ("erase", "set")
            if data[phase]["selected_field_mT"] < data[phase]["max_critical_field_mT"]]
    assert weak, data                        # the premise: the field is too weak somewhere
    assert not data["works"]
    assert data["binding"] in {f"{phase}: a selected dot does not switch" for phase in weak}
    code = main(["margins", "--config", config, "--surface", str(small_surface.path),
                 "--lines", "2"])
    verdict = capsys.readouterr().out.strip().splitlines()[-1]
    assert code == 1
    assert verdict == f"THE DEVICE DOES NOT WORK as configured: {data['binding']}"


@pytest.mark.slow
def test_the_shipped_device_works(capsys):
    """The shipped configuration on the shipped surface (about 15 s to build its line): every
    static margin positive, so exit 0; its selected fields exceed every B_c and its worst
    crosstalk stays below them (the JSON's own fields, checked here one by one)."""
    assert main(["margins", "--lines", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for phase in ("erase", "set"):
        m = data[phase]
        assert m["unknown"] == 0
        assert m["selected_field_mT"] > m["max_critical_field_mT"]
        assert m["worst_crosstalk_ratio"] < 1.0
    assert data["read_window_kPa"] is not None and data["works"]


def test_unknown_thresholds_mean_the_device_is_not_shown_to_work():
    from cell.margins import Margins, PhaseMargins, _binding
    good = PhaseMargins(0, -40.0, 400.0, 300.0, 0.1, 0.3, 0.9, 0.2)
    blind = PhaseMargins(3, -40.0, 400.0, 300.0, 0.1, 0.3, 0.9, 0.2)
    assert Margins(good, good, 1.0, 4.4, 1.0, (5.0, 40.0), {}, "").works
    assert not Margins(blind, good, 1.0, 4.4, 1.0, (5.0, 40.0), {}, "").works
    assert "3 dots' thresholds are unknown" in _binding(blind, good, (5.0, 40.0))


def test_margin_figures_draw_the_margins_numbers(small_surface, tmp_path):
    """The figures' lines are the Margins' own numbers and the histogram is the same dots':
    its largest B_c is max_critical_field_mT (to its 0.01 mT rounding), the weakest force
    holds the finger exactly over the read window, and both files are PNGs. The coils are a
    test matrix (own field 1.3 B_c(0), 2 % of it on every other dot): Line.build's coil model
    would take 15 s."""
    from cell.line import Line
    from coils.model import Drive
    from cell.margins import device_margins
    from cell.margins_plots import plot_margins
    from controller.config import load_config
    cfg = load_config(_small_device(tmp_path))
    dots = DotArray.scattered(small_surface, cfg.dot, 6, cfg.cell.scatter, cfg.cell.dynamics)
    drive = Drive(voltage=24.0, resistance=5.4, inductance=35.6e-6, diode_drop=0.8)
    k0 = 1.3 * dots.critical_field(0.0).max() / (drive.voltage / drive.resistance)
    line = Line(dots, k0 * (0.98 * np.eye(6) + 0.02), drive, cfg.cell.chamber)
    line.surface = small_surface
    m = device_margins(line, cfg, monte_carlo_lines=2)
    paths, drawn = plot_margins(m, line, cfg, tmp_path / "figures")
    assert [p.name for p in paths] == ["margins_write.png", "margins_read.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)
    for phase in ("erase", "set"):
        v, pm = drawn[phase], getattr(m, phase)
        assert v["unknown"] == pm.unknown and len(v["critical_field_mT"]) == 6 - pm.unknown
        assert max(v["critical_field_mT"]) == pytest.approx(pm.max_critical_field_mT, abs=0.005)
        assert v["selected_field_mT"] == pm.selected_field_mT
        assert v["worst_crosstalk_field_mT"] == pm.worst_crosstalk_field_mT
        assert 0 < pm.worst_crosstalk_field_mT < pm.selected_field_mT
    read = drawn["read"]
    holds = read["pressure_kPa"][read["weakest_force_mN"] >= read["finger_force_mN"]]
    window = None if not len(holds) else (round(holds.min(), 2), round(holds.max(), 2))
    assert window == m.read_window_kPa
    assert read["min_critical_pressure_kPa"] == m.min_critical_pressure_kPa
    assert m.min_critical_pressure_kPa == pytest.approx(
        dots.critical_pressure_effective.min() / 1e3, abs=0.005)


def test_margins_plot_into_a_file_is_a_one_line_error(small_surface, tmp_path, capsys):
    """A file in DIR's place: exit 2 and one line naming it, before anything is computed."""
    blocker = tmp_path / "taken"
    blocker.write_text("a file")
    code = main(["margins", "--config", str(_small_device(tmp_path)), "--surface",
                 str(small_surface.path), "--plot", str(blocker)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and f"{blocker}: exists and is not a directory" in err[0]
