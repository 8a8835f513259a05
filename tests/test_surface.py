"""Reading a response surface: interpolation rules, exact end points, clear range errors."""
import numpy as np
import pytest

from dotfe.surface import SurfaceRangeError


@pytest.fixture(scope="module")
def small(small_surface):
    return small_surface


def test_grid_point_returns_the_record(small):
    rec = small.record(0.3, 0.15)
    dot = small.dot(0.3, 0.15)
    assert dot.height == pytest.approx(rec["height_top_mm"] * 1e-3, rel=1e-12)
    assert dot.critical_pressure == pytest.approx(rec["critical_pressure_kPa"] * 1e3, rel=1e-12)
    s, pcr = small.fractions, dot.critical_pressure
    for k, frac in enumerate(s):
        fold = rec["critical_field_on_to_off_mT"][k] * 1e-3
        onset = rec["critical_field_on_to_off_asymmetric_mT"][k]
        assert dot.critical_field(frac * pcr, "on_to_off", threshold="axisymmetric") == \
            pytest.approx(fold, rel=1e-12)
        if onset is not None:         # the effective field: the onset where one comes first
            assert dot.critical_field(frac * pcr, "on_to_off") == \
                pytest.approx(min(fold, onset * 1e-3), rel=1e-12)


def test_midpoint_is_the_mean_of_its_neighbours(small):
    # multilinear: halfway in t at a grid lambda is the mean of the two designs (at equal dP/P_cr)
    a, b, m = small.dot(0.2, 0.15), small.dot(0.3, 0.15), small.dot(0.25, 0.15)
    assert m.height == pytest.approx((a.height + b.height) / 2, rel=1e-12)
    assert m.blocking_force(0.0) == pytest.approx((a.blocking_force(0) + b.blocking_force(0)) / 2)


def test_pressure_alone_snaps_at_the_critical_pressure(small):
    dot = small.dot(0.22, 0.16)
    pcr = dot.critical_pressure
    assert dot.critical_field(-pcr, "on_to_off") == 0.0
    assert dot.critical_field(pcr, "off_to_on") == 0.0
    # between the last table level (-0.9 P_cr) and -P_cr the field falls linearly to zero
    b90 = dot.critical_field(-0.9 * pcr, "on_to_off")
    assert dot.critical_field(-0.95 * pcr, "on_to_off") == pytest.approx(b90 / 2, rel=1e-9)


def test_off_to_on_field_at_zero_pressure_is_the_traced_mirror_snap(default_dot):
    """Mirror symmetry z -> -z at dP = 0: B_c(OFF->ON) = B_c(ON->OFF). ``characterize`` records
    the first as the second without tracing it; here both snaps are traced separately (from the
    ON state, field down; from the OFF state, field up) on the production mesh. The mesh is its
    own mirror image and OFF is ON's re-converged mirror, so they agree to the Newton tolerance
    (measured 5e-13 relative at t = 0.2 mm, lambda = 0.15): rel 1e-9."""
    from dotfe.loading import critical_load
    down = critical_load(default_dot, default_dot.u_on, "field")
    up = critical_load(default_dot, default_dot.u_off, "field")
    assert up.critical_load == pytest.approx(down.critical_load, rel=1e-9)
    # and they are two different paths: the poles move in opposite directions
    assert np.sign(up.pole[-1] - up.pole[0]) == -np.sign(down.pole[-1] - down.pole[0])


def test_surface_records_the_mirror_at_zero_pressure(small):
    """Every done design of the test surface and of the shipped one stores B_c(OFF->ON) =
    B_c(ON->OFF) at dP = 0 (the shipped file's dP = 0 values were traced separately before
    issue 15 and agree to its 1e-4 mT rounding; rel 1e-6 allows that)."""
    from dotfe.surface import ResponseSurface
    checked = 0
    for surface in (small, ResponseSurface.load()):
        zero = int(np.flatnonzero(surface.fractions == 0.0)[0])
        for rec in surface.records:
            if rec["status"] != "done":
                continue
            down = rec["critical_field_on_to_off_mT"][zero]
            up = rec["critical_field_off_to_on_mT"][zero]
            assert up == pytest.approx(down, rel=1e-6), (rec["thickness_mm"], rec["prestretch"])
            checked += 1
    assert checked >= 4 + 50


def test_stored_off_to_on_field_under_pressure_matches_a_fresh_fe_trace(small, default_dot):
    """Away from dP = 0 the surface stores B_c(OFF->ON, dP) as B_c(ON->OFF, -dP) (the mirror
    relation). Trace the OFF->ON snap itself, from the OFF state under +0.45 P_cr, on the same
    design and mesh the test surface was built with (t = 0.2 mm, lambda = 0.15, 4 x aspect 2):
    it must agree with the stored value up to which face the pressure acts on, 5 % (measured
    0.5 % at 30 kPa in tests/test_validation.py)."""
    from dotfe.characterize import pressure_level
    from dotfe.loading import critical_load, pressurize
    rec = small.record(0.2, 0.15)
    k = int(np.flatnonzero(np.isclose(small.fractions, 0.45))[0])
    dp = pressure_level(0.45, rec["critical_pressure_kPa"]) * 1e3
    stored = rec["critical_field_off_to_on_mT"][k] * 1e-3
    assert default_dot.design.thickness == 0.2e-3 and default_dot.design.prestretch == 0.15
    fresh = critical_load(default_dot, pressurize(default_dot, default_dot.u_off, dp), "field", dp)
    assert fresh.critical_load == pytest.approx(stored, rel=0.05)
    # and the pressure matters at this level: the mirror relation is not just B_c(0)
    assert abs(fresh.critical_load - rec["critical_field_off_to_on_mT"][k - 1] * 1e-3) > 0.05 * stored


def test_suction_lowers_and_overpressure_raises_the_erase_field(small):
    dot = small.dot(0.2, 0.15)
    fields = [dot.critical_field(s * dot.critical_pressure) for s in (-0.6, -0.3, 0.0, 0.3, 0.6)]
    assert np.all(np.diff(fields) > 0)
    forces = [dot.blocking_force(s * dot.critical_pressure) for s in (0.0, 0.45, 0.9)]
    assert np.all(np.diff(forces) > 0)


@pytest.mark.parametrize("query, message", [
    (dict(thickness_mm=0.35, prestretch=0.15), "thickness_mm = 0.35 is outside"),
    (dict(thickness_mm=0.2, prestretch=0.1), "prestretch = 0.1 is outside"),
    (dict(thickness_mm=0.2, prestretch=0.15, diameter_mm=1.5), "diameter_mm = 1.5 is outside"),
])
def test_outside_the_grid_is_a_clear_error(small, query, message):
    with pytest.raises(SurfaceRangeError, match=message):
        small.dot(**query)


def test_pressure_outside_the_tables_is_a_clear_error(small):
    dot = small.dot(0.2, 0.15)
    with pytest.raises(SurfaceRangeError, match="outside the surface's pressure range"):
        dot.blocking_force(-1e3)
    with pytest.raises(SurfaceRangeError, match="outside the surface's pressure range"):
        dot.critical_field(0.95 * dot.critical_pressure, "on_to_off")


def test_force_indentation_curve_peaks_at_the_blocking_force(small):
    dot = small.dot(0.2, 0.15)
    assert dot.indentation_travel[0] == 0.0 and np.all(np.diff(dot.indentation_travel) > 0)
    assert dot.indentation_force.max() == pytest.approx(dot.blocking_force(0.0), rel=0.02)
