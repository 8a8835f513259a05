"""A line's dots: scatter reproducible with a seed, thresholds equal to the surface's."""
import numpy as np
import pytest

from cell.dots import DotArray, DynamicsConfig, ScatterConfig, pressure_snaps
from cell.line import Line
from cell.pneumatics import ChamberConfig
from coils.model import Drive
from dotfe.design import DotDesign
from dotfe.surface import SurfaceRangeError

DESIGN = DotDesign(thickness=0.25e-3, prestretch=0.16)
DRIVE = Drive(voltage=24.0, resistance=5.4, inductance=35.6e-6, diode_drop=0.8)


def _line(surface, seed, n=12, std=0.004e-3):
    return DotArray.scattered(surface, DESIGN, n, ScatterConfig(std, 0.002, seed), DynamicsConfig())


def test_scatter_is_reproducible_with_a_seed(small_surface):
    a, b, c = _line(small_surface, 7), _line(small_surface, 7), _line(small_surface, 8)
    assert np.array_equal(a.thickness, b.thickness)
    assert np.array_equal(a.critical_field(0.0), b.critical_field(0.0))
    assert not np.array_equal(a.thickness, c.thickness)
    # the thresholds scatter as the designs do
    assert np.ptp(a.critical_field(0.0)) > 0


def test_without_scatter_every_dot_is_the_surface_design(small_surface):
    line = DotArray.scattered(small_surface, DESIGN, 3, ScatterConfig(0.0, 0.0), DynamicsConfig())
    dot = small_surface.dot(0.25, 0.16)
    # inside the levels every corner's onsets know: at (0.3, 0.175) the state that +0.45 P_cr
    # holds is itself unstable (n = 3) on this mesh, so ON->OFF is not known above dP = 0, nor
    # its mirror OFF->ON below, and the surface says so rather than interpolate
    for p, direction in [(-0.4, "on_to_off"), (-0.2, "on_to_off"), (0.0, "on_to_off"),
                         (0.0, "off_to_on"), (0.3, "off_to_on"), (0.4, "off_to_on")]:
        dp = p * dot.critical_pressure
        assert line.critical_field(dp, direction) == pytest.approx(
            [dot.critical_field(dp, direction)] * 3, rel=1e-12)
    with pytest.raises(SurfaceRangeError, match="did not compute it"):
        dot.critical_field(0.3 * dot.critical_pressure, "on_to_off")
    assert line.blocking_force(0.0) == pytest.approx([dot.blocking_force(0.0)] * 3, rel=1e-12)


def test_pressure_alone_snaps_at_each_dots_own_critical_pressure(small_surface):
    """The rule (``pressure_snaps``, which the line's quasi-static search applies): ON dots snap
    at dP <= -P_cr, OFF dots at dP >= P_cr, and a pressure of the other sign only presses a dot
    into its well. P_cr is the effective one: on the test surface suction goes asymmetric
    before the axisymmetric fold, and the line snaps at the onset. Through the line: a chamber
    sucked toward a level between the weakest and the strongest dot's -P_cr snaps exactly the
    dots whose own P_cr lies below that level, each when its chamber passes its -P_cr (within
    2 %: the snaps are found on a 0.1 ms grid)."""
    dots = _line(small_surface, 3)
    pcr = dots.critical_pressure_effective      # the lower of the fold and the asymmetric onset
    on, off = np.ones(len(dots), bool), np.zeros(len(dots), bool)
    assert not pressure_snaps(np.full(len(dots), -0.99), on).any()
    assert pressure_snaps(np.full(len(dots), -1.0), on).all()
    assert not pressure_snaps(0.99, off).any() and pressure_snaps(1.0, off).all()
    assert not pressure_snaps(1.5, on).any() and not pressure_snaps(-1.5, off).any()
    assert (pcr < 0.99 * dots.critical_pressure).any()       # onsets bind, on this surface
    mid = float(np.median(pcr))
    line = Line(dots, 0.1 * np.eye(len(dots)), DRIVE, ChamberConfig(vacuum_gauge_pressure=-mid))
    run = line.simulate([], [(0.0, "vacuum", True)], 1.0, on)
    weak = pcr < mid
    assert weak.any() and not weak.all()
    assert np.array_equal(run.final_on, ~weak)
    assert {s[3] for s in run.snaps} == {"pressure"}
    for t, d, direction, _ in run.snaps:
        assert direction == "on_to_off"
        assert run.dot_pressure(t)[d] == pytest.approx(-pcr[d], rel=0.02)


def test_a_design_outside_the_surface_is_a_clear_error(small_surface):
    far = DotDesign(thickness=0.5e-3, prestretch=0.16)
    with pytest.raises(ValueError, match="outside what the surface can answer"):
        DotArray.scattered(small_surface, far, 2, ScatterConfig(), DynamicsConfig())
