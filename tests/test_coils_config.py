"""Configuration dataclasses: defaults, units, one-line ValueErrors naming the field."""
import dataclasses
import math

import pytest

from coils.config import CoilGeometry, CoilSystemConfig, CoreConfig, PulseConfig, SupplyConfig
from coils.geometry import coil_properties
from coils.wire import COPPER_RESISTIVITY_20C, awg_area, awg_diameter


def test_every_field_has_a_default():
    config = CoilSystemConfig()
    for section in dataclasses.fields(config):
        assert dataclasses.is_dataclass(getattr(config, section.name)) or section.name == \
            "critical_field"


@pytest.mark.parametrize("cls, kwargs, name", [
    (CoilGeometry, {"inner_radius": -1e-3}, "inner_radius"),
    (CoilGeometry, {"outer_radius": 0.2e-3}, "outer_radius"),
    (CoilGeometry, {"fill_factor": 1.5}, "fill_factor"),
    (CoilGeometry, {"wire_awg": 80}, "wire_awg"),
    (SupplyConfig, {"voltage": 0.0}, "voltage"),
    (PulseConfig, {"mode": "pwm"}, "mode"),
    (CoreConfig, {"relative_permeability": 0.5}, "relative_permeability"),
    (CoilGeometry, {"length": float("nan")}, "length"),
])
def test_bad_values_raise_one_line_value_error_naming_the_field(cls, kwargs, name):
    with pytest.raises(ValueError) as err:
        cls(**kwargs)
    message = str(err.value)
    assert message.startswith(name + ":") and "\n" not in message


def test_awg_diameters_match_the_astm_table():
    """ASTM B258: AWG 36 is 0.127 mm exactly and AWG 40 0.0799 mm (table, 4 digits)."""
    assert awg_diameter(36) == pytest.approx(0.127e-3, rel=1e-12)
    assert awg_diameter(40) == pytest.approx(0.0799e-3, rel=1e-3)


def test_resistance_follows_from_wire_length():
    """R = rho N 2 pi r_mean / A_wire, by hand."""
    g = CoilGeometry()
    props = coil_properties(g)
    length = props.turns * 2 * math.pi * 0.5 * (g.inner_radius + g.outer_radius)
    assert props.resistance == pytest.approx(COPPER_RESISTIVITY_20C * length
                                             / awg_area(g.wire_awg), rel=1e-12)
    assert props.turns == int(g.fill_factor * (g.outer_radius - g.inner_radius) * g.length
                              / awg_area(g.wire_awg))
