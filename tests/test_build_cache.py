"""The device build cache (``controller.build_cache``): a second build reuses what the first
stored, a changed device rebuilds what depends on the change, and a corrupt or stale entry is
rebuilt with a one-line note, never trusted and never a traceback."""
import dataclasses
import shutil

import numpy as np
import pytest
import yaml

from controller.build_cache import (BuildCache, build_key, dataclass_arrays,
                                    dataclass_from_arrays, device_key)
from controller.config import load_config
from dotfe.units import section_to_mapping


def small_device(thickness=None):
    """The shipped device on a line of two cells (12 dots: its windows build in about a
    second; the cored coil's FE as shipped)."""
    cfg = load_config()
    layout = dataclasses.replace(cfg.coils.layout, cells_per_line=2)
    cfg = dataclasses.replace(cfg, coils=dataclasses.replace(cfg.coils, layout=layout))
    if thickness is not None:
        cfg = dataclasses.replace(cfg, dot=dataclasses.replace(cfg.dot, thickness=thickness))
    return cfg


class Heard(list):
    def __call__(self, text):
        self.append(text)

    def building(self):
        return [t for t in self if t.startswith("building")]


def build(cfg, root, **kwargs):
    from controller.display import Display
    heard = Heard()
    display = Display.build(cfg, progress=heard, cache=BuildCache(root, say=heard, **kwargs))
    return display, heard


@pytest.fixture(scope="module")
def first_build(tmp_path_factory):
    """(cache directory, display, what it said) of one build of the small device."""
    root = tmp_path_factory.mktemp("cache")
    display, heard = build(small_device(), root)
    return root, display, heard


@pytest.fixture
def cache_copy(first_build, tmp_path):
    root = tmp_path / "cache"
    shutil.copytree(first_build[0], root)
    return root


def _forbid(monkeypatch):
    """Make building the coils or a snap window fail: only the cache can provide them."""
    def refuse(*args, **kwargs):
        raise AssertionError("built again although cached")
    import cell.slot_model
    import coils.model
    monkeypatch.setattr(coils.model, "coil_model", refuse)
    monkeypatch.setattr(cell.slot_model.SlotModel, "_window", refuse)


def _same_limits(a, b):
    for phase in ("erase_limits", "set_limits"):
        x, y = getattr(a.firmware, phase), getattr(b.firmware, phase)
        assert x.need == y.need and x.ceiling == y.ceiling
        assert np.array_equal(x.allow_down, y.allow_down)
        assert np.array_equal(x.allow_up, y.allow_up)


def test_the_first_build_says_what_it_builds_and_stores_it(first_build):
    root, _, heard = first_build
    assert len(heard.building()) == 2          # the coils, the dots' windows
    stored = {items for _, names, _ in BuildCache(root).entries() for items in names}
    assert stored == {"coil_model", "slot_windows"}


def test_a_second_build_reuses_the_cache(first_build, cache_copy, monkeypatch):
    _forbid(monkeypatch)
    display, heard = build(small_device(), cache_copy)
    assert heard.building() == []
    _same_limits(display, first_build[1])
    assert np.array_equal(display.line.crosstalk, first_build[1].line.crosstalk)


def test_a_changed_dot_rebuilds_the_windows_and_keeps_the_coils(first_build, cache_copy,
                                                                monkeypatch):
    import coils.model
    monkeypatch.setattr(coils.model, "coil_model", lambda *a: pytest.fail("coils rebuilt"))
    display, heard = build(small_device(thickness=0.18e-3), cache_copy)
    assert len(heard.building()) == 1 and "dynamic thresholds" in heard.building()[0]
    # a thicker dot is stiffer: its windows differ from the first build's
    assert not np.array_equal(display.firmware.set_limits.allow_up,
                              first_build[1].firmware.set_limits.allow_up)


@pytest.mark.parametrize("damage", ["garbage", "truncated", "other key"])
def test_a_corrupt_or_stale_entry_is_rebuilt_with_one_note(first_build, cache_copy, damage):
    cache = BuildCache(cache_copy)
    key = device_key(small_device(), first_build[1].line.surface.checksum)
    path = cache.path(key, "slot_windows")
    if damage == "garbage":
        path.write_bytes(b"not a zip file")
    elif damage == "truncated":
        path.write_bytes(path.read_bytes()[:1000])
    else:                                       # a valid entry of another build, renamed here
        arrays = cache.load(key, "slot_windows")
        cache.save("f" * 64, "slot_windows", arrays)
        shutil.copy(cache.path("f" * 64, "slot_windows"), path)
    display, heard = build(small_device(), cache_copy)
    notes = [t for t in heard if "corrupt or stale" in t]
    assert len(notes) == 1 and str(path) in notes[0] and "\n" not in notes[0]
    _same_limits(display, first_build[1])
    assert BuildCache(cache_copy).load(key, "slot_windows") is not None     # stored again


