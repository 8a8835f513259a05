"""Time per drive transient (fresh, not cached) and per worst-case line of pulses, and the
field-model costs. Prints one line per figure; run from the repository root."""
import tempfile
import time

from coils.config import DOTS_PER_CELL, CoilSystemConfig
from coils.drive import PulseLibrary, circuit_spec
from coils.model import coil_model
from coils.power import power_budget, worst_case_slots
from coils import spice


def timed(fn, *args, **kwargs):
    start = time.perf_counter()
    out = fn(*args, **kwargs)
    return out, time.perf_counter() - start


def main():
    config = CoilSystemConfig()
    model, t_model = timed(coil_model, config)
    print(f"coil model (R, L, crosstalk of {DOTS_PER_CELL * config.layout.cells_per_line} dots): "
          f"{t_model * 1e3:.0f} ms")
    if spice.ngspice_missing_reason():
        print(spice.ngspice_missing_reason())
        return
    spice.run_transient(circuit_spec(config, model.resistance, model.inductance))  # warm up
    times = {}
    for mode in ("voltage", "current"):
        for coils in (1, config.limits.max_simultaneous_coils):
            spec = circuit_spec(config, model.resistance, model.inductance * 1.0001,
                                (1,) * coils, mode=mode)
            waves, t_run = timed(spice.run_transient, spec)
            times[mode, coils] = t_run
            print(f"transient, {mode} mode, {coils} coil(s): {t_run * 1e3:.0f} ms "
                  f"({len(waves['time'])} time points)")
    with tempfile.TemporaryDirectory() as tmp:
        _, t_cold = timed(power_budget, config, library=PulseLibrary(tmp), model=model)
        _, t_warm = timed(power_budget, config, library=PulseLibrary(tmp), model=model)
    n = DOTS_PER_CELL * config.layout.cells_per_line
    slots = worst_case_slots(n, config.limits.max_simultaneous_coils)
    print(f"power budget, cold pulse library: {t_cold * 1e3:.0f} ms; warm: {t_warm * 1e3:.0f} ms")
    at_once = config.limits.max_simultaneous_coils
    for mode in ("voltage", "current"):
        print(f"line of pulses ({n} dots, {slots} slots of {at_once}), {mode} mode, every "
              f"slot simulated: {slots * times[mode, at_once]:.2f} s")
    print(f"line of pulses from the pulse library (all slots alike): {t_warm * 1e3:.0f} ms")
    spice.shutdown_worker()


if __name__ == "__main__":
    main()
