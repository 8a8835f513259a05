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
from dotfe.asymmetric import on_state_frequencies, path_stability, wrinkled
from dotfe.azimuthal import FourierModes
from dotfe.design import DotDesign
from dotfe.engine import Engine
from dotfe.fabrication import fabricate
from dotfe.loading import critical_load
from dotfe.retry import CAREFUL_FABRICATION, CAREFUL_TRACE, StepFailed, run_step
from dotfe.surface_file import design_key, read_surface, write_surface

MODES = 8
NOTE = (f"azimuthal_frequency_on_Hz: the ON state's lowest frequency for azimuthal modes n = 1.."
        f"{MODES} (negative: unstable); wrinkled: some n unstable at the fabricated state; "
        "critical_field_asymmetric_mT: where the dP = 0 writing path goes unstable to mode "
        "asymmetric_mode_writing before its axisymmetric fold (null: it does not)")


def record_keys(frequencies, writing_mode, writing_field_mT):
    """A record's stability keys, the one place they are named: the ON state's lowest frequency
    per azimuthal mode (None: not computed) and whether the plate wrinkled by that rule
    (``asymmetric.wrinkled``), and the mode and critical field (mT) where the dP = 0 writing
    path goes asymmetric (None: it does not, or it was not checked)."""
    return {"azimuthal_frequency_on_Hz": frequencies or None,
            "wrinkled": wrinkled(frequencies) if frequencies else None,
            "asymmetric_mode_writing": writing_mode,
            "critical_field_asymmetric_mT": writing_field_mT}


def from_characterization(res):
    """The record's stability keys from a ``characterize(..., azimuthal_modes=MODES)`` result."""
    return record_keys(res.azimuthal_frequency_on_Hz, res.asymmetric_mode_writing,
                       res.critical_field_asymmetric_mT)


def _careful(fn, *args, careful):
    """fn, retried as ``characterize`` retries a step (``dotfe.retry``); where it fails for
    good, the last attempt's own exception."""
    try:
        return run_step(fn, *args, careful=careful)[0]
    except StepFailed as failed:
        raise failed.error from None


def stability_keys(point, material, mesh):
    """The stability keys of one design, computed alone (as characterize computes them)."""
    t_mm, lam, d_mm = point
    design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam, diameter=d_mm * 1e-3)
    modes = range(1, MODES + 1)
    try:
        fab = _careful(fabricate, design, material, mesh, careful=CAREFUL_FABRICATION)
        fm = FourierModes(fab.model)
        freqs = on_state_frequencies(fm, fab.u_on, modes)
        snap = _careful(critical_load, fab, fab.u_on, "field", careful=CAREFUL_TRACE)
        ps = path_stability(fab, snap, "field", 0.0, tuple(modes), fm)
    except (ValueError, ArithmeticError, RuntimeError) as err:
        return {"stability_failure": str(err)}
    return record_keys(freqs, ps.mode,
                       None if ps.load is None else round(abs(ps.load) * 1e3, 4))


def _job(point, material, mesh):
    return point, stability_keys(point, material, mesh)


def add_stability(path, material, mesh, workers=1, progress=None):
    """Add the stability keys to every done design of the surface file that lacks them;
    the file is rewritten atomically after each. Returns the number of designs checked."""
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
