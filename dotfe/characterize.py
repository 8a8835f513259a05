"""One dot characterization: fabrication, writing, reading and pressure, as plain data.

``characterize`` runs the paper's steps on one design and returns a ``Characterization``: numbers
with their units in their names, the curves behind them, and every failure with its reason. It
saves to and loads from JSON (no pickle): the response surface is built from these.
"""
import dataclasses
import functools
import json
import time
from dataclasses import dataclass, field

import numpy as np

from dotfe.asymmetric import (face_modes_at_rest, onset, on_state_frequencies,
                               path_stability, wrinkled)
from dotfe.azimuthal import FourierModes
from dotfe.design import DotDesign, Material, MeshSpec, braille_constraints
from dotfe.dynamics import natural_frequency
from dotfe.fabrication import fabricate
from dotfe.forked import run_tasks
from dotfe.loading import critical_load, pressurize
from dotfe.quadrant import largest_axial, quadrant_response
from dotfe.reading import blocking_force, indentation_tracer
from dotfe.retry import (CAREFUL_FABRICATION, CAREFUL_INDENTATION, CAREFUL_TRACE, StepFailed,
                         run_step)
from dotfe.stability import min_pole_stretch


SCHEMA = "braille-sim/dot-characterization/1"


@dataclass
class Characterization:
    thickness_mm: float
    prestretch: float
    diameter_mm: float
    elements_through_thickness: int
    elements_along_radius: int
    height_mid_mm: float = None          # mid-surface rise at the pole
    height_top_mm: float = None          # top-surface rise at the pole: what a finger feels
    critical_pressure_kPa: float = None  # suction that snaps the bump on its own
    critical_field_mT: float = None      # ON -> OFF (field down) at dP = 0
    critical_field_off_to_on_mT: float = None  # OFF -> ON (field up) at dP = 0
    blocking_force_mN: float = None      # at dP = 0
    # pressure sweeps: B_c(ON -> OFF) over dP in (-P_cr, P_cr), F over dP in [0, P_cr)
    field_sweep_pressure_kPa: list = field(default_factory=list)
    field_sweep_critical_field_mT: list = field(default_factory=list)
    force_sweep_pressure_kPa: list = field(default_factory=list)
    force_sweep_blocking_force_mN: list = field(default_factory=list)
    height_sweep_pressure_kPa: list = field(default_factory=list)   # top-face pole rise at dP
    height_sweep_top_mm: list = field(default_factory=list)
    # curves behind the numbers
    profile_r_mm: list = field(default_factory=list)
    profile_z_mm: list = field(default_factory=list)
    field_path_field_mT: list = field(default_factory=list)
    field_path_pole_mm: list = field(default_factory=list)
    indentation_travel_mm: list = field(default_factory=list)
    indentation_force_mN: list = field(default_factory=list)
    # smallest principal stretch near the pole, ON state and along the writing path to the snap
    # (a crease guide: below stability.CREASE_STRETCH the concave face may crease)
    pole_stretch_min_on: float = None
    swept_volume_mm3: float = None       # air volume a snap ON -> OFF displaces (bottom face)
    natural_frequency_Hz: float = None   # lowest mode of the ON state at dynamics.REFERENCE_DENSITY
    pole_stretch_min_writing: float = None
    # stability against azimuthal modes n = 1..azimuthal_modes (``asymmetric``), when asked:
    # the ON state's lowest frequency per n (Hz, negative: unstable; OFF is its mirror), whether
    # the plate wrinkled, and the mode and load where the writing / suction path goes
    # asymmetric before its axisymmetric fold (None: it does not; the axisymmetric value holds)
    azimuthal_modes: int = 0
    azimuthal_frequency_on_Hz: list = field(default_factory=list)
    wrinkled: bool = None
    asymmetric_mode_writing: int = None
    critical_field_asymmetric_mT: float = None
    asymmetric_mode_pressure: int = None
    critical_pressure_asymmetric_kPa: float = None
    asymmetric_mode_reading: int = None
    blocking_force_asymmetric_mN: float = None
    # every path checked, at every pressure level: {"path": "writing" (ON -> OFF) | "suction" |
    # "reading", "pressure_kPa", "mode" (0: none before the fold), "load" (mT, kPa or mN; 0
    # where the mode is unstable from the path's start; None where mode is 0)}
    asymmetric_onsets: list = field(default_factory=list)
    # modes confined to the compressed (concave) face near the pole, which the frequency check
    # does not see (``asymmetric.PathStability.surface_mode``): the n with one at the ON state,
    # and per path checked {"path", "pressure_kPa", "mode", "load": [last point without, first
    # point with it] (mT, kPa or mN; [0, 0]: at the path's first state)}
    surface_modes_on: list = None            # None: not checked
    # the quadrant remanence's n = 4 harmonic, which the radial equivalent leaves out: the
    # largest axial departure of the quadrant dot from the axisymmetric state at
    # QUADRANT_FRACTION of the effective B_c ON -> OFF (dP = 0), first order (``quadrant``), / t
    quadrant_departure_over_thickness: float = None
    surface_onsets: list = field(default_factory=list)
    folds: list = field(default_factory=list)
    failures: list = field(default_factory=list)
    retried: list = field(default_factory=list)   # steps that failed once and passed carefully
    seconds: dict = field(default_factory=dict)   # per step, in the process that ran it
    wall_seconds: float = None                     # the whole characterization, wall clock

    @property
    def converged(self):
        core = (self.height_mid_mm, self.critical_pressure_kPa, self.critical_field_mT,
                self.blocking_force_mN)
        return not self.failures and all(v is not None for v in core)

    def constraints(self):
        """Which braille constraints the design meets at dP = 0 (None where not computed)."""
        return braille_constraints(self.height_top_mm, self.critical_field_mT,
                                   self.blocking_force_mN)

    def to_dict(self):
        d = dataclasses.asdict(self)
        d["converged"] = self.converged
        d["schema"] = SCHEMA
        return d

    @classmethod
    def from_dict(cls, d):
        if d.get("schema") != SCHEMA:
            raise ValueError(f"not a dot characterization (schema {d.get('schema')!r})")
        names = {f.name for f in dataclasses.fields(cls)}
        return cls(**{k: v for k, v in d.items() if k in names})

    def save(self, path):
        with open(path, "w") as fh:
            json.dump(self.to_dict(), fh, indent=1)

    @classmethod
    def load(cls, path):
        try:
            with open(path) as fh:
                return cls.from_dict(json.load(fh))
        except json.JSONDecodeError as err:
            raise ValueError(f"{path}: not valid JSON ({err.msg} at line {err.lineno})") from None


