"""Drive-circuit transients: the netlist description, the pulse library, the energy balance.

This module never imports PySpice (``coils.spice`` does); it describes a circuit as a plain
dict (``circuit_spec``), asks ``coils.spice`` to run it in the worker process, caches the
waveforms as data (.npz, loaded with allow_pickle=False) keyed by a hash of that dict, and
books the energy: source = source-resistance loss + ESR loss + capacitor energy change
+ coil copper loss + switch (MOSFET and diode) loss + magnetic energy left in the coils.

With ``core.enabled`` the coil carries the core's saturating flux linkage psi(i): the core FE
model (``coils.core_fe.flux_linkage_curve``) is solved at FLUX_POINTS currents up to
FLUX_HEADROOM times the most the circuit can drive (V_supply / R_coil), the table is cached
as .npz data beside the pulses (``flux/``, keyed by a hash of the coil, core and currents),
and the spec's coils carry it (``flux_table``); ``coils.spice`` turns it into a flux-state
element. The magnetic energy left is then int i dpsi along that curve.
"""
import hashlib
import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from coils import spice
from coils.model import FIELD_CURVE_POINTS, FLUX_GRADING, FLUX_HEADROOM, graded_currents

LIBRARY_FORMAT = 1        # bump when the circuit or the stored arrays change meaning
PULSE_START = 5e-6        # s: gates stay off this long so the rail starts settled
FLUX_TABLE_FORMAT = 1     # bump when the flux-linkage table changes meaning
FLUX_POINTS = FIELD_CURVE_POINTS   # the coil model's table: the same FE solves, the same psi(i)
FLUX_FAR = 10.0           # one more point this many times further on the last segment's
                          # slope, so ngspice never extrapolates the table


def default_library_dir():
    """Where pulses are cached: $BRAILLE_SIM_PULSE_LIBRARY or ~/.cache/braille-sim/pulses."""
    env = os.environ.get("BRAILLE_SIM_PULSE_LIBRARY")
    return Path(env) if env else Path.home() / ".cache" / "braille-sim" / "pulses"


def flux_table_currents(config, resistance, points=FLUX_POINTS):
    """The currents (A, increasing, from 0) of the flux-linkage table of a coil of
    ``resistance`` ohm on the config's supply."""
    return graded_currents(config, resistance, points)


def core_flux_table(config, resistance, directory=None, points=FLUX_POINTS):
    """The core's flux-linkage table {"current": [A], "linkage": [Wb-turns]} (lists, from
    (0, 0), plus the far point), cached in ``directory`` (default: the pulse library's
    ``flux/``) as .npz data holding its own key, so a stale file is recomputed."""
    currents = flux_table_currents(config, resistance, points)
    key = {"format": FLUX_TABLE_FORMAT, "coil": asdict(config.coil),
           "core": asdict(config.core), "currents": [float(i) for i in currents]}
    key_json = json.dumps(key, sort_keys=True)
    directory = Path(directory) if directory else default_library_dir() / "flux"
    path = directory / f"{spec_key(key)}.npz"
    psi = None
    if path.is_file():
        try:
            with np.load(path, allow_pickle=False) as data:
                if str(data["key_json"]) == key_json:
                    psi = np.array(data["linkage"], dtype=float)
        except (OSError, ValueError, KeyError):
            psi = None
    if psi is None:
        from coils.core_fe import flux_linkage_curve  # scikit-fem only when a core asks
        psi = np.concatenate([[0.0], flux_linkage_curve(config, currents[1:])])
        directory.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.stem + f".{os.getpid()}.tmp.npz")
        np.savez_compressed(tmp, key_json=np.array(key_json), current=currents, linkage=psi)
        os.replace(tmp, path)
    slope = (psi[-1] - psi[-2]) / (currents[-1] - currents[-2])
    far = FLUX_FAR * currents[-1]
    return {"current": [float(i) for i in currents] + [float(far)],
            "linkage": [float(p) for p in psi] + [float(psi[-1] + slope * (far - currents[-1]))]}


