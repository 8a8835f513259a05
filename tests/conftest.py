import pytest

from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import fabricate


@pytest.fixture(scope="session")
def default_dot():
    """The default design fabricated on a coarse mesh (4 x aspect 2): quick, and converged
    enough for the symmetry and balance checks, which hold at any mesh."""
    return fabricate(DotDesign(), Material(), MeshSpec(4, 2.0))
