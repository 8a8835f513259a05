"""The power budget of a whole device: its coils driven to snap its own dot.

``write_phases(cfg)`` are the writes a line refresh asks of the coil (the configured erase and
set); ``device_critical_field(cfg)`` is the configured dot's critical field for them (response
surface or FE, ``dotfe.critical_field``); ``device_power_budget(cfg)`` is the coils' budget
(``coils.power``) at that field, with the transients behind it.
"""


def write_phases(cfg, pressure_kPa=None):
    """(direction, dP in Pa) of each write the coil must manage: the configured erase (ON->OFF
    at the vacuum level) and set (OFF->ON at the supply level), or ON->OFF at one pressure
    ``pressure_kPa``."""
    if pressure_kPa is not None:
        return [("on_to_off", pressure_kPa * 1e3)]
    chamber = cfg.cell.chamber
    return [("on_to_off", chamber.vacuum_gauge_pressure), ("off_to_on", chamber.supply_gauge_pressure)]


def device_critical_field(cfg, pressure_kPa=None, say=None):
    """The configured dot's critical field (T) for the write phases, the larger of erase and
    set (``dotfe.critical_field.write_critical_field``)."""
    from dotfe.critical_field import write_critical_field
    writes = write_phases(cfg, pressure_kPa)
    return write_critical_field(cfg.dot, cfg.material, cfg.mesh, writes, say).field


def device_power_budget(cfg, critical_field=None, write_pressure_kPa=None, pulse_library=None,
                        say=None, cache=None):
    """(budget, runs) of the device's coils (``coils.power.power_budget_with_runs``). The
    critical field (T) is ``critical_field`` when given, else the configured dot's for the
    write phases (or for ON->OFF at ``write_pressure_kPa``). ``pulse_library``: where SPICE
    transients are cached (default ~/.cache/braille-sim); ``say(text)`` hears progress; the coil
    model comes from the device build cache ``cache`` (default: the user's)."""
    from coils.drive import PulseLibrary
    from coils.power import power_budget_with_runs
    from controller.build_cache import BuildCache, cached_coil_model
    if critical_field is None:
        critical_field = device_critical_field(cfg, write_pressure_kPa, say)
    model = cached_coil_model(cache or BuildCache(say=say), cfg)
    return power_budget_with_runs(cfg.coils, critical_field, PulseLibrary(pulse_library), model)
