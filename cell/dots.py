"""The dots of a line: each its own design, drawn from the manufacturing scatter, with its
thresholds read from the response surface (never from the FE solver).

Thresholds are held as arrays over the dots so a line is evaluated at once: at a chamber
pressure dP, every dot's B_c in each direction and its blocking force; ``pressure_snaps`` is
the rule of when the pressure alone snaps a dot. The dP dependence is each dot's surface table
at fractions of its own P_cr (``dotfe.surface``), interpolated linearly.
"""
from dataclasses import dataclass, field

import numpy as np

from cell.snap import SnapModel
from dotfe.surface import SurfaceRangeError
from coils.config import DOTS_PER_CELL
from dotfe.units import check, non_negative, unit


def dot_name(index):
    """'cell 3 dot 5' for line dot index 16 (cells and dots counted from 1), the name every
    message and table gives a dot."""
    return f"cell {index // DOTS_PER_CELL + 1} dot {index % DOTS_PER_CELL + 1}"


@dataclass(frozen=True)
class ScatterConfig:
    """Manufacturing scatter of a line's dots: normal, seeded, reproducible. Design choices:
    2.5 % of the default 0.2 mm plate thickness (the order of a film applicator's gap
    tolerance) and 0.005 in pre-stretch (0.01 mm on the 1.45 mm annulus cylinder)."""
    thickness_std: float = field(default=0.005e-3, metadata=unit("mm"))
    prestretch_std: float = 0.005
    seed: int = 1

    def __post_init__(self):
        check(self, [non_negative("thickness_std"), non_negative("prestretch_std"),
                     ("seed", lambda v: isinstance(v, int) and not isinstance(v, bool)
                      and 0 <= v < 2 ** 32, "an integer in [0, 2^32)")])


@dataclass(frozen=True)
class DynamicsConfig:
    """Inertia and damping of the snap. Density: rule of mixtures for the paper's h-MRE
    (VPS-32 with 18.7 vol % NdPrFeB, section 4.1) with typical densities of addition-cure
    silicone (1.16 g/cm^3) and NdFeB powder (7.6 g/cm^3): 0.813 * 1.16 + 0.187 * 7.6 = 2.36
    g/cm^3 (an estimate, not a measurement). Damping ratio 0.1: design choice (elastomer loss
    factor of order 0.1-0.2; air damping neglected)."""
    density: float = field(default=2360.0, metadata=unit("kg_per_m3"))
    damping_ratio: float = 0.1

    def __post_init__(self):
        if not self.density > 0:
            raise ValueError(f"dynamics.density: must be positive, got {self.density!r}")
        if not 0 <= self.damping_ratio < 1:
            raise ValueError(f"dynamics.damping_ratio: must be in [0, 1), got {self.damping_ratio!r}")


def pressure_snaps(ratio, on):
    """The pressure-snap rule: whether the chamber pressure alone snaps a dot, at ``ratio`` =
    dP / P_cr (its own P_cr): an ON dot when ratio <= -1 (suction pulls the bump through), an
    OFF dot when ratio >= 1 (overpressure pushes the dimple up). Element-wise over ``ratio`` and
    ``on`` (bool, or one bool for every ratio)."""
    ratio = np.asarray(ratio)
    if np.ndim(on) == 0:
        return ratio <= -1.0 if on else ratio >= 1.0
    return np.where(on, ratio <= -1.0, ratio >= 1.0)


def _table_at(fractions, table, s):
    """Row-wise linear interpolation: table (n, m) over common ``fractions`` at s (n,)."""
    j = np.clip(np.searchsorted(fractions, s) - 1, 0, len(fractions) - 2)
    x0, x1 = fractions[j], fractions[j + 1]
    w = np.clip((s - x0) / (x1 - x0), 0.0, 1.0)
    rows = np.arange(len(s))
    y0, y1 = table[rows, j], table[rows, j + 1]
    # on a level itself only that level counts (its neighbour may be one the FE could not do)
    with np.errstate(invalid="ignore"):
        return np.where(w == 0.0, y0, np.where(w == 1.0, y1, (1 - w) * y0 + w * y1))


