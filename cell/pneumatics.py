"""Lumped pneumatics of the air chamber under the dots: chamber pressure and gas mass over time
under valve commands, the steady levels, and the switching times that set a line's pneumatic
refresh time. The valves' flow law (ISO 6358) is ``cell.valves``.

- Chamber: states p and m, mean temperature Tc = p V / (m R). Lumped energy balance without a
  wall heat term (Richer and Hurmuzlu 2000, J. Dyn. Sys. Meas. Control 122:416; polytropic n as
  in Beater, Pneumatic Drives, Springer 2007):
      dp/dt = (n R / V) sum_i q_i T_up,i - (n p / V) dV/dt,      dm/dt = sum_i q_i,
  q_i > 0 into the chamber, T_up = source temperature T for inflow, Tc for outflow (Tc also
  enters the ISO law of outflow). n = 1: starting at Tc = T, p V = m R T holds for all time
  (isothermal). n = 1.4: the adiabatic first law, the gas cools on discharge and, lacking a wall
  term, never warms back. Sources and atmosphere are at T.
- Volume: base volume plus linear ramps (t_start, dV, duration): a dot rising OFF -> ON
  enlarges the chamber by the volume its shell sweeps, ON -> OFF shrinks it.
"""
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from cell.valves import ANR_TEMPERATURE, ATMOSPHERE, R_AIR, VALVES, Orifice, ValveConfig
from dotfe.units import check, open_fraction, unit


@dataclass(frozen=True)
class ChamberConfig:
    """The chamber under one line of dots, its three valves and its sources."""
    # 40 cells x 6.2 mm pitch (NLS Specification 800) x 10 mm (one line spacing) x 2 mm high
    # = 4960 mm^3, rounded: design choice; add tubing dead volume here.
    base_volume: float = field(default=5000e-9, metadata=unit("mm3"))
    # n = 1 (isothermal), design choice: a 2 mm high chamber exchanges heat with its walls in
    # about h^2 / (pi^2 alpha) = (2 mm)^2 / (pi^2 * 2.2e-5 m^2/s) = 18 ms, shorter than a switch.
    polytropic_exponent: float = 1.0
    temperature: float = field(default=ANR_TEMPERATURE, metadata=unit("K"))  # room, sources
    atmosphere_pressure: float = field(default=ATMOSPHERE, metadata=unit("kPa"))  # absolute
    # Paper section 3.3: suction of about -60 kPa halves B_c when writing; with |dP| >= 40 kPa
    # reading and writing work across its thickness range (Fig. 4c). The read level is the
    # supply's +40 kPa (reading needs dP > 0), which also serves the OFF -> ON write.
    supply_gauge_pressure: float = field(default=40e3, metadata=unit("kPa"))
    vacuum_gauge_pressure: float = field(default=-40e3, metadata=unit("kPa"))
    supply_valve: ValveConfig = field(default_factory=ValveConfig)
    vacuum_valve: ValveConfig = field(default_factory=ValveConfig)
    vent_valve: ValveConfig = field(default_factory=ValveConfig)    # to atmosphere
    # A leak to atmosphere as one more, always open, ISO 6358 orifice; 0 = none. b = 0.5:
    # design choice for a narrow gap.
    leak_conductance: float = field(default=0.0, metadata=unit("dm3_per_s_bar"))
    leak_critical_ratio: float = 0.5
    # Pressure ratio above which the subsonic law turns linear (``cell.valves``).
    laminar_ratio: float = 0.999

    def __post_init__(self):
        atm = self.atmosphere_pressure
        check(self, [("base_volume", lambda v: v > 0, "positive"),
                      ("polytropic_exponent", lambda v: 1 <= v <= 1.4,
                       "from 1 (isothermal) to 1.4 (adiabatic air)"),
                      ("temperature", lambda v: v > 0, "positive (kelvin)"),
                      ("atmosphere_pressure", lambda v: v > 0, "positive (absolute)"),
                      ("supply_gauge_pressure", lambda v: v > -atm, "above -atmosphere"),
                      ("vacuum_gauge_pressure", lambda v: v > -atm, "above -atmosphere"),
                      ("leak_conductance", lambda v: v >= 0, "zero or positive"),
                      open_fraction("leak_critical_ratio"), open_fraction("laminar_ratio")])
        b_max = max(self.leak_critical_ratio,
                    *(getattr(self, f"{v}_valve").critical_ratio for v in VALVES))
        if self.laminar_ratio <= b_max:
            raise ValueError(f"laminar_ratio: must exceed every critical ratio "
                             f"({self.laminar_ratio!r} <= {b_max!r})")

    def source_pressure(self, valve):
        """Absolute pressure (Pa) behind ``valve`` ("supply", "vacuum", "vent")."""
        gauge = {"supply": self.supply_gauge_pressure, "vacuum": self.vacuum_gauge_pressure,
                 "vent": 0.0}
        if valve not in gauge:
            raise ValueError(f"unknown valve {valve!r} (valves: {', '.join(VALVES)})")
        return self.atmosphere_pressure + gauge[valve]


