"""What a dot is: its geometry, its material and the mesh that resolves it.

Frozen dataclasses with SI fields; the ``unit`` in each field's metadata is the unit users write
at the edges (configuration keys and CLI options), converted once on loading. Defaults are the
paper's (Abbasi, Chen, Aymon and Reis, "Designing a braille reader using the snap buckling of
bistable magnetic shells", sections 2, 3.3 and 5.2; ``../shared/reference``).
"""
import math
from dataclasses import dataclass, field

from dotfe.units import check, positive, unit

# The braille constraints a dot must meet. Paper section 2: dot height 0.4 to 0.9 mm (Library
# of Congress 2014) and a blocking force above 50 mN (Runyan and Blazie 2011, the World Blind
# Union's figure for a reading finger); section 3.2: a critical field of at most 500 mT, the
# upper end of the h-MRE's linear B-H range.
HEIGHT_RANGE_MM = (0.4, 0.9)
MIN_BLOCKING_FORCE_MN = 50.0
MAX_CRITICAL_FIELD_MT = 500.0

# A dot snaps either way: ON -> OFF (field down, helped by suction) or OFF -> ON (field up,
# helped by overpressure).
DIRECTIONS = ("on_to_off", "off_to_on")


def on_to_off_pressure(direction, pressure):
    """The chamber pressure at which an ON -> OFF snap mirrors a ``direction`` snap at
    ``pressure``. The OFF state is the mirror image z -> -z of the ON state, so
    B_c^{OFF->ON}(dP) = B_c^{ON->OFF}(-dP) (DESIGN.md, "Two stable states are mirror images";
    exact but for the top and bottom faces' areas, 0.5 % apart in tests/test_validation.py)."""
    if direction not in DIRECTIONS:
        raise ValueError(f"direction must be one of {DIRECTIONS}, got {direction!r}")
    return pressure if direction == "on_to_off" else -pressure


def braille_constraints(height_top_mm, critical_field_mT, blocking_force_mN,
                        height_range_mm=HEIGHT_RANGE_MM):
    """Which braille constraints a dot meets: {"height", "blocking_force", "critical_field"}
    each True, False, or None where the value is not known."""
    lo, hi = height_range_mm

    def meets(value, ok):
        return None if value is None else bool(ok(value))
    return {"height": meets(height_top_mm, lambda h: lo <= h <= hi),
            "blocking_force": meets(blocking_force_mN, lambda f: f >= MIN_BLOCKING_FORCE_MN),
            "critical_field": meets(critical_field_mT, lambda b: b <= MAX_CRITICAL_FIELD_MT)}

# The four-quadrant in-plane remanence of the paper (its equation 1: each quadrant magnetized
# along its diagonal, towards the centre) does work in a uniform axial field only through its
# radial component. Averaged over the azimuth, |cos(theta - 45 deg)| over a quadrant has mean
# 2 sqrt(2) / pi, so for axisymmetric deformation the pattern acts exactly as a radial-inward
# remanence of this fraction of B^r (DESIGN.md, "Axisymmetric reduction").
QUADRANT_TO_RADIAL = 2.0 * math.sqrt(2.0) / math.pi

# What the radial equivalent leaves out is measured by the quadrant pattern's n = 4 departure
# from the axisymmetric state at 0.99 of the effective B_c (``dotfe.quadrant``, stored per
# design in the surface, of t). The 3-D model of the paper's protocol (quadrants, field tilted
# 1 degree, 48 x 10 x 6 cells; README, issue 16) put B_c ON -> OFF at dP = 0 below the
# effective threshold by 3.1 % at a departure of 0.096 t (t = 0.2 mm, lambda = 0.15), 4.8 % at
# 0.148 t (0.175, 0.15), 9.4 % at 0.300 t (0.15, 0.175) and 39 % at 1.455 t (0.1, 0.15). Up to
# this departure the effective thresholds are the 3-D ones within 10 % (upper bounds); past it
# nothing here has checked them at dP = 0, and at 1.5 t they lay far above the dot's. Under the
# assist (dP = -0.45 P_cr) the threshold field is lower and so is the departure: there the 3-D
# B_c lay 3.4-8.5 % below the effective one at all four designs, (0.1, 0.15) included.
VALIDATED_QUADRANT_DEPARTURE = 0.30


def within_3d_validation(quadrant_departure_over_thickness):
    """Whether a design's quadrant departure (of t) lies in the range the 3-D model confirmed
    (``VALIDATED_QUADRANT_DEPARTURE``); None where it is not known."""
    if quadrant_departure_over_thickness is None:
        return None
    return quadrant_departure_over_thickness <= VALIDATED_QUADRANT_DEPARTURE


