"""The design space of a dot: which (t, lambda) meet the braille constraints, with and without
the pneumatic assist, read from a response surface (never from the FE solver).

Constraints (``dotfe.design``, cited there): dot height 0.4 to 0.9 mm (the top surface's pole
rise, what a finger feels), blocking force >= 50 mN, critical field <= 500 mT in both
directions. The assist (paper section 3.3, "Design improvement using a pneumatic system"):
suction under the dots while erasing (ON -> OFF), overpressure while setting (OFF -> ON) and
while reading. The smallest |dP| that makes a design work is found on the surface's tables, up
to 0.9 P_cr: beyond that the surface has no data, and at P_cr the pressure alone snaps the dots.
"""
from dataclasses import asdict, dataclass

import numpy as np

from dotfe.design import (HEIGHT_RANGE_MM, MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN,
                          VALIDATED_QUADRANT_DEPARTURE, braille_constraints, within_3d_validation)
from dotfe.surface import SurfaceRangeError

_SEARCH_POINTS = 181          # fractions of P_cr searched for the smallest assist


@dataclass
class DesignPoint:
    thickness_mm: float
    prestretch: float
    diameter_mm: float
    status: str                          # done / failed / missing (from the surface)
    reason: str = ""
    height_top_mm: float = None
    critical_pressure_kPa: float = None
    critical_field_mT: float = None      # the larger of the two directions at dP = 0
    blocking_force_mN: float = None
    height_ok: bool = None
    force_ok: bool = None
    field_ok: bool = None
    write_pressure_kPa: float = None     # smallest |dP| for B_c <= 500 mT both ways (None: none)
    read_pressure_kPa: float = None      # smallest dP >= 0 for F >= 50 mN (None: none)
    wrinkled: bool = None                # an azimuthal mode unstable at fabrication (None: unchecked)
    critical_field_asymmetric_mT: float = None   # where writing goes asymmetric first (dP = 0)
    # the quadrant remanence's n = 4 departure at the threshold (of t; None: not recorded) and
    # whether it lies where the 3-D model confirmed the thresholds (``dotfe.design``)
    quadrant_departure_over_thickness: float = None
    within_3d_validation: bool = None

    @property
    def feasible(self):
        return bool(self.height_ok and self.force_ok and self.field_ok and not self.wrinkled)

    @property
    def feasible_with_assist(self):
        return bool(self.height_ok and self.write_pressure_kPa is not None
                    and self.read_pressure_kPa is not None and not self.wrinkled)

    @property
    def assist_kPa(self):
        """The smallest |dP| the design needs (the larger of the write and read levels)."""
        if not self.feasible_with_assist:
            return None
        return max(self.write_pressure_kPa, self.read_pressure_kPa)

    def binding(self):
        """The constraints it fails at dP = 0."""
        names = (("height", self.height_ok), ("blocking force", self.force_ok),
                 ("critical field", self.field_ok),
                 ("smooth shell (it wrinkles)", None if self.wrinkled is None else not self.wrinkled))
        return [n for n, ok in names if ok is False]


def _smallest_pressure(dot, ok):
    """Smallest dP = s P_cr (s in [0, 0.9]) with ok(dP), in kPa, or None. Levels the FE could
    not compute are skipped (the answer is then an upper bound of the true smallest dP)."""
    for s in np.linspace(0.0, 0.9, _SEARCH_POINTS):
        try:
            if ok(s * dot.critical_pressure):
                return round(s * dot.critical_pressure / 1e3, 2)
        except SurfaceRangeError:
            continue
    return None


