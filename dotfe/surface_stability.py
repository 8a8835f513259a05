"""The Fourier-mode stability of a surface's designs: in every new build, and added to a file
that was built before the check existed (``braille-sim surface stability``).

Each done design gets: the ON state's lowest frequency per azimuthal mode n = 1..MODES (Hz,
negative when unstable), ``wrinkled`` (a mode unstable at the fabricated state: the plate
wrinkles instead of forming a smooth shell; ``cell.design_space`` excludes it), and, where the
writing path (ON -> OFF, dP = 0) goes asymmetric before its axisymmetric fold, the mode and the
critical field it gives. Adding them to an existing file computes only these (fabrication, the
dP = 0 field path and the check, with the same first-plain-then-careful retries as
``characterize``), so every other number of the file stays as it was.
"""
from dotfe.asymmetric import path_stability
from dotfe.azimuthal import FourierModes
from dotfe.characterize import CAREFUL_FABRICATION, CAREFUL_TRACE
from dotfe.continuation import ContinuationFailure
from dotfe.design import DotDesign
from dotfe.fabrication import NoBump, fabricate
from dotfe.loading import SurfaceInstability, critical_load

MODES = 8
KEYS = ("azimuthal_frequency_on_Hz", "wrinkled", "asymmetric_mode_writing",
        "critical_field_asymmetric_mT")
NOTE = (f"azimuthal_frequency_on_Hz: the ON state's lowest frequency for azimuthal modes n = 1.."
        f"{MODES} (negative: unstable); wrinkled: some n unstable at the fabricated state; "
        "critical_field_asymmetric_mT: where the dP = 0 writing path goes unstable to mode "
        "asymmetric_mode_writing before its axisymmetric fold (null: it does not)")
_TROUBLE = (ContinuationFailure, FloatingPointError, RuntimeError)


def from_characterization(res):
    """The record's stability keys from a ``characterize(..., azimuthal_modes=MODES)`` result."""
    return {"azimuthal_frequency_on_Hz": res.azimuthal_frequency_on_Hz or None,
            "wrinkled": res.wrinkled, "asymmetric_mode_writing": res.asymmetric_mode_writing,
            "critical_field_asymmetric_mT": res.critical_field_asymmetric_mT}


def _twice(fn, *args, careful):
    """fn, and once more carefully where it fails, as ``characterize`` does (not for a plate
    that makes no bump or a surface instability: those are answers, not numerical trouble)."""
    try:
        return fn(*args)
    except (NoBump, SurfaceInstability):
        raise
    except _TROUBLE:
        return fn(*args, **careful)


def stability_keys(point, material, mesh):
    """The stability keys of one design, computed alone (as characterize computes them)."""
    t_mm, lam, d_mm = point
    design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam, diameter=d_mm * 1e-3)
    try:
        fab = _twice(fabricate, design, material, mesh, careful=CAREFUL_FABRICATION)
        fm = FourierModes(fab.model)
        freqs = [round(fm.lowest_frequency(fab.u_on, n), 2) for n in range(1, MODES + 1)]
        snap = _twice(critical_load, fab, fab.u_on, "field", careful=CAREFUL_TRACE)
        ps = path_stability(fab, snap, "field", 0.0, tuple(range(1, MODES + 1)), fm)
    except (ValueError, ArithmeticError, RuntimeError) as err:
        return {"stability_failure": str(err)}
    return {"azimuthal_frequency_on_Hz": freqs, "wrinkled": any(f < 0 for f in freqs),
            "asymmetric_mode_writing": ps.mode,
            "critical_field_asymmetric_mT": None if ps.load is None else round(abs(ps.load) * 1e3, 4)}


def _job(point, material, mesh):
    return point, stability_keys(point, material, mesh)


def add_stability(path, material, mesh, workers=1, progress=None):
    """Add the stability keys to every done design of the surface file that lacks them;
    the file is rewritten atomically after each. Returns the number of designs checked."""
    from dotfe.surface_file import design_key, read_surface, write_surface
    from dotfe.surface_build import Engine
    say = progress or (lambda text: None)
    payload = read_surface(path)
    index = {design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]): r
             for r in payload["designs"]}
    todo = [(r["thickness_mm"], r["prestretch"], r["diameter_mm"]) for r in payload["designs"]
            if r["status"] == "done" and "wrinkled" not in r and "stability_failure" not in r]
    say(f"{path}: {len(todo)} designs to check against azimuthal modes n = 1..{MODES}")
    if NOTE not in payload["notes"]:
        payload["notes"].append(NOTE)
    engine = Engine(workers)
    try:
        for k, (point, keys) in enumerate(engine.run(_job, [(p, material, mesh) for p in todo]), 1):
            index[design_key(*point)].update(keys)
            write_surface(path, payload)
            verdict = keys.get("stability_failure") or (
                "WRINKLED" if keys["wrinkled"] else "smooth") + (
                f", asymmetric n = {keys['asymmetric_mode_writing']} at "
                f"{keys['critical_field_asymmetric_mT']:.1f} mT"
                if keys.get("asymmetric_mode_writing") else "")
            say(f"  [{k}/{len(todo)}] t = {point[0]:g} mm, lambda = {point[1]:g}: {verdict}")
    finally:
        engine.close()
    return len(todo)