def _mm(x):
    return [round(float(v) * 1e3, 7) for v in np.atleast_1d(x)]


class _Run:
    """Runs steps, timing each and recording a failure instead of a number where one fails."""

    def __init__(self, result, progress):
        self.result, self.progress = result, progress

    def __call__(self, name, fn, *args, careful=None, **kwargs):
        """fn(*args, **kwargs), retried with ``careful`` (extra keyword arguments) by the policy
        of ``dotfe.retry``; None where it fails, with the reason in ``result.failures``, and a
        step that passed on its careful retry named in ``result.retried``."""
        if self.progress:
            self.progress(name)
        t0 = time.perf_counter()
        try:
            out, first = run_step(fn, *args, careful=careful, **kwargs)
        except StepFailed as failed:
            self.result.failures.append(f"{name}: {failed}")
            return None
        finally:
            self.result.seconds[name] = round(time.perf_counter() - t0, 3)
        if first is not None:
            self.result.retried.append(f"{name}: {first}")
        return out


def characterize(design=DotDesign(), material=Material(), mesh=MeshSpec(),
                 pressures_kPa=(), sweep_levels=0, progress=None, sweep_fractions=(),
                 azimuthal_modes=0, workers=1):
    """Characterize one dot. ``pressures_kPa`` adds B_c and F at those dP; ``sweep_levels`` > 0
    adds sweeps of B_c over dP in (-P_cr, P_cr) and of F over [0, P_cr) with that many levels;
    ``sweep_fractions`` adds levels at those fractions of the dot's own P_cr;
    ``azimuthal_modes`` > 0 checks the ON state and the writing and suction paths against the
    azimuthal modes n = 1..azimuthal_modes (``dotfe.asymmetric``). The steps after fabrication
    run on ``workers`` forked processes (``dotfe.forked``), with the same result."""
    t0 = time.perf_counter()
    res = Characterization(design.thickness * 1e3, design.prestretch, design.diameter * 1e3,
                           mesh.elements_through_thickness, mesh.elements_along_radius(design))
    run = _Run(res, progress)
    fab = run("fabrication", fabricate, design, material, mesh, careful=CAREFUL_FABRICATION)
    if fab is not None:
        _fabricated(run, fab, res)
        modes = tuple(range(1, azimuthal_modes + 1))
        fm = FourierModes(fab.model) if modes else None
        res.azimuthal_modes = len(modes)
        # longest first; the reading path's check is a step of its own, which the other
        # worker can take while the first is still tracing
        steps = [_reading, _pressure, _field] + ([_on_state] if modes else [])
        parts = _in_parts(res, progress, workers,
                          [functools.partial(step, fab, fm, modes) for step in steps],
                          {0: functools.partial(_reading_check, fab, fm, modes)} if modes else {})
        for step in (_pressure, _field, _reading, _on_state):          # the record's order
            if step in steps:
                _merge(res, parts[steps.index(step)])
            if step is _reading and modes:
                _merge(res, parts[len(steps)])
        res.critical_field_off_to_on_mT = res.critical_field_mT
        levels = sorted(set(float(p) for p in pressures_kPa))
        if sweep_levels and res.critical_pressure_kPa:
            levels += list(np.round(np.linspace(-0.9, 0.9, sweep_levels) * res.critical_pressure_kPa, 3))
        if res.critical_pressure_kPa:
            levels += [pressure_level(s, res.critical_pressure_kPa) for s in sweep_fractions]
        levels = [p for p in sorted(set(levels)) if p != 0.0]
        for part in _in_parts(res, progress, workers, [
                functools.partial(_pressure_level, fab, fm, modes, p) for p in levels]):
            _merge(res, part)
    res.wall_seconds = round(time.perf_counter() - t0, 3)
    return res


