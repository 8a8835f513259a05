"""The chamber model against closed forms of the equations it integrates, and its bookkeeping.

Each test names what it compares against and the tolerance it earns; the solver runs at
rtol = 1e-9, so the closed forms are met far inside the 1 % the design needs.
"""
import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from dotfe.units import from_si, to_si
from cell.pneumatics import ChamberConfig, simulate, steady_pressure, switching_times
from cell.valves import (ANR_DENSITY, ANR_TEMPERATURE, R_AIR, ValveConfig, flow_function,
                         orifice_mass_flow)

C = 0.08e-8           # m^3/(s Pa), the default valve
V = 5000e-9           # m^3, the default chamber


def _tau(volume, conductance, temperature):
    """Choked isothermal discharge time constant V / (R T C rho0 sqrt(T0 / T))."""
    return volume / (R_AIR * temperature * conductance * ANR_DENSITY
                     * math.sqrt(ANR_TEMPERATURE / temperature))


def _deep_vacuum(**kw):
    """A vacuum at 1.325 kPa absolute: outflow stays choked (r <= b = 0.4) above 3.3 kPa."""
    return ChamberConfig(vacuum_gauge_pressure=-100e3, **kw)


# ---------------------------------------------------------------- ISO 6358 flow law

def test_conductance_units():
    """1 dm^3/(s bar) = 1e-3 m^3 / (1e5 Pa s) = 1e-8 m^3/(s Pa), both ways."""
    dm3, bar = 1e-3, 1e5
    assert to_si(1.0, "dm3_per_s_bar") == pytest.approx(dm3 / bar, rel=1e-15)
    assert from_si(to_si(0.08, "dm3_per_s_bar"), "dm3_per_s_bar") == pytest.approx(0.08, rel=1e-15)


def test_iso6358_values_by_hand():
    """The ISO 6358 formula evaluated by hand: C = 1 dm^3/(s bar), p1 = 600 kPa, T1 = T0:
    choked q = 1e-8 * 6e5 * 1.185 = 7.11e-3 kg/s; at r = 0.7, b = 0.4 the ellipse gives
    phi = sqrt(1 - 0.5^2); the 2013 exponent m = 1 gives 0.75; T1 = 4 T0 halves the flow."""
    c = to_si(1.0, "dm3_per_s_bar")
    assert orifice_mass_flow(600e3, 100e3, c, 0.4) == pytest.approx(7.11e-3, rel=1e-12)
    assert orifice_mass_flow(600e3, 420e3, c, 0.4) == pytest.approx(7.11e-3 * math.sqrt(0.75),
                                                                    rel=1e-12)
    assert flow_function(0.7, 0.4, subsonic_exponent=1.0) == pytest.approx(0.75, rel=1e-12)
    assert orifice_mass_flow(600e3, 100e3, c, 0.4, t1=4 * ANR_TEMPERATURE) == \
        pytest.approx(7.11e-3 / 2, rel=1e-12)


def test_flow_function_continuous_at_b_and_at_the_laminar_threshold():
    """phi is 1 up to b and the ellipse is 1 at b: jump across b of order eps (here < 1e-6).
    At the threshold the linear continuation starts at the ellipse's value: jump of order
    eps times the ellipse's slope (< 1e-4 for eps = 1e-9). Above it the slope is the finite
    phi(r_lin) / (1 - r_lin) everywhere, so the law is Lipschitz up to r = 1, phi(1) = 0."""
    b, rl, eps = 0.4, 0.999, 1e-9
    assert flow_function(b - eps, b) == 1.0
    assert abs(flow_function(b + eps, b) - 1.0) < 1e-6
    assert abs(flow_function(rl + eps, b) - flow_function(rl - eps, b)) < 1e-4
    slope = flow_function(rl, b) / (1 - rl)
    r = np.linspace(rl, 1.0, 50)
    quotients = -np.diff(flow_function(r, b)) / np.diff(r)
    assert np.allclose(quotients, slope, rtol=1e-9)
    assert flow_function(1.0, b) == 0.0


def test_flow_reverses_with_the_pressure_difference_and_vanishes_at_equal_pressures():
    """Swapping the ports swaps the sign exactly (same temperatures); equal pressures give
    zero; near equilibrium the regularized flow is linear in dP (doubling dP doubles it within
    1e-3; the unregularized ellipse would give sqrt 2)."""
    p = 101325.0
    for p2 in (40e3, 95e3, 101e3, p - 1.0):
        assert orifice_mass_flow(p, p2, C, 0.4) == -orifice_mass_flow(p2, p, C, 0.4)
        assert orifice_mass_flow(p, p2, C, 0.4) > 0
    assert orifice_mass_flow(p, p, C, 0.4) == 0.0
    q1, q2 = orifice_mass_flow(p + 1.0, p, C, 0.4), orifice_mass_flow(p + 2.0, p, C, 0.4)
    assert q2 / q1 == pytest.approx(2.0, rel=1e-3)