def incremental_inductance(table):
    """(current at each segment's middle, dpsi/di of each segment) of a flux table."""
    i, psi = np.asarray(table["current"]), np.asarray(table["linkage"])
    return 0.5 * (i[1:] + i[:-1]), np.diff(psi) / np.diff(i)


def magnetic_energy(table, psi):
    """int i dpsi (J) from 0 to ``psi`` along the table's piecewise-linear curve (even)."""
    i, p = np.asarray(table["current"]), np.asarray(table["linkage"])
    x = abs(float(psi))
    nodes = np.concatenate([p[p < x], [x]])
    return float(np.trapezoid(np.interp(nodes, p, i), nodes))


def circuit_spec(config, resistance, inductance, polarities=(1,), mode=None, width=None,
                 flux_table=None):
    """The plain-dict description of a drive transient: the config's supply and bridge, one
    coil (``resistance`` ohm, ``inductance`` H) per entry of ``polarities``, all pulsed at
    once. ``mode`` and ``width`` override the config's pulse. With ``core.enabled`` the coils
    carry the core's flux table (``flux_table``, else ``core_flux_table``: FE, cached) and
    ``inductance`` is only nominal: the timing follows the table's largest (end time) and
    smallest (step) incremental inductance."""
    pulse = config.pulse
    mode = mode or pulse.mode
    width = float(width or pulse.width)
    tau = tau_step = inductance / resistance
    if config.core.enabled and flux_table is None:
        flux_table = core_flux_table(config, resistance)
    if config.core.enabled:
        _, l_inc = incremental_inductance(flux_table)
        tau = max(float(l_inc.max()), inductance) / resistance
        tau_step = min(float(l_inc.min()), inductance) / resistance
    coils = [{"resistance": float(resistance), "inductance": float(inductance),
              "polarity": int(p), "delay": PULSE_START, "width": width, "mode": mode,
              "setpoint": float(pulse.current_setpoint), "band": float(pulse.chopper_band)}
             for p in polarities]
    if config.core.enabled:
        for coil in coils:
            coil["flux_table"] = {"current": list(flux_table["current"]),
                                  "linkage": list(flux_table["linkage"])}
    return {"format": LIBRARY_FORMAT, "circuit": spice.CIRCUIT_VERSION,
            "supply": asdict(config.supply), "bridge": asdict(config.bridge), "coils": coils,
            "end_time": PULSE_START + width + 8 * tau + 5e-6,
            "max_step": float(min(tau_step / 50, width / 400))}


def spec_key(spec):
    """A short stable hash of a spec (the pulse library's file name)."""
    text = json.dumps(spec, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:24]


class PulseLibrary:
    """A directory of transients, one ``<key>.npz`` per spec, each holding its own spec as
    JSON text so a hash collision or a stale file is detected, not trusted."""

    def __init__(self, directory=None):
        self.directory = Path(directory) if directory else default_library_dir()
        self.hits = self.misses = 0

    def flux_table(self, config, resistance):
        """The core's flux-linkage table, cached in this library's ``flux/``."""
        return core_flux_table(config, resistance, self.directory / "flux")

    def path(self, spec):
        return self.directory / f"{spec_key(spec)}.npz"

    def load(self, spec):
        path = self.path(spec)
        if not path.is_file():
            return None
        try:
            with np.load(path, allow_pickle=False) as data:
                if str(data["spec_json"]) != json.dumps(spec, sort_keys=True):
                    return None
                return {k: data[k] for k in data.files if k != "spec_json"}
        except (OSError, ValueError, KeyError):
            return None  # unreadable: recompute and overwrite

    def store(self, spec, waveforms):
        self.directory.mkdir(parents=True, exist_ok=True)
        path = self.path(spec)
        tmp = path.with_name(path.stem + f".{os.getpid()}.tmp.npz")
        np.savez_compressed(tmp, spec_json=np.array(json.dumps(spec, sort_keys=True)),
                            **waveforms)
        os.replace(tmp, path)  # atomic: a reader never sees half a file

    def run(self, spec):
        """The waveforms of ``spec``: from the library, or simulated and stored."""
        cached = self.load(spec)
        if cached is not None:
            self.hits += 1
            return cached
        self.misses += 1
        waveforms = spice.run_transient(spec)
        self.store(spec, waveforms)
        return waveforms


