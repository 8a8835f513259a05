"""Inductance from the exact loop mutual inductances, against Wheeler's formulas."""
import pytest

from coils.config import CoilGeometry
from coils.field import coaxial_mutual_inductance, MU0
from coils.geometry import coil_properties, wheeler_inductance
from coils.inductance import air_core_inductance

INCH = 0.0254


def test_mutual_inductance_of_distant_loops_is_dipolar():
    """M -> mu0 pi a^2 b^2 / (2 d^3) for d >> a, b; at d = 100 a the correction is ~1e-4."""
    a, b, d = 1e-3, 0.5e-3, 0.1
    assert coaxial_mutual_inductance(a, b, d) == pytest.approx(
        MU0 * 3.141592653589793 * a * a * b * b / (2 * d ** 3), rel=1e-3)


def test_thin_coil_against_wheeler_single_layer():
    """Wheeler's single-layer formula L[uH] = a^2 N^2 / (9a + 10b) (inches) claims ~1 % for
    b > 0.8 a; a 1 um thick winding stands for the current sheet. Within 2 % asserted."""
    a, b, n = 0.7e-3, 4e-3, 100
    exact = air_core_inductance(a - 0.5e-6, a + 0.5e-6, b, n)
    wheeler = 1e-6 * (a / INCH) ** 2 * n * n / (9 * a / INCH + 10 * b / INCH)
    assert exact == pytest.approx(wheeler, rel=0.02)


def test_thick_coil_against_wheeler_multilayer():
    """Wheeler's multilayer formula is good to ~1 % when 6a, 9b and 10c are of like size
    (a = 1.5, b = 1, c = 0.9 mm here); the issue asks 5 %, measured 0.44 %."""
    a, b, c, n = 1.5e-3, 1.0e-3, 0.9e-3, 100
    exact = air_core_inductance(a - c / 2, a + c / 2, b, n)
    assert exact == pytest.approx(wheeler_inductance(n, a, b, c), rel=0.05)
    assert exact == pytest.approx(wheeler_inductance(n, a, b, c), rel=0.01)


def test_default_coil_inductance_converged():
    """Doubling the radial points changes L by less than 0.1 %."""
    g = CoilGeometry()
    n = coil_properties(g).turns
    l1 = air_core_inductance(g.inner_radius, g.outer_radius, g.length, n, n_radial=24)
    l2 = air_core_inductance(g.inner_radius, g.outer_radius, g.length, n, n_radial=48)
    assert l1 == pytest.approx(l2, rel=1e-3)


@pytest.mark.parametrize("inner_mm, outer_mm, low, high", [
    (0.3, 1.1, 0.05, 0.15),      # the earlier default: 6a = 4.2 mm
    (0.6, 1.2, 0.0, 0.05),       # the shipped default: 6a = 5.4 mm, measured +3.1 %
])
def test_wheelers_multilayer_formula_reads_high_on_a_long_coil(inner_mm, outer_mm, low, high):
    """A long, thin-walled coil (9b = 36 mm against 6a = 4.2 mm) is outside Wheeler's
    multilayer formula, made for 6a ~ 9b ~ 10c: it reads about 11 % high there (its long-coil
    limit is 0.8/9 where the current sheet needs 1/10), less on the shipped, wider coil.
    Recorded, not hidden: the exact value is what the simulator uses."""
    g = CoilGeometry(inner_radius=inner_mm * 1e-3, outer_radius=outer_mm * 1e-3)
    props = coil_properties(g)
    exact = air_core_inductance(g.inner_radius, g.outer_radius, g.length, props.turns)
    assert low < props.wheeler_inductance / exact - 1 < high
