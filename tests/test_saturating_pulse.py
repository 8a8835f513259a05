"""The drive's current through a saturating flux linkage (``coils.saturating_pulse``)."""
import numpy as np
import pytest

from coils.model import Drive
from coils.saturating_pulse import pulse_current, pulse_pieces

V, R, VD, L, WIDTH = 24.0, 5.4, 0.8, 35.6e-6, 200e-6
T = np.linspace(-1e-5, 3e-4, 4001)
SATURATING = ((0.0, 1.0, 2.0, 3.0, 6.0), (0.0, 4e-4, 6e-4, 6.6e-4, 7.8e-4))   # A, Wb-turns


def test_a_straight_table_is_the_linear_closed_form():
    """psi = L i, in one segment or split into three collinear ones, is ``Drive``'s linear
    closed form (rise and diode decay): the current to 1e-12 A, the decay time to 1e-12
    relative."""
    linear = Drive(V, R, L, VD)
    for currents in [(0.0, 10.0), (0.0, 1.0, 2.5, 10.0)]:
        table = (currents, tuple(L * c for c in currents))
        i = pulse_current(T, V, R, VD, *table, WIDTH)
        assert np.max(np.abs(i - linear.current(T, WIDTH))) < 1e-12
        assert pulse_pieces(V, R, VD, *table, WIDTH)[2] == pytest.approx(
            linear.decay_time(WIDTH), rel=1e-12)


def test_the_pulse_conserves_energy():
    """No hysteresis: psi returns to 0 with the current, so over the pulse and its decay the
    rail's net energy (V i in, V i back through the diodes) is the copper's R i^2 plus the two
    diodes' V_d i (the trapezoid on 40,000 points: 1e-4 relative)."""
    drive = Drive(V, R, L, VD, linkage=SATURATING)
    end = WIDTH + drive.decay_time(WIDTH)
    t = np.linspace(0.0, end, 40001)
    i = drive.current(t, WIDTH)
    pulse = t <= WIDTH
    rail = V * (np.trapezoid(np.where(pulse, i, 0), t) - np.trapezoid(np.where(pulse, 0, i), t))
    losses = R * np.trapezoid(i * i, t) + 2 * VD * np.trapezoid(np.where(pulse, 0, i), t)
    assert rail == pytest.approx(losses, rel=1e-4)
    assert drive.energy(WIDTH)[0] == pytest.approx(rail, rel=1e-3)


def test_a_saturating_coil_rises_and_decays_faster_than_its_chord():
    """Past the knee the incremental inductance is the table's last slopes, far below the
    chord of 1 A (4e-4 H): the current reaches 90 % of V/R sooner, and the stored flux being
    smaller than the chord's L i, it decays to 0 sooner; the current at any time lies between
    0 and V/R."""
    chord = Drive(V, R, 4e-4, VD)
    sat = Drive(V, R, 4e-4, VD, linkage=SATURATING)
    i_sat, i_chord = sat.current(T, WIDTH), chord.current(T, WIDTH)
    cross = lambda i: T[np.argmax(i >= 0.9 * V / R)]
    assert cross(i_sat) < cross(i_chord)
    assert sat.decay_time(WIDTH) < chord.decay_time(WIDTH)
    assert np.all(i_sat >= 0) and np.all(i_sat <= V / R + 1e-12)


def test_a_table_that_does_not_increase_is_refused():
    with pytest.raises(ValueError, match="increase"):
        pulse_pieces(V, R, VD, (0.0, 1.0, 2.0), (0.0, 1e-4, 1e-4), WIDTH)
