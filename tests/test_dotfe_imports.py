"""Reading a surface does not load the solver; the package's facade still works."""
import subprocess
import sys

import pytest

SOLVER = ("skfem", "numba", "dotfe.model", "dotfe.characterize")


def _loaded_after(code):
    """The solver modules in sys.modules of a fresh interpreter after ``code``."""
    probe = f"{code}\nimport sys\nprint(' '.join(m for m in {SOLVER!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True)
    return out.stdout.split()


@pytest.mark.parametrize("module", ["dotfe.surface", "dotfe.units", "dotfe.design",
                                    "dotfe.surface_file"])
def test_reading_a_surface_does_not_import_the_solver(module):
    assert _loaded_after(f"import {module}") == []


def test_the_probe_sees_the_solver_when_it_is_imported():
    assert set(_loaded_after("import dotfe.characterize")) == set(SOLVER)


def test_the_facade_names_import_on_first_use():
    import dotfe
    import dotfe.characterize as characterize_module   # the name is the function, as before
    from dotfe import Characterization, ContinuationFailure, DotDesign, characterize
    from dotfe.continuation import ContinuationFailure as home
    assert callable(characterize) and characterize.__module__ == "dotfe.characterize"
    assert characterize_module is characterize and dotfe.characterize is characterize
    assert Characterization.__module__ == "dotfe.characterize" and ContinuationFailure is home
    assert DotDesign().prestretch == 0.15
    with pytest.raises(AttributeError):
        dotfe.no_such_name


def test_the_function_wins_when_the_module_is_imported_first():
    code = ("import dotfe.characterize\nfrom dotfe import characterize\n"
            "assert callable(characterize) and not hasattr(characterize, '__file__')")
    subprocess.run([sys.executable, "-c", code], check=True)