# ---------------------------------------------------------------- chamber against closed forms

def test_isothermal_choked_discharge_is_exponential():
    """Closed form: while r <= b, dm/dt = -C p rho0 sqrt(T0/T) and p = m R T / V, so
    p(t) = p_i exp(-t / tau), tau = V / (R T C rho0 sqrt(T0/T)). Compared over 0.15 s
    (141 -> 13 kPa, choked throughout) within 1e-6 relative (the test's bound; 1 % needed).
    settling_time against the same closed form: a 20 +- 5 kPa absolute band is entered when
    p = 25 kPa, at t = tau ln(p_i / 25 kPa), within 1e-6 relative."""
    config = _deep_vacuum()
    p_i, tau = config.atmosphere_pressure + 40e3, _tau(V, C, config.temperature)
    run = simulate(config, [(0.0, "vacuum", True)], 0.15, initial_gauge=40e3, output_step=1e-3)
    assert np.max(np.abs(run.pressure / (p_i * np.exp(-run.t / tau)) - 1)) < 1e-6
    target = 20e3 - config.atmosphere_pressure
    short = simulate(config, [(0.0, "vacuum", True)], tau * math.log(p_i / 16e3),
                     initial_gauge=40e3)
    assert short.settling_time(target, 5e3) == pytest.approx(tau * math.log(p_i / 25e3),
                                                             rel=1e-6)


def test_isothermal_choked_fill_is_linear():
    """Closed form: while p / p_s <= b the inflow C p_s rho0 sqrt(T0/T) is constant, so
    dp/dt = R T C p_s rho0 sqrt(T0/T) / V. Supply 401 kPa absolute, b = 0.5, chamber from
    11 kPa, T = 313.15 K (so the sqrt(T0/T) factor counts); 25 ms stays choked (p < 200 kPa).
    Within 1e-6 relative of the rise."""
    config = ChamberConfig(supply_gauge_pressure=300e3, temperature=313.15,
                           supply_valve=ValveConfig(critical_ratio=0.5))
    p_s, t = config.atmosphere_pressure + 300e3, config.temperature
    run = simulate(config, [(0.0, "supply", True)], 0.025, initial_gauge=-90e3, output_step=1e-3)
    slope = R_AIR * t * C * p_s * ANR_DENSITY * math.sqrt(ANR_TEMPERATURE / t) / V
    rise = run.pressure - run.pressure[0]
    assert run.pressure[-1] < 0.5 * p_s
    assert np.max(np.abs(rise[1:] / (slope * run.t[1:]) - 1)) < 1e-6


def test_adiabatic_choked_discharge():
    """Model as written with n = 1.4: dp/dt = -(n R Tc / V) q, dm/dt = -q, so p ~ m^n and
    Tc = T_i (p/p_i)^((n-1)/n). With q = C p rho0 sqrt(T0/Tc):
    d(p/p_i)/dt = -(n/tau) (p/p_i)^(1 + (n-1)/(2n)), tau at T_i, hence
    p/p_i = (1 + (n-1)/2 * t/tau)^(-2n/(n-1)). Compared within 1e-6 relative over 0.12 s
    (choked throughout), and Tc against the isentrope within 1e-6."""
    n = 1.4
    config = _deep_vacuum(polytropic_exponent=n)
    p_i, tau = config.atmosphere_pressure + 40e3, _tau(V, C, config.temperature)
    run = simulate(config, [(0.0, "vacuum", True)], 0.12, initial_gauge=40e3, output_step=1e-3)
    closed = p_i * (1 + 0.5 * (n - 1) * run.t / tau) ** (-2 * n / (n - 1))
    assert run.pressure[-1] > 3.4e3
    assert np.max(np.abs(run.pressure / closed - 1)) < 1e-6
    isentrope = config.temperature * (run.pressure / p_i) ** ((n - 1) / n)
    assert np.max(np.abs(run.temperature / isentrope - 1)) < 1e-6


