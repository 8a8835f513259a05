"""Every use of PySpice and ngspice: the drive-circuit netlist and its transient.

The circuit: an ideal source behind ``source_resistance`` feeds the rail; a bulk capacitor
(with its ESR) holds the rail up; each coil hangs between the two legs of its own H-bridge of
four N-channel MOSFETs (SPICE level 1, bulk tied to source) with a body diode across each.
A coil is its resistance in series with its inductance: a linear inductor (air core), or,
where the spec gives the coil a ``flux_table`` (a soft-magnetic core), a flux-state element:
node psi<k> integrates the coil's voltage (a behavioural current source v(m, b) charging
1/PSI_SCALE farad, so v(psi) = PSI_SCALE * psi, psi = int v dt) and a behavioural current
source i = I(psi) -- the inverse of the core's flux-linkage curve, piecewise linear through
the table, odd in psi -- carries the coil current. No hysteresis: the energy the coil holds
is int i dpsi, a function of psi alone. Positive polarity turns on the high
switch of leg A and the low switch of leg B (current A -> B, field up: sets a dot), negative
polarity the other pair (field down: erases). When the gates turn off, the current decays
through the opposite pair's body diodes back into the rail (fast decay).

In ``current`` mode a hysteretic chopper regulates the coil current: a voltage-controlled
switch with hysteresis (SPICE ``SW`` model, VT = 0, VH = band / 2) turns the high-side gate on
while |i| < setpoint - band/2 and off above setpoint + band/2; with the high side off the
current free-wheels through the low switch and the other low switch's body diode (slow decay).

Every switch has a 0 V source in series so its current is known, and every loss can be
booked (``coils.drive`` does the energy balance). Transients run in a separate process
(multiprocessing, spawn) that is replaced every ``TASKS_PER_WORKER`` runs, because ngspice
keeps memory across runs (PySpice issues #246, #373); a dead worker is replaced, not fatal.

The library: Debian ships ngspice as ``libngspice0`` (libngspice.so.0) while PySpice 1.5 looks
for an unversioned libngspice.so (PySpice issues #117, #174, #194), so LIBRARY_PATH is set from
ctypes.util.find_library. PySpice 1.5 knows ngspice up to version 34 and warns 'Unsupported
Ngspice version' for later ones (issues #181, #379); that warning is known and filtered, the
version itself is checked here (MIN_NGSPICE_VERSION) and reported with every result.
"""
import atexit
import ctypes
import ctypes.util
import logging
import math
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

import numpy as np

INSTALL_HINT = "ngspice not found: install it with 'apt-get install libngspice0' (Debian/Ubuntu)"
MIN_NGSPICE_VERSION = 30   # shared-library API with the vector callbacks PySpice uses
TASKS_PER_WORKER = 40
CIRCUIT_VERSION = 4         # bump whenever the netlist changes: it keys the pulse library
THERMAL_VOLTAGE = 0.025852  # V, kT/q at 300 K
DIODE_EMISSION = 1.5        # a power-diode ideality factor, design choice
COSS, CISS = 200e-12, 1e-9  # F: output and input capacitance, small SO-8 MOSFET order
GATE_RESISTANCE = 10.0      # ohm: gate driver plus gate resistor, design choice
PSI_SCALE = 1e4             # V per weber-turn at a flux node: psi ~ 1e-4 Wb lands near 1 V,
                            # well above vntol, so the flux is solved to reltol
FLUX_LEAK = 1e9             # ohm across a flux node: a DC path (time constant 1e5 s)


# Tight tolerances first; looser ones only if ngspice gives up ("timestep too small").
SOLVER_OPTIONS = ({"reltol": 1e-4, "abstol": 1e-9, "vntol": 1e-6, "method": "gear", "itl4": 100},
                  {"reltol": 1e-3, "abstol": 1e-8, "vntol": 1e-5, "method": "trap",
                   "itl4": 200})


class NgspiceMissing(RuntimeError):
    """ngspice's shared library cannot be loaded; the message says what to install."""


class _KnownWarnings(logging.Filter):
    """Drop PySpice's messages that are known and harmless here."""
    KNOWN = ("Unsupported Ngspice version", "spinit", "initialization file")

    def filter(self, record):
        return not any(text in record.getMessage() for text in self.KNOWN)


def library_path():
    """The ngspice shared library's name or path, or None where there is none."""
    found = ctypes.util.find_library("ngspice")
    for name in ([found] if found else []) + ["libngspice.so.0", "libngspice.so"]:
        try:
            ctypes.CDLL(name)
            return name
        except OSError:
            continue
    return None


def ngspice_missing_reason():
    """None when ngspice can be loaded, else the one-line reason (for pytest.skip)."""
    return None if library_path() else INSTALL_HINT


def require_ngspice():
    if library_path() is None:
        raise NgspiceMissing(INSTALL_HINT)


