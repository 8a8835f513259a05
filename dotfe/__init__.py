"""dotfe: finite-element model of one bistable hard-magnetic braille dot (scikit-fem).

A first characterization is three lines::

    from dotfe import characterize, DotDesign
    result = characterize(DotDesign(thickness=0.2e-3, prestretch=0.15))
    print(result.critical_field_mT, result.blocking_force_mN)

The names below are imported on first use (PEP 562), so reading a response surface
(``dotfe.surface``), the house rules (``dotfe.units``) or a design (``dotfe.design``) does not
load the solver (scikit-fem, numba).
"""
import importlib
import sys
import types

_HOMES = {"Characterization": "dotfe.characterize", "characterize": "dotfe.characterize",
          "ContinuationFailure": "dotfe.continuation", "DotDesign": "dotfe.design",
          "Material": "dotfe.design", "MeshSpec": "dotfe.design"}
__all__ = list(_HOMES)


def __getattr__(name):
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_HOMES[name]), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_HOMES))


class _Package(types.ModuleType):
    """``dotfe.characterize`` is the function, whichever is imported first: the import system
    binds a submodule to its package's attribute of the same name, and is not let replace the
    function by the module ``dotfe.characterize`` (that stays in ``sys.modules``)."""

    def __setattr__(self, name, value):
        if name in _HOMES and isinstance(value, types.ModuleType):
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