@pytest.mark.parametrize("n", [1.0, 1.4])
def test_closed_chamber_volume_change_follows_the_polytrope(n):
    """All valves closed, the volume grows by 10 % in a 10 ms ramp: p V^n stays constant
    (Boyle for n = 1, the adiabat for n = 1.4), within 1e-7 relative."""
    config = ChamberConfig(polytropic_exponent=n)
    run = simulate(config, [], 0.03, volume_ramps=[(0.005, 0.1 * V, 0.01)], output_step=1e-3)
    assert run.volume[-1] == pytest.approx(1.1 * V, rel=1e-12)
    invariant = run.pressure * run.volume ** n
    assert np.max(np.abs(invariant / invariant[0] - 1)) < 1e-7


def test_many_overlapping_ramps_keep_the_volume_and_boyle():
    """200 ramps as a line's snaps make them (random starts, +-0.5 mm^3, 50-150 us, many
    overlapping), valves closed, isothermal: the volume at every output point equals the sum of
    the ramps' done parts computed ramp by ramp (1e-12 relative), ends at V0 + sum dV, and
    p V stays p0 V0 (1e-7 relative)."""
    rng = np.random.default_rng(3)
    ramps = [(float(ts), float(dv), float(dur)) for ts, dv, dur in
             zip(rng.uniform(0.0, 0.02, 200), rng.choice([-0.5e-9, 0.5e-9], 200),
                 rng.uniform(50e-6, 150e-6, 200))]
    run = simulate(ChamberConfig(), [], 0.025, volume_ramps=ramps, output_step=1e-4)
    by_hand = [V + sum(dv * min(max((t - ts) / dur, 0.0), 1.0) for ts, dv, dur in ramps)
               for t in run.t]
    assert np.max(np.abs(run.volume / by_hand - 1)) < 1e-12
    assert run.volume[-1] == pytest.approx(V + sum(r[1] for r in ramps), rel=1e-12)
    invariant = run.pressure * run.volume
    assert np.max(np.abs(invariant / invariant[0] - 1)) < 1e-7


def test_mass_is_conserved_and_the_gas_law_holds():
    """Three valves and a leak switching, plus two dot-sweep volume ramps, isothermal:
    (1) m(t) - m(0) equals the trapezoid integral of the reported net valve flows (20 us grid)
    within 1e-5 of the gas that passed the valves; (2) p V = m R T within 1e-7 relative at all
    times (p and m are integrated as separate states, so this checks the energy equation)."""
    config = ChamberConfig(leak_conductance=0.005e-8)
    commands = [(0.0, "vacuum", True), (0.08, "vacuum", False), (0.08, "supply", True),
                (0.15, "vent", True), (0.15, "supply", False), (0.2, "vent", False)]
    ramps = [(0.05, -120e-9, 5e-4), (0.12, 200e-9, 5e-4)]
    run = simulate(config, commands, 0.25, initial_gauge=40e3, volume_ramps=ramps,
                   output_step=2e-5)
    assert set(run.flows) == {"supply", "vacuum", "vent", "leak"}
    gained = cumulative_trapezoid(run.net_flow, run.t, initial=0.0)
    passed = np.trapezoid(sum(np.abs(q) for q in run.flows.values()), run.t)
    assert np.max(np.abs(run.mass - run.mass[0] - gained)) < 1e-5 * passed
    law = run.pressure * run.volume / (run.mass * R_AIR * config.temperature)
    assert np.max(np.abs(law - 1)) < 1e-7


# ---------------------------------------------------------------- steady states and switching

def test_steady_state_is_the_source_pressure_without_a_leak():
    """One valve open, no leak: the net flow vanishes only at that source's pressure, and a
    1 s run from the opposite level ends there within 1 Pa."""
    config = ChamberConfig()
    for valve, start in (("supply", -60e3), ("vacuum", 40e3), ("vent", 40e3)):
        p_s = config.source_pressure(valve)
        assert steady_pressure(config, (valve,)) == p_s
        run = simulate(config, [(0.0, valve, True)], 1.0, initial_gauge=start)
        assert abs(run.pressure[-1] - p_s) < 1.0


def test_steady_state_with_a_leak_balances_two_choked_flows():
    """Closed form: vacuum valve choked out (C_v p rho0) against a leak choked in
    (C_l p_atm rho0) settles at p = (C_l / C_v) p_atm = 10.13 kPa (r = 0.23 < 0.4 and
    0.1 < 0.5 keep both choked). The approach is exponential with tau = 63 ms: after 1.5 s
    e^-24 of the step is left. steady_pressure and the run within 1e-6 relative."""
    config = ChamberConfig(vacuum_gauge_pressure=-99e3, leak_conductance=0.1 * C)
    expected = 0.1 * config.atmosphere_pressure
    assert steady_pressure(config, ("vacuum",)) == pytest.approx(expected, rel=1e-9)
    run = simulate(config, [(0.0, "vacuum", True)], 1.5)
    assert run.pressure[-1] == pytest.approx(expected, rel=1e-6)


