"""The power budget and the ``power`` subcommand."""
import argparse
import json

import pytest
import yaml

from coils import spice
from coils.power import worst_case_slots
from controller.cli.power import register, run as run_power
from controller.config import load_config

REASON = spice.ngspice_missing_reason()
needs_ngspice = pytest.mark.needs_library("ngspice", REASON)   # tests/conftest.py


# The air-core coil: a linear inductor, seconds per budget. The cored default needs its FE
# flux-linkage table first (about 12 s per current), so its budget test is marked slow.
AIR, CORED = {"coils": {"core": {"enabled": False}}}, {}


def test_worst_case_slots():
    """Every dot flips: ceil(a/k) + ceil((n-a)/k) at its worst split, at most ceil(n/k) + 1."""
    assert worst_case_slots(120, 4) == 31
    assert worst_case_slots(6, 6) == 2
    assert worst_case_slots(7, 1) == 7


def _run(tmp_path, capsys, *argv, device=AIR):
    """The power subcommand on the shipped device with ``device`` overrides (YAML mapping):
    (exit code, standard output, the device's coils configuration)."""
    path = tmp_path / "device.yaml"
    path.write_text(yaml.safe_dump(device))
    parser = argparse.ArgumentParser()
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["power", "--pulse-library", str(tmp_path / "lib"),
                              "--config", str(path), *argv])
    code = run_power(args)
    return code, capsys.readouterr().out, load_config(path).coils


@needs_ngspice
@pytest.mark.parametrize("device", [AIR, pytest.param(CORED, marks=pytest.mark.slow)],
                         ids=["air", "cored-default"])
def test_power_json_is_consistent(tmp_path, capsys, device):
    """One JSON object; energy per pulse covers the coil's copper loss (what is drawn is
    at least what is burnt, within the 1 % balance); the temperature rise is E / (m c)."""
    code, out, config = _run(tmp_path, capsys, "--json", "--critical-field-mT", "50",
                             device=device)
    budget = json.loads(out)
    pulse, coil = budget["pulse"], budget["coil"]
    assert code == 0 and all(lim["pass"] for lim in budget["limits"])
    assert pulse["critical_field_mT"] == pytest.approx(50)
    assert pulse["energy_per_pulse_mJ"] > 0.99 * pulse["energy_dissipated_coil_mJ"]
    assert pulse["peak_current_A"] <= config.supply.voltage / coil["resistance_ohm"]
    assert {lim["name"] for lim in budget["limits"]} >= {"supply current", "rail droop",
                                                       "coil temperature rise", "battery life"}
    # adiabatic rise of one pulse: the copper loss over the copper's heat capacity, m c, with
    # c = 385 J/(kg K) for copper at 25 C (CRC Handbook of Chemistry and Physics); the budget's
    # energy and mass are rounded only by float printing, so rel 1e-9
    energy = pulse["energy_dissipated_coil_mJ"] * 1e-3
    mass = coil["copper_mass_mg"] * 1e-6
    assert energy > 0 and mass > 0
    assert pulse["temperature_rise_K"] == pytest.approx(energy / (mass * 385.0), rel=1e-9)


@needs_ngspice
def test_power_table_reports_a_failed_limit(tmp_path, capsys):
    """A critical field above what the coil delivers fails, with a negative margin."""
    code, out, _ = _run(tmp_path, capsys, "--critical-field-mT", "400")
    assert code == 1
    line = next(text for text in out.splitlines() if text.strip().startswith("field at own dot"))
    assert "FAIL" in line and "margin -" in line


def test_bad_critical_field_is_refused_where_it_is_parsed(tmp_path, capsys):
    """A negative or non-finite field is an argument error (exit 2, one line), before any
    transient runs."""
    for value in ("-5", "nan"):
        with pytest.raises(SystemExit) as stop:
            _run(tmp_path, capsys, "--critical-field-mT", value)
        assert stop.value.code == 2
        assert "critical-field-mT" in capsys.readouterr().err
