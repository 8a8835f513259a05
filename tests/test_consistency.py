"""One quantity, one definition: what two commands report of the same thing agrees."""
import numpy as np
import pytest

from coils import spice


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


def test_type_books_an_all_flip_refresh_as_powers_closed_form_figure(new_display,
                                                                      shipped_line):
    """The coil-pulse energy `type` reports for a refresh in which every dot flips (all set,
    then all erased) is the closed-form figure `power` prints for its worst-case refresh
    (one function books both, ``coils.power.pulses_energy``): one full pulse per dot, no
    more. Before, `power` printed only its SPICE figure (4,315 mJ) and `type` 3,728 mJ,
    with nothing relating them."""
    import numpy as np
    from coils.power import closed_form_line_energy
    config, line, _ = shipped_line
    display = new_display()
    n = len(display.on)
    expected = closed_form_line_energy(config.coils, line.drive)
    for target in (np.ones(n, bool), np.zeros(n, bool)):
        result = display.refresh(target, "slots")
        assert result.correct and len(result.record.pulses) == n
        assert result.energy == pytest.approx(expected, rel=1e-12)


@pytest.mark.needs_library("ngspice", spice.ngspice_missing_reason())   # tests/conftest.py
def test_spice_and_the_closed_form_agree_where_the_closed_form_holds(tmp_path):
    """The closed-form drive (``coils.model.Drive``) is the SPICE circuit without the rail's
    sag and with a linear coil. On an air coil (linear) fed by a stiff rail (1 mOhm source,
    0.1 mOhm ESR, 0.1 F) the two energies of one pulse agree to 0.5 % (measured 0.02 %;
    what is left is the MOSFETs' switching and the diodes' curve). On the shipped rail, 4 coils
    at once, SPICE draws less than the closed form by the current's sag under the rail's droop
    (energy = V x charge: measured 3.2 % against a 3.4 % sag; within 1 point). The shipped
    cored coil: ``test_the_saturating_drive_is_spice_on_an_ideal_rail``."""
    import dataclasses as dc
    from coils.drive import PulseLibrary, simulate
    from coils.model import Drive, coil_model
    from coils.power import drawn_energy, power_budget
    from controller.config import load_config
    coils = load_config().coils
    air = dc.replace(coils, core=dc.replace(coils.core, enabled=False))
    stiff = dc.replace(air, supply=dc.replace(air.supply, source_resistance=1e-3,
                                              bulk_esr=1e-4, bulk_capacitance=0.1))
    library = PulseLibrary(tmp_path)
    model = coil_model(air)
    spec, waveforms, summary = simulate(stiff, model.resistance, model.inductance,
                                        library=library)
    closed = Drive.of(stiff, model).energy(stiff.pulse.width)[0]
    assert drawn_energy(spec, waveforms, summary) == pytest.approx(closed, rel=0.005)
    line = power_budget(air, critical_field=0.05, library=library, model=model)["line"]
    deficit = 1 - line["coil_pulse_energy_spice_mJ"] / line["coil_pulse_energy_closed_form_mJ"]
    assert 0 < deficit == pytest.approx(line["field_sag_percent"] / 100, abs=0.01)


@pytest.mark.slow
@pytest.mark.needs_library("ngspice", spice.ngspice_missing_reason())   # tests/conftest.py
def test_the_saturating_drive_is_spice_on_an_ideal_rail(tmp_path):
    """The closed-form drive of the shipped cored coil follows the core's flux linkage psi(i)
    (``coils.saturating_pulse``), the table ngspice's flux-state element gets: the two differ
    by the rail alone. So the worst-case refresh's SPICE energy is below the closed form's by
    the current's sag (within 1.5 points: the sag is read at the held current, the energy
    integrates the whole pulse), and one pulse's current 50 us in, on the rise where the
    core saturates, agrees within 3 % (a linear coil of the 1 A chord is 30 % low there)."""
    from coils.drive import PulseLibrary, simulate
    from coils.model import Drive, coil_model
    from coils.power import power_budget
    from controller.config import load_config
    coils = load_config().coils
    library = PulseLibrary(tmp_path)
    model = coil_model(coils)
    line = power_budget(coils, library=library, model=model)["line"]
    deficit = line["spice_below_closed_form_percent"]
    assert 0 < deficit == pytest.approx(line["field_sag_percent"], abs=1.5)
    spec, waveforms, _ = simulate(coils, model.resistance, model.inductance, library=library)
    t = waveforms["time"] - spec["coils"][0]["delay"]
    at = np.interp(50e-6, t, np.abs(waveforms["i_vcoil0"]))
    assert Drive.of(coils, model).current(50e-6, coils.pulse.width) == pytest.approx(at, rel=0.03)
