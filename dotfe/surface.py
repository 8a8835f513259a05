"""Reading a response surface: what ``cell`` knows about a dot, without the FE solver.

    surface = ResponseSurface.load()             # the shipped surface, verified
    dot = surface.dot(thickness_mm=0.2, prestretch=0.15)
    dot.critical_field(-20e3, "on_to_off")        # T, at dP = -20 kPa (SI inside)

Between grid points the values are multilinear in (D, t, lambda). Pressure dependence is stored
at fixed fractions s = dP / P_cr of each design's own critical pressure, so the curves of
neighbouring designs are blended at equal s and mapped back to dP with the blended P_cr. Two
exact end points join the table: the ON -> OFF critical field is zero at dP = -P_cr (suction
alone snaps the bump) and the OFF -> ON one at dP = +P_cr. Asking outside the grid, or next to a
design whose FE failed, raises ``SurfaceRangeError`` naming the reason.
"""
from dataclasses import dataclass
from importlib import resources
from itertools import product
from pathlib import Path

import numpy as np

from dotfe.design import DIRECTIONS, on_to_off_pressure
from dotfe.surface_file import SurfaceGrid, checksum, design_key, read_surface

DEFAULT_SURFACE_NAME = "default_surface.json"
CURVE_POINTS = 41


class SurfaceRangeError(ValueError):
    """A query the surface cannot answer: outside its grid or next to a failed design."""


def default_surface_path():
    return Path(str(resources.files("dotfe") / "data" / DEFAULT_SURFACE_NAME))


def _bracket(axis, value, name):
    """[(index, weight)] of the grid points around ``value`` on one axis."""
    axis = np.asarray(axis)
    if len(axis) == 1 or np.isclose(value, axis).any():
        hits = np.nonzero(np.isclose(value, axis, rtol=0, atol=1e-9))[0]
        if len(hits):
            return [(int(hits[0]), 1.0)]
    if not axis[0] <= value <= axis[-1]:
        raise SurfaceRangeError(f"{name} = {value:g} is outside the surface's grid "
                                f"[{axis[0]:g}, {axis[-1]:g}]")
    j = int(np.searchsorted(axis, value)) - 1
    w = (value - axis[j]) / (axis[j + 1] - axis[j])
    return [(j, 1.0 - w), (j + 1, w)]