def _ngspice():
    """The process's NgSpiceShared instance, with the library path set and warnings filtered."""
    require_ngspice()
    for name in ("PySpice", "PySpice.Spice.NgSpice.Shared"):
        logging.getLogger(name).addFilter(_KnownWarnings())
    logging.getLogger("PySpice.Spice.NgSpice.Shared.NgSpiceShared").addFilter(_KnownWarnings())
    from PySpice.Spice.NgSpice.Shared import NgSpiceShared
    NgSpiceShared.LIBRARY_PATH = library_path()
    shared = NgSpiceShared.new_instance()
    version = int(shared.ngspice_version)
    if version < MIN_NGSPICE_VERSION:
        raise NgspiceMissing(f"ngspice {version} is too old (need {MIN_NGSPICE_VERSION} or "
                             f"later): install a newer libngspice0")
    return shared, version


def _gate_pwl(start, width, edge, level, end_time):
    """Piecewise-linear gate drive: 0, up to ``level`` at ``start``, down after ``width``."""
    points = [(0.0, 0.0), (start, 0.0), (start + edge, level), (start + width, level),
              (start + width + edge, 0.0), (max(end_time, start + width + 2 * edge), 0.0)]
    return [(t, v) for t, v in points]


def _add_models(circuit, bridge, coils):
    kp = 1.0 / (bridge["on_resistance"] * (bridge["gate_drive"] - bridge["threshold_voltage"]))
    circuit.model("nsw", "NMOS", level=1, vto=bridge["threshold_voltage"], kp=kp)
    i_s = 1.0 / math.expm1(bridge["diode_forward_voltage"] / (DIODE_EMISSION * THERMAL_VOLTAGE))
    circuit.model("dbody", "D", IS=i_s, N=DIODE_EMISSION, RS=0.01)
    for k, coil in enumerate(coils):
        if coil["mode"] == "current":
            circuit.model(f"swc{k}", "SW", VT=0.0, VH=0.5 * coil["band"], RON=1.0, ROFF=1e9)


def _add_switch(circuit, name, top, drain, source, gate):
    """A MOSFET with its body diode and output capacitance, its gate behind a resistor and
    gate capacitance, its current sensed by V<name> from ``top``. The capacitances (of the
    order of small SO-8 MOSFETs') also keep ngspice's timestep from collapsing at the
    switching edges of the floating high-side nodes."""
    circuit.V(name, top, drain, 0.0)
    circuit.MOSFET(name, drain, f"{gate}i", source, source, model="nsw")
    circuit.D(name, source, drain, model="dbody")
    circuit.C(f"oss{name}", drain, source, COSS)
    circuit.R(f"g{name}", gate, f"{gate}i", GATE_RESISTANCE)
    circuit.C(f"gs{name}", f"{gate}i", source, CISS)


def _add_coil(circuit, k, coil, bridge, end_time):
    """Bridge k: legs a{k}, b{k}; switches q1 (high a), q2 (low a), q3 (high b), q4 (low b)."""
    a, b = f"a{k}", f"b{k}"
    switches = {1: ("rail", a), 2: (a, circuit.gnd), 3: ("rail", b), 4: (b, circuit.gnd)}
    for q, (top, source) in switches.items():
        _add_switch(circuit, f"q{q}_{k}", top, f"d{q}_{k}", source, f"g{q}_{k}")
    circuit.V(f"coil{k}", a, f"c{k}", 0.0)
    circuit.R(f"coil{k}", f"c{k}", f"m{k}", coil["resistance"])
    if "flux_table" in coil:
        _add_flux_coil(circuit, k, coil["flux_table"], f"m{k}", b)
    else:
        circuit.L(f"coil{k}", f"m{k}", b, coil["inductance"])
    high, low = (1, 4) if coil["polarity"] > 0 else (3, 2)
    sources = {1: a, 2: circuit.gnd, 3: b, 4: circuit.gnd}
    window = _gate_pwl(coil["delay"], coil["width"], bridge["switching_time"],
                       bridge["gate_drive"], end_time)
    for q in (1, 2, 3, 4):
        if q == high and coil["mode"] == "current":
            _add_chopper(circuit, k, coil, bridge, window, f"g{q}_{k}", sources[q])
        elif q in (high, low):
            circuit.PieceWiseLinearVoltageSource(f"g{q}_{k}", f"g{q}_{k}", sources[q],
                                                 values=window)
        else:
            circuit.V(f"g{q}_{k}", f"g{q}_{k}", sources[q], 0.0)


def flux_pwl_points(table):
    """(psi, i) breakpoints of the odd current-of-flux curve from a table of i >= 0."""
    current = np.asarray(table["current"], float)
    psi = np.asarray(table["linkage"], float)
    if current[0] != 0 or psi[0] != 0 or np.any(np.diff(psi) <= 0) or np.any(np.diff(current) <= 0):
        raise ValueError("flux_table: needs (0, 0) first and increasing current and linkage")
    return np.concatenate([-psi[:0:-1], psi]), np.concatenate([-current[:0:-1], current])


