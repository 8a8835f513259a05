import pytest

from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import fabricate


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
