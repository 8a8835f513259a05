"""The power budget: what one pulse, one worst-case line refresh and one reading session cost,
and whether each configured limit holds. Pure functions of the configuration (transients come
through the pulse library); the result is a plain dict whose keys carry their unit."""
import math

import numpy as np

from coils.config import DOTS_PER_CELL
from coils.drive import PulseLibrary, simulate
from coils.model import Drive, coil_model, equivalent_current, slot_period


def worst_case_slots(n_dots, at_once):
    """Pulse slots of a refresh in which every dot flips: the erase phase pulses the dots
    going OFF, the set phase those going ON, ``at_once`` coils per slot; the worst split."""
    return max(math.ceil(a / at_once) + math.ceil((n_dots - a) / at_once)
               for a in range(n_dots + 1))


def drawn_energy(spec, waveforms, summary):
    """Energy the supply must deliver for the transient: what the source gave during it plus
    what recharging the bulk capacitor to its starting voltage will take (the source's
    voltage times the charge, V C dV: a constant-voltage source delivers V per coulomb)."""
    sup = spec["supply"]
    v_cap = waveforms["v_cap"]
    recharge = sup["voltage"] * sup["bulk_capacitance"] * (v_cap[0] - v_cap[-1])
    return summary.source_energy + max(recharge, 0.0)


def _held_current(spec, waveforms, k=0):
    """Smallest |current| of coil k over the second half of its pulse: the field the dot
    is sure to see for at least half the pulse."""
    coil, t = spec["coils"][k], waveforms["time"]
    start, end = coil["delay"] + 0.5 * coil["width"], coil["delay"] + coil["width"]
    window = (t >= start) & (t <= end)
    return float(np.min(np.abs(waveforms[f"i_vcoil{k}"][window])))


def _group_runs(config, model, library):
    """Transients of 1 .. max_simultaneous_coils coils firing together (cached)."""
    runs = {}
    for m in range(1, config.limits.max_simultaneous_coils + 1):
        runs[m] = simulate(config, model.resistance, model.inductance, (1,) * m,
                           library=library)
    return runs


def pulse_figures(config, model, run, group_run, critical_field):
    """One pulse of one coil; the field delivered is the one held with the largest group
    of coils firing at once (the rail sags under them), from the core's saturating field
    curve (``CoilModel.own_field``), not the chord at 1 A."""
    spec, waveforms, summary = run
    held = _held_current(*group_run[:2])
    field = float(model.own_field(held))
    copper = summary.coil_copper_energy[0]
    balance = summary.balance
    return {
        "mode": config.pulse.mode, "width_us": config.pulse.width * 1e6,
        "peak_current_A": summary.peak_current[0], "held_current_A": held,
        "field_delivered_mT": field * 1e3,
        "field_delivered_alone_mT": float(model.own_field(_held_current(spec, waveforms))) * 1e3,
        "field_delivered_linear_mT": model.own_field_per_ampere * held * 1e3,
        "critical_field_mT": critical_field * 1e3,
        "field_margin_percent": 100 * (field / critical_field - 1),
        "neighbour_field_mT": model.neighbour_field_per_ampere
        * float(equivalent_current(model.saturation, summary.peak_current[0])) * 1e3,
        "energy_per_pulse_mJ": drawn_energy(spec, waveforms, summary) * 1e3,
        "energy_dissipated_coil_mJ": copper * 1e3,
        "energy_dissipated_switches_mJ": balance.switches * 1e3,
        "temperature_rise_K": copper / model.heat_capacity,
        "energy_balance_residual_percent": 100 * balance.residual / balance.source,
    }


def pulses_energy(drive, widths):
    """Energy (J) a refresh's coil pulses of ``widths`` (s) draw by the closed-form drive
    (``coils.model.Drive``: the same coil, saturating core included, on an ideal rail): the
    one booking of `type`'s firmware and of the closed-form line figure here."""
    energy = {}
    for w in widths:
        if w not in energy:
            energy[w] = drive.energy(w)[0]
    return float(sum(energy[w] for w in widths))


def closed_form_line_energy(config, drive):
    """Energy (J) of the worst-case refresh's coil pulses (every dot one full pulse) by the
    closed-form ``drive``: what `type` reports for a refresh in which every dot flips."""
    n_dots = DOTS_PER_CELL * config.layout.cells_per_line
    return pulses_energy(drive, [config.pulse.width] * n_dots)


