"""The coil with a soft-magnetic core in the drive circuit: its flux-linkage table from the FE
model, and the flux-state (saturating) coil in ngspice -- linear limit, energy balance,
saturation. Every cache (pulses and flux tables) lives in tmp dirs. The FE tables take about
12 s per current, hence the slow marks."""
import dataclasses

import numpy as np
import pytest

from coils import spice
from coils.config import CoilSystemConfig, CoreConfig
from coils.drive import (PULSE_START, PulseLibrary, circuit_spec, core_flux_table,
                         energy_balance, incremental_inductance, magnetic_energy, simulate)
from coils.geometry import coil_properties

REASON = spice.ngspice_missing_reason()
needs_ngspice = pytest.mark.needs_library("ngspice", REASON)   # tests/conftest.py

CONFIG = CoilSystemConfig()
R_COIL = coil_properties(CONFIG.coil).resistance
AIR = dataclasses.replace(CONFIG, core=CoreConfig(enabled=False))
SATURATING = dataclasses.replace(CONFIG, core=CoreConfig(enabled=True))
# mu_r 1000 as the default core, but J_s = 1000 T: the core stays linear at any current here.
LINEAR = dataclasses.replace(CONFIG, core=CoreConfig(enabled=True,
                                                     saturation_polarization=1e3))


def _table_part(table):
    """The FE points of a table (without the far extension point)."""
    return np.array(table["current"][:-1]), np.array(table["linkage"][:-1])


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    return PulseLibrary(tmp_path_factory.mktemp("pulses"))


@pytest.fixture(scope="module")
def linear_table(library):
    return core_flux_table(LINEAR, R_COIL, library.directory / "flux", points=3)


@pytest.fixture(scope="module")
def saturating_table(library):
    return library.flux_table(SATURATING, R_COIL)


def test_magnetic_energy_of_a_linear_table():
    """psi = L i: int i dpsi = psi^2 / (2 L), either sign, also between breakpoints."""
    table = {"current": [0.0, 1.0, 3.0, 30.0], "linkage": [0.0, 2e-4, 6e-4, 6e-3]}
    for psi in (1e-4, -4e-4, 6e-4, 1e-3):
        assert magnetic_energy(table, psi) == pytest.approx(psi ** 2 / (2 * 2e-4), rel=1e-12)


def test_air_core_netlist_is_unchanged_and_core_netlist_has_a_flux_node():
    """Air core: a plain inductor, no flux table. Core: no inductor, a flux node and the
    behavioural coil current (tables given, no FE run here)."""
    table = {"current": [0.0, 1.0, 3.0, 30.0], "linkage": [0.0, 2e-4, 4e-4, 1.4e-3]}
    air = circuit_spec(AIR, R_COIL, 35.6e-6, (1,))
    assert "flux_table" not in air["coils"][0]
    assert "Lcoil0" in str(spice.build_circuit(air))
    core = circuit_spec(SATURATING, R_COIL, 173e-6, (1,), flux_table=table)
    netlist = str(spice.build_circuit(core))
    assert "Lcoil0" not in netlist and "Bcoil0" in netlist and "psi0" in netlist
    # timing follows the largest (end) and smallest (step) incremental inductance
    assert core["end_time"] == pytest.approx(PULSE_START + 200e-6 + 8 * 2e-4 / R_COIL + 5e-6)
    assert core["max_step"] == pytest.approx(min(1e-3 / 27 / R_COIL / 50, 200e-6 / 400))


@pytest.mark.slow
def test_flux_table_is_cached_as_data(tmp_path):
    """A second call reads the .npz (allow_pickle=False) instead of solving again."""
    first = core_flux_table(LINEAR, R_COIL, tmp_path, points=2)
    files = list(tmp_path.glob("*.npz"))
    assert len(files) == 1
    with np.load(files[0], allow_pickle=False) as data:
        assert np.allclose(data["linkage"], first["linkage"][:-1])
    assert core_flux_table(LINEAR, R_COIL, tmp_path, points=2) == first