class ResponseSurface:
    """A verified surface file and interpolation over it."""

    def __init__(self, payload, path=None):
        self.payload, self.path = payload, path
        self.grid = SurfaceGrid.from_dict(payload["grid"])
        self.fractions = np.array(self.grid.pressure_fraction)
        self._records = {design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]): r
                         for r in payload["designs"]}

    @classmethod
    def load(cls, path=None):
        path = default_surface_path() if path is None else Path(path)
        return cls(read_surface(path), path)

    @property
    def checksum(self):
        """The sha256 of the payload (what the file carries; the device build cache's key)."""
        if getattr(self, "_checksum", None) is None:
            self._checksum = checksum(self.payload)
        return self._checksum

    @property
    def records(self):
        return list(self.payload["designs"])

    def record(self, thickness_mm, prestretch, diameter_mm=None):
        d = self.grid.diameter_mm[0] if diameter_mm is None else diameter_mm
        key = design_key(thickness_mm, prestretch, d)
        if key not in self._records:
            raise SurfaceRangeError(f"(t, lambda, D) = {key} is not a grid point of the surface")
        return self._records[key]

    def dot(self, thickness_mm, prestretch, diameter_mm=None):
        """The interpolated response of a design inside the grid."""
        d = self.grid.diameter_mm[0] if diameter_mm is None else diameter_mm
        axes = [_bracket(self.grid.diameter_mm, d, "diameter_mm"),
                _bracket(self.grid.thickness_mm, thickness_mm, "thickness_mm"),
                _bracket(self.grid.prestretch, prestretch, "prestretch")]
        corners = []
        for (i_d, w_d), (i_t, w_t), (i_l, w_l) in product(*axes):
            w = w_d * w_t * w_l
            if w == 0.0:
                continue
            rec = self._records[design_key(self.grid.thickness_mm[i_t],
                                           self.grid.prestretch[i_l], self.grid.diameter_mm[i_d])]
            if rec["status"] != "done":
                why = "; ".join(rec.get("failures", [])[:1]) or "not computed yet"
                raise SurfaceRangeError(
                    f"(t, lambda) = ({thickness_mm:g} mm, {prestretch:g}) needs the design "
                    f"t = {rec['thickness_mm']:g} mm, lambda = {rec['prestretch']:g}, which is "
                    f"{rec['status']} ({why})")
            corners.append((w, rec))
        return DotResponse.blend(corners, self.fractions, (thickness_mm, prestretch, d))

    def summary(self):
        recs = self.records
        count = {s: sum(r["status"] == s for r in recs) for s in ("done", "failed", "missing")}
        return {"path": str(self.path), "made_by": self.payload["made_by"],
                "grid": self.payload["grid"], "designs": count,
                "material": self.payload["material"], "mesh": self.payload["mesh"],
                "units": self.payload["units"], "notes": self.payload["notes"]}

    def describe(self):
        s = self.summary()
        g, c = s["grid"], s["designs"]
        lines = [f"response surface {s['path']}",
                 f"  made by braille-sim {s['made_by']['version']}: {s['made_by']['command']}",
                 f"  grid: t = {_span(g['thickness_mm'])} mm, lambda = {_span(g['prestretch'])}, "
                 f"D = {_span(g['diameter_mm'])} mm; dP at {g['pressure_levels']} levels, "
                 f"s = dP/P_cr in {g['pressure_fraction']}",
                 f"  designs: {c['done']} done, {c['failed']} failed, {c['missing']} missing",
                 f"  material: {_kv(s['material'])}", f"  mesh: {_kv(s['mesh'])}"]
        failed = [r for r in self.records if r["status"] == "failed"]
        if failed:
            lines.append("  failed designs (t mm, lambda: first reason):")
            lines += [f"    {r['thickness_mm']:g}, {r['prestretch']:g}: "
                      f"{(r.get('failures') or ['?'])[0][:110]}" for r in failed]
        lines += _stability_lines(self.records)
        lines += _onset_lines(self.records)
        lines += [f"  note: {n}" for n in s["notes"]]
        return "\n".join(lines)


def _stability_lines(records):
    """The Fourier-mode check of the done designs: wrinkled ones, asymmetric writing fields."""
    done = [r for r in records if r["status"] == "done" and "wrinkled" in r]
    if not done:
        return []
    name = lambda r: f"{r['thickness_mm']:g}, {r['prestretch']:g}"          # noqa: E731
    lines = [f"  wrinkled (an azimuthal mode unstable at fabrication): "
             + (", ".join(f"({name(r)})" for r in done if r["wrinkled"]) or "none")]
    asym = [r for r in done if r.get("critical_field_asymmetric_mT") is not None]
    if asym:
        lines.append("  writing goes asymmetric first (t mm, lambda: B_c axisymmetric -> "
                     "asymmetric mT, mode n):")
        lines += [f"    {name(r)}: {r['critical_field_on_to_off_mT'][len(r['critical_field_on_to_off_mT']) // 2]:.1f}"
                  f" -> {r['critical_field_asymmetric_mT']:.1f}, n = {r['asymmetric_mode_writing']}"
                  for r in asym]
    return lines