def _orifices(config):
    """Every orifice of ``config``: the three valves, then the leak if there is one."""
    out = []
    for name in VALVES:
        v = getattr(config, f"{name}_valve")
        out.append(Orifice(name, config.source_pressure(name), config.temperature,
                            v.conductance, v.critical_ratio, v.subsonic_exponent))
    if config.leak_conductance > 0:
        out.append(Orifice("leak", config.atmosphere_pressure, config.temperature,
                            config.leak_conductance, config.leak_critical_ratio, 0.5))
    return out


def _rhs(open_orifices, seg, config, scale):
    """The ODE right side on one segment; states scaled by ``scale`` = (p_ref, m_ref)."""
    n, lr = config.polytropic_exponent, config.laminar_ratio
    t0, v0, rate = seg
    p_ref, m_ref = scale

    def rhs(t, y):
        p, m = max(y[0] * p_ref, 1e-9), max(y[1] * m_ref, 1e-30)  # guard solver trial steps
        v = v0 + rate * (t - t0)
        tc = p * v / (m * R_AIR)
        q_net = enthalpy = 0.0
        for o in open_orifices:
            q, t_up = o.inflow(p, tc, lr)
            q_net += q
            enthalpy += q * t_up
        dp = n * R_AIR * enthalpy / v - n * p * rate / v
        return [dp / p_ref, q_net / m_ref]
    return rhs


def _volume_knots(v0, ramps):
    """V(t) is piecewise linear with knots at every ramp start and end: the sorted knots, V at
    each and dV/dt after each (O(n log n): a line's snaps make hundreds of ramps)."""
    ts, dv, dur = (np.array(c, float) for c in zip(*ramps))
    knots, change = np.r_[ts, ts + dur], np.r_[dv / dur, -dv / dur]
    order = np.argsort(knots, kind="stable")
    knots, slope = knots[order], np.cumsum(change[order])
    slope[-1] = 0.0                   # every ramp has ended (not a rounding residue)
    return knots, v0 + np.r_[0.0, np.cumsum(slope[:-1] * np.diff(knots))], slope


def _volumes(times, v0, ramps):
    """Chamber volume (m^3) at ``times``: base plus the part of every ramp done by then."""
    times = np.asarray(times, float)
    if not ramps:
        return np.full(times.shape, float(v0))
    knots, volume, _ = _volume_knots(v0, ramps)
    return np.interp(times, knots, volume)


def _volume_rates(cuts, ramps):
    """dV/dt (m^3/s) on every segment (cuts[i], cuts[i + 1]), which no ramp start or end splits."""
    mid = 0.5 * (np.asarray(cuts[:-1], float) + np.asarray(cuts[1:], float))
    if not ramps:
        return np.zeros(len(mid))
    knots, _, slope = _volume_knots(0.0, ramps)
    k = np.searchsorted(knots, mid, side="right") - 1
    return np.where(k >= 0, slope[np.maximum(k, 0)], 0.0)


def _checked_commands(commands):
    """Commands as (t, valve, open) sorted by time, or ValueError naming the bad one."""
    out = []
    for t, name, is_open in commands:
        if not (math.isfinite(t) and t >= 0):
            raise ValueError(f"commands: time must be finite and >= 0, got {t!r}")
        if name not in VALVES:
            raise ValueError(f"commands: unknown valve {name!r} (valves: {', '.join(VALVES)})")
        if not isinstance(is_open, (bool, np.bool_)):
            raise ValueError(f"commands: open must be True or False, got {is_open!r}")
        out.append((float(t), name, bool(is_open)))
    return sorted(out, key=lambda c: c[0])   # stable: same-time commands keep their order


