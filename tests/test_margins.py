"""Margins of the half-select scheme: the crosstalk bound, the margin's zero, and the command."""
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


def test_margins_command_explains_the_verdict(small_surface, tmp_path, capsys):
    cfg = {"dot": {"thickness_mm": 0.25, "prestretch": 0.16},
           "coils": {"layout": {"cells_per_line": 1}},
           "cell": {"scatter": {"thickness_std_mm": 0.002, "prestretch_std": 0.002}}}
    path = tmp_path / "device.yaml"
    path.write_text(yaml.safe_dump(cfg))
    code = main(["margins", "--config", str(path), "--surface", str(small_surface.path),
                 "--lines", "3"])
    out = capsys.readouterr().out
    assert "erase at dP" in out and "set at dP" in out and "write yield" in out
    verdict = out.strip().splitlines()[-1]
    assert verdict.startswith("THE DEVICE")
    assert (code == 0) == verdict.startswith("THE DEVICE WORKS")


def test_unknown_thresholds_mean_the_device_is_not_shown_to_work():
    from cell.margins import Margins, PhaseMargins, _binding
    good = PhaseMargins(0, -40.0, 400.0, 300.0, 0.1, 0.3, 0.9, 0.2)
    blind = PhaseMargins(3, -40.0, 400.0, 300.0, 0.1, 0.3, 0.9, 0.2)
    assert Margins(good, good, 1.0, 4.4, 1.0, (5.0, 40.0), {}, "").works
    assert not Margins(blind, good, 1.0, 4.4, 1.0, (5.0, 40.0), {}, "").works
    assert "3 dots' thresholds are unknown" in _binding(blind, good, (5.0, 40.0))