def assess(surface, record, height_range_mm=HEIGHT_RANGE_MM, threshold="effective"):
    """One design against the constraints, on its ``threshold``s: "effective" (the lower of
    the axisymmetric fold and the first asymmetric onset) or "axisymmetric" (the folds)."""
    point = DesignPoint(record["thickness_mm"], record["prestretch"], record["diameter_mm"],
                        record["status"])
    if record["status"] != "done":
        point.reason = (record.get("failures") or ["not computed yet"])[0]
        return point
    if threshold == "effective" and "critical_field_on_to_off_asymmetric_mT" not in record:
        point.status = "unchecked"
        point.reason = ("no asymmetric onsets at every pressure level: `braille-sim surface "
                        "stability FILE` adds them (or `design --threshold axisymmetric`)")
        return point
    point.wrinkled = record.get("wrinkled")
    point.critical_field_asymmetric_mT = record.get("critical_field_asymmetric_mT")
    point.quadrant_departure_over_thickness = record.get("quadrant_departure_over_thickness")
    point.within_3d_validation = within_3d_validation(point.quadrant_departure_over_thickness)
    dot = surface.dot(point.thickness_mm, point.prestretch, point.diameter_mm)
    b_max = MAX_CRITICAL_FIELD_MT * 1e-3
    point.height_top_mm = round(dot.height * 1e3, 4)
    point.critical_pressure_kPa = round(dot.critical_pressure / 1e3, 2)
    point.critical_field_mT = round(max(dot.critical_field(0.0, d, threshold)
                                        for d in ("on_to_off", "off_to_on")) * 1e3, 1)
    point.blocking_force_mN = round(dot.blocking_force(0.0, threshold) * 1e3, 2)
    meets = braille_constraints(point.height_top_mm, point.critical_field_mT,
                                point.blocking_force_mN, height_range_mm)
    point.height_ok, point.force_ok, point.field_ok = (
        meets["height"], meets["blocking_force"], meets["critical_field"])
    limit = dot.suction_threshold(threshold)        # beyond it the pressure alone snaps the dot
    point.write_pressure_kPa = _smallest_pressure(
        dot, lambda p: p < limit and max(dot.critical_field(-p, "on_to_off", threshold),
                                         dot.critical_field(p, "off_to_on", threshold)) <= b_max)
    point.read_pressure_kPa = _smallest_pressure(
        dot, lambda p: p < limit and dot.blocking_force(p, threshold) >= MIN_BLOCKING_FORCE_MN * 1e-3)
    return point


@dataclass
class DesignSpace:
    points: list
    surface_path: str
    height_range_mm: tuple = HEIGHT_RANGE_MM
    threshold: str = "effective"

    def axis(self, name):
        return sorted({getattr(p, name) for p in self.points})

    def at(self, thickness_mm, prestretch, diameter_mm=None):
        for p in self.points:
            if (np.isclose(p.thickness_mm, thickness_mm) and np.isclose(p.prestretch, prestretch)
                    and (diameter_mm is None or np.isclose(p.diameter_mm, diameter_mm))):
                return p
        raise KeyError((thickness_mm, prestretch, diameter_mm))

    def to_dict(self):
        rows = []
        for p in self.points:
            row = asdict(p)
            row.update(feasible=p.feasible, feasible_with_assist=p.feasible_with_assist,
                       assist_kPa=p.assist_kPa)
            rows.append(row)
        return {"surface": self.surface_path, "threshold": self.threshold, "constraints": {
            "height_top_mm": list(self.height_range_mm), "min_blocking_force_mN": MIN_BLOCKING_FORCE_MN,
            "max_critical_field_mT": MAX_CRITICAL_FIELD_MT}, "designs": rows}


def design_space(surface, height_range_mm=HEIGHT_RANGE_MM, threshold="effective"):
    """Every grid design assessed; ``height_range_mm`` may tighten the height spec (the paper's
    Figure 3a applies h >= 0.48 mm, its model dot's height, where section 2 says 0.4 mm);
    ``threshold`` as for ``assess``."""
    lo, hi = height_range_mm
    if not 0 < lo < hi:
        raise ValueError(f"height range must satisfy 0 < min < max, got {lo:g} to {hi:g} mm")
    points = [assess(surface, r, height_range_mm, threshold) for r in surface.records]
    return DesignSpace(points, str(surface.path), tuple(height_range_mm), threshold)


def _symbol(p):
    if p.status in ("missing", "unchecked"):
        return "?"
    if p.status == "failed":
        return "x"
    if p.wrinkled:
        return "w"
    if p.feasible:
        return "#"
    return "+" if p.feasible_with_assist else "."