def _fabricated(run, fab, res):
    """The fabricated dot's numbers and its natural frequency."""
    res.height_mid_mm, res.height_top_mm = (round(h * 1e3, 6) for h in fab.heights())
    res.pole_stretch_min_on = round(min_pole_stretch(fab.model, fab.u_on), 4)
    prof = fab.profile()
    res.profile_r_mm, res.profile_z_mm = _mm(prof[0]), _mm(prof[1])
    bottom = fab.model.bottom
    res.swept_volume_mm3 = round((bottom.volume(fab.u_on) - bottom.volume(fab.u_off)) * 1e9, 7)
    freq = run("natural_frequency", natural_frequency, fab)
    res.natural_frequency_Hz = None if freq is None else round(freq, 3)


def _blank(res):
    """An empty Characterization of the same design and mesh: one task's part of the result."""
    return Characterization(res.thickness_mm, res.prestretch, res.diameter_mm,
                            res.elements_through_thickness, res.elements_along_radius)


def _in_parts(res, progress, workers, steps, then=None):
    """Run each step(part, run) on a blank part of ``res``, on ``workers`` processes, and for
    each index k of ``then`` then[k](carry, part, run) on another blank part, carry being what
    step k returned; returns the parts in the order of ``steps``, then of ``then``'s keys."""
    then = then or {}

    def task(step, carries):
        part = _blank(res)
        carry = step(part, _Run(part, progress))
        return (part, carry) if carries else part

    def follow(after, done):
        part = _blank(res)
        after(done[1], part, _Run(part, progress))
        return part
    results = run_tasks([functools.partial(task, step, k in then) for k, step in enumerate(steps)],
                        workers, {k: functools.partial(follow, after) for k, after in then.items()})
    parts = [r[0] if k in then else r for k, r in enumerate(results[:len(steps)])]
    return parts + results[len(steps):]


def _merge(res, part):
    """Add a task's part to the result: its lists appended, its step times and the values it set."""
    blank = _blank(res)
    for f in dataclasses.fields(Characterization):
        value = getattr(part, f.name)
        if isinstance(value, list) and f.name != "surface_modes_on":
            getattr(res, f.name).extend(value)
        elif isinstance(value, dict):
            getattr(res, f.name).update(value)
        elif value != getattr(blank, f.name):
            setattr(res, f.name, value)


