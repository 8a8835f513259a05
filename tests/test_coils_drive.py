"""Drive-circuit transients in ngspice: RL step, energy balance, polarity, shared supply,
the pulse library. Skipped, with the reason, where ngspice's library is missing."""
import dataclasses

import numpy as np
import pytest

from coils import spice
from coils.config import BridgeConfig, CoilSystemConfig, CoreConfig, SupplyConfig
from coils.drive import PULSE_START, PulseLibrary, circuit_spec, simulate

REASON = spice.ngspice_missing_reason()
pytestmark = pytest.mark.needs_library("ngspice", REASON)   # tests/conftest.py

R_COIL, L_COIL = 5.312, 35.6e-6
# The air-core coil: a linear inductor, the circuit these closed forms describe (the cored
# coil's saturating drive is tested in test_coils_nonlinear.py).
CONFIG = CoilSystemConfig(core=CoreConfig(enabled=False))
# A stiff rail (1 F, 1 mohm) and 1 ns gate edges: the circuit reduces to an RL step.
STIFF = dataclasses.replace(
    CONFIG, supply=SupplyConfig(source_resistance=1e-3, bulk_capacitance=1.0, bulk_esr=1e-3),
    bridge=BridgeConfig(switching_time=1e-9))


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    return PulseLibrary(tmp_path_factory.mktemp("pulses"))


def test_rl_step_response_matches_closed_form(library):
    """i(t) = V / R_t (1 - exp(-t R_t / L)), R_t = R + 2 R_on (two switches conduct):
    within 1 % of the final current over the whole rise (the issue's bound)."""
    spec, w, _ = simulate(STIFF, R_COIL, L_COIL, (1,), library=library)
    r_total = R_COIL + 2 * STIFF.bridge.on_resistance
    t = w["time"] - PULSE_START
    rise = (t > 0) & (t < spec["coils"][0]["width"])
    final = STIFF.supply.voltage / r_total
    exact = final * (1 - np.exp(-t[rise] * r_total / L_COIL))
    assert np.max(np.abs(w["i_vcoil0"][rise] - exact)) < 0.01 * final


@pytest.mark.parametrize("mode, polarities", [("voltage", (1,)), ("current", (1,)),
                                              ("voltage", (1, -1, 1, 1))])
def test_energy_balance_closes(library, mode, polarities):
    """Source = source R + ESR + capacitor change + copper + switches + magnetic energy left,
    within 1 % of the source energy (the issue's bound)."""
    _, _, summary = simulate(CONFIG, R_COIL, L_COIL, polarities, library=library, mode=mode)
    balance = summary.balance
    assert balance.source > 0
    assert abs(balance.residual) < 0.01 * balance.source


def test_negative_polarity_reverses_current(library):
    """Field down (erase) is the mirror of field up: the same waveform with the opposite
    sign. Compared at fixed times on the rise and the plateau (the two runs have their own
    time steps, so 1e-3 of the peak for interpolation)."""
    spec, up, _ = simulate(CONFIG, R_COIL, L_COIL, (1,), library=library)
    _, down, _ = simulate(CONFIG, R_COIL, L_COIL, (-1,), library=library)
    times = PULSE_START + np.array([2e-6, 5e-6, 10e-6, 50e-6, 150e-6])
    i_up = np.interp(times, up["time"], up["i_vcoil0"])
    i_down = np.interp(times, down["time"], down["i_vcoil0"])
    assert np.all(i_up > 0)
    assert np.allclose(i_down, -i_up, atol=1e-3 * np.max(i_up))


def test_chopper_holds_current_in_its_band(library):
    """Current mode: the current stays within setpoint +- band/2 (plus 2 % for the finite
    gate edges) over the second half of the pulse."""
    spec, w, _ = simulate(CONFIG, R_COIL, L_COIL, (1,), library=library, mode="current")
    coil = spec["coils"][0]
    t = w["time"]
    late = (t > coil["delay"] + coil["width"] / 2) & (t < coil["delay"] + coil["width"])
    i = np.abs(w["i_vcoil0"][late])
    tolerance = 0.5 * coil["band"] + 0.02 * coil["setpoint"]
    assert np.all(np.abs(i - coil["setpoint"]) < tolerance)


def test_shared_supply_droops_and_fields_sag(library):
    """Four coils at once draw four times the rail current: the rail droops more than for
    one coil and each coil's end-of-pulse current (hence its field) is lower."""
    _, _, one = simulate(CONFIG, R_COIL, L_COIL, (1,), library=library)
    _, _, four = simulate(CONFIG, R_COIL, L_COIL, (1, 1, 1, 1), library=library)
    assert four.rail_droop > 2 * one.rail_droop
    assert max(four.end_of_pulse_current) < one.end_of_pulse_current[0]


def test_pulse_library_caches_as_data(tmp_path):
    """The second identical request is a hit; the file loads with allow_pickle=False."""
    lib = PulseLibrary(tmp_path)
    spec = circuit_spec(CONFIG, R_COIL, L_COIL, (1,))
    first = lib.run(spec)
    second = lib.run(spec)
    assert (lib.misses, lib.hits) == (1, 1)
    assert np.array_equal(first["i_vcoil0"], second["i_vcoil0"])
    with np.load(lib.path(spec), allow_pickle=False) as data:
        assert "time" in data.files
    other = circuit_spec(CONFIG, R_COIL, 2 * L_COIL, (1,))
    assert lib.path(other) != lib.path(spec)