def test_no_cache_builds_afresh_and_stores_nothing(first_build, tmp_path, monkeypatch):
    root = tmp_path / "cache"
    shutil.copytree(first_build[0], root)
    before = sorted(p.stat().st_mtime_ns for p in root.rglob("*.npz"))
    import cell.slot_model
    calls = []
    original = cell.slot_model.SlotModel._window
    monkeypatch.setattr(cell.slot_model.SlotModel, "_window",
                        lambda self, *a: calls.append(1) or original(self, *a))
    display, heard = build(small_device(), root, enabled=False)
    assert calls and all("--no-cache" in t for t in heard.building())
    assert sorted(p.stat().st_mtime_ns for p in root.rglob("*.npz")) == before
    _same_limits(display, first_build[1])


def test_the_key_follows_the_values_not_the_file(tmp_path):
    cfg = load_config()
    text = yaml.safe_dump(section_to_mapping(cfg))
    (tmp_path / "a.yaml").write_text(text)
    (tmp_path / "b.yaml").write_text("# the same device, commented\n" + text)
    a, b = (load_config(tmp_path / n) for n in ("a.yaml", "b.yaml"))
    assert device_key(a, "s") == device_key(b, "s") == device_key(cfg, "s")
    other = dataclasses.replace(cfg, cell=dataclasses.replace(
        cfg.cell, chamber=dataclasses.replace(cfg.cell.chamber, vacuum_gauge_pressure=-41e3)))
    assert device_key(other, "s") != device_key(cfg, "s")
    assert device_key(cfg, "another surface") != device_key(cfg, "s")
    assert build_key(other.coils) == build_key(cfg.coils)     # the coils did not change


def test_a_coil_model_round_trips_through_plain_arrays():
    from coils.model import CoilModel
    coils = dataclass_from_arrays(CoilModel, {
        "turns": np.array(7), "resistance": np.array(1.5), "inductance": np.array(2e-6),
        "wheeler_inductance": np.array(1e-6), "copper_mass": np.array(1e-6),
        "heat_capacity": np.array(1e-3), "own_field_per_ampere": np.array(0.09),
        "neighbour_field_per_ampere": np.array(-0.01), "neighbour_distance": np.array(2.5e-3),
        "crosstalk": np.eye(3), "core": np.array(True),
        "field_curve_current": np.array([0.0, 1.0, 4.0]),
        "field_curve_field": np.array([0.0, 0.09, 0.2]),
        "field_curve_linkage": np.array([0.0, 2e-6, 5e-6])})
    back = dataclass_from_arrays(CoilModel, dataclass_arrays(coils))
    assert type(back.turns) is int and type(back.core) is bool and back.turns == 7
    assert np.array_equal(back.crosstalk, np.eye(3)) and back.resistance == 1.5
    assert back.own_field(4.0) == pytest.approx(0.2) and back.own_field(-1.0) == -0.09


def test_an_unwritable_cache_is_a_note_not_an_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    heard = Heard()
    cache = BuildCache(blocker, say=heard)             # its devices/ cannot be made
    cache.save("k" * 64, "item", {"x": np.arange(3)})
    assert len(heard) == 1 and "could not write the build cache" in heard[0]
    assert cache.load("k" * 64, "item") is None


def test_cache_info_and_clear(first_build, cache_copy, monkeypatch, capsys):
    from controller.cli import main
    monkeypatch.setenv("BRAILLE_SIM_CACHE", str(cache_copy))
    monkeypatch.setenv("BRAILLE_SIM_PULSE_LIBRARY", str(cache_copy / "pulses"))
    assert main(["cache", "info"]) == 0
    out = capsys.readouterr().out
    assert "coil_model" in out and "slot_windows" in out and "2 builds" in out
    assert main(["cache", "clear"]) == 0
    assert "removed 2 device builds" in capsys.readouterr().out
    assert BuildCache(cache_copy).entries() == []


def test_type_on_the_command_line_reuses_the_cache(first_build, cache_copy, tmp_path,
                                                   monkeypatch, capsys):
    from controller.cli import main
    _forbid(monkeypatch)
    monkeypatch.setenv("BRAILLE_SIM_CACHE", str(cache_copy))
    device = tmp_path / "small.yaml"
    device.write_text(yaml.safe_dump(section_to_mapping(small_device())))
    assert main(["type", "ab", "--config", str(device)]) == 0
    captured = capsys.readouterr()
    assert "building" not in captured.err and "every refresh verified" in captured.out
