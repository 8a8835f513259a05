"""The response-surface file: data, not code.

One JSON document (no pickle)::

    {"schema": "braille-sim/response-surface/1",
     "sha256": "<hex digest of the canonical payload>",
     "payload": {"made_by": {...}, "units": {...}, "grid": {...}, "material": {...},
                 "mesh": {...}, "notes": [...], "designs": [...]}}

The payload carries its grid, the units of every quantity, the material and mesh that made it,
the package version and the command line that rebuilds it. ``designs`` lists every grid point in
grid order with a ``status``: ``done``, ``failed`` (with the FE's reasons) or ``missing`` (not yet
computed: a build in progress or interrupted). The checksum is over the payload serialized with
sorted keys and no whitespace, so a file edited or truncated by hand is refused on loading.
Files are replaced atomically: an interrupted write leaves the previous file whole.
"""
import hashlib
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dotfe.design import on_to_off_pressure

SCHEMA = "braille-sim/response-surface/1"
REFERENCE_DENSITY = 1000.0   # kg/m^3: natural_frequency_Hz is stored at this density
STATUSES = ("done", "failed", "missing")

# units of every per-design quantity (the names carry them too)
UNITS = {
    "thickness_mm": "mm", "prestretch": "1", "diameter_mm": "mm",
    "height_mid_mm": "mm", "height_top_mm": "mm", "critical_pressure_kPa": "kPa",
    "pressure_fraction": "1 (dP / P_cr of the design)",
    "height_top_vs_pressure_mm": "mm", "critical_field_on_to_off_mT": "mT",
    "critical_field_off_to_on_mT": "mT", "blocking_force_mN": "mN",
    "indentation_travel_mm": "mm", "indentation_force_mN": "mN",
    "pole_stretch_min_on": "1", "pole_stretch_min_writing": "1",
    "swept_volume_mm3": "mm^3", "natural_frequency_Hz": "Hz (at a density of 1000 kg/m^3)",
    "field_path_field_mT": "mT", "field_path_pole_mm": "mm",
    "critical_pressure_asymmetric_kPa": "kPa",
    "critical_field_on_to_off_asymmetric_mT": "mT", "critical_field_off_to_on_asymmetric_mT": "mT",
    "blocking_force_asymmetric_mN": "mN",
    "asymmetric_mode_pressure": "1 (azimuthal mode n; 0: none before the fold)",
    "asymmetric_mode_on_to_off": "1", "asymmetric_mode_off_to_on": "1",
    "asymmetric_mode_reading": "1",
    "quadrant_departure_over_thickness": "1 (of the thickness t)",
}


class SurfaceFileError(ValueError):
    """A surface file that cannot be used; the message is one line naming the problem."""


def grid_steps(start, stop, step):
    """start, start + step, ... up to stop included (to 1e-6), as floats."""
    return tuple(float(v) for v in np.round(np.arange(start, stop + step / 2, step), 6))


@dataclass(frozen=True)
class SurfaceGrid:
    """The designs of a surface: every (D, t, lambda) combination, and the pressure levels at
    which each is characterized, as fractions of its own critical pressure.

    The defaults are the paper's design grid (section 3.2, Figures 3-4: t = 0.025 to 0.325 mm by
    0.025, lambda = 0.05 to 0.2 by 0.025, D = 1.45 mm), extended to t = 0.4 mm because this
    model's feasible region at dP = 0 reaches the paper's thickest plate (its critical field is
    higher than the paper's 3D one and falls with t beyond t = 0.2 mm)."""
    thickness_mm: tuple = grid_steps(0.025, 0.4, 0.025)
    prestretch: tuple = grid_steps(0.05, 0.2, 0.025)
    diameter_mm: tuple = (1.45,)
    pressure_levels: int = 5

    def __post_init__(self):
        for name in ("thickness_mm", "prestretch", "diameter_mm"):
            values = tuple(round(float(v), 6) for v in getattr(self, name))
            if not values or any(v <= 0 for v in values) or len(set(values)) != len(values):
                raise ValueError(f"grid {name} must be distinct positive numbers, got {values}")
            object.__setattr__(self, name, tuple(sorted(values)))
        n = self.pressure_levels
        if not (isinstance(n, int) and n >= 3 and n % 2 == 1):
            # odd, so dP = 0 is a level and the levels are symmetric (the mirror relation)
            raise ValueError(f"pressure_levels must be an odd integer >= 3, got {n!r}")

    @property
    def pressure_fraction(self):
        """dP / P_cr at each level: symmetric in (-P_cr, P_cr), 0.9 P_cr at the ends."""
        return tuple(round(float(s), 6) for s in np.linspace(-0.9, 0.9, self.pressure_levels))

    def points(self):
        """Every design as (thickness_mm, prestretch, diameter_mm), in grid order."""
        return [(t, lam, d) for d in self.diameter_mm for t in self.thickness_mm
                for lam in self.prestretch]

    def to_dict(self):
        return {"thickness_mm": list(self.thickness_mm), "prestretch": list(self.prestretch),
                "diameter_mm": list(self.diameter_mm), "pressure_levels": self.pressure_levels,
                "pressure_fraction": list(self.pressure_fraction)}

    @classmethod
    def from_dict(cls, d):
        return cls(tuple(d["thickness_mm"]), tuple(d["prestretch"]), tuple(d["diameter_mm"]),
                   int(d["pressure_levels"]))


