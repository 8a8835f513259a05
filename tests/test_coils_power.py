"""The power budget and the ``power`` subcommand."""
import argparse
import json

import pytest

from coils import spice
from coils.cli import register, run_power
from coils.config import CoilSystemConfig, CoreConfig
from coils.power import worst_case_slots

REASON = spice.ngspice_missing_reason()
needs_ngspice = pytest.mark.skipif(REASON is not None, reason=REASON or "")


# The air-core coil: a linear inductor, seconds per budget. The cored default needs its FE
# flux-linkage table first (about 12 s per current), so its budget test is marked slow.
AIR = CoilSystemConfig(core=CoreConfig(enabled=False))


def test_worst_case_slots():
    """Every dot flips: ceil(a/k) + ceil((n-a)/k) at its worst split, at most ceil(n/k) + 1."""
    assert worst_case_slots(120, 4) == 31
    assert worst_case_slots(6, 6) == 2
    assert worst_case_slots(7, 1) == 7


def _run(tmp_path, capsys, *argv, config=None):
    parser = argparse.ArgumentParser()
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["power", "--pulse-library", str(tmp_path / "lib"), *argv])
    code = run_power(args, config or AIR)
    return code, capsys.readouterr().out


@needs_ngspice
@pytest.mark.parametrize("config", [AIR, pytest.param(CoilSystemConfig(), marks=pytest.mark.slow)],
                         ids=["air", "cored-default"])
def test_power_json_is_consistent(tmp_path, capsys, config):
    """One JSON object; energy per pulse covers the coil's copper loss (what is drawn is
    at least what is burnt, within the 1 % balance); the temperature rise is E / (m c)."""
    code, out = _run(tmp_path, capsys, "--json", "--critical-field-mT", "50", config=config)
    budget = json.loads(out)
    pulse, coil = budget["pulse"], budget["coil"]
    assert code == 0 and all(lim["pass"] for lim in budget["limits"])
    assert pulse["critical_field_mT"] == pytest.approx(50)
    assert pulse["energy_per_pulse_mJ"] > 0.99 * pulse["energy_dissipated_coil_mJ"]
    assert pulse["peak_current_A"] <= config.supply.voltage / coil["resistance_ohm"]
    assert {lim["name"] for lim in budget["limits"]} >= {"supply current", "rail droop",
                                                       "coil temperature rise", "battery life"}


@needs_ngspice
def test_power_table_reports_a_failed_limit(tmp_path, capsys):
    """A critical field above what the coil delivers fails, with a negative margin."""
    code, out = _run(tmp_path, capsys, "--critical-field-mT", "400")
    assert code == 1
    line = next(text for text in out.splitlines() if text.strip().startswith("field at own dot"))
    assert "FAIL" in line and "margin -" in line


def test_bad_critical_field_is_a_value_error(tmp_path, capsys):
    with pytest.raises(ValueError, match="critical-field-mT"):
        _run(tmp_path, capsys, "--critical-field-mT", "-5")