def _pressure(fab, fm, modes, res, run):
    snap = run("critical_pressure", critical_load, fab, fab.u_on, "pressure",
               careful=CAREFUL_TRACE)
    if snap is not None:
        res.critical_pressure_kPa = round(snap.critical_load / 1e3, 5)
        res.folds += [dict(step="pressure", load=f.load, kind=f.kind) for f in snap.folds]
        _check(run, fab, fm, modes, res, "suction", snap, 0.0)


def _field(fab, fm, modes, res, run):
    # OFF -> ON at dP = 0 is the mirror image z -> -z of ON -> OFF, and so is the discrete
    # problem (mirror-symmetric dofs and quadrature; OFF is ON's re-converged mirror): the two
    # traces agree to 5e-13 (tests/test_surface.py), so the second is not run
    snap = run("critical_field", critical_load, fab, fab.u_on, "field", careful=CAREFUL_TRACE)
    if snap is not None:
        res.critical_field_mT = round(snap.critical_load * 1e3, 4)
        upto = int(np.argmax(snap.loads)) + 1
        res.pole_stretch_min_writing = round(min(min_pole_stretch(fab.model, p.u)
                                                 for p in snap.path[:upto]), 4)
        res.field_path_field_mT = [round(float(b) * 1e3, 4) for b in snap.loads]
        res.field_path_pole_mm = _mm(snap.pole)
        res.folds += [dict(step="field", load=f.load, kind=f.kind) for f in snap.folds]
        _check(run, fab, fm, modes, res, "writing", snap, 0.0)
        if modes:
            res.quadrant_departure_over_thickness = run(
                "quadrant remanence's n = 4 departure", _quadrant_departure, fab, fm, snap, res)


QUADRANT_FRACTION = 0.99    # of the effective B_c: just below it, on the path before its fold
QUADRANT_FIELD_TOL = 1e-6   # the state's field: within this (relative) of that target


def _quadrant_departure(fab, fm, snap, res):
    """``quadrant_departure_over_thickness``: at QUADRANT_FRACTION of the lower of the writing
    path's fold and its first asymmetric onset, on the state of the path at that field (located
    between the two path points around it on states the path's tracer converges: Newton at a
    fixed field from the point below failed near the fold at 8 of the shipped grid's designs);
    None where that threshold is 0 (a plate unstable from rest)."""
    thresholds = [v for v in (res.critical_field_mT, res.critical_field_asymmetric_mT)
                  if v is not None]
    field = QUADRANT_FRACTION * min(thresholds) * 1e-3
    if field <= 0:
        return None
    path = snap.path
    lo = max(k for k in range(int(np.argmax([abs(p.lam) for p in path])) + 1)
             if abs(path[k].lam) <= field)
    point = path[lo]
    if snap.tracer is not None and lo + 1 < len(path):
        ends, _ = snap.tracer.bracket(
            path[lo], path[lo + 1], lambda p: abs(p.lam) - field,
            lambda f, ends, a, b: abs(f) <= QUADRANT_FIELD_TOL * field)
        point = min((p for p, _ in ends), key=lambda p: abs(abs(p.lam) - field))
    against = -np.sign(fab.pole_deflection(fab.u_on))      # the writing field's sign
    departure = quadrant_response(fm, point.u[: fab.model.ndofs], against * abs(point.lam),
                                  fab.material.remanence)
    return round(largest_axial(fm, departure) / fab.design.thickness, 4)


def _reading(fab, fm, modes, res, run):
    """The blocking force at dP = 0; returns its result without its tracer (which does not
    pickle) and the tracer's options, for ``_reading_check``, or None."""
    ind = run("blocking_force", blocking_force, fab, fab.u_on, careful=CAREFUL_INDENTATION)
    if ind is None:
        return None
    res.blocking_force_mN = round(ind.blocking_force * 1e3, 4)
    res.folds += [dict(step="indentation", load=f.load, kind=f.kind) for f in ind.folds]
    res.indentation_travel_mm = _mm(ind.travel)
    res.indentation_force_mN = [round(float(f) * 1e3, 4) for f in ind.force]
    return dataclasses.replace(ind, tracer=None), ind.tracer.opts