def _checked_ramps(ramps, v0):
    """Ramps as (t_start, dV, duration) floats, or ValueError naming the bad one."""
    out = [(float(ts), float(dv), float(dur)) for ts, dv, dur in ramps]
    for ts, dv, dur in out:
        if not (math.isfinite(ts) and ts >= 0 and math.isfinite(dv) and dur > 0):
            raise ValueError(f"volume_ramps: need t_start >= 0, finite dV, duration > 0, "
                             f"got {(ts, dv, dur)!r}")
    # V(t) is piecewise linear: positive at every ramp start and end means positive throughout.
    ends = [ts for ts, _, _ in out] + [ts + dur for ts, _, dur in out]
    bad = np.nonzero(_volumes(ends, v0, out) <= 0)[0]
    if len(bad):
        raise ValueError(f"volume_ramps: chamber volume would be <= 0 at t = {ends[bad[0]]!r} s")
    return out


@dataclass
class ChamberResult:
    """Chamber history. Arrays share ``t`` (s); at a command instant t appears twice (the
    valve flows' left and right limits). Flows are kg/s into the chamber, per orifice."""
    t: np.ndarray
    pressure: np.ndarray          # Pa, absolute
    mass: np.ndarray              # kg
    volume: np.ndarray            # m^3
    flows: dict                   # orifice name -> kg/s (closed valves: 0)
    atmosphere: float             # Pa
    segments: list                # (t0, t1, dense solution, (p_ref, m_ref))

    @property
    def gauge(self):
        """dP = chamber minus atmosphere (Pa)."""
        return self.pressure - self.atmosphere

    @property
    def temperature(self):
        """Mean chamber temperature p V / (m R) (K)."""
        return self.pressure * self.volume / (self.mass * R_AIR)

    @property
    def net_flow(self):
        """Net mass flow into the chamber (kg/s)."""
        return sum(self.flows.values())

    def pressure_at(self, t):
        """Absolute chamber pressure (Pa) at any t in the run, from the dense solution."""
        for t0, t1, sol, (p_ref, _) in self.segments:
            if t0 <= t <= t1:
                return float(sol(t)[0]) * p_ref
        raise ValueError(f"t: {t!r} s is outside the simulated interval")

    def settling_time(self, target_gauge, tolerance, start=0.0):
        """First time >= start from which |dP - target_gauge| <= tolerance (Pa) holds to the end
        of the run (None if not at the end), refined on the dense solution. An excursion between
        two in-band output points is not seen: use ``output_step`` if the response may ring."""
        keep = self.t >= start
        t, excess = self.t[keep], np.abs(self.gauge[keep] - target_gauge) - tolerance
        if excess.size == 0 or excess[-1] > 0:
            return None
        outside = np.nonzero(excess > 0)[0]
        if outside.size == 0:
            return float(t[0])
        i = outside[-1]

        def f(s):
            return abs(self.pressure_at(s) - self.atmosphere - target_gauge) - tolerance
        if f(t[i]) * f(t[i + 1]) >= 0:
            return float(t[i + 1])
        return float(brentq(f, t[i], t[i + 1], xtol=1e-12))


def _breakpoints(commands, ramps, t_end):
    """Segment ends: 0, every command instant and ramp start or end inside the run, t_end."""
    inner = {c[0] for c in commands} | {ts for ts, _, _ in ramps} | \
        {ts + dur for ts, _, dur in ramps}
    return [0.0] + sorted(t for t in inner if 0 < t < t_end) + [float(t_end)]


def simulate(config, commands, t_end, *, initial_gauge=0.0, volume_ramps=(), output_step=None,
             method="LSODA", rtol=1e-9):
    """Chamber pressure and mass from t = 0 to ``t_end`` (s) under valve ``commands``, a list
    of (t_s, valve, open) with valve in VALVES. All valves start closed; commands at t = 0 act
    at the start, later ones at their instant (the run is split there so each discontinuity is
    handled exactly), commands after t_end are ignored. The chamber starts at ``initial_gauge``
    (Pa) and the configured temperature. ``volume_ramps``: (t_start_s, delta_volume_m3,
    duration_s) linear changes of the chamber volume. ``output_step`` (s): a uniform output
    grid instead of the solver's own steps."""
    if not (math.isfinite(t_end) and t_end > 0):
        raise ValueError(f"t_end: must be a positive number of seconds, got {t_end!r}")
    commands, ramps = _checked_commands(commands), _checked_ramps(volume_ramps, config.base_volume)
    p0 = config.atmosphere_pressure + initial_gauge
    if not p0 > 0:
        raise ValueError(f"initial_gauge: absolute pressure must be positive, got {p0!r} Pa")
    scale = (config.atmosphere_pressure,
             config.atmosphere_pressure * config.base_volume / (R_AIR * config.temperature))
    y = [p0 / scale[0], p0 * config.base_volume / (R_AIR * config.temperature) / scale[1]]
    orifices, is_open = _orifices(config), {name: False for name in VALVES}
    out, segments, k = [], [], 0
    cuts = _breakpoints(commands, ramps, t_end)
    volumes, rates = _volumes(cuts[:-1], config.base_volume, ramps), _volume_rates(cuts, ramps)
    for a, b, v_a, rate in zip(cuts[:-1], cuts[1:], volumes, rates):
        while k < len(commands) and commands[k][0] <= a:
            is_open[commands[k][1]] = commands[k][2]
            k += 1
        seg = (a, float(v_a), float(rate))
        active = [o for o in orifices if is_open.get(o.name, True)]
        grid = None if output_step is None else \
            np.linspace(a, b, max(2, math.ceil((b - a) / output_step) + 1))
        sol = solve_ivp(_rhs(active, seg, config, scale), (a, b), y, method=method, rtol=rtol,
                        atol=1e-12, dense_output=True, t_eval=grid)
        if not sol.success:
            raise RuntimeError(f"chamber integration failed on [{a}, {b}] s: {sol.message}")
        y = sol.y[:, -1]
        out.append(_segment_output(sol, seg, scale, orifices, is_open, config.laminar_ratio))
        segments.append((a, b, sol.sol, scale))
    arrays = [np.concatenate([o[i] for o in out]) for i in range(4)]
    flows = {name: np.concatenate([o[4][name] for o in out]) for name in out[0][4]}
    return ChamberResult(*arrays, flows, config.atmosphere_pressure, segments)


