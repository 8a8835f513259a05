"""The README's numbers for the shipped device are the commands' numbers: each claim below is
computed afresh and looked for, formatted as the README writes it, in the README's text
(whitespace and line breaks aside). A change that moves a number fails here until the README
says the new one."""
from pathlib import Path

import pytest

from coils import spice

README = Path(__file__).resolve().parents[1] / "README.md"


@pytest.fixture(scope="module")
def readme():
    return " ".join(README.read_text().split())


def _claimed(readme, *phrases):
    missing = [p for p in phrases if p not in readme]
    assert not missing, f"README does not say {missing}"


def test_the_margins_paragraph(readme):
    from controller.config import load_config
    from controller.margins import device_line_margins
    m, _ = device_line_margins(load_config(), monte_carlo_lines=20)
    axi = m.erase_axisymmetric
    _claimed(readme,
             f"({m.erase.selected_field_mT:.0f} mT at the dot at the full "
             f"{m.peak_current_A:.1f} A pulse",
             f"Its margins: erase and set {100 * m.erase.selected:+.1f} %",
             f"the largest scattered effective B_c at +-40 kPa is "
             f"{m.erase.max_critical_field_mT:.0f} mT; against the folds, "
             f"{axi.max_critical_field_mT:.0f} mT, it would be {100 * axi.selected:+.1f} %",
             f"crosstalk {100 * m.erase.unselected:+.1f} %",
             f"pressure {100 * m.erase.pressure:+.1f} % against the smallest effective P_cr",
             f"minimum pulse {m.min_pulse_width_us:.0f} us")
    assert m.works and m.write_yield == 1.0 and m.write_yield_stepped == 1.0
    assert "write yield 100 % static and time-stepped over 20 Monte Carlo lines" in readme


@pytest.mark.needs_library("ngspice", spice.ngspice_missing_reason())   # tests/conftest.py
def test_the_power_budget_sentence(readme):
    from controller.config import load_config
    from controller.power import device_power_budget
    budget, _ = device_power_budget(load_config())
    pulse = budget["pulse"]
    _claimed(readme,
             f"{pulse['field_delivered_mT']:.1f} mT delivered with 4 coils on the sagging rail "
             f"against {pulse['critical_field_mT']:.1f} mT needed, "
             f"{pulse['field_margin_percent']:+.1f} %",
             f"battery life {budget['session']['battery_life_h']:.1f} h against 8 h")
    assert all(limit["pass"] for limit in budget["limits"])


def test_the_main_jobs_example(readme):
    from controller.report_type import type_text
    summary, report = type_text("Hello, world!")
    last = [line.strip() for line in report.splitlines() if line.strip().startswith("refresh ")]
    assert summary["all_correct"] and len(last) == 1
    _claimed(readme, last[0], summary["unicode"])