def mirror_levels(fractions):
    """For each pressure level, the index of the level whose ON -> OFF snap an OFF -> ON snap
    at it mirrors (``dotfe.design.on_to_off_pressure``): the nearest, as the levels are
    symmetric to their rounding (1e-6)."""
    s = np.asarray(fractions)
    return [int(np.argmin(np.abs(s - on_to_off_pressure("off_to_on", x)))) for x in fractions]


def design_key(thickness_mm, prestretch, diameter_mm):
    return (round(float(thickness_mm), 6), round(float(prestretch), 6), round(float(diameter_mm), 6))


def missing_record(point):
    t, lam, d = point
    return {"thickness_mm": t, "prestretch": lam, "diameter_mm": d, "status": "missing"}


def _canonical(payload):
    return json.dumps(payload, sort_keys=True, separators=(",", ":"), allow_nan=False)


def checksum(payload):
    return hashlib.sha256(_canonical(payload).encode()).hexdigest()


def write_surface(path, payload):
    """Write atomically: a temporary file beside the target, flushed, then renamed over it."""
    path = Path(path)
    text = json.dumps({"schema": SCHEMA, "sha256": checksum(payload), "payload": payload},
                      sort_keys=True, separators=(",", ":"), allow_nan=False)
    tmp = path.with_name(path.name + ".partial")
    with open(tmp, "w") as fh:
        fh.write(text + "\n")
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def read_surface(path):
    """The verified payload of a surface file, or SurfaceFileError saying what is wrong."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise SurfaceFileError(f"{path}: no such surface file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise SurfaceFileError(f"{path}: cannot read ({err})") from None
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as err:
        raise SurfaceFileError(f"{path}: not a response surface (not valid JSON: {err.msg} at "
                               f"line {err.lineno}; truncated or corrupted?)") from None
    if not isinstance(doc, dict) or doc.get("schema") != SCHEMA:
        found = doc.get("schema") if isinstance(doc, dict) else type(doc).__name__
        raise SurfaceFileError(f"{path}: not a braille-sim response surface (schema {found!r}, "
                               f"expected {SCHEMA!r})")
    payload = doc.get("payload")
    if not isinstance(payload, dict) or doc.get("sha256") != checksum(payload):
        raise SurfaceFileError(f"{path}: checksum mismatch: the file was changed or corrupted "
                               "after it was written; rebuild it with the command it records")
    _check_structure(path, payload)
    return payload


def _check_structure(path, payload):
    try:
        grid = SurfaceGrid.from_dict(payload["grid"])
        designs = payload["designs"]
        keys = [design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]) for r in designs]
        statuses = {r["status"] for r in designs}
    except (KeyError, TypeError, ValueError) as err:
        raise SurfaceFileError(f"{path}: malformed surface payload ({err})") from None
    if keys != [design_key(*p) for p in grid.points()]:
        raise SurfaceFileError(f"{path}: its designs do not match its grid")
    if not statuses <= set(STATUSES):
        raise SurfaceFileError(f"{path}: unknown design status {sorted(statuses - set(STATUSES))}")
    for record in designs:
        if record["status"] == "done":
            _check_physics(path, record)


# What each stored quantity can physically be (a checksum proves integrity, not sense: a file
# edited and re-checksummed must still hold a dot). Lists are checked entry by entry; null is
# "not computed" wherever it is stored.
POSITIVE = ("critical_pressure_kPa", "height_mid_mm", "height_top_mm",
            "natural_frequency_Hz")
NON_NEGATIVE = ("critical_field_on_to_off_mT", "critical_field_off_to_on_mT",
                "blocking_force_mN", "swept_volume_mm3", "critical_pressure_asymmetric_kPa",
                "critical_field_on_to_off_asymmetric_mT", "critical_field_off_to_on_asymmetric_mT",
                "blocking_force_asymmetric_mN", "critical_field_asymmetric_mT",
                "indentation_travel_mm", "field_path_field_mT")


def _check_physics(path, record):
    def values(key):
        v = record.get(key)
        return v if isinstance(v, list) else [v]
    for keys, ok, what in ((POSITIVE, lambda v: v > 0, "positive"),
                           (NON_NEGATIVE, lambda v: v >= 0, "zero or positive")):
        for key in keys:
            for v in values(key):
                if v is None:
                    continue
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not (
                        math.isfinite(v) and ok(v)):
                    raise SurfaceFileError(
                        f"{path}: design t = {record['thickness_mm']:g} mm, lambda = "
                        f"{record['prestretch']:g}: {key} = {v!r} is not {what} (physically "
                        "impossible; was the file edited?)")
