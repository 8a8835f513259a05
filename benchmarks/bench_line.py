"""Time one full-line refresh in simulation: every dot of a 40-cell line changes state, the
dots' swept volume fed back into the chamber (and, for comparison, without it).

The schedule is the plain one (the firmware's scheduler comes with its issue): suction, then
the erase pulses in slots of ``max_simultaneous_coils`` coils, then overpressure and the set
pulses; the chamber is given its switching time before each phase.
    .venv/bin/python benchmarks/bench_line.py [--cells 40]
"""
import argparse
import dataclasses
import os
import platform
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from cell.line import Line  # noqa: E402
from cell.pneumatics import switching_times  # noqa: E402
from cell.pulses import Pulse  # noqa: E402
from controller.config import load_config  # noqa: E402


def plain_refresh(line, config, old_on, new_on):
    """(pulses, valves, t_end) of an erase-then-set refresh."""
    pulse, per_slot = config.coils.pulse, config.coils.limits.max_simultaneous_coils
    switching = switching_times(config.cell.chamber)
    slot = pulse.width + pulse.slot_gap + 1e-3          # a pulse, its gap and the ringing
    pulses, t = [], switching.to_suction
    valves = [(0.0, "vacuum", True)]
    for polarity, todo in ((-1, np.nonzero(old_on & ~new_on)[0]),
                           (+1, np.nonzero(~old_on & new_on)[0])):
        if polarity > 0:
            valves += [(t, "vacuum", False), (t, "supply", True)]
            t += switching.to_overpressure
        for k in range(0, len(todo), per_slot):
            pulses += [Pulse(int(c), t, pulse.width, polarity) for c in todo[k:k + per_slot]]
            t += slot
    return pulses, valves, t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cells", type=int, default=40)
    ap.add_argument("--surface", help="response surface (default: the shipped one)")
    ap.add_argument("--chamber-layout", choices=("line", "cell"), default="line")
    args = ap.parse_args()
    cfg = load_config()
    layout = dataclasses.replace(cfg.coils.layout, cells_per_line=args.cells)
    cfg = dataclasses.replace(cfg, coils=dataclasses.replace(cfg.coils, layout=layout),
                              cell=dataclasses.replace(cfg.cell,
                                                       chamber_layout=args.chamber_layout))
    t0 = time.perf_counter()
    from dotfe.surface import ResponseSurface
    line = Line.build(cfg, ResponseSurface.load(args.surface))
    built = time.perf_counter() - t0
    n = len(line.dots)
    rng = np.random.default_rng(0)
    old_on = rng.random(n) < 0.5
    new_on = ~old_on
    pulses, valves, t_end = plain_refresh(line, cfg, old_on, new_on)
    line.simulate(pulses[:2], valves, 0.01, old_on)      # compile and warm up
    runs = []
    for _ in range(3):
        t0 = time.perf_counter()
        run = line.simulate(pulses, valves, t_end, old_on)
        runs.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    bare = line.simulate(pulses, valves, t_end, old_on, swept_volume=False)
    bare_time = time.perf_counter() - t0
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}")
    print(f"  line of {args.cells} cells ({n} dots, chamber per {args.chamber_layout}), "
          f"{len(pulses)} pulses, device time "
          f"{t_end * 1e3:.0f} ms; building the line {built:.2f} s")
    print(f"  simulated refresh: {min(runs) * 1e3:.0f} ms (best of 3), "
          f"{t_end / min(runs):.1f} x faster than the device; without the swept volume "
          f"{bare_time * 1e3:.0f} ms")
    print(f"  swept-volume feedback: {run.passes} runs of the dots "
          f"({'converged' if run.converged else 'NOT converged'}), largest pressure change "
          f"{run.feedback_pressure_change / 1e3:.3f} kPa; every dot switched: "
          f"{bool(np.all(run.final_on == new_on))} (without the feedback "
          f"{bool(np.all(bare.final_on == new_on))})")


if __name__ == "__main__":
    main()
