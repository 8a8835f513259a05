"""One design in 3-D, start to end: the numbers ``braille-sim dot --3d`` would print.

``characterize3d`` fabricates the dot, ramps the tilted field through the snap (ON -> OFF at
dP = 0, ``writing.field_ramp``) with the chosen remanence, and returns a ``Characterization3D``; ``table`` formats it
like ``braille-sim dot``, with the mesh and the time. Pressure, P_cr and the blocking force are
not yet in the 3-D model (issue 16, stage 4).
"""
import time
from dataclasses import dataclass

from dotfe.solid3d.protocol import fabricate3d
from dotfe.solid3d.writing import field_ramp


@dataclass
class Characterization3D:
    thickness_mm: float
    prestretch: float
    diameter_mm: float
    mesh: str
    unknowns: int
    solver: str
    remanence: str
    tilt_deg: float
    height_mid_mm: float
    height_top_mm: float
    critical_field_mT: float           # the jump that takes the dot over: the snap
    local_jumps_mT: list               # jumps before it that leave the dot ON (local folds)
    snapped: bool                      # the snap ended in the dimple
    path_points: int
    seconds: float


def characterize3d(design, material, spec, remanence="quadrant", tilt_deg=1.0, backend=None,
                   say=None):
    """Fabricate ``design`` on the 3-D mesh ``spec`` and snap it ON -> OFF by the tilted field."""
    say = say or (lambda text: None)
    t0 = time.perf_counter()
    say("... fabrication (3-D)")
    dot = fabricate3d(design, material, spec, remanence, backend)
    say(f"... writing ON->OFF, field tilted {tilt_deg:g} deg")
    snap = field_ramp(dot, dot.u_on, tilt_deg, keep_states=False)
    h_mid, h_top = dot.heights()
    return Characterization3D(
        design.thickness * 1e3, design.prestretch, design.diameter * 1e3,
        f"{spec.around} around x {spec.radial} ring x {spec.through} through t, 27-node hexes, "
        f"{'half' if spec.half else 'full'} model", dot.model.ndofs, dot.solver.backend,
        remanence, tilt_deg, h_mid * 1e3, h_top * 1e3, snap.critical_field * 1e3,
        [j[0] * 1e3 for j in snap.jumps[:-1]], snap.snapped, len(snap.fields),
        time.perf_counter() - t0)


def table(c):
    """The characterization as ``braille-sim dot`` prints one, in 3-D."""
    local = ", ".join(f"{b:.1f}" for b in c.local_jumps_mT) or "none"
    return "\n".join([
        f"dot t = {c.thickness_mm:g} mm, lambda = {c.prestretch:g}, D = {c.diameter_mm:g} mm "
        f"(3-D: {c.mesh}; {c.unknowns} unknowns, {c.solver})",
        f"  height, top surface (finger)      {c.height_top_mm:.4f} mm",
        f"  height, mid-surface               {c.height_mid_mm:.4f} mm",
        f"  critical field ON->OFF (dP=0)      {c.critical_field_mT:.1f} mT   "
        f"({c.remanence} remanence, field tilted {c.tilt_deg:g} deg"
        f"{'' if c.snapped else '; NOT through to the dimple'})",
        f"  local jumps before the snap        {local} (mT; the dot stays ON)",
        f"  time {c.seconds:.1f} s ({c.path_points} path points)"])
