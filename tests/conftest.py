"""Shared fixtures, and the rule for tests that need a system library.

A test that needs ngspice, liblouis or brltty (with python3-brlapi) carries ``@pytest.mark.needs_library(name, reason)``,
``reason`` None when the library loads, else why not (the test file computes it, e.g.
``coils.spice.ngspice_missing_reason()``). Where it is missing the test is skipped, saying
why, on a laptop; under ``CI=true`` (what .ci/run exports) it fails instead, naming the
library: CI installs them (tools/sysdeps.sh), so a missing one is a broken CI image, not a
reason to pass. ``BRAILLE_SIM_HIDE_LIBRARIES=ngspice,liblouis`` makes the named libraries count
as missing, to try this rule on a machine that has them.
"""
import os

# One BLAS thread, as the command line sets (controller/cli/__init__.py): the FE's tangents are
# thin bands, and OpenBLAS's threads spin against the other work on a 2-core machine (the
# axisymmetric reference fixture of tests/test_solid3d_loads.py: 6 s one-threaded, 352 s with
# the other core busy). It takes where numpy is not loaded yet (no plugin here loads it); a
# user's own setting wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pytest  # noqa: E402

from dotfe.design import DotDesign, Material, MeshSpec  # noqa: E402
from dotfe.fabrication import fabricate  # noqa: E402

SYSTEM_LIBRARIES = ("ngspice", "liblouis", "brltty")
HIDE_VARIABLE = "BRAILLE_SIM_HIDE_LIBRARIES"


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "needs_library(name, reason): needs a system library (ngspice, liblouis, brltty); "
        "reason None when it loads. Missing: skipped, but a failure under CI=true")


def missing_library_outcome(name, reason, environ=os.environ):
    """(None | "skip" | "fail", message) for a test needing library ``name``."""
    if name not in SYSTEM_LIBRARIES:
        raise ValueError(f"needs_library: unknown system library {name!r}")
    hidden = [n.strip() for n in environ.get(HIDE_VARIABLE, "").split(",")]
    if name in hidden:
        reason = f"hidden by {HIDE_VARIABLE}"
    if reason is None:
        return None, ""
    if environ.get("CI") == "true":
        return "fail", (f"CI=true: the system library {name} is missing ({reason}); CI must "
                        "install it (tools/sysdeps.sh) rather than skip its tests")
    return "skip", f"{name} missing: {reason}"


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item):
    for mark in item.iter_markers("needs_library"):
        outcome, message = missing_library_outcome(*mark.args)
        if outcome == "fail":
            pytest.fail(message, pytrace=False)
        if outcome == "skip":
            pytest.skip(message)


@pytest.fixture(scope="session", autouse=True)
def private_build_cache(tmp_path_factory):
    """The tests' device builds and drive pulses go to caches of their own (shared by the
    session), never the user's: ``controller.build_cache`` reads $BRAILLE_SIM_CACHE and
    ``coils.drive`` $BRAILLE_SIM_PULSE_LIBRARY."""
    names = {"BRAILLE_SIM_CACHE": "build_cache", "BRAILLE_SIM_PULSE_LIBRARY": "pulses"}
    old = {name: os.environ.get(name) for name in names}
    for name, folder in names.items():
        os.environ[name] = str(tmp_path_factory.mktemp(folder))
    yield
    for name, value in old.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value


@pytest.fixture(scope="session")
def default_dot():
    """The default design fabricated on a coarse mesh (4 x aspect 2): quick, and converged
    enough for the symmetry and balance checks, which hold at any mesh."""
    return fabricate(DotDesign(thickness=0.2e-3), Material(), MeshSpec(4, 2.0))


@pytest.fixture(scope="session")
def small_surface(tmp_path_factory):
    """A 2 x 2 response surface on the coarse mesh (t = 0.2, 0.3 mm; lambda = 0.15, 0.175),
    built on two processes: the reading and design-space tests run on it."""
    from dotfe.surface import ResponseSurface
    from dotfe.surface_file import SurfaceGrid
    from dotfe.surface_build import build_surface
    path = tmp_path_factory.mktemp("surface") / "surface.json"
    grid = SurfaceGrid(thickness_mm=(0.2, 0.3), prestretch=(0.15, 0.175), pressure_levels=5)
    build_surface(path, grid, Material(), MeshSpec(4, 2.0), workers=2)
    return ResponseSurface.load(path)


@pytest.fixture(scope="session")
def shipped_line():
    """The shipped device's line (its cored coils' crosstalk, 240 scattered dots) and the
    dots' dynamic thresholds: built once (about 15 s), shared by the firmware tests."""
    from cell.line import Line
    from cell.slot_model import SlotModel
    from controller.config import load_config
    config = load_config()
    line = Line.build(config)
    return config, line, SlotModel(line, config.coils.pulse.width)


@pytest.fixture
def new_display(shipped_line):
    """A factory of fresh displays (all dots OFF, chamber at atmosphere) on the shipped line."""
    from controller.display import Display
    return lambda: Display(*shipped_line)
