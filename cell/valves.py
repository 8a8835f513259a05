"""The valves between the chamber and its sources: the ISO 6358 flow law of an orifice.

- Valve flow, ISO 6358-1:2013: q_m = C p1 rho0 sqrt(T0/T1) phi(p2/p1), phi = 1 for r <= b
  (choked), (1 - ((r - b)/(1 - b))^2)^m above (m = 0.5: the classic ellipse); ANR reference of
  ISO 8778; p1, T1 those of the upstream port, flow runs down the pressure difference.
- Regularization (numerical, not ISO): phi has an infinite slope at r -> 1, which makes a solver
  crawl near equilibrium. Above r = laminar_ratio (0.999) phi is the straight line from its
  value there to 0 at r = 1: continuous and Lipschitz; the flow becomes proportional to p1 - p2.

The chamber these orifices fill and empty is ``cell.pneumatics``.
"""
import math
from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np

from dotfe.units import check, open_fraction, unit

# ISO 8778 standard reference atmosphere (ANR: 20 degC, 100 kPa, 65 % relative humidity), the
# reference of ISO 6358's sonic conductance.
ANR_TEMPERATURE = 293.15      # K
ANR_DENSITY = 1.185           # kg/m^3
R_AIR = 287.05                # J/(kg K), dry air
ATMOSPHERE = 101325.0         # Pa, ISO 2533 standard atmosphere at sea level
VALVES = ("supply", "vacuum", "vent")


@dataclass(frozen=True)
class ValveConfig:
    """One valve between the chamber and a source: an ISO 6358 orifice when open."""
    # Sonic conductance, SI m^3/(s Pa) inside, dm^3/(s bar) at the edge (1 dm^3/(s bar) =
    # 1e-8). 0.08 dm^3/(s bar) and b = 0.4: design choice, of the order of miniature 2/2
    # solenoid valves (about 0.05-0.1 dm^3/(s bar), b 0.3-0.5); not one datasheet.
    conductance: float = field(default=0.08e-8, metadata=unit("dm3_per_s_bar"))
    critical_ratio: float = 0.4
    subsonic_exponent: float = 0.5   # ISO 6358-1:2013 m; 0.5 is the classic ellipse

    def __post_init__(self):
        check(self, [("conductance", lambda v: v > 0, "positive"),
                      open_fraction("critical_ratio"),
                      ("subsonic_exponent", lambda v: v > 0, "positive")])


def _phi(r, b, m, laminar_ratio):
    """ISO 6358 flow function at 0 <= r <= 1, linear above laminar_ratio (unchecked)."""
    if r <= b:
        return 1.0
    if r <= laminar_ratio:
        return (1.0 - ((r - b) / (1.0 - b)) ** 2) ** m
    at_threshold = (1.0 - ((laminar_ratio - b) / (1.0 - b)) ** 2) ** m
    return at_threshold * (1.0 - r) / (1.0 - laminar_ratio)


def _mass_flow(p1, p2, t1, t2, c, b, m, laminar_ratio):
    """Signed mass flow (kg/s) from port 1 to port 2 (unchecked scalars)."""
    if p1 < p2:
        return -_mass_flow(p2, p1, t2, t1, c, b, m, laminar_ratio)
    return c * p1 * ANR_DENSITY * math.sqrt(ANR_TEMPERATURE / t1) * _phi(p2 / p1, b, m,
                                                                         laminar_ratio)


def _check_orifice(b, m, laminar_ratio):
    if not 0 < b < 1:
        raise ValueError(f"critical_ratio: must be in (0, 1), got {b!r}")
    if not m > 0:
        raise ValueError(f"subsonic_exponent: must be positive, got {m!r}")
    if not b < laminar_ratio < 1:
        raise ValueError(f"laminar_ratio: must be in (critical_ratio, 1), got {laminar_ratio!r}")


def flow_function(r, critical_ratio, subsonic_exponent=0.5, laminar_ratio=0.999):
    """phi(r) of ISO 6358 with the linear continuation above ``laminar_ratio``."""
    _check_orifice(critical_ratio, subsonic_exponent, laminar_ratio)
    r = np.asarray(r, dtype=float)
    if np.any((r < 0) | (r > 1)):
        raise ValueError("r: pressure ratio p2/p1 must be in [0, 1]")
    out = np.vectorize(_phi, otypes=[float])(r, critical_ratio, subsonic_exponent, laminar_ratio)
    return float(out) if out.ndim == 0 else out


def orifice_mass_flow(p1, p2, conductance, critical_ratio, subsonic_exponent=0.5,
                      t1=ANR_TEMPERATURE, t2=ANR_TEMPERATURE, laminar_ratio=0.999):
    """Mass flow (kg/s) from port 1 to port 2 of an ISO 6358 component; negative when port 2
    is at the higher pressure. Pressures absolute (Pa), temperatures (K), C in m^3/(s Pa)."""
    _check_orifice(critical_ratio, subsonic_exponent, laminar_ratio)
    if np.any(np.asarray(p1) <= 0) or np.any(np.asarray(p2) <= 0):
        raise ValueError("p1, p2: absolute pressures must be positive")
    out = np.vectorize(_mass_flow, otypes=[float])(p1, p2, t1, t2, conductance, critical_ratio,
                                                   subsonic_exponent, laminar_ratio)
    return float(out) if out.ndim == 0 else out


class Orifice(namedtuple("Orifice", "name p_source t_source c b m")):
    """An ISO 6358 orifice between the chamber and a source at (p_source Pa, t_source K):
    conductance c (m^3/(s Pa)), critical ratio b, subsonic exponent m. Values are trusted
    (the configuration that made them checked them)."""
    __slots__ = ()

    def inflow(self, p, tc, laminar_ratio):
        """(mass flow into a chamber at p (Pa), tc (K), its upstream temperature)."""
        q = _mass_flow(self.p_source, p, self.t_source, tc, self.c, self.b, self.m,
                       laminar_ratio)
        return q, (self.t_source if q > 0 else tc)
