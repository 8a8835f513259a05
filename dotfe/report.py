"""Views of one dot's ``Characterization`` (what ``braille-sim dot`` prints): the text report,
the JSON summary with units in its keys, and a PNG of the curves (matplotlib, imported lazily)."""
from pathlib import Path

from dotfe.design import HEIGHT_RANGE_MM, MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN
from dotfe.stability import CREASE_STRETCH


def dot_summary_json(r):
    """The keys promised by the ``dot`` command's --json, with units in their names."""
    keys = ("thickness_mm", "prestretch", "diameter_mm", "height_mid_mm", "height_top_mm",
            "critical_pressure_kPa", "critical_field_mT", "critical_field_off_to_on_mT",
            "blocking_force_mN", "field_sweep_pressure_kPa", "field_sweep_critical_field_mT",
            "force_sweep_pressure_kPa", "force_sweep_blocking_force_mN",
            "elements_through_thickness", "elements_along_radius", "pole_stretch_min_on",
            "pole_stretch_min_writing", "azimuthal_modes", "azimuthal_frequency_on_Hz",
            "wrinkled", "asymmetric_mode_writing", "critical_field_asymmetric_mT",
            "asymmetric_mode_pressure", "critical_pressure_asymmetric_kPa",
            "asymmetric_mode_reading", "blocking_force_asymmetric_mN")
    out = {k: getattr(r, k) for k in keys}
    out["meets"] = r.constraints()
    out["converged"] = r.converged
    out["failures"] = r.failures
    return out


def _fmt(v, spec=".3f"):
    return "failed" if v is None else format(v, spec)


def dot_report(r):
    c = r.constraints()
    mark = {True: "meets", False: "FAILS", None: "n/a"}
    lo, hi = HEIGHT_RANGE_MM
    lines = [
        f"dot t = {r.thickness_mm:g} mm, lambda = {r.prestretch:g}, D = {r.diameter_mm:g} mm "
        f"(mesh {r.elements_through_thickness} x {r.elements_along_radius} P2 cells)",
        f"  height, top surface (finger)  {_fmt(r.height_top_mm, '.4f'):>10} mm   "
        f"{mark[c['height']]} {lo}-{hi} mm",
        f"  height, mid-surface           {_fmt(r.height_mid_mm, '.4f'):>10} mm",
        f"  critical pressure P_cr        {_fmt(r.critical_pressure_kPa, '.2f'):>10} kPa",
        f"  critical field ON->OFF (dP=0) {_fmt(r.critical_field_mT, '.1f'):>10} mT   "
        f"{mark[c['critical_field']]} <= {MAX_CRITICAL_FIELD_MT:g} mT (axisymmetric: an upper bound)",
        f"  critical field OFF->ON (dP=0) {_fmt(r.critical_field_off_to_on_mT, '.1f'):>10} mT",
        f"  blocking force (dP=0)         {_fmt(r.blocking_force_mN, '.2f'):>10} mN   "
        f"{mark[c['blocking_force']]} >= {MIN_BLOCKING_FORCE_MN:g} mN",
    ]
    for p, b in zip(r.field_sweep_pressure_kPa, r.field_sweep_critical_field_mT):
        lines.append(f"  B_c at dP = {p:8.2f} kPa      {b:10.1f} mT")
    for p, f in zip(r.force_sweep_pressure_kPa, r.force_sweep_blocking_force_mN):
        lines.append(f"  F   at dP = {p:8.2f} kPa      {f:10.2f} mN")
    if r.pole_stretch_min_on is not None:
        worst = min(v for v in (r.pole_stretch_min_on, r.pole_stretch_min_writing) if v is not None)
        note = (f"   below {CREASE_STRETCH:g}: the concave face may crease (not resolved)"
                if worst < CREASE_STRETCH else "")
        lines.append(f"  smallest stretch near the pole  {worst:8.3f}{note}")
    lines += _azimuthal_lines(r)
    lines.append(f"  converged: {'yes' if r.converged else 'NO'}   "
                 f"(time {sum(r.seconds.values()):.1f} s)")
    lines += [f"  failure: {f}" for f in r.failures]
    return "\n".join(lines)


def _azimuthal_lines(r):
    if not r.azimuthal_modes or not r.azimuthal_frequency_on_Hz:
        return []
    freqs = ", ".join(f"{n}: {f / 1e3:.2f}" for n, f in enumerate(r.azimuthal_frequency_on_Hz, 1))
    lines = [f"  ON state, lowest frequency per azimuthal mode n (kHz; < 0 unstable): {freqs}",
             "  " + ("WRINKLED: a mode n >= 1 is unstable at the fabricated state" if r.wrinkled
                     else "smooth shell: stable against n = 1.."
                     f"{r.azimuthal_modes} (OFF is its mirror)")]
    for name, mode, value, unit, axi in (
            ("writing ON->OFF", r.asymmetric_mode_writing, r.critical_field_asymmetric_mT, "mT",
             r.critical_field_mT),
            ("suction", r.asymmetric_mode_pressure, r.critical_pressure_asymmetric_kPa, "kPa",
             r.critical_pressure_kPa),
            ("reading (indenter)", r.asymmetric_mode_reading, r.blocking_force_asymmetric_mN,
             "mN", r.blocking_force_mN)):
        if mode is None:
            lines.append(f"  {name}: axisymmetric up to its fold (no n = 1..{r.azimuthal_modes}"
                         " goes unstable first)")
        else:
            drop = f", {100 * (1 - value / axi):.1f} % below the axisymmetric" if axi else ""
            lines.append(f"  {name}: ASYMMETRIC, mode n = {mode} goes unstable at {value:.1f} "
                         f"{unit}{drop} value (which is then an upper bound)")
    return lines


def plot_dot(r, directory):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    ax[0].plot(r.profile_r_mm, r.profile_z_mm)
    ax[0].set(xlabel="r (mm)", ylabel="z (mm)", title="fabricated mid-surface", aspect="equal")
    ax[1].plot(r.field_path_pole_mm, r.field_path_field_mT)
    ax[1].set(xlabel="pole deflection (mm)", ylabel="|B| (mT)", title="writing: ON to OFF")
    ax[2].plot(r.indentation_travel_mm, r.indentation_force_mN)
    ax[2].set(xlabel="indenter travel (mm)", ylabel="force (mN)", title="reading")
    fig.suptitle(f"t = {r.thickness_mm:g} mm, lambda = {r.prestretch:g}, D = {r.diameter_mm:g} mm")
    fig.tight_layout()
    path = out / "dot.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