def _add_flux_coil(circuit, k, table, plus, minus):
    """The saturating coil k between ``plus`` and ``minus``: flux node psi<k> and the
    behavioural coil current I(psi) (see the module docstring)."""
    node = f"psi{k}"
    circuit.BehavioralSource(f"flux{k}", circuit.gnd, node,
                             current_expression=f"v({plus}, {minus})")
    circuit.C(f"flux{k}", node, circuit.gnd, 1.0 / PSI_SCALE)
    circuit.R(f"flux{k}", node, circuit.gnd, FLUX_LEAK)
    psi, current = flux_pwl_points(table)
    pairs = ", ".join(f"{PSI_SCALE * p:.12g}, {i:.12g}" for p, i in zip(psi, current))
    circuit.BehavioralSource(f"coil{k}", plus, minus,
                             current_expression=f"pwl(v({node}), {pairs})")


def _add_chopper(circuit, k, coil, bridge, window, gate, source):
    """The hysteretic current regulator of coil k acting on its high-side gate: switch
    chop{k} pulls node st{k} (pulled up to 1 V, filtered to a 100 ns edge) low while the
    current is above the band or the window is shut; the gate follows st{k}."""
    scaled = [(t, v / bridge["gate_drive"]) for t, v in window]
    circuit.PieceWiseLinearVoltageSource(f"win{k}", f"win{k}", circuit.gnd, values=scaled)
    circuit.BehavioralSource(
        f"ctl{k}", f"ctl{k}", circuit.gnd,
        voltage_expression=f"v(win{k}) > 0.5 ? abs(i(vcoil{k})) - {coil['setpoint']} : 1")
    circuit.V(f"one{k}", f"one{k}", circuit.gnd, 1.0)
    circuit.R(f"up{k}", f"one{k}", f"st{k}", 1e3)
    circuit.C(f"st{k}", f"st{k}", circuit.gnd, 100e-12)
    circuit.VoltageControlledSwitch(f"chop{k}", f"st{k}", circuit.gnd, f"ctl{k}", circuit.gnd,
                                    model=f"swc{k}")
    circuit.BehavioralSource(f"gate{k}", gate, source,
                             voltage_expression=f"{bridge['gate_drive']} * v(st{k})")


def build_circuit(spec):
    """The PySpice Circuit of ``spec`` (see ``coils.drive.circuit_spec``)."""
    from PySpice.Spice.Netlist import Circuit
    supply, bridge = spec["supply"], spec["bridge"]
    circuit = Circuit("coil drive")
    _add_models(circuit, bridge, spec["coils"])
    circuit.V("supply", "src", circuit.gnd, supply["voltage"])
    circuit.R("source", "src", "rail", supply["source_resistance"])
    circuit.R("esr", "rail", "cap", supply["bulk_esr"])
    circuit.C("bulk", "cap", circuit.gnd, supply["bulk_capacitance"])
    for k, coil in enumerate(spec["coils"]):
        _add_coil(circuit, k, coil, bridge, spec["end_time"])
    return circuit


def run_transient_here(spec):
    """Run ``spec``'s transient in this process; a dict of numpy arrays (SI units)."""
    from PySpice.Spice.NgSpice.Shared import NgSpiceCommandError
    shared, version = _ngspice()
    circuit = build_circuit(spec)
    for attempt, options in enumerate(SOLVER_OPTIONS):
        simulator = circuit.simulator(temperature=27, nominal_temperature=27,
                                      simulator="ngspice-shared", ngspice_shared=shared)
        simulator.options(**options)
        try:
            analysis = simulator.transient(step_time=spec["max_step"],
                                           end_time=spec["end_time"],
                                           max_time=spec["max_step"])
            break
        except NgSpiceCommandError:
            if attempt == len(SOLVER_OPTIONS) - 1:
                raise RuntimeError("ngspice failed on this circuit with every solver "
                                   "setting tried (timestep too small)") from None
    out = {"time": np.array(analysis.time, dtype=float),
           "ngspice_version": np.array(version), "solver_attempt": np.array(attempt)}
    for node in ["src", "rail", "cap"] + [f"{p}{k}" for k in range(len(spec["coils"]))
                                          for p in ("a", "b")]:
        out[f"v_{node}"] = np.array(analysis.nodes[node], dtype=float)
    for k, coil in enumerate(spec["coils"]):
        if "flux_table" in coil:   # flux linkage (Wb-turns) of a saturating coil
            out[f"psi_coil{k}"] = np.array(analysis.nodes[f"psi{k}"], dtype=float) / PSI_SCALE
    for name, branch in analysis.branches.items():
        out[f"i_{name}"] = np.array(branch, dtype=float)
    return out


_pool = None


def _executor():
    global _pool
    if _pool is None:
        _pool = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn"),
                                    max_tasks_per_child=TASKS_PER_WORKER)
        atexit.register(shutdown_worker)
    return _pool


def shutdown_worker():
    """Stop the worker process (it is started again on the next transient)."""
    global _pool
    if _pool is not None:
        _pool.shutdown(wait=True, cancel_futures=True)
        _pool = None


def run_transient(spec):
    """Run ``spec``'s transient in the worker process; a dict of numpy arrays."""
    require_ngspice()
    try:
        return _executor().submit(run_transient_here, spec).result()
    except BrokenProcessPool:
        shutdown_worker()  # the worker died (ngspice crashed or ran out of memory)
        raise RuntimeError("ngspice worker process died during a transient") from None
