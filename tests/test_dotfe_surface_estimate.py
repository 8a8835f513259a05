"""The time-left estimate of ``surface build`` (issue 19: at the start it was ~300 times short).

A build is run with a stand-in for the FE (``design_record``) on a clock of its own: each design
"takes" a known time, so the true time left after every finished design is known exactly and
the printed estimate is compared with it. The stand-in's costs follow the shape a real build
has: the thick plates, first in the build order, either are refused before any work (a
pre-stretch that cannot buckle them) or fail in fabrication at once, and the thin ones cost
the most, growing as (D/t)^1.3 (the estimator assumes 1.4; the measured exponent depends on
the grid), with a cost scale twice the estimator's built-in one (a slower machine).
"""
import re

from dotfe import surface_build
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import can_buckle
from dotfe.surface_file import SurfaceGrid

GRID = SurfaceGrid((0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4), (0.05, 0.1, 0.15, 0.2), (1.45,))


class _Clock:
    now = 0.0

    def perf_counter(self):
        return self.now


def _cost(point, levels):
    """Seconds the stand-in takes, and whether it fails in fabrication."""
    t_mm, lam, d_mm = point
    if not can_buckle(DotDesign(thickness=t_mm * 1e-3, prestretch=lam, diameter=d_mm * 1e-3)):
        return 0.01, True
    if t_mm >= 0.3 and lam <= 0.1:                      # "did not buckle": one quick Newton run
        return 0.5, True
    scale = 2 * surface_build.TimeLeft.SECONDS_PER_WEIGHT * levels
    return scale * (d_mm / t_mm) ** 1.3, False


def _seconds(text):
    value, unit = re.search(r"~(\d+) (s|min)", text).groups()
    return float(value) * (60 if unit == "min" else 1)


def test_time_left_is_within_a_factor_of_three_from_the_start(tmp_path, monkeypatch):
    """Every estimate, from the one printed before the first design to the last, is within a
    factor of 3 of the true time left (and the rounding of the printed figure). Fails on the old
    estimator, which scaled the elapsed time by the weight done: the instant thick-plate
    failures counted as work done made it read a few seconds left where minutes were."""
    clock = _Clock()
    levels = len(GRID.pressure_fraction)

    def stand_in(point, material, mesh, fractions):
        seconds, fails = _cost(point, levels)
        clock.now += seconds
        record = {"thickness_mm": point[0], "prestretch": point[1], "diameter_mm": point[2]}
        if fails:
            return {**record, "status": "failed", "failures": ["fabrication: did not buckle"]}
        return {**record, "status": "done", "failures": []}

    monkeypatch.setattr(surface_build, "design_record", stand_in)
    monkeypatch.setattr(surface_build, "time", clock)
    order = surface_build._order(GRID.points())
    total = sum(_cost(p, levels)[0] for p in order)
    lines = []
    surface_build.build_surface(tmp_path / "s.json", GRID, Material(), MeshSpec(), workers=1,
                                progress=lines.append)
    estimates = [line for line in lines if line.startswith("[") or " to compute at " in line]
    assert len(estimates) == len(order) + 1
    spent = 0.0
    for k, line in enumerate(estimates):
        truth = total - spent
        said = _seconds(line.split("elapsed")[-1])
        rounding = 30 if said >= 120 else 1             # minutes above 2 min, else seconds
        assert truth / 3 - rounding <= said <= 3 * truth + rounding, (k, line, truth)
        if k < len(order):
            spent += _cost(order[k], levels)[0]


def test_a_refused_design_weighs_nothing():
    """A pre-stretch that cannot buckle the plate is refused before any work (fabricate's
    check): no time is expected for it; the thinnest plate weighs most."""
    assert surface_build.design_weight((0.4, 0.05, 1.45)) == 0.0
    assert (surface_build.design_weight((0.05, 0.15, 1.45))
            > surface_build.design_weight((0.2, 0.15, 1.45)) > 0)
