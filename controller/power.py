"""The power budget of a whole device: its coils driven to snap its own dot.

``write_phases(cfg)`` are the writes a line refresh asks of the coil (the configured erase and
set); ``device_critical_field(cfg)`` is the field they need: the largest effective B_c over the
line's scattered dots, as ``margins`` judges (else the configured dot's, surface or FE);
``device_power_budget(cfg)`` is the coils' budget (``coils.power``) at that field, with the
transients behind it.
"""
import numpy as np


def write_phases(cfg, pressure_kPa=None):
    """(direction, dP in Pa) of each write the coil must manage: the configured erase (ON->OFF
    at the vacuum level) and set (OFF->ON at the supply level), or ON->OFF at one pressure
    ``pressure_kPa``."""
    if pressure_kPa is not None:
        return [("on_to_off", pressure_kPa * 1e3)]
    chamber = cfg.cell.chamber
    return [("on_to_off", chamber.vacuum_gauge_pressure), ("off_to_on", chamber.supply_gauge_pressure)]


def device_critical_field(cfg, pressure_kPa=None, say=None):
    """The field (T) the coil must give for the write phases: the largest effective B_c over
    the configured line's scattered dots (the same dots, seed and thresholds ``margins``
    judges), the larger of erase and set. Where the response surface cannot give the
    scattered dots, the configured dot's own (``dotfe.critical_field.write_critical_field``,
    the surface or the FE)."""
    from dotfe.critical_field import write_critical_field
    writes = write_phases(cfg, pressure_kPa)
    scattered = scattered_critical_field(cfg, writes)
    if scattered is not None:
        if say:
            say(f"the largest effective B_c over the line's {scattered[1]} scattered dots for "
                f"the write phases: {scattered[0] * 1e3:.1f} mT (as `margins` judges)")
        return scattered[0]
    return write_critical_field(cfg.dot, cfg.material, cfg.mesh, writes, say).field


def scattered_critical_field(cfg, writes):
    """(largest effective B_c (T) over the line's scattered dots for ``writes``, dot count),
    or None where the shipped surface cannot give every dot's threshold."""
    from cell.dots import DotArray
    from coils.config import DOTS_PER_CELL
    from dotfe.surface import ResponseSurface, SurfaceRangeError
    n = DOTS_PER_CELL * cfg.coils.layout.cells_per_line
    try:
        dots = DotArray.scattered(ResponseSurface.load(), cfg.dot, n, cfg.cell.scatter,
                                  cfg.cell.dynamics)
        fields = np.array([dots.critical_field(p, d) for d, p in writes])
    except (SurfaceRangeError, ValueError):
        return None
    if np.isnan(fields).any():
        return None
    return float(fields.max()), n


def device_power_budget(cfg, critical_field=None, write_pressure_kPa=None, pulse_library=None,
                        say=None, cache=None, model=None):
    """(budget, runs) of the device's coils (``coils.power.power_budget_with_runs``). The
    critical field (T) is ``critical_field`` when given, else the configured dot's for the
    write phases (or for ON->OFF at ``write_pressure_kPa``). ``pulse_library``: where SPICE
    transients are cached (default ~/.cache/braille-sim); ``say(text)`` hears progress; the coil
    model is ``model`` when given, else from the device build cache ``cache`` (default: the
    user's)."""
    from coils.drive import PulseLibrary
    from coils.power import power_budget_with_runs
    from controller.build_cache import BuildCache, cached_coil_model
    if critical_field is None:
        critical_field = device_critical_field(cfg, write_pressure_kPa, say)
    model = model or cached_coil_model(cache or BuildCache(say=say), cfg)
    return power_budget_with_runs(cfg.coils, critical_field, PulseLibrary(pulse_library), model)
