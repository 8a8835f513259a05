"""The wheel carries every package of the tree: pyproject's find rule against the packages on
disk (a listed set of packages once left ``dotfe.solid3d`` out of the wheel, so that
``pip install .`` without ``-e`` had no ``braille-sim dot3d``), and the shipped data files."""
import fnmatch
from pathlib import Path

import pytest

tomllib = pytest.importorskip("tomllib", reason="Python 3.11's TOML reader")

ROOT = Path(__file__).resolve().parents[1]
TOP = ("dotfe", "cell", "coils", "controller")


def _setuptools():
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_package_on_disk_goes_into_the_wheel():
    include = _setuptools()["packages"]["find"]["include"]
    on_disk = {init.parent.relative_to(ROOT).as_posix().replace("/", ".")
               for top in TOP for init in (ROOT / top).rglob("__init__.py")}
    left_out = [p for p in sorted(on_disk) if not any(fnmatch.fnmatch(p, i) for i in include)]
    assert "dotfe.solid3d" in on_disk and not left_out
    assert not any(fnmatch.fnmatch("tests", i) for i in include)


def test_the_shipped_data_files_are_package_data():
    data = _setuptools()["package-data"]
    for package, patterns in data.items():
        matched = [f for pattern in patterns for f in (ROOT / package).glob(pattern)]
        assert matched, f"{package}: {patterns} match no file"
    assert (ROOT / "dotfe/data/default_surface.json") in [
        f for pattern in data["dotfe"] for f in (ROOT / "dotfe").glob(pattern)]
