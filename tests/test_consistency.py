"""One quantity, one definition: what two commands report of the same thing agrees."""
import pytest


def test_power_asks_for_the_field_margins_judges_the_line_by(shipped_line):
    """`power`'s required field is the largest effective B_c over the line's scattered dots
    at the write phases, the number `margins` prints as the largest B_c (it once was the
    nominal dot's, 163 mT against the margins' 265 mT)."""
    from cell.margins import phase_margins
    from controller.power import device_critical_field
    config, line, _ = shipped_line
    chamber = config.cell.chamber
    phases = [phase_margins(line.dots, line.crosstalk, 1.0, p, d, 4)
              for p, d in ((chamber.vacuum_gauge_pressure, "on_to_off"),
                           (chamber.supply_gauge_pressure, "off_to_on"))]
    judged = max(m.max_critical_field_mT for m in phases)
    assert device_critical_field(config) * 1e3 == pytest.approx(judged, abs=0.005)


def test_the_line_gives_a_selected_dot_the_saturating_cores_field(shipped_line):
    """The field the line (and so `margins`, `type`) puts on a selected dot at the full pulse
    is the cored coil's FE at that current, to the field curve's interpolation (2 %), not the
    field per ampere at 1 A scaled (which is over 40 % higher on the shipped coil)."""
    from coils.core_fe import solve_core
    from coils.effective import effective_field
    config, line, _ = shipped_line
    coils = config.coils
    full = line.drive.voltage / line.drive.resistance
    via_line = abs(line.crosstalk[0, 0]) * float(line.drive.field_current(full))
    solved = solve_core(coils, current=full)
    fresh = effective_field(solved.field_per_ampere, [0.0], coils.coil.gap_to_dot,
                            coils.layout.dot_diameter / 2, coils.layout.weighting,
                            current=full)[0]
    assert via_line == pytest.approx(fresh, rel=0.02)
    assert abs(line.crosstalk[0, 0]) * full > 1.4 * fresh