def line_figures(config, runs, drive):
    """Worst-case line refresh (every dot flips), in groups of up to max_simultaneous. Its
    coil-pulse energy twice: by the SPICE transients (the saturating core, the sagging rail)
    and by the closed-form ``drive`` (``closed_form_line_energy``, what `type` books)."""
    n_dots = DOTS_PER_CELL * config.layout.cells_per_line
    at_once = config.limits.max_simultaneous_coils
    slots = worst_case_slots(n_dots, at_once)
    full, rest = divmod(n_dots, at_once)
    energy = full * drawn_energy(*runs[at_once]) + (drawn_energy(*runs[rest]) if rest else 0.0)
    closed = closed_form_line_energy(config, drive)
    spec, waveforms, shared = runs[at_once]
    single = runs[1][2]
    sag = 1 - _held_current(spec, waveforms) / _held_current(*runs[1][:2])
    return {"dots": n_dots, "coils_at_once": at_once, "slots": slots,
            "refresh_time_ms": slots * slot_period(config.pulse.width, config.pulse.slot_gap)
            * 1e3,
            "coil_pulse_energy_spice_mJ": energy * 1e3,
            "coil_pulse_energy_closed_form_mJ": closed * 1e3,
            "spice_below_closed_form_percent": 100 * (1 - energy / closed),
            "peak_supply_current_A": float(np.max(-waveforms["i_vsupply"])),
            "peak_rail_current_A": float(sum(shared.peak_current)),
            "rail_droop_V": shared.rail_droop, "single_coil_rail_droop_V": single.rail_droop,
            "field_sag_percent": 100 * sag}


def session_figures(config, model, line, pulse):
    s, b = config.session, config.battery
    coil_power = line["coil_pulse_energy_spice_mJ"] * 1e-3 * s.lines_per_minute / 60.0
    average = coil_power / b.converter_efficiency + b.baseline_power
    battery_wh = b.capacity * b.voltage / 3600.0
    per_coil = pulse["energy_dissipated_coil_mJ"] * 1e-3 * s.lines_per_minute / 60.0
    return {"lines_per_minute": s.lines_per_minute, "hours": s.duration / 3600.0,
            "average_power_mW": average * 1e3, "session_energy_Wh": average * s.duration / 3600,
            "battery_energy_Wh": battery_wh, "battery_life_h": battery_wh / average,
            "coil_temperature_rise_K": per_coil * s.thermal_resistance_K_per_W
            + pulse["temperature_rise_K"]}


def _limit(name, value, limit, unit, upper=True):
    margin = (limit - value) / limit if upper else (value - limit) / limit
    return {"name": name, "value": value, "limit": limit, "unit": unit,
            "kind": "max" if upper else "min", "pass": bool(margin >= 0),
            "margin_percent": 100 * margin}


def limit_checks(config, pulse, line, session):
    lim = config.limits
    return [
        _limit("field at own dot", pulse["field_delivered_mT"], pulse["critical_field_mT"],
               "mT", upper=False),
        _limit("supply current", line["peak_supply_current_A"], lim.max_supply_current, "A"),
        _limit("rail droop", line["rail_droop_V"], lim.max_rail_droop, "V"),
        _limit("coil temperature rise", session["coil_temperature_rise_K"],
               lim.max_coil_temperature_rise, "K"),
        _limit("battery life", session["battery_life_h"], lim.min_battery_life / 3600, "h",
               upper=False),
    ]


def coil_figures(model):
    return {"turns": model.turns, "resistance_ohm": model.resistance,
            "inductance_uH": model.inductance * 1e6,
            "wheeler_inductance_uH": model.wheeler_inductance * 1e6,
            "time_constant_us": model.time_constant * 1e6,
            "copper_mass_mg": model.copper_mass * 1e6,
            "own_field_per_ampere_mT_per_A": model.own_field_per_ampere * 1e3,
            "neighbour_field_per_ampere_mT_per_A": model.neighbour_field_per_ampere * 1e3,
            "neighbour_distance_mm": model.neighbour_distance * 1e3,
            "core": model.core}


def power_budget(config, critical_field=None, library=None, model=None):
    """The whole budget of a ``CoilSystemConfig`` as a plain dict (keys carry units).
    ``critical_field`` (T) overrides the configuration's (e.g. from a response surface)."""
    return power_budget_with_runs(config, critical_field, library, model)[0]


def power_budget_with_runs(config, critical_field=None, library=None, model=None):
    """(budget dict, transients by number of coils at once) -- the runs are for plots."""
    critical = config.critical_field if critical_field is None else float(critical_field)
    if not critical > 0:
        raise ValueError(f"critical_field: must be positive, got {critical!r}")
    model = model or coil_model(config)
    library = library or PulseLibrary()
    runs = _group_runs(config, model, library)
    pulse = pulse_figures(config, model, runs[1], runs[max(runs)], critical)
    line = line_figures(config, runs, Drive.of(config, model))
    session = session_figures(config, model, line, pulse)
    return {"coil": coil_figures(model), "pulse": pulse, "line": line, "session": session,
            "limits": limit_checks(config, pulse, line, session)}, runs
