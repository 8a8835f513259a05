"""The shipped response surface: it loads and verifies, it is what this code computes, and its
interpolation error at off-grid designs, measured against fresh FE runs."""
import pytest

from dotfe.surface import ResponseSurface, default_surface_path
from dotfe.surface_build import design_record
from dotfe.surface_check import compare, surface_config

# `braille-sim surface check --points 10 --min-thickness-mm 0.1` on the shipped surface measured
# at (t, lambda) = (0.1625 mm, 0.1625): h 0.23 %, P_cr 0.06 %, B_c 3.96 %, F 1.07 % (worst over
# the pressure levels); over its ten cell centres up to 1.5 / 4.0 / 35.6 / 5.0 % (README). The
# test allows a little more than that cell's figures.
INTERPOLATION_POINT = (0.1625, 0.1625, 1.45)
INTERPOLATION_BOUND = {"height": 0.005, "critical_pressure": 0.005, "critical_field": 0.05,
                       "blocking_force": 0.02}


@pytest.fixture(scope="module")
def shipped():
    return ResponseSurface.load(default_surface_path())


def test_shipped_surface_loads_verifies_and_covers_the_paper_grid(shipped):
    summary = shipped.summary()
    assert summary["made_by"]["command"].startswith("braille-sim surface build")
    assert summary["designs"]["missing"] == 0
    # the paper's grid (t = 0.025 to 0.325 mm, lambda = 0.05 to 0.2), extended in t
    assert shipped.grid.thickness_mm[0] <= 0.025 and shipped.grid.thickness_mm[-1] >= 0.325
    assert shipped.grid.prestretch[0] <= 0.05 and shipped.grid.prestretch[-1] >= 0.2
    dot = shipped.dot(0.2, 0.15)
    # the default design as `braille-sim dot` computes it (README: h 0.4219 mm, B_c 691.9 mT)
    assert dot.height == pytest.approx(0.4219e-3, abs=1e-7)
    assert dot.critical_field(0.0, threshold="axisymmetric") == pytest.approx(0.6919, abs=1e-4)
    # and its effective threshold, the n = 1 onset (README: 550.7 mT, `dot` prints it)
    assert dot.critical_field(0.0) == pytest.approx(0.5507, abs=1e-4)


def test_shipped_surface_matches_the_configuration_it_records(shipped):
    material, mesh = surface_config(shipped)
    from controller.config import load_config
    cfg = load_config()
    assert (material, mesh) == (cfg.material, cfg.mesh)


@pytest.mark.slow
def test_rebuilding_a_grid_point_reproduces_the_shipped_record(shipped):
    point = (0.2, 0.15, 1.45)
    material, mesh = surface_config(shipped)
    fresh = design_record(point, material, mesh, shipped.grid.pressure_fraction)
    stored = shipped.record(*point)
    for key, value in stored.items():
        assert fresh[key] == value, key


@pytest.mark.slow
def test_interpolation_error_at_a_cell_centre(shipped):
    # the centre of a cell is where multilinear interpolation is worst
    material, mesh = surface_config(shipped)
    errors = compare(shipped, design_record(INTERPOLATION_POINT, material, mesh,
                                            shipped.grid.pressure_fraction))
    for name, bound in INTERPOLATION_BOUND.items():
        assert errors[name] <= bound, (name, errors[name])


def test_shipped_surface_records_the_fourier_mode_check(shipped):
    """Every done design carries the check; the default-adjacent design (0.2, 0.15) writes
    asymmetrically (n = 1) below its axisymmetric field, as `braille-sim dot` finds; the thin
    plates wrinkle, and `surface info` names them."""
    done = [r for r in shipped.records if r["status"] == "done"]
    assert all("wrinkled" in r for r in done)
    rec = shipped.record(0.2, 0.15)
    assert rec["asymmetric_mode_writing"] == 1
    assert rec["critical_field_asymmetric_mT"] < rec["critical_field_on_to_off_mT"][2]
    assert shipped.record(0.025, 0.1)["wrinkled"] and not rec["wrinkled"]
    assert "(0.025, 0.1)" in shipped.describe()