def _onset_lines(records):
    """The effective thresholds of the designs whose onsets at every level are recorded."""
    done = [r for r in records if r["status"] == "done"]
    have = [r for r in done if "critical_field_on_to_off_asymmetric_mT" in r]
    if not done:
        return []
    lines = [f"  asymmetric onsets at every pressure level: {len(have)} of {len(done)} done designs"
             + ("" if len(have) == len(done) else
                " (the rest are refused where effective thresholds are asked for; `braille-sim "
                "surface stability FILE` adds them)")]
    if have:
        lines.append("  effective thresholds (t mm, lambda: P_cr -> effective; B_c ON->OFF and F "
                     "per level, * where an asymmetric onset binds, ? not computed):")
    for r in have:
        def level(axi, mode, onset):
            if mode is None or axi is None or (mode and onset is None):
                return "?"
            return f"{axi:.0f}" if mode == 0 else f"{min(axi, onset):.0f}*"
        b = [level(*v) for v in zip(r["critical_field_on_to_off_mT"], r["asymmetric_mode_on_to_off"],
                                    r["critical_field_on_to_off_asymmetric_mT"])]
        f = [level(*v) for s, *v in zip(r["blocking_force_mN"], r["blocking_force_mN"],
                                        r["asymmetric_mode_reading"],
                                        r["blocking_force_asymmetric_mN"]) if s is not None]
        pcr, mode = r["critical_pressure_kPa"], r["asymmetric_mode_pressure"]
        eff = "?" if mode is None else f"{pcr:.1f}" if mode == 0 else \
            f"{min(pcr, r['critical_pressure_asymmetric_kPa']):.1f}* (n = {mode})"
        lines.append(f"    {r['thickness_mm']:g}, {r['prestretch']:g}: P_cr {pcr:.1f} -> {eff} kPa; "
                     f"B_c {', '.join(b)} mT; F {', '.join(f)} mN")
    return lines


def _span(xs):
    if len(xs) > 2 and np.allclose(np.diff(xs), xs[1] - xs[0]):
        return f"{xs[0]:g} to {xs[-1]:g} by {xs[1] - xs[0]:g}"
    return ", ".join(f"{x:g}" for x in xs)


def _kv(mapping):
    return ", ".join(f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}"
                     for k, v in mapping.items())


