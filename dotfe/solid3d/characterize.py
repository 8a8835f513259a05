"""One design in 3-D, start to end: the numbers ``braille-sim dot`` prints, from the 3-D model.

``characterize3d`` fabricates the dot, ramps the tilted field through the snap ON -> OFF at
dP = 0 (``writing.field_ramp``), finds the critical pressure P_cr (``suction``), ramps the field
again under the paper's pressure assist dP = -0.45 P_cr (``dotfe.characterize`` uses the same
fraction in its sweep, ``pressure_fraction`` of the shipped surface), and presses the pole with
the flat indenter for the blocking force F (``indenter``); it returns a ``Characterization3D``,
and ``table`` formats it like ``braille-sim dot``, with the mesh and the time. A step that
finds no number, or one with a caveat, says so in ``notes`` and the
others still run.
"""
import time
from dataclasses import dataclass, field

from dotfe.solid3d.indenter import blocking_force
from dotfe.solid3d.protocol import fabricate3d
from dotfe.solid3d.solver import PathFailure
from dotfe.solid3d.suction import critical_pressure, pressurize
from dotfe.solid3d.writing import field_ramp

ASSIST_FRACTION = -0.45      # dP / P_cr of the pressure-assisted writing (issue 16's table)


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
    critical_field_mT: float           # the jump that takes the dot over: the snap (None:
                                       # the writing not run)
    local_jumps_mT: list               # jumps before it that leave the dot ON (local folds)
    snapped: bool                      # the snap ended in the dimple (None: not run)
    path_points: int
    seconds: float
    critical_pressure_kPa: float = None      # suction that snaps the bump on its own
    pressure_fold_kPa: float = None          # the suction path's fold, stability unchecked
    assist_pressure_kPa: float = None        # dP of the assisted writing (< 0)
    critical_field_assisted_mT: float = None   # B_c ON -> OFF at that dP
    assisted_snapped: bool = None
    blocking_force_mN: float = None
    indentation_ended: str = None
    step_seconds: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)    # why a step gave no number


def characterize3d(design, material, spec, remanence="quadrant", tilt_deg=1.0, backend=None,
                   say=None, pressure=True, indenter=True, assist_pressure_kPa=None,
                   writing=True):
    """Fabricate ``design`` on the 3-D mesh ``spec``, (``writing``) snap it ON -> OFF by the
    tilted field, then (``pressure``) P_cr and, with ``writing``, B_c at dP =
    ``assist_pressure_kPa`` (default -0.45 P_cr), and (``indenter``) the blocking force."""
    say = say or (lambda text: None)
    t0 = time.perf_counter()
    clock = _Clock()
    say("... fabrication (3-D)")
    dot = clock("fabrication", fabricate3d, design, material, spec, remanence, backend)
    h_mid, h_top = dot.heights()
    c = Characterization3D(
        design.thickness * 1e3, design.prestretch, design.diameter * 1e3,
        f"{spec.around} around x {spec.radial} ring x {spec.through} through t, 27-node hexes, "
        f"{'half' if spec.half else 'full'} model", dot.model.ndofs, dot.solver.backend,
        remanence, tilt_deg, h_mid * 1e3, h_top * 1e3, None, [], None, 0, 0.0)
    if writing:
        say(f"... writing ON->OFF, field tilted {tilt_deg:g} deg")
        snap = clock("writing", field_ramp, dot, dot.u_on, tilt_deg, keep_states=False)
        c.critical_field_mT, c.snapped = snap.critical_field * 1e3, snap.snapped
        c.local_jumps_mT = [j[0] * 1e3 for j in snap.jumps[:-1]]
        c.path_points = len(snap.fields)
        if not snap.landed:
            c.notes.append("writing: past B_c the relaxation did not settle (where the dot "
                           "lands is not known)")
    if pressure:
        _pressure_steps(c, dot, tilt_deg, assist_pressure_kPa, clock, say, assisted=writing)
    if indenter:
        say("... reading: the indenter pressed on the pole")
        try:
            ind = clock("reading", blocking_force, dot, dot.u_on)
            c.blocking_force_mN, c.indentation_ended = ind.blocking_force * 1e3, ind.ended
        except PathFailure as err:
            c.notes.append(f"blocking force: {err}")
    c.step_seconds = clock.seconds
    c.seconds = time.perf_counter() - t0
    return c