@pytest.mark.parametrize("key, index, value, what", [
    ("critical_pressure_kPa", None, -37.2, "is not positive"),
    ("critical_field_on_to_off_mT", 2, -700.0, "is not zero or positive"),
    ("blocking_force_mN", 3, "60", "is not zero or positive"),
    ("height_top_mm", None, 0.0, "is not positive"),
])
def test_an_edited_and_rechecksummed_surface_is_refused_for_its_physics(tmp_path, key, index,
                                                                        value, what, capsys):
    """The checksum proves integrity, not sense: a file whose P_cr was made negative and its
    checksum recomputed once gave `design` a write pressure of -19.6 kPa."""
    import json as json_module
    from controller.cli import main
    from dotfe.surface_file import SurfaceFileError, write_surface
    payload = json_module.loads(default_surface_path().read_text())["payload"]
    record = next(r for r in payload["designs"] if r["status"] == "done"
                  and r["thickness_mm"] == 0.175 and r["prestretch"] == 0.15)
    if index is None:
        record[key] = value
    else:
        record[key][index] = value
    path = tmp_path / "edited.json"
    write_surface(path, payload)
    with pytest.raises(SurfaceFileError, match=f"t = 0.175 mm, lambda = 0.15: {key} = .* {what}"):
        ResponseSurface.load(path)
    assert main(["margins", "--surface", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "physically impossible" in err


def test_the_quadrant_departure_falls_as_the_plate_thickens(shipped):
    """quadrant_departure_over_thickness (``dotfe.quadrant``): the n = 4 load grows as t and the
    n = 4 bending stiffness as t^3, so along lambda = 0.15 the departure per thickness at the
    threshold falls as t grows from 0.1 to 0.25 mm, from over t (1.455 t at 0.1 mm, where the
    3-D quadrant dot loses its state 36 % early) to under a tenth of it at 0.2 mm (0.8 % in 3-D).
    Not outside that range: it is taken at each design's own B_c, which below 0.1 mm is a low
    asymmetric onset (small fields) and past 0.25 mm falls with t."""
    row = dict((r["thickness_mm"], r["quadrant_departure_over_thickness"])
               for r in shipped.records
               if r["prestretch"] == 0.15 and r.get("quadrant_departure_over_thickness"))
    values = [row[t] for t in (0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25)]
    assert all(a > b for a, b in zip(values, values[1:]))
    assert row[0.1] > 1.0 and row[0.2] < 0.1


def test_a_dot_unstable_under_suction_snaps_on_the_suction_path_before_it(shipped):
    """Two checks of one state agree: where the ON state pressurized to a suction level is
    already unstable in some mode (ON -> OFF B_c recorded 0: the pressure alone is past the
    asymmetric threshold), the suction path from dP = 0 meets its own onset (the effective P_cr,
    the lower of the fold and the first asymmetric onset) before that level. Before the count
    of negative eigenvalues followed modes past the concave face's (``dotfe.asymmetric``),
    three thick designs broke this: (0.25, 0.2) and (0.3, 0.175) at -0.9 P_cr and
    (0.325, 0.2) at -0.45 P_cr, whose suction paths carried effective P_cr of 0.96-1.0 P_cr."""
    fractions = shipped.grid.pressure_fraction
    checked = 0
    for r in shipped.records:
        if r["status"] != "done" or not r.get("critical_pressure_kPa"):
            continue
        p_cr = r["critical_pressure_kPa"]
        effective = min(v for v in (p_cr, r.get("critical_pressure_asymmetric_kPa"))
                        if v is not None)
        for s, b_c in zip(fractions, r["critical_field_on_to_off_asymmetric_mT"]):
            if s < 0 and b_c == 0.0:
                checked += 1
                assert effective < abs(s) * p_cr, (r["thickness_mm"], r["prestretch"], s)
    assert checked >= 50           # 57 (level, design) pairs in the file built 2026-12-22
