"""API habits: unknown keys and options are refused with a 'did you mean', units are required."""
import dataclasses

import re

import pytest
import yaml

from controller.cli import main
from controller.config import ConfigError, DeviceConfig, load_config
from dotfe.units import section_to_mapping


def _write(tmp_path, data):
    p = tmp_path / "device.yaml"
    p.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return p


def _same(a, b):
    """Equal configurations, floats to 1e-12 (0.28 mm -> 0.28 / 1000 is not the literal 0.28e-3)."""
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if dataclasses.is_dataclass(x):
            _same(x, y)
        elif isinstance(x, float):
            assert x == pytest.approx(y, rel=1e-12), f.name
        else:
            assert x == y, f.name
    return True


def test_shipped_default_equals_the_dataclass_defaults():
    # one place for defaults: the shipped file may not drift from the cited dataclass defaults
    assert _same(load_config(), DeviceConfig())


def test_round_trip_through_yaml_units(tmp_path):
    cfg = DeviceConfig()
    assert _same(load_config(_write(tmp_path, section_to_mapping(cfg))), cfg)


def test_mm_key_converts_to_si(tmp_path):
    cfg = load_config(_write(tmp_path, {"dot": {"thickness_mm": 0.15}}))
    assert cfg.dot.thickness == pytest.approx(0.15e-3)


@pytest.mark.parametrize("section, key, hint", [
    ("dot", "thicknes_mm", "did you mean 'thickness_mm'"),
    ("dot", "thickness", "missing unit (did you mean 'thickness_mm'"),
    ("dot", "thickness_kPa", "wrong unit"),
    ("material", "youngs_modulus_Pa", "did you mean 'youngs_modulus_MPa'"),
])
def test_bad_keys_are_refused_with_a_hint(tmp_path, section, key, hint):
    with pytest.raises(ConfigError, match=hint.replace("(", r"\(")):
        load_config(_write(tmp_path, {section: {key: 0.2}}))


def test_unknown_section_and_bad_values(tmp_path):
    with pytest.raises(ConfigError, match="did you mean 'dot'"):
        load_config(_write(tmp_path, {"dots": {}}))
    with pytest.raises(ConfigError, match="dot.thickness_mm: must be positive, got -1$"):
        load_config(_write(tmp_path, {"dot": {"thickness_mm": -1}}))
    with pytest.raises(ConfigError, match="not valid YAML at line"):
        load_config(_write(tmp_path, "dot: [1, 2\n  x: }"))


@pytest.mark.parametrize("section, written, said", [
    ({"cell": {"chamber": {"vacuum_gauge_pressure_kPa": -200}}},
     "cell.chamber.vacuum_gauge_pressure_kPa", "got -200$"),
    ({"cell": {"reading": {"finger_force_mN": -50}}}, "cell.reading.finger_force_mN",
     "got -50$"),
    ({"cell": {"scatter": {"seed": -1}}}, "cell.scatter.seed", "got -1$"),
    ({"coils": {"coil": {"inner_radius_mm": -0.3}}}, "coils.coil.inner_radius_mm",
     "got -0.3$"),
])
def test_a_bad_value_is_named_by_key_file_and_the_unit_written(tmp_path, section, written,
                                                                said):
    """The message names the file and the key as written, and the value in the user's unit
    (not the SI value inside: -200 kPa, not -200000.0)."""
    path = _write(tmp_path, section)
    with pytest.raises(ConfigError) as err:
        load_config(path)
    text = str(err.value)
    assert text.startswith(f"{path}: {written}: ") and "\n" not in text
    assert re.search(said, text), text


def test_cli_gives_one_line_errors(capsys, tmp_path):
    with pytest.raises(SystemExit):
        main(["dot", "--thickness-mm", "-0.2"])
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "must be positive" in err
    with pytest.raises(SystemExit):
        main(["dot", "--thicknes-mm", "0.2"])
    assert "did you mean --thickness-mm" in capsys.readouterr().err
    assert main(["dot", "--config", str(_write(tmp_path, {"dot": {"thickness": 1}}))]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "missing unit" in err


def test_a_prestretch_that_cannot_buckle_the_plate_is_refused(capsys):
    # thin-plate onset strain 14.68 t^2 / (18 a^2) = 0.062 at t = 0.2 mm: lambda = 0.001 is far below
    assert main(["dot", "--prestretch", "0.001"]) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert "cannot buckle" in err and err.startswith("braille-sim: error:")


def test_dataclasses_are_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        DeviceConfig().dot.thickness = 1.0
