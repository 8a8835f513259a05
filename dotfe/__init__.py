"""dotfe: finite-element model of one bistable hard-magnetic braille dot (scikit-fem).

A first characterization is three lines::

    from dotfe import characterize, DotDesign
    result = characterize(DotDesign(thickness=0.2e-3, prestretch=0.15))
    print(result.critical_field_mT, result.blocking_force_mN)
"""
from dotfe.characterize import Characterization, characterize
from dotfe.continuation import ContinuationFailure
from dotfe.design import DotDesign, Material, MeshSpec

__all__ = ["Characterization", "characterize", "ContinuationFailure", "DotDesign", "Material",
           "MeshSpec"]