def _segment_output(sol, seg, scale, orifices, is_open, lr):
    """(t, p, m, V, flows) at one segment's output points; closed valves carry 0, the leak
    is always open."""
    t0, v0, rate = seg
    p, m = sol.y[0] * scale[0], sol.y[1] * scale[1]
    v = v0 + rate * (sol.t - t0)
    tc = p * v / (m * R_AIR)
    flows = {o.name: np.array([o.inflow(pi, ti, lr)[0] if is_open.get(o.name, True) else 0.0
                               for pi, ti in zip(p, tc)]) for o in orifices}
    return sol.t, p, m, v, flows


def steady_pressure(config, open_valves):
    """Absolute chamber pressure (Pa) at which the net flow through ``open_valves`` (and the
    leak) vanishes, at the configured temperature. Without a leak and with one valve open,
    that valve's source pressure."""
    for name in open_valves:
        config.source_pressure(name)   # raises on an unknown name
    active = [o for o in _orifices(config) if o.name in open_valves or o.name == "leak"]
    if not active:
        raise ValueError("open_valves: nothing connects the chamber to a source")
    lo, hi = min(o.p_source for o in active), max(o.p_source for o in active)
    if lo == hi:
        return lo
    t, lr = config.temperature, config.laminar_ratio

    def net(p):   # decreases with the chamber pressure p
        return sum(o.inflow(p, t, lr)[0] for o in active)
    return float(brentq(net, lo, hi, xtol=1e-9, rtol=1e-14))


@dataclass(frozen=True)
class SwitchingTimes:
    """Pneumatic phases of one line refresh: read (overpressure) -> suction (erase ON -> OFF)
    -> overpressure (set OFF -> ON, then read again)."""
    to_suction: float           # s, overpressure level -> suction level, vacuum valve only
    to_overpressure: float      # s, suction level -> overpressure level, supply valve only
    suction_gauge: float        # Pa, the steady suction level (leak included)
    overpressure_gauge: float   # Pa, the steady overpressure (= read) level

    @property
    def cycle(self):
        """Pneumatic time of one refresh cycle (s)."""
        return self.to_suction + self.to_overpressure


def _transition(config, start_gauge, valve, final_gauge, band, t_max):
    """Settling time (s) from start_gauge with only ``valve`` open."""
    run = simulate(config, [(0.0, valve, True)], t_max, initial_gauge=start_gauge)
    t = run.settling_time(final_gauge, band)
    if t is None:
        raise ValueError(f"{valve}: the chamber does not settle within {t_max} s")
    return t


def switching_times(config, tolerance=1e3, fraction=0.02, t_max=5.0):
    """Times (s) to move the chamber between its steady levels with one valve open, each to
    within max(tolerance Pa, fraction * |final dP|) of the final dP (the looser of the two)."""
    high = steady_pressure(config, ("supply",)) - config.atmosphere_pressure
    low = steady_pressure(config, ("vacuum",)) - config.atmosphere_pressure
    down = _transition(config, high, "vacuum", low, max(tolerance, fraction * abs(low)), t_max)
    up = _transition(config, low, "supply", high, max(tolerance, fraction * abs(high)), t_max)
    return SwitchingTimes(down, up, low, high)
