"""The device configuration: one YAML file describes a whole device.

Each package defines its own section as frozen dataclasses with SI fields and cited defaults
(``dotfe.design``, ``coils.config``, ``cell.config``, ``controller.firmware``), under the house
rules of ``dotfe.units``; this module composes them into a device and loads YAML into it. Keys
carry their unit (``thickness_mm: 0.2``); a key without its unit, or an unknown key, is refused
with a 'did you mean' message. A default device ships beside this module and every command uses it
unless given ``--config FILE``.
"""
import dataclasses
from importlib import resources
from pathlib import Path

import yaml

from cell.config import CellConfig
from coils.config import CoilSystemConfig
from dotfe.design import DotDesign, Material, MeshSpec
from controller.firmware import FirmwareConfig
from dotfe.units import ConfigError, section_from_mapping

DEFAULT_CONFIG_NAME = "default_device.yaml"


@dataclasses.dataclass(frozen=True)
class DeviceConfig:
    """A whole device. Sections are added as the packages that own them land."""
    dot: DotDesign = dataclasses.field(default_factory=DotDesign)
    material: Material = dataclasses.field(default_factory=Material)
    mesh: MeshSpec = dataclasses.field(default_factory=MeshSpec)
    coils: CoilSystemConfig = dataclasses.field(default_factory=CoilSystemConfig)
    cell: CellConfig = dataclasses.field(default_factory=CellConfig)
    firmware: FirmwareConfig = dataclasses.field(default_factory=FirmwareConfig)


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