@pytest.mark.slow
@needs_ngspice
def test_linear_core_matches_the_constant_inductance_circuit(library, linear_table):
    """A core that stays linear: its table is psi = L i (chord constant to 1e-4) and the
    flux-state coil's transient is the constant-L circuit's within 1 % of the peak."""
    current, psi = _table_part(linear_table)
    chord = psi[1:] / current[1:]
    assert np.ptp(chord) < 1e-4 * chord.mean()
    l_core = float(chord[-1])
    spec, w, _ = simulate(LINEAR, R_COIL, l_core, (1,), library=library,
                          flux_table=linear_table)
    assert "flux_table" in spec["coils"][0]
    _, w_lin, _ = simulate(AIR, R_COIL, l_core, (1,), library=library)
    i_lin = np.interp(w["time"], w_lin["time"], w_lin["i_vcoil0"])
    peak = np.max(np.abs(w_lin["i_vcoil0"]))
    assert np.max(np.abs(w["i_vcoil0"] - i_lin)) < 0.01 * peak


@pytest.mark.slow
@needs_ngspice
@pytest.mark.parametrize("mode, cut", [("voltage", 0.5), ("voltage", None), ("current", None)])
def test_saturating_coil_energy_balance_closes(library, saturating_table, mode, cut):
    """Source = source R + ESR + capacitor change + copper + switches + magnetic energy left
    (int i dpsi along the core's curve), within 1 % of the source energy; ``cut`` ends the
    run mid-pulse, so most of the energy is still in the core. The magnetic energy of the
    table agrees with int i dpsi along the waveform."""
    spec = circuit_spec(SATURATING, R_COIL, 173e-6, (1,), mode=mode,
                        flux_table=saturating_table)
    if cut is None:
        w = library.run(spec)
    else:
        spec["end_time"] = PULSE_START + cut * spec["coils"][0]["width"]
        w = spice.run_transient(spec)
    balance = energy_balance(spec, w)
    assert balance.source > 0
    assert abs(balance.residual) < 0.01 * balance.source
    along = float(np.trapezoid(w["i_vcoil0"], w["psi_coil0"]))
    assert balance.magnetic_left == pytest.approx(along, abs=1e-3 * balance.source)
    if cut is not None:
        assert balance.magnetic_left > 0.05 * balance.source


@pytest.mark.slow
@needs_ngspice
def test_saturating_core_current_rises_faster_past_the_knee(library, saturating_table):
    """The default iron core saturates within the drive's reach: incremental inductance at
    the top of the table well under half its initial value. The circuit follows the table
    (i = I(psi) to 0.2 % of the peak), and once psi passes the knee (incremental L down to
    half) the current runs ahead of the linear circuit with the initial inductance, by more
    than 10 % somewhere on the rise."""
    mid, l_inc = incremental_inductance(saturating_table)
    assert l_inc[-1] < 0.5 * l_inc[0]
    current, psi = _table_part(saturating_table)
    spec, w, _ = simulate(SATURATING, R_COIL, 173e-6, (1,), library=library)
    i = w["i_vcoil0"]
    peak = np.max(np.abs(i))
    flux = w["psi_coil0"]   # odd curve: the current rings slightly negative after turn-off
    assert np.max(np.abs(i - np.sign(flux) * np.interp(np.abs(flux), psi, current))) \
        < 2e-3 * peak
    _, w_lin, _ = simulate(AIR, R_COIL, float(l_inc[0]), (1,), library=library)
    t = w["time"]
    i_lin = np.interp(t, w_lin["time"], w_lin["i_vcoil0"])
    knee_psi = saturating_table["linkage"][int(np.argmax(l_inc < 0.5 * l_inc[0]))]
    end = spec["coils"][0]["delay"] + spec["coils"][0]["width"]
    past = (w["psi_coil0"] > knee_psi) & (t < end)
    assert past.any()
    assert np.all(i[past] >= i_lin[past])
    assert np.max(i[past] / i_lin[past]) > 1.1
