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
from dotfe.characterize import characterize, pressure_level
from dotfe.surface_file import design_key, mirror_levels, read_surface, write_surface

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


ONSET_NOTE = ("*_asymmetric_*, asymmetric_mode_*: the first non-axisymmetric onset (Fourier "
              f"modes n = 1..{MODES}) along each path at every pressure level: writing both ways "
              "(OFF -> ON by the mirror relation), suction (one path, from dP = 0) and reading "
              "(dP >= 0); mode 0 with a null load: none before the axisymmetric fold, which then "
              "is the threshold; load 0: the mode is unstable already at the pressurized state "
              "where the pressure helps the snap (the pressure alone is past the asymmetric "
              "threshold); a mode with a null load: unstable already where the pressure resists "
              "the snap (threshold unknown); mode null: not computed")


def onset_keys(res, fractions):
    """A record's asymmetric-onset keys from a ``characterize(..., azimuthal_modes=MODES)``
    result run at the surface's pressure levels (``fractions`` of its own P_cr): per level the
    mode and load where each path first goes non-axisymmetric (``dotfe.asymmetric.onset``)."""
    pcr = res.critical_pressure_kPa
    found = {(o["path"], o["pressure_kPa"]): o for o in res.asymmetric_onsets}

    def at(path, s):
        level = 0.0 if s == 0 else pressure_level(s, pcr) if pcr else None
        return found.get((path, level), {"mode": None, "load": None})
    writing = [at("writing", s) for s in fractions]
    reading = [at("reading", s) if s >= 0 else {"mode": None, "load": None} for s in fractions]
    mirror = mirror_levels(fractions)
    suction = found.get(("suction", 0.0), {"mode": None, "load": None})
    return {"critical_pressure_asymmetric_kPa": suction["load"],
            "asymmetric_mode_pressure": suction["mode"],
            "critical_field_on_to_off_asymmetric_mT": [o["load"] for o in writing],
            "asymmetric_mode_on_to_off": [o["mode"] for o in writing],
            "critical_field_off_to_on_asymmetric_mT": [writing[j]["load"] for j in mirror],
            "asymmetric_mode_off_to_on": [writing[j]["mode"] for j in mirror],
            "blocking_force_asymmetric_mN": [o["load"] for o in reading],
            "asymmetric_mode_reading": [o["mode"] for o in reading]}


def has_onsets(record):
    """Whether a surface record carries the asymmetric onsets at every level."""
    return "critical_field_on_to_off_asymmetric_mT" in record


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


def _onset_job(point, material, mesh, fractions):
    """One design characterized again with the checks at every level: its onset keys, and the
    axisymmetric thresholds it found (to compare with the file's: the FE is deterministic)."""
    t_mm, lam, d_mm = point
    design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam, diameter=d_mm * 1e-3)
    res = characterize(design, material, mesh, sweep_fractions=fractions, azimuthal_modes=MODES)
    keys = onset_keys(res, fractions)
    failed = [f for f in res.failures if f.startswith("azimuthal")]
    if failed:
        keys["onset_failures"] = failed
    return point, keys, (res.critical_pressure_kPa, res.critical_field_mT)


def add_onsets(path, material, mesh, workers=1, progress=None, near=None):
    """Add the asymmetric onsets at every pressure level (``onset_keys``) to every done design
    of surface file ``path`` that lacks them, nearest to ``near`` (thickness_mm, prestretch)
    first; the file is rewritten atomically after each. A design whose fresh axisymmetric P_cr
    or B_c differs from the file's is refused (the file and the code disagree). Returns the
    number of designs upgraded."""
    say = progress or (lambda text: None)
    payload = read_surface(path)
    fractions = payload["grid"]["pressure_fraction"]
    index = {design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]): r
             for r in payload["designs"]}
    todo = [(r["thickness_mm"], r["prestretch"], r["diameter_mm"]) for r in payload["designs"]
            if r["status"] == "done" and not has_onsets(r)]
    if near is not None:
        todo.sort(key=lambda p: (abs(p[0] - near[0]) / 0.025 + abs(p[1] - near[1]) / 0.025,
                                 -p[0]))
    say(f"{path}: {len(todo)} designs to check for asymmetric onsets at every pressure level")
    if ONSET_NOTE not in payload["notes"]:
        payload["notes"].append(ONSET_NOTE)
    engine = Engine(workers)
    try:
        jobs = [(p, material, mesh, fractions) for p in todo]
        for k, (point, keys, axisymmetric) in enumerate(engine.run(_onset_job, jobs), 1):
            record = index[design_key(*point)]
            if axisymmetric != (record["critical_pressure_kPa"],
                                record["critical_field_on_to_off_mT"][len(fractions) // 2]):
                keys = {"onset_failures": [f"the fresh run's P_cr and B_c {axisymmetric} are "
                                           "not the file's: not upgraded"]}
            record.update(keys)
            write_surface(path, payload)
            say(f"  [{k}/{len(todo)}] t = {point[0]:g} mm, lambda = {point[1]:g}: "
                + _onset_summary(keys))
    finally:
        engine.close()
    return len(todo)


def _onset_summary(keys):
    if "critical_field_on_to_off_asymmetric_mT" not in keys:
        return "FAILED " + "; ".join(keys["onset_failures"])
    b = keys["critical_field_on_to_off_asymmetric_mT"]
    p = keys["critical_pressure_asymmetric_kPa"]
    return ("writing ON->OFF onsets (mT) " + ", ".join("-" if v is None else f"{v:.0f}" for v in b)
            + "; suction " + ("none before P_cr" if p is None else f"{p:.1f} kPa"))