@dataclass
class DotArray:
    """n dots with their own designs (SI inside: m, Pa, T, N)."""
    thickness: np.ndarray
    prestretch: np.ndarray
    diameter: float
    height: np.ndarray
    critical_pressure: np.ndarray
    fractions: np.ndarray               # dP / P_cr of the tables
    field_on_to_off: np.ndarray         # (n, m) T, effective: fold or asymmetric onset
    field_off_to_on: np.ndarray
    blocking_force_table: np.ndarray    # (n, m) N, NaN at dP < 0, effective
    swept_volume: np.ndarray            # m^3
    snap: SnapModel
    critical_pressure_effective: np.ndarray = None   # Pa: the suction that snaps it alone
    axisymmetric: dict = None           # the folds alone: "on_to_off", "off_to_on", "force"

    @classmethod
    def from_surface(cls, surface, thickness, prestretch, diameter, dynamics):
        """The dots' thresholds from the surface: the effective ones (the lower of the
        axisymmetric fold and the first asymmetric onset, at every pressure level) drive the
        line; the folds alone are kept in ``axisymmetric`` for reports."""
        responses = []
        for t, lam in zip(thickness, prestretch):
            try:
                responses.append(surface.dot(t * 1e3, lam, diameter * 1e3))
            except SurfaceRangeError as err:
                raise ValueError(f"a dot of the line (t = {t * 1e3:.4f} mm, lambda = {lam:.4f})"
                                 f" is outside what the surface can answer: {err}") from None
        lacking = [r.design for r in responses if not r.has_onsets]
        if lacking:
            raise ValueError(f"the response surface has no asymmetric onsets at every pressure "
                             f"level for a dot of the line ({lacking[0][0]:.4f} mm, "
                             f"{lacking[0][1]:.4f}): add them with `braille-sim surface "
                             "stability FILE` (the line is judged on the effective thresholds)")
        return cls(
            thickness=np.asarray(thickness, float), prestretch=np.asarray(prestretch, float),
            diameter=float(diameter), height=np.array([r.height for r in responses]),
            critical_pressure=np.array([r.critical_pressure for r in responses]),
            fractions=responses[0].fractions,
            field_on_to_off=np.array([r.effective_field_tables["on_to_off"] for r in responses]),
            field_off_to_on=np.array([r.effective_field_tables["off_to_on"] for r in responses]),
            blocking_force_table=np.array([r.effective_force_table for r in responses]),
            swept_volume=np.array([r.swept_volume for r in responses]),
            snap=SnapModel.from_responses(responses, dynamics.density, dynamics.damping_ratio),
            critical_pressure_effective=np.array([r.critical_pressure_effective
                                                  for r in responses]),
            axisymmetric={"on_to_off": np.array([r.field_tables["on_to_off"] for r in responses]),
                          "off_to_on": np.array([r.field_tables["off_to_on"] for r in responses]),
                          "force": np.array([r.force_table for r in responses])})

    @classmethod
    def scattered(cls, surface, design, n, scatter, dynamics):
        """n dots around ``design`` (a DotDesign) with the configured scatter and seed."""
        rng = np.random.default_rng(scatter.seed)
        t = design.thickness + scatter.thickness_std * rng.standard_normal(n)
        lam = design.prestretch + scatter.prestretch_std * rng.standard_normal(n)
        return cls.from_surface(surface, t, lam, design.diameter, dynamics)

    def __len__(self):
        return len(self.thickness)

    def critical_field(self, pressure, direction="on_to_off", threshold="effective"):
        """|B_c| (T) of every dot at chamber pressure dP (Pa); 0 where pressure alone snaps it.
        ``threshold``: "effective" (what the line runs on) or "axisymmetric" (the fold alone)."""
        s = pressure / self.critical_pressure
        tables = {"on_to_off": self.field_on_to_off, "off_to_on": self.field_off_to_on}
        if threshold == "axisymmetric":
            tables = self.axisymmetric
        elif threshold != "effective":
            raise ValueError(f"threshold must be 'effective' or 'axisymmetric', got {threshold!r}")
        if direction == "on_to_off":
            xs = np.r_[-1.0, self.fractions]
            table = np.c_[np.zeros(len(self)), tables["on_to_off"]]
        elif direction == "off_to_on":
            xs = np.r_[self.fractions, 1.0]
            table = np.c_[tables["off_to_on"], np.zeros(len(self))]
        else:
            raise ValueError(f"direction must be 'on_to_off' or 'off_to_on', got {direction!r}")
        if np.any(s > xs[-1]) or np.any(s < xs[0]):
            out = np.zeros(len(self))            # beyond +-P_cr the pressure alone snaps it
            inside = (s >= xs[0]) & (s <= xs[-1])
            out[inside] = _table_at(xs, table[inside], s[inside])
            beyond = s > xs[-1] if direction == "on_to_off" else s < xs[0]
            out[beyond] = np.nan                  # no data: the dot is pushed into its well
            return out
        return _table_at(xs, table, s)

    def blocking_force(self, pressure, threshold="effective"):
        """F (N) of every ON dot at read pressure dP (Pa) in [0, 0.9 P_cr]: the force that
        presses it flat or first tips it into an asymmetric mode ("effective"), or the fold
        alone ("axisymmetric")."""
        s = pressure / self.critical_pressure
        keep = self.fractions >= 0
        xs = self.fractions[keep]
        kPa = float(np.max(np.atleast_1d(pressure))) / 1e3
        if np.any(s < xs[0]) or np.any(s > xs[-1]):
            raise ValueError(f"read pressure {kPa:g} kPa is outside [0, 0.9 P_cr] "
                             "of some dot of the line")
        table = self.axisymmetric["force"] if threshold == "axisymmetric" else \
            self.blocking_force_table
        force = _table_at(xs, table[:, keep], s)
        if np.isnan(force).any():
            raise ValueError(f"blocking force at {kPa:g} kPa: the surface lacks it "
                             "for some dot of the line (a pressure level the FE could not do)")
        return force

    @property
    def critical_field_at_rest(self):
        """B_c (T) at dP = 0, the same both ways (mirror): the unit of the snap's drive."""
        if getattr(self, "_b0", None) is None:
            self._b0 = self.critical_field(0.0)
        return self._b0

    def pressure_drive(self, pressure):
        """The pressure's drive toward OFF in units of B_c(0), per dot: the mean of the two
        directions' tables (equal where B_c is linear in dP); 0 where a table lacks it."""
        down = self.critical_field(pressure, "on_to_off")
        up = self.critical_field(pressure, "off_to_on")
        return np.nan_to_num((up - down) / (2 * self.critical_field_at_rest), nan=0.0)