def test_bigger_conductance_switches_faster():
    """Flow scales with C at fixed pressures, so the whole transient scales as 1/C: doubling
    every valve's C halves both switching times (within 1e-3; the settle band is fixed)."""
    base = ChamberConfig()
    fast_valve = ValveConfig(conductance=2 * C)
    fast = replace(base, supply_valve=fast_valve, vacuum_valve=fast_valve)
    slow_times, fast_times = switching_times(base), switching_times(fast)
    assert slow_times.suction_gauge == base.vacuum_gauge_pressure
    assert slow_times.overpressure_gauge == base.supply_gauge_pressure
    assert fast_times.to_suction == pytest.approx(slow_times.to_suction / 2, rel=1e-3)
    assert fast_times.to_overpressure == pytest.approx(slow_times.to_overpressure / 2, rel=1e-3)


def _band_entry(run, start, end, target, band):
    """Time after ``start`` from which |dP - target| <= band holds up to ``end``, read off the
    run's uniform output grid: the last sample outside the band and the next one, the band
    edge between them linearly interpolated."""
    keep = (run.t >= start) & (run.t <= end)
    t, excess = run.t[keep], np.abs(run.gauge[keep] - target) - band
    i = np.nonzero(excess > 0)[0][-1]
    return t[i] + (t[i + 1] - t[i]) * excess[i] / (excess[i] - excess[i + 1]) - start


@pytest.mark.parametrize("leak", [0.0, 0.01e-8])
def test_switching_times_are_what_a_refresh_cycle_of_the_chamber_takes(leak):
    """One time-stepped run through a refresh's valve commands (from the read level, vacuum
    open for 0.6 s, then supply open for 0.6 s), sampled every 20 us: the time each phase takes
    to enter its settle band (max(1 kPa, 2 % of the level), around the level the run settles
    at, not steady_pressure's) is switching_times', and their sum is its cycle. With a leak the
    levels are not the sources' pressures. Within 1e-6 s (1e-5 of the times): the interpolated
    crossing on the 20 us grid is off by at most h^2 / (8 tau) = 1e-9 s, the solver runs at
    rtol 1e-9, and after 0.6 s (8 time constants of 63 ms past the band) each plateau is within
    1e-3 Pa of the steady level (checked), which moves a band entry by under 1e-7 s (the
    pressure still moves 15 kPa/s at the band's edge)."""
    config = ChamberConfig(leak_conductance=leak)
    times = switching_times(config)
    t1, t2 = 0.6, 1.2
    commands = [(0.0, "vacuum", True), (t1, "vacuum", False), (t1, "supply", True)]
    run = simulate(config, commands, t2, initial_gauge=times.overpressure_gauge,
                   output_step=2e-5)
    low, high = run.gauge[run.t <= t1][-1], run.gauge[-1]
    assert low == pytest.approx(times.suction_gauge, abs=1e-3)
    assert high == pytest.approx(times.overpressure_gauge, abs=1e-3)
    down = _band_entry(run, 0.0, t1, low, max(1e3, 0.02 * abs(low)))
    up = _band_entry(run, t1, t2, high, max(1e3, 0.02 * abs(high)))
    assert down == pytest.approx(times.to_suction, abs=1e-6)
    assert up == pytest.approx(times.to_overpressure, abs=1e-6)
    assert down + up == pytest.approx(times.cycle, abs=2e-6)


# ---------------------------------------------------------------- bad input

@pytest.mark.parametrize("make, name", [
    (lambda: ChamberConfig(base_volume=-1e-6), "base_volume"),
    (lambda: ValveConfig(critical_ratio=1.2), "critical_ratio"),
    (lambda: ValveConfig(critical_ratio=0.0), "critical_ratio"),
    (lambda: ChamberConfig(polytropic_exponent=1.6), "polytropic_exponent"),
    (lambda: ChamberConfig(laminar_ratio=0.3), "laminar_ratio"),
    (lambda: flow_function(0.5, 1.0), "critical_ratio"),
    (lambda: simulate(ChamberConfig(), [(0.0, "pressure", True)], 0.1), "unknown valve 'pressure'"),
    (lambda: simulate(ChamberConfig(), [(0.0, "supply", True)], 0.1,
                      volume_ramps=[(0.0, -2 * V, 1e-3)]), "volume_ramps"),
])
def test_bad_input_is_refused_in_one_line(make, name):
    """Each bad value raises ValueError with a single-line message naming it."""
    with pytest.raises(ValueError) as err:
        make()
    assert name in str(err.value) and "\n" not in str(err.value)