def _map(space, diameter, cell):
    lams = space.axis("prestretch")
    head = "  t (mm) \\ lambda " + "".join(f"{lam:>8g}" for lam in lams)
    lines = [head]
    for t in space.axis("thickness_mm"):
        cells = "".join(f"{cell(space.at(t, lam, diameter)):>8}" for lam in lams)
        lines.append(f"  {t:>16g} {cells}")
    return lines


def design_report(space):
    lines = [f"design space from {space.surface_path}",
             f"constraints: height {space.height_range_mm[0]:g} to {space.height_range_mm[1]:g} mm (top "
             f"surface), F >= {MIN_BLOCKING_FORCE_MN:g} mN, B_c <= {MAX_CRITICAL_FIELD_MT:g} mT "
             f"both ways; thresholds {space.threshold}"
             + (" (the lower of the axisymmetric fold and the first asymmetric onset)"
                if space.threshold == "effective" else " (folds alone: upper bounds)")]
    for d in space.axis("diameter_mm"):
        pts = [p for p in space.points if np.isclose(p.diameter_mm, d)]
        lines += ["", f"D = {d:g} mm: # feasible at dP = 0, + feasible with pneumatic assist, "
                  ". infeasible, w wrinkles, x FE failed or no bistable dot, ? not computed "
                  "(or, for effective thresholds, no asymmetric onsets recorded)"]
        lines += _map(space, d, _symbol)
        lines += ["", "smallest |dP| (kPa) that makes each design work (suction to erase, "
                  "overpressure to set and read); 0 = works without; - = no |dP| < 0.9 P_cr does"]
        lines += _map(space, d, lambda p: "" if p.status != "done" else
                      ("-" if p.assist_kPa is None else f"{p.assist_kPa:.1f}"))
        done = [p for p in pts if p.status == "done"]
        lines += ["", f"feasible at dP = 0: {sum(p.feasible for p in done)} of {len(done)} "
                  f"computed designs; with assist: {sum(p.feasible_with_assist for p in done)}"]
        for name in ("height", "blocking force", "critical field"):
            n = sum(name in p.binding() for p in done)
            lines.append(f"  fail {name} at dP = 0: {n}")
        checked = [p for p in done if p.wrinkled is not None]
        lines.append(f"  wrinkle (an azimuthal mode unstable at fabrication): "
                     f"{sum(bool(p.wrinkled) for p in checked)} of {len(checked)} checked"
                     + ("" if len(checked) == len(done) else
                        " (run `braille-sim surface stability` for the rest)"))
        asym = [p for p in done if p.critical_field_asymmetric_mT is not None]
        if asym:
            lines.append(f"  write asymmetrically before the axisymmetric snap: {len(asym)} "
                         "(the B_c above is then an upper bound)")
        lines += _validation_lines(done)
        failed = [p for p in pts if p.status == "failed"]
        if failed:
            lines.append(f"  FE failed or not bistable: {len(failed)} (see surface info)")
    return "\n".join(lines)


def _validation_lines(done):
    """The designs whose thresholds the 3-D model has not confirmed (``dotfe.design``)."""
    beyond = [p for p in done if p.within_3d_validation is False]
    if not beyond:
        return []
    usable = [p for p in beyond if p.feasible or p.feasible_with_assist]
    names = ", ".join(f"({p.thickness_mm:g}, {p.prestretch:g})" for p in usable) or "none"
    # the flag judges the dP = 0 threshold; why the assisted ones held is told where the limit
    # is set (``dotfe.design.VALIDATED_QUADRANT_DEPARTURE``)
    return [f"  beyond the 3-D model's check (quadrant n = 4 departure over "
            f"{VALIDATED_QUADRANT_DEPARTURE:g} t at the dP = 0 threshold): {len(beyond)}; their "
            "B_c at dP = 0 is an upper bound only (the 3-D dot's lay 39 % below it at 1.5 t), so "
            "a half-select margin on it is not known (under the assist the 3-D B_c lay within "
            f"10 % of the effective one at all four designs); feasible among them: {names}"]
