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
    from cell.surface import ResponseSurface
    from cell.surface_file import SurfaceGrid
    from dotfe.surface_build import build_surface
    path = tmp_path_factory.mktemp("surface") / "surface.json"
    grid = SurfaceGrid(thickness_mm=(0.2, 0.3), prestretch=(0.15, 0.175), pressure_levels=5)
    build_surface(path, grid, Material(), MeshSpec(4, 2.0), workers=2)
    return ResponseSurface.load(path)
