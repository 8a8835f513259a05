"""Views of one dot's ``Characterization`` (what ``braille-sim dot`` prints): the text report,
the JSON summary with units in its keys, and a PNG of the curves (matplotlib, imported lazily)."""
from pathlib import Path

from dotfe.design import (HEIGHT_RANGE_MM, MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN,
                          VALIDATED_QUADRANT_DEPARTURE, within_3d_validation)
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
            "asymmetric_mode_reading", "blocking_force_asymmetric_mN",
            "quadrant_departure_over_thickness")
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
    wall = sum(r.seconds.values()) if r.wall_seconds is None else r.wall_seconds
    lines.append(f"  converged: {'yes' if r.converged else 'NO'}   (time {wall:.1f} s)")
    lines += [f"  failure: {f}" for f in r.failures]
    return "\n".join(lines)


def _azimuthal_lines(r):
    if not r.azimuthal_modes or not r.azimuthal_frequency_on_Hz:
        return []
    freqs = ", ".join(f"{n}: {f / 1e3:.2f}" for n, f in enumerate(r.azimuthal_frequency_on_Hz, 1))
    lines = [f"  ON state, lowest frequency per azimuthal mode n (kHz; < 0 unstable): {freqs}",
             "  " + ("WRINKLED: a mode n >= 1 is unstable at the fabricated state" if r.wrinkled
                     else "smooth shell: stable against n = 1.."
                     f"{r.azimuthal_modes} (OFF is its mirror)"
                     + (" but for the concave face (below)" if r.surface_modes_on else ""))]
    for path, mode, value, axi in (
            ("writing", r.asymmetric_mode_writing, r.critical_field_asymmetric_mT,
             r.critical_field_mT),
            ("suction", r.asymmetric_mode_pressure, r.critical_pressure_asymmetric_kPa,
             r.critical_pressure_kPa),
            ("reading", r.asymmetric_mode_reading, r.blocking_force_asymmetric_mN,
             r.blocking_force_mN)):
        name, unit = _PATH_UNITS[path]
        if mode is None:
            lines.append(f"  {name}: axisymmetric up to its fold (no n = 1..{r.azimuthal_modes}"
                         " goes unstable first)")
        else:
            drop = f", {100 * (1 - value / axi):.1f} % below the axisymmetric" if axi else ""
            lines.append(f"  {name}: ASYMMETRIC, mode n = {mode} goes unstable at {value:.1f} "
                         f"{unit}{drop} value (which is then an upper bound)"
                         + (BEHIND_FACE if _behind_face(r, path, mode) else ""))
    return lines + _quadrant_lines(r) + _surface_lines(r)


# measured at (0.325, 0.2): issue 16's note of 2026-12-22 and ``dotfe.asymmetric._Scan``
BEHIND_FACE = ("; it crossed behind a mode of the concave face in the same n, and such a "
               "crossing moves with the mesh (up to 39 % at t = 0.325 mm, lambda = 0.2)")


def _behind_face(r, path, mode):
    """Whether the dP = 0 onset of mode n on ``path`` came past a face mode of the same n (one
    of the ON state's, or the path's earliest)."""
    if mode in (r.surface_modes_on or ()):
        return True
    return any(o["path"] == path and o["pressure_kPa"] == 0 and o["mode"] == mode
               for o in r.surface_onsets)


def _quadrant_lines(r):
    """The quadrant remanence's n = 4 departure at the threshold (``dotfe.quadrant``), and
    whether it lies where the 3-D model confirmed the thresholds (``dotfe.design``)."""
    x = r.quadrant_departure_over_thickness
    if x is None:
        return []
    verdict = ("inside the range the 3-D model confirmed" if within_3d_validation(x) else
               "PAST the range the 3-D model confirmed: B_c is an upper bound only")
    return [f"  quadrant remanence: n = 4 departure at 0.99 B_c {x:.3f} t (first order; the "
            "axisymmetric model carries the radial equivalent, which leaves it out), "
            f"{verdict} (up to {VALIDATED_QUADRANT_DEPARTURE:g} t: the 3-D B_c lay 3.1-9.4 % "
            "below the effective one there, 39 % below at 1.5 t)"]


_PATH_UNITS = {"writing": ("writing ON->OFF", "mT"), "suction": ("suction", "kPa"),
               "reading": ("reading (indenter)", "mN")}