@dataclass(frozen=True)
class DotDesign:
    """Geometry of one dot: a plate of diameter (1 + prestretch) D, clamped and pushed in to D."""
    thickness: float = field(default=0.175e-3, metadata=unit("mm"))  # see default_device.yaml
    prestretch: float = 0.15  # lambda = Delta D / D (paper section 5.2 uses 0.15 for Fig. 4)
    diameter: float = field(default=1.45e-3, metadata=unit("mm"))  # paper section 2

    def __post_init__(self):
        check(self, [positive("thickness"), positive("diameter"), positive("prestretch")])
        if self.thickness >= self.diameter / 2:
            raise ValueError(f"thickness {self.thickness * 1e3:g} mm is not a plate: it must be "
                             f"well below the radius {self.diameter * 5e2:g} mm")
        if self.prestretch > 1.0:
            raise ValueError(f"prestretch {self.prestretch:g} is outside the model's range (0, 1]")

    @property
    def plate_radius(self):
        """Radius of the flat plate before it is pushed in."""
        return 0.5 * (1.0 + self.prestretch) * self.diameter

    @property
    def clamp_radius(self):
        return 0.5 * self.diameter

    @property
    def edge_compression_strain(self):
        """Nominal radial strain of the edge: (plate radius - clamp radius) / plate radius."""
        return self.prestretch / (1.0 + self.prestretch)


@dataclass(frozen=True)
class Material:
    """Nearly incompressible neo-Hookean h-MRE (paper section 3.3 and 5.1)."""
    youngs_modulus: float = field(default=1.76e6, metadata=unit("MPa"))
    bulk_to_shear_ratio: float = 100.0  # "bulk modulus 100 times higher than its shear modulus"
    remanence: float = field(default=0.1689, metadata=unit("T"))  # B^r = mu0 * 134.4 kA/m

    def __post_init__(self):
        check(self, [positive("youngs_modulus"), positive("remanence")])
        if not self.bulk_to_shear_ratio > 2.0 / 3.0:
            raise ValueError("bulk_to_shear_ratio must exceed 2/3 (positive Poisson ratio)")

    @property
    def shear_modulus(self):
        return self.youngs_modulus / 3.0  # G = E/3 as in the paper (incompressible limit)

    @property
    def bulk_modulus(self):
        return self.bulk_to_shear_ratio * self.shear_modulus

    @property
    def radial_remanence(self):
        """Axisymmetric equivalent of the four-quadrant remanence (inward), in T."""
        return QUADRANT_TO_RADIAL * self.remanence


# The largest mesh accepted: 4000 elements along the radius is D/t of about 1000 at the
# production mesh (6 through t, aspect 1), minutes of FE; beyond, a design is refused, not run
# for hours (the paper's scaled-up plates reach D/t = 150).
MAX_ELEMENTS_ALONG_RADIUS = 4000


@dataclass(frozen=True)
class MeshSpec:
    """Structured P2 triangle mesh of the plate's (r, z) section.

    Elements through the thickness control the critical field (two quadratic elements through t
    overestimate B_c by over 10 %), so they are set directly; along the radius the count follows
    from the largest element aspect ratio.
    """
    elements_through_thickness: int = 6
    max_aspect_ratio: float = 1.0
    imperfection_ratio: float = 0.01  # initial out-of-plane perturbation / t (paper section 5.2)

    def __post_init__(self):
        n = self.elements_through_thickness
        if not (isinstance(n, int) and 2 <= n <= 32 and n % 2 == 0):
            # even, so the mesh is its own mirror image and ON and OFF are exact mirrors
            raise ValueError(f"elements_through_thickness must be an even integer from 2 to 32, got {n!r}")
        check(self, [positive("max_aspect_ratio")])
        if not 0 < self.imperfection_ratio < 0.5:
            raise ValueError("imperfection_ratio must lie in (0, 0.5)")

    def refined(self, factor=2):
        """The next refinement: every element split ``factor`` times in each direction."""
        return MeshSpec(self.elements_through_thickness * factor, self.max_aspect_ratio,
                        self.imperfection_ratio)

    def elements_along_radius(self, design):
        dz = design.thickness / self.elements_through_thickness
        n = max(8, math.ceil(design.plate_radius / (self.max_aspect_ratio * dz)))
        if n > MAX_ELEMENTS_ALONG_RADIUS:
            raise ValueError(f"D/t = {design.diameter / design.thickness:.4g} needs {n} elements "
                             f"along the radius at this mesh, more than the "
                             f"{MAX_ELEMENTS_ALONG_RADIUS} this model solves in reasonable time "
                             "(the paper's plates reach D/t = 150)")
        return n