def _pressure_steps(c, dot, tilt_deg, assist_pressure_kPa, clock, say, assisted=True):
    """P_cr, then (``assisted``) B_c at the assisting suction, into ``c``."""
    say("... suction: the critical pressure")
    try:
        ps = clock("critical pressure", critical_pressure, dot, dot.u_on, keep_states=False)
        c.critical_pressure_kPa = ps.critical_pressure / 1e3
        c.pressure_fold_kPa = ps.fold_pressure / 1e3
        _, before, after = ps.jumps[-1]
        if not ps.landed:
            c.notes.append(f"suction: past P_cr the relaxation did not settle (pole "
                           f"{before * 1e3:.4f} -> {after * 1e3:.4f} mm when it stopped)")
        elif not ps.snapped:
            c.notes.append("suction: P_cr is a loss of stability the relaxation did not leave "
                           "(a symmetric state at a bifurcation)")
    except PathFailure as err:
        c.notes.append(f"critical pressure: {err}")
    if not assisted:
        return
    if assist_pressure_kPa is None:
        if c.critical_pressure_kPa is None:
            return
        assist_pressure_kPa = ASSIST_FRACTION * c.critical_pressure_kPa
    c.assist_pressure_kPa = assist_pressure_kPa
    say(f"... writing ON->OFF at dP = {assist_pressure_kPa:.2f} kPa")
    try:
        u = clock("pressurize", pressurize, dot, dot.u_on, assist_pressure_kPa * 1e3)
        r = clock("assisted writing", field_ramp, dot, u, tilt_deg, keep_states=False,
                  pressure=assist_pressure_kPa * 1e3)
        c.critical_field_assisted_mT, c.assisted_snapped = r.critical_field * 1e3, r.snapped
        if not r.landed:
            c.notes.append("assisted writing: past B_c the relaxation did not settle")
    except PathFailure as err:
        c.notes.append(f"assisted writing: {err}")


class _Clock:
    """Calls a step and keeps its wall time (s) by name."""

    def __init__(self):
        self.seconds = {}

    def __call__(self, name, fn, *args, **kwargs):
        t0 = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            self.seconds[name] = round(time.perf_counter() - t0, 2)


def _value(x, fmt, unit):
    return "not computed" if x is None else f"{x:{fmt}} {unit}"


def table(c):
    """The characterization as ``braille-sim dot`` prints one, in 3-D."""
    local = ", ".join(f"{b:.1f}" for b in c.local_jumps_mT) or "none"
    fold = ("" if c.pressure_fold_kPa is None
            else f"   (fold of the path {c.pressure_fold_kPa:.2f} kPa)")
    assisted = "not computed" if c.critical_field_assisted_mT is None else (
        f"{c.critical_field_assisted_mT:.1f} mT" + ("" if c.assisted_snapped else
                                                    "   (NOT through to the dimple)"))
    at = "" if c.assist_pressure_kPa is None else f"{c.assist_pressure_kPa:.2f} kPa"
    lines = [
        f"dot t = {c.thickness_mm:g} mm, lambda = {c.prestretch:g}, D = {c.diameter_mm:g} mm "
        f"(3-D: {c.mesh}; {c.unknowns} unknowns, {c.solver})",
        f"  height, top surface (finger)      {c.height_top_mm:.4f} mm",
        f"  height, mid-surface               {c.height_mid_mm:.4f} mm",
        f"  critical pressure P_cr (suction)  "
        f"{_value(c.critical_pressure_kPa, '.2f', 'kPa')}{fold}",
        f"  critical field ON->OFF (dP=0)      " + (
            "not computed" if c.critical_field_mT is None else
            f"{c.critical_field_mT:.1f} mT   ({c.remanence} remanence, field tilted "
            f"{c.tilt_deg:g} deg{'' if c.snapped else '; NOT through to the dimple'})"),
        f"  critical field ON->OFF (dP={at or '-0.45 P_cr'})  {assisted}",
        f"  blocking force (dP=0)             {_value(c.blocking_force_mN, '.2f', 'mN')}",
        f"  local jumps before the snap        {local} (mT; the dot stays ON)"]
    lines += [f"  note: {n}" for n in c.notes]
    steps = ", ".join(f"{k} {v:.0f} s" for k, v in c.step_seconds.items())
    lines.append(f"  time {c.seconds:.1f} s ({steps}; {c.path_points} writing path points)")
    return "\n".join(lines)