def _surface_lines(r):
    """The modes confined to the concave face near the pole (dP = 0 paths), which the frequency
    check does not see: reported, not taken as thresholds (their wavelength is the mesh's)."""
    lines = []
    if r.surface_modes_on:
        lines.append(f"  concave face near the pole: UNSTABLE at the ON state in n = "
                     f"{', '.join(map(str, r.surface_modes_on))} (a mode confined to the face)")
    for o in r.surface_onsets:
        lo, hi = o["load"]
        if o["pressure_kPa"] != 0 or (hi == 0 and o["mode"] in (r.surface_modes_on or ())):
            continue                # dP = 0 only; a face mode of the ON state said once above
        name, unit = _PATH_UNITS[o["path"]]
        where = "from its start" if hi == 0 else f"between {lo:.1f} and {hi:.1f} {unit}"
        lines.append(f"  {name}: a mode n = {o['mode']} confined to the concave face near the "
                     f"pole goes unstable {where} (mesh-dependent: reported, not a threshold)")
    return lines


def _near(xs, ys, value, upto=None):
    """(x, y) of the path point whose y is nearest ``value`` (up to index ``upto``)."""
    ys = list(ys[:upto]) if upto else list(ys)
    k = min(range(len(ys)), key=lambda j: abs(ys[j] - value))
    return xs[k], ys[k]


def _fold_marks(r, step, xs, ys):
    """(x, y, kind) of each fold of ``step`` ("field" or "indentation") on its traced path:
    the global fold at the path's peak load, a local one where the path first reaches its
    load."""
    if not len(ys):
        return []
    peak = max(range(len(ys)), key=lambda j: ys[j])
    marks = []
    for f in r.folds:
        if f["step"] != step:
            continue
        if f["kind"] == "global":
            marks.append((xs[peak], ys[peak], "global"))
        else:
            marks.append((*_near(xs, ys, f["load"] * 1e3, peak + 1), f["kind"]))
    return marks


def _with_zero(pressures, values, at_zero):
    """(dP list, value list) of a sweep with its dP = 0 value in place, sorted by dP; a
    level that failed (None) is left out."""
    pts = {p: v for p, v in zip(pressures, values) if v is not None}
    if at_zero is not None:
        pts.setdefault(0.0, at_zero)
    keys = sorted(pts)
    return keys, [pts[p] for p in keys]


def dot_figure_values(r):
    """What the dot figure draws besides the curves: its panels' titles and axis labels, the
    folds on the writing and reading paths (x, y, kind), the braille limits, the asymmetric
    onsets at dP = 0 and, with a sweep, the swept values and their onsets."""
    lo, hi = HEIGHT_RANGE_MM
    v = {"panels": ["fabricated mid-surface", "writing: ON to OFF at dP = 0",
                    "reading at dP = 0"],
         "xlabel": ["r (mm)", "pole height, mid-surface (mm)", "indenter travel (mm)"],
         "height_range_mm": (lo, hi), "height_top_mm": r.height_top_mm,
         "writing_folds": _fold_marks(r, "field", r.field_path_pole_mm, r.field_path_field_mT),
         "reading_folds": _fold_marks(r, "indentation", r.indentation_travel_mm,
                                      r.indentation_force_mN),
         "field_limit_mT": MAX_CRITICAL_FIELD_MT, "force_limit_mN": MIN_BLOCKING_FORCE_MN,
         "writing_onset_mT": r.critical_field_asymmetric_mT,
         "reading_onset_mN": r.blocking_force_asymmetric_mN, "sweep": None}
    if r.field_sweep_pressure_kPa or r.force_sweep_pressure_kPa:
        onsets = {p: [(o["pressure_kPa"], o["load"]) for o in r.asymmetric_onsets
                      if o["path"] == p and o["mode"] and o["load"] is not None]
                  for p in ("writing", "reading")}
        v["sweep"] = {"field": _with_zero(r.field_sweep_pressure_kPa,
                                          r.field_sweep_critical_field_mT, r.critical_field_mT),
                      "force": _with_zero(r.force_sweep_pressure_kPa,
                                          r.force_sweep_blocking_force_mN, r.blocking_force_mN),
                      "onsets": onsets, "critical_pressure_kPa": r.critical_pressure_kPa}
        v["panels"] += ["B_c ON to OFF against dP (sweep)", "blocking force against dP (sweep)"]
        v["xlabel"] += ["dP (kPa)", "dP (kPa)"]
    return v