def _array(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


@dataclass(frozen=True)
class DotResponse:
    """One design's thresholds and curves, SI inside (m, Pa, T, N)."""
    design: tuple                 # (thickness_mm, prestretch, diameter_mm) asked for
    height_mid: float
    height: float                 # top-surface pole rise: what a finger feels
    critical_pressure: float
    fractions: np.ndarray         # dP / P_cr of the tables
    height_table: np.ndarray      # m
    field_tables: dict            # direction -> T
    force_table: np.ndarray       # N (NaN at dP < 0)
    indentation_travel: np.ndarray  # m
    indentation_force: np.ndarray   # N
    swept_volume: float = None      # m^3 of air a snap ON -> OFF moves
    natural_frequency: float = None  # Hz at the reference density (1000 kg/m^3)
    path_travel: np.ndarray = None  # ON -> OFF equilibrium path at dP = 0: pole travel / h_mid
    path_field: np.ndarray = None   # ... and the field holding it there / B_c(dP = 0)
    # the effective thresholds: the lower of the axisymmetric fold and the first asymmetric
    # onset (None: the surface has no onsets at every level; NaN where a check failed)
    effective_field_tables: dict = None      # direction -> T
    effective_force_table: np.ndarray = None  # N (NaN at dP < 0)
    critical_pressure_effective: float = None  # Pa, the suction that snaps the bump alone

    @property
    def has_onsets(self):
        return self.effective_field_tables is not None

    @classmethod
    def blend(cls, corners, fractions, design):
        def mix(fn):
            return sum(w * fn(r) for w, r in corners)
        travel, force = _blend_indentation(corners)
        x, b = _blend_field_path(corners)
        optional = {}
        if all(r.get("natural_frequency_Hz") for _, r in corners):
            optional = dict(swept_volume=mix(lambda r: r["swept_volume_mm3"]) * 1e-9,
                            natural_frequency=mix(lambda r: r["natural_frequency_Hz"]))
        return cls(design=design, path_travel=x, path_field=b, **optional,
                   height_mid=mix(lambda r: r["height_mid_mm"]) * 1e-3,
                   height=mix(lambda r: r["height_top_mm"]) * 1e-3,
                   critical_pressure=mix(lambda r: r["critical_pressure_kPa"]) * 1e3,
                   fractions=fractions,
                   height_table=mix(lambda r: _array(r["height_top_vs_pressure_mm"])) * 1e-3,
                   field_tables={d: mix(lambda r: _array(r[f"critical_field_{d}_mT"])) * 1e-3
                                 for d in DIRECTIONS},
                   force_table=mix(lambda r: _array(r["blocking_force_mN"])) * 1e-3,
                   indentation_travel=travel, indentation_force=force,
                   **_effective(corners, mix))

    def _fraction(self, pressure):
        return float(pressure) / self.critical_pressure

    def _effective(self, what):
        if not self.has_onsets:
            raise SurfaceRangeError(
                f"{what} of {self.design}: the surface has no asymmetric onsets at every "
                "pressure level (made before they were recorded); add them with "
                "`braille-sim surface stability FILE`, or ask for the axisymmetric threshold")

    def critical_field(self, pressure=0.0, direction="on_to_off", threshold="effective"):
        """|B_c| (T) that snaps the dot in ``direction`` at chamber pressure difference dP (Pa);
        0 where the pressure alone snaps it. ``threshold``: "effective" (the lower of the
        axisymmetric fold and the first asymmetric onset: what the device is judged on) or
        "axisymmetric" (the fold alone, an upper bound where an onset comes first)."""
        _check_threshold(threshold)
        # +1 ON -> OFF, -1 OFF -> ON: the mirror dP -> -dP (the pressure that helps this snap)
        sign = on_to_off_pressure(direction, 1.0)
        s = self._fraction(pressure)
        if sign * s <= -1.0:
            return 0.0
        if threshold == "effective":
            self._effective("critical field")
        tables = self.field_tables if threshold == "axisymmetric" else self.effective_field_tables
        xs, ys = self.fractions, tables[direction]
        end = -sign                                          # B_c = 0 at dP = -/+ P_cr
        xs, ys = (np.r_[end, xs], np.r_[0.0, ys]) if sign > 0 else (np.r_[xs, end], np.r_[ys, 0.0])
        return self._lookup(xs, ys, s, "critical field")

    def blocking_force(self, pressure=0.0, threshold="effective"):
        """F (N) that presses the ON dot flat, or first tips it into an asymmetric mode
        (``threshold`` as for ``critical_field``), at read pressure dP (Pa) in [0, 0.9 P_cr]."""
        _check_threshold(threshold)
        if threshold == "effective":
            self._effective("blocking force")
        table = self.force_table if threshold == "axisymmetric" else self.effective_force_table
        s = self._fraction(pressure)
        keep = self.fractions >= 0
        return self._lookup(self.fractions[keep], table[keep], s, "blocking force")

    def suction_threshold(self, threshold="effective"):
        """The suction (Pa, positive) that snaps the bump alone: P_cr, or the asymmetric onset
        where it comes first."""
        _check_threshold(threshold)
        if threshold == "axisymmetric":
            return self.critical_pressure
        self._effective("critical pressure")
        return self.critical_pressure_effective

    def binding(self, effective, axisymmetric):
        """Which threshold binds: "asymmetric" where the effective value lies below the fold."""
        return "asymmetric" if effective < axisymmetric * (1 - 1e-9) else "axisymmetric"

    def _lookup(self, xs, ys, s, what):
        if not xs[0] - 1e-9 <= s <= xs[-1] + 1e-9:
            raise SurfaceRangeError(
                f"{what} at dP = {s * self.critical_pressure / 1e3:.1f} kPa: outside the "
                f"surface's pressure range [{xs[0]:g}, {xs[-1]:g}] x P_cr "
                f"(P_cr = {self.critical_pressure / 1e3:.1f} kPa)")
        j = int(np.clip(np.searchsorted(xs, s) - 1, 0, len(xs) - 2))
        y0, y1 = ys[j], ys[j + 1]
        w = float(np.clip((s - xs[j]) / (xs[j + 1] - xs[j]), 0.0, 1.0))
        # on a level itself only that level counts (its neighbour may be a failed one)
        value = y0 if w == 0.0 else y1 if w == 1.0 else (1 - w) * y0 + w * y1
        if not np.isfinite(value):
            raise SurfaceRangeError(f"{what} at dP/P_cr = {s:.2f}: the FE did not compute it "
                                    f"for a design next to {self.design}")
        return float(value)


THRESHOLDS = ("effective", "axisymmetric")


def _check_threshold(threshold):
    if threshold not in THRESHOLDS:
        raise ValueError(f"threshold must be one of {THRESHOLDS}, got {threshold!r}")


def _lower(axisymmetric, modes, onsets):
    """Per level: the fold where no onset came first (mode 0), the onset where one did, NaN
    where the check was not made (mode None)."""
    out = []
    for value, mode, load in zip(axisymmetric, modes, onsets):
        if mode is None or value is None or (mode and load is None):
            out.append(None)            # not computed, or the state itself unstable there
        else:
            out.append(value if mode == 0 else min(value, load))
    return _array(out)


def _effective(corners, mix):
    """The blended effective thresholds of the corners (each corner's lower of fold and onset,
    then blended), or {} where a corner has no onsets at every level."""
    if not all("critical_field_on_to_off_asymmetric_mT" in r for _, r in corners):
        return {}

    def suction(r):
        mode = r["asymmetric_mode_pressure"]
        if mode is None:
            return np.nan
        pcr = r["critical_pressure_kPa"]
        return pcr if mode == 0 else min(pcr, r["critical_pressure_asymmetric_kPa"])
    return dict(
        effective_field_tables={d: mix(lambda r: _lower(r[f"critical_field_{d}_mT"],
                                                        r[f"asymmetric_mode_{d}"],
                                                        r[f"critical_field_{d}_asymmetric_mT"]))
                                * 1e-3 for d in DIRECTIONS},
        effective_force_table=mix(lambda r: _lower(r["blocking_force_mN"],
                                                   r["asymmetric_mode_reading"],
                                                   r["blocking_force_asymmetric_mN"])) * 1e-3,
        critical_pressure_effective=mix(suction) * 1e3)


def _blend_field_path(corners):
    """The ON -> OFF field path, blended at equal pole travel / h_mid, field / B_c(dP = 0)."""
    curves = []
    for w, r in corners:
        pole = np.asarray(r.get("field_path_pole_mm") or [np.nan])
        if not np.isfinite(pole).all() or len(pole) < 3:
            return None, None                         # a surface made before paths were kept
        field = np.asarray(r["field_path_field_mT"])
        b_c = r["critical_field_on_to_off_mT"][len(r["critical_field_on_to_off_mT"]) // 2]
        x = np.maximum.accumulate((pole[0] - pole) / pole[0])
        curves.append((w, x, field / b_c))
    x = np.linspace(0.0, min(c[1][-1] for c in curves), CURVE_POINTS)
    return x, sum(w * np.interp(x, xc, bc) for w, xc, bc in curves)


def _blend_indentation(corners):
    """The force-indentation curve, blended at equal travel / height (travel in m, force N)."""
    curves = []
    for w, r in corners:
        x = np.asarray(r["indentation_travel_mm"]) / r["height_top_mm"]
        curves.append((w, x, np.asarray(r["indentation_force_mN"])))
    x_end = min(c[1][-1] for c in curves)
    x = np.linspace(0.0, x_end, CURVE_POINTS)
    force = sum(w * np.interp(x, xc, fc) for w, xc, fc in curves) * 1e-3
    height = sum(w * r["height_top_mm"] for w, r in corners) * 1e-3
    return x * height, force
