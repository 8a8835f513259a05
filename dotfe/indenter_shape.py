"""The rigid flat indenter both models press with (``dotfe.reading``, axisymmetric, and
``dotfe.solid3d.indenter``): its size, its smooth rim, the penalty's ramp and when a push ends.
Plain numbers and one pure function, so the 3-D model shares them without importing the
axisymmetric solver."""
import numpy as np

INDENTER_DIAMETER_RATIO = 0.8   # paper sections 3.1 and 5.2
# A fold of the force after which it falls less than this and climbs again is the ring-contact
# transition inside the contact (the flattened cap buckles into a dimple), not the snap: the
# dot is still ON. The blocking force is the largest force before a fall of 10 %, or before
# the pole is pressed down to the clamp plane (the dot is then flat: erased).
SNAP_FORCE_DROP = 0.10
RIM_WIDTH_RATIO = 0.02
# the penalty stiffness ramps up over this penetration (/ t): 1e-4 t still lets a node leaving
# the inner edge of a contact ring stall the path (t = 0.1 mm; D/t = 22.7 at lambda = 0.1)
CONTACT_RAMP_RATIO = 1e-3


def smooth_rim(r, radius, width):
    """Rim weight s(r): 1 inside r < radius - width, 0 outside radius, smoothstep between, and
    its first two r-derivatives. A sharp rim would switch a penetrating node's force off in one
    step as it slides out, which stalls the path; width = 2 % of D, a small fillet."""
    x = np.clip((radius - r) / width, 0.0, 1.0)
    inside = (x > 0) & (x < 1)
    s = x * x * (3 - 2 * x)
    ds = np.where(inside, -6 * x * (1 - x) / width, 0.0)
    d2s = np.where(inside, (6 - 12 * x) / width ** 2, 0.0)
    return s, ds, d2s
