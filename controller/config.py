"""The device configuration: one YAML file describes a whole device.

Each package defines its own section as frozen dataclasses with SI fields and cited defaults
(``dotfe.design``, later ``coils.config``, ...); this module only loads YAML into them. Keys carry
their unit (``thickness_mm: 0.2``); a key without its unit, or an unknown key, is refused with a
'did you mean' message. A default device ships beside this module and every command uses it
unless given ``--config FILE``.
"""
import dataclasses
import difflib
from importlib import resources
from pathlib import Path

import yaml

from cell.config import CellConfig
from coils.config import CoilSystemConfig
from dotfe.design import DotDesign, Material, MeshSpec
from controller.firmware import FirmwareConfig
from controller.units import SI_SCALE, from_si, to_si

DEFAULT_CONFIG_NAME = "default_device.yaml"


class ConfigError(ValueError):
    """A configuration that cannot be loaded; the message is one line naming the problem."""


@dataclasses.dataclass(frozen=True)
class DeviceConfig:
    """A whole device. Sections are added as the packages that own them land."""
    dot: DotDesign = dataclasses.field(default_factory=DotDesign)
    material: Material = dataclasses.field(default_factory=Material)
    mesh: MeshSpec = dataclasses.field(default_factory=MeshSpec)
    coils: CoilSystemConfig = dataclasses.field(default_factory=CoilSystemConfig)
    cell: CellConfig = dataclasses.field(default_factory=CellConfig)
    firmware: FirmwareConfig = dataclasses.field(default_factory=FirmwareConfig)


def _unit_of(f):
    return f.metadata.get("unit", "")


def _yaml_key(f):
    unit = _unit_of(f)
    return f"{f.name}_{unit}" if unit else f.name


def _suggest(key, candidates):
    close = difflib.get_close_matches(key, candidates, n=1, cutoff=0.5)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _field_for_key(cls, key, where):
    """The dataclass field a YAML key names, or a ConfigError saying what is wrong."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    by_key = {_yaml_key(f): f for f in fields.values()}
    if key in by_key:
        return by_key[key]
    if key in fields:  # the bare name of a field that needs a unit
        raise ConfigError(f"{where}{key}: missing unit (did you mean '{_yaml_key(fields[key])}'?)")
    for name, f in fields.items():  # right name, wrong unit
        if key.startswith(name + "_") and key[len(name) + 1:] in SI_SCALE:
            raise ConfigError(f"{where}{key}: wrong unit for '{name}' "
                              f"(did you mean '{_yaml_key(f)}'?)")
    raise ConfigError(f"{where}{key}: unknown key{_suggest(key, list(by_key))}")


def _convert(f, value, where):
    if isinstance(f.type, type) and dataclasses.is_dataclass(f.type):
        return section_from_mapping(f.type, value, where + f.name + ".")
    if f.type is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where}{_yaml_key(f)}: expected true or false, got {value!r}")
        return value
    if f.type is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}{_yaml_key(f)}: expected an integer, got {value!r}")
        return value
    if f.type is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where}{_yaml_key(f)}: expected text, got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where}{_yaml_key(f)}: expected a number, got {value!r}")
    return to_si(value, _unit_of(f))


def section_from_mapping(cls, mapping, where=""):
    """Build dataclass ``cls`` from a YAML mapping, converting unit-tagged keys to SI."""
    if mapping is None:
        mapping = {}
    if not isinstance(mapping, dict):
        raise ConfigError(f"{where.rstrip('.') or 'config'}: expected a mapping of keys, "
                          f"got {type(mapping).__name__}")
    values = {}
    for key, value in mapping.items():
        f = _field_for_key(cls, str(key), where)
        values[f.name] = _convert(f, value, where)
    try:
        obj = cls(**values)
    except (TypeError, ValueError) as err:
        prefix = where.rstrip(".")
        raise ConfigError(f"{prefix}: {err}" if prefix else str(err)) from None
    return obj


def section_to_mapping(obj):
    """The YAML mapping of a dataclass, in the units users write (inverse of the loader)."""
    out = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            out[f.name] = section_to_mapping(value)
        elif isinstance(value, (bool, int, str)):
            out[_yaml_key(f)] = value
        else:
            out[_yaml_key(f)] = round(from_si(value, _unit_of(f)), 12)
    return out


def default_config_path():
    return resources.files("controller").joinpath(DEFAULT_CONFIG_NAME)


def load_config(path=None):
    """Load a device configuration; ``None`` gives the shipped default."""
    if path is None:
        text = default_config_path().read_text()
        name = DEFAULT_CONFIG_NAME
    else:
        p = Path(path)
        if not p.is_file():
            raise ConfigError(f"{path}: no such configuration file")
        text, name = p.read_text(), str(path)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        at = f" at line {mark.line + 1}" if mark else ""
        raise ConfigError(f"{name}: not valid YAML{at}") from None
    try:
        return section_from_mapping(DeviceConfig, data)
    except ConfigError as err:
        raise ConfigError(f"{name}: {err}") from None