def _mark_folds(ax, marks, unit):
    for x, y, kind in marks:
        ax.plot(x, y, "o" if kind == "global" else "s", mfc="none", ms=8,
                color="tab:red" if kind == "global" else "tab:purple",
                label=f"{'fold (the snap)' if kind == 'global' else 'local fold'} "
                      f"{y:.1f} {unit}")


def _sweep_panels(ax_b, ax_f, v):
    s = v["sweep"]
    ax_b.plot(*s["field"], "o-", ms=3, label="axisymmetric fold")
    ax_f.plot(*s["force"], "o-", ms=3, label="axisymmetric fold")
    for ax, key in ((ax_b, "writing"), (ax_f, "reading")):
        if s["onsets"][key]:
            ax.plot(*zip(*s["onsets"][key]), "x", color="tab:orange", ms=7,
                    label="first asymmetric onset")
    ax_b.axhline(v["field_limit_mT"], color="k", ls="--", lw=0.8,
                 label=f"braille limit {v['field_limit_mT']:g} mT")
    ax_f.axhline(v["force_limit_mN"], color="k", ls="--", lw=0.8,
                 label=f"braille limit {v['force_limit_mN']:g} mN")
    if s["critical_pressure_kPa"]:
        for sign in (-1, 1):
            ax_b.axvline(sign * s["critical_pressure_kPa"], color="0.5", lw=0.8)
        ax_f.axvline(s["critical_pressure_kPa"], color="0.5", lw=0.8,
                     label=f"P_cr {s['critical_pressure_kPa']:.1f} kPa (pressure alone snaps)")
    ax_b.set(ylabel="B_c (mT)")
    ax_f.set(ylabel="blocking force F (mN)")


def plot_dot(r, directory):
    """Write dot.png into ``directory``: the profile, the writing and reading paths with their
    folds and the braille limits, and with a sweep B_c and F against dP; returns (path, the
    values drawn, ``dot_figure_values``)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    v = dot_figure_values(r)
    fig, ax = plt.subplots(1, len(v["panels"]), figsize=(4.4 * len(v["panels"]), 4.2))
    lo, hi = v["height_range_mm"]
    ax[0].plot(r.profile_r_mm, r.profile_z_mm, label="mid-surface")
    rise = "" if v["height_top_mm"] is None else f"; this dot's {v['height_top_mm']:.3f} mm"
    ax[0].axhspan(lo, hi, color="tab:green", alpha=0.12,
                  label=f"braille height {lo:g}-{hi:g} mm (the top face's pole rise{rise})")
    ax[0].set(ylabel="z (mm)", aspect="equal")
    ax[1].plot(r.field_path_pole_mm, r.field_path_field_mT, label="traced path")
    _mark_folds(ax[1], v["writing_folds"], "mT")
    ax[1].axhline(v["field_limit_mT"], color="k", ls="--", lw=0.8,
                  label=f"braille limit {v['field_limit_mT']:g} mT")
    if v["writing_onset_mT"] is not None:
        ax[1].axhline(v["writing_onset_mT"], color="tab:orange", ls=":",
                      label=f"asymmetric onset {v['writing_onset_mT']:.1f} mT")
    ax[1].set(ylabel="|B| (mT)")
    ax[1].invert_xaxis()                      # the pole falls from ON towards the clamp plane
    ax[2].plot(r.indentation_travel_mm, r.indentation_force_mN, label="traced path")
    _mark_folds(ax[2], v["reading_folds"], "mN")
    ax[2].axhline(v["force_limit_mN"], color="k", ls="--", lw=0.8,
                  label=f"braille limit {v['force_limit_mN']:g} mN")
    if v["reading_onset_mN"] is not None:
        ax[2].axhline(v["reading_onset_mN"], color="tab:orange", ls=":",
                      label=f"asymmetric onset {v['reading_onset_mN']:.1f} mN")
    ax[2].set(ylabel="force (mN)")
    if v["sweep"]:
        _sweep_panels(ax[3], ax[4], v)
    for a, title, xlabel in zip(ax, v["panels"], v["xlabel"]):
        a.set(title=title, xlabel=xlabel)
        a.legend(fontsize=6)
    fig.suptitle(f"t = {r.thickness_mm:g} mm, lambda = {r.prestretch:g}, D = {r.diameter_mm:g} mm")
    fig.tight_layout()
    path = out / "dot.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path, v