def _integral(y, t):
    return float(np.trapezoid(y, t))


def _switch_terminals(k):
    """(sense branch, top node, source node) of the four switches of bridge k."""
    a, b = f"v_a{k}", f"v_b{k}"
    return [(f"i_vq1_{k}", "v_rail", a), (f"i_vq2_{k}", a, None),
            (f"i_vq3_{k}", "v_rail", b), (f"i_vq4_{k}", b, None)]


@dataclass(frozen=True)
class EnergyBalance:
    """Energies (J) over one transient; ``residual`` = source - everything booked."""
    source: float
    source_resistance: float
    bulk_esr: float
    capacitor_change: float
    coil_copper: float
    switches: float
    magnetic_left: float

    @property
    def residual(self):
        return self.source - (self.source_resistance + self.bulk_esr + self.capacitor_change
                              + self.coil_copper + self.switches + self.magnetic_left)


def energy_balance(spec, w):
    """Book every joule of the transient ``w`` (waveforms of ``spec``)."""
    t, sup = w["time"], spec["supply"]
    copper = switches = magnetic = 0.0
    for k, coil in enumerate(spec["coils"]):
        i = w[f"i_vcoil{k}"]
        copper += _integral(i * i * coil["resistance"], t)
        if "flux_table" in coil:
            magnetic += magnetic_energy(coil["flux_table"], w[f"psi_coil{k}"][-1])
        else:
            magnetic += 0.5 * coil["inductance"] * i[-1] ** 2
        for branch, top, source in _switch_terminals(k):
            v = w[top] - (w[source] if source else 0.0)
            switches += _integral(v * w[branch], t)
    v_cap = w["v_cap"]
    return EnergyBalance(
        source=_integral(-w["v_src"] * w["i_vsupply"], t),
        source_resistance=_integral((w["v_src"] - w["v_rail"]) ** 2, t) / sup["source_resistance"],
        bulk_esr=_integral((w["v_rail"] - v_cap) ** 2, t) / sup["bulk_esr"],
        capacitor_change=0.5 * sup["bulk_capacitance"] * (v_cap[-1] ** 2 - v_cap[0] ** 2),
        coil_copper=copper, switches=switches, magnetic_left=magnetic)


@dataclass(frozen=True)
class PulseSummary:
    """What one transient delivered, SI units, per coil where a list."""
    peak_current: list
    end_of_pulse_current: list
    source_energy: float
    coil_copper_energy: list
    rail_start: float
    rail_min: float
    balance: EnergyBalance

    @property
    def rail_droop(self):
        return self.rail_start - self.rail_min


def summarize(spec, w):
    """Peak and end-of-pulse currents, rail droop and energies of waveforms ``w``."""
    t = w["time"]
    peaks, ends, copper = [], [], []
    for k, coil in enumerate(spec["coils"]):
        i = w[f"i_vcoil{k}"]
        peaks.append(float(np.max(np.abs(i))))
        t_end = coil["delay"] + coil["width"]
        ends.append(float(abs(np.interp(t_end, t, i))))
        copper.append(_integral(i * i * coil["resistance"], t))
    before = t <= PULSE_START
    balance = energy_balance(spec, w)
    return PulseSummary(peak_current=peaks, end_of_pulse_current=ends,
                        source_energy=balance.source, coil_copper_energy=copper,
                        rail_start=float(w["v_rail"][before][-1]),
                        rail_min=float(np.min(w["v_rail"])), balance=balance)


def simulate(config, resistance, inductance, polarities=(1,), library=None, **overrides):
    """Run (or fetch) the transient of coils with polarities ``polarities`` firing at once;
    returns (spec, waveforms, PulseSummary)."""
    library = library or PulseLibrary()
    if config.core.enabled and "flux_table" not in overrides:
        overrides["flux_table"] = library.flux_table(config, resistance)
    spec = circuit_spec(config, resistance, inductance, polarities, **overrides)
    waveforms = library.run(spec)
    return spec, waveforms, summarize(spec, waveforms)