def _reading_check(fab, fm, modes, traced, res, run):
    """The Fourier check of ``_reading``'s path, on the tracer it was traced with (rebuilt:
    it holds no state of the path, so the check is the one in the tracing process)."""
    if traced is not None:
        ind, opts = traced
        ind.tracer = indentation_tracer(fab, 0.0, opts)
        _check(run, fab, fm, modes, res, "reading", ind, 0.0)


def _on_state(fab, fm, modes, res, run):
    """The ON state's lowest frequency per mode, and its concave-face modes."""
    freqs = run("azimuthal modes of the ON state", on_state_frequencies, fm, fab.u_on, modes)
    if freqs is not None:
        res.azimuthal_frequency_on_Hz = freqs
        res.wrinkled = wrinkled(freqs)
        res.surface_modes_on = run("concave-face modes of the ON state", face_modes_at_rest,
                                   fm, fab.u_on, modes, freqs)


# the paths checked for asymmetric onsets: (load kind, unit factor from SI, digits, the
# dP = 0 result's mode and value attributes)
_PATHS = {"writing": ("field", 1e3, 4, "asymmetric_mode_writing", "critical_field_asymmetric_mT"),
          "suction": ("pressure", 1e-3, 5, "asymmetric_mode_pressure",
                      "critical_pressure_asymmetric_kPa"),
          "reading": ("force", 1e3, 4, "asymmetric_mode_reading", "blocking_force_asymmetric_mN")}


def _check(run, fab, fm, modes, res, path, snap, pressure_kPa):
    """The onset along one path (where modes are checked), recorded in
    ``res.asymmetric_onsets`` (and the dP = 0 summary)."""
    if not modes:
        return
    load, to_unit, digits, mode_key, value_key = _PATHS[path]
    where = "" if pressure_kPa == 0 else f" at {pressure_kPa:g} kPa"
    ps = run(f"azimuthal modes along the {path} path{where}", path_stability, fab, snap,
             load, pressure_kPa * 1e3, modes, fm)
    if ps is None:
        return
    # suction helps ON -> OFF; overpressure resists it (and helps hold a reading finger)
    mode, value = onset(ps, pressure_helps=not (path == "writing" and pressure_kPa > 0))
    res.asymmetric_onsets.append({"path": path, "pressure_kPa": pressure_kPa, "mode": mode,
                                  "load": None if value is None else round(value * to_unit,
                                                                           digits)})
    if ps.surface_mode is not None:
        res.surface_onsets.append({"path": path, "pressure_kPa": pressure_kPa,
                                   "mode": ps.surface_mode,
                                   "load": [round(abs(v) * to_unit, digits)
                                            for v in ps.surface_load]})
    if pressure_kPa == 0 and ps.asymmetric:     # the dP = 0 summary
        setattr(res, mode_key, ps.mode)
        setattr(res, value_key, round(abs(ps.load) * to_unit, digits))


def pressure_level(fraction, critical_pressure_kPa):
    """dP (kPa) at a fraction of P_cr, rounded as the sweeps record it."""
    return round(float(fraction) * critical_pressure_kPa, 3)


def _pressure_level(fab, fm, modes, p, res, run):
    """B_c (and for dP > 0 the blocking force) at pressure difference p (kPa), checked."""
    u = run(f"pressurize {p:g} kPa", pressurize, fab, fab.u_on, p * 1e3)
    if u is None:
        return
    res.height_sweep_pressure_kPa.append(p)
    res.height_sweep_top_mm.append(round(fab.heights(u)[1] * 1e3, 6))
    snap = run(f"critical_field at {p:g} kPa", critical_load, fab, u, "field", p * 1e3,
               careful=CAREFUL_TRACE)
    if snap is not None:
        res.field_sweep_pressure_kPa.append(p)
        res.field_sweep_critical_field_mT.append(round(snap.critical_load * 1e3, 4))
        _check(run, fab, fm, modes, res, "writing", snap, p)
    if p > 0:
        ind = run(f"blocking_force at {p:g} kPa", blocking_force, fab, u, p * 1e3,
                  careful=CAREFUL_INDENTATION)
        if ind is not None:
            res.force_sweep_pressure_kPa.append(p)
            res.force_sweep_blocking_force_mN.append(round(ind.blocking_force * 1e3, 4))
            _check(run, fab, fm, modes, res, "reading", ind, p)
