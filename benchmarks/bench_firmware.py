"""Time the firmware: planning a 40-cell line refresh, and simulating a long text against the
time the device would take to show it.
    .venv/bin/python benchmarks/bench_firmware.py [--lines 1000]
Prints: the plan time per refresh (worst case: every dot changes; typical: text lines), the
scheduler's slots against the naive plan's, and the simulated-to-device time ratio for a text of
--lines display lines (slot model), with the per-refresh time of the stepped model beside it.
"""
import argparse
import os
import platform
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from controller.display import Display, cells_to_dots  # noqa: E402
from controller.layout import pages  # noqa: E402
from controller.translate import translate  # noqa: E402

WORDS = ("braille readers move their fingers along a line of raised dots while the display "
         "refreshes the next line in a fraction of a second 1 2 3 Cells and Dots").split()


def text_lines(display, count, seed=3):
    rng, out = np.random.default_rng(seed), []
    while len(out) < count:
        out += pages(translate(" ".join(rng.choice(WORDS, size=40))), display.cells_per_line)
    return out[:count]


def time_plan(display, targets, repeat=5):
    fw, best = display.firmware, np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for before, after in zip(targets[:-1], targets[1:]):
            fw.plan(np.where(before, 1, 0), after)
        best = min(best, (time.perf_counter() - t) / (len(targets) - 1))
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lines", type=int, default=1000)
    args = ap.parse_args()
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}")
    t = time.perf_counter()
    display = Display.build()
    print(f"build (coils, 240 dots, dynamic thresholds): {time.perf_counter() - t:.1f} s")
    n = len(display.line.dots)
    worst = [np.zeros(n, bool), np.ones(n, bool), np.zeros(n, bool)]
    print(f"plan, worst case (all {n} dots change): {1e3 * time_plan(display, worst):.2f} ms")
    lines = text_lines(display, args.lines)
    targets = [np.zeros(n, bool)] + [cells_to_dots(c, display.cells_per_line) for c in lines]
    print(f"plan, typical text line: {1e3 * time_plan(display, targets[:51]):.2f} ms")
    for label, model, count in (("stepped", "stepped", 10), ("slots", "slots", len(lines))):
        d = Display(display.config, display.line, display.slot_model)
        d.show_cells(lines[0], model)                 # warm-up: caches, numba
        t, device, ok, slots, naive = time.perf_counter(), 0.0, 0, 0, 0
        for cells in lines[1:count]:
            r = d.show_cells(cells, model)
            device += r.refresh_time
            ok += r.correct
            slots, naive = slots + r.plan.slots, naive + r.plan.naive_slots
        wall = time.perf_counter() - t
        k = count - 1
        print(f"{label}: {k} refreshes in {wall:.2f} s ({1e3 * wall / k:.2f} ms each), device "
              f"time {device:.1f} s, ratio {device / wall:.0f}x, {ok}/{k} verified, "
              f"slots {slots} vs naive {naive} ({naive / max(slots, 1):.2f}x)")


if __name__ == "__main__":
    main()
