"""Wall time of the commands a user runs, each in a fresh process as a user would start it:
first (a fresh install: empty device build cache, numba cache and SPICE pulse library), cold
(an empty device build cache; numba's compiled code and the pulse library kept) and warm (the
same device built before).
    .venv/bin/python benchmarks/bench_commands.py [--repeat 2]
Prints one row per command: first, cold and warm seconds (best of --repeat for warm), and the
machine.
"""
import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BIN = Path(sys.executable).with_name("braille-sim")
COMMANDS = (("--help",), ("translate", "Hello"), ("type", "Hello, world!"), ("power",),
            ("margins",))


def wall(argv, env):
    start = time.perf_counter()
    subprocess.run([str(BIN), *argv], env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, check=False)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=2)
    args = parser.parse_args()
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}; OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}")
    print(f"{'command':<28} {'first s':>8} {'cold s':>8} {'warm s':>8}")
    for argv in COMMANDS:
        with tempfile.TemporaryDirectory() as fresh:       # first: nothing built or compiled
            first = wall(argv, dict(os.environ, BRAILLE_SIM_CACHE=f"{fresh}/devices",
                                    NUMBA_CACHE_DIR=f"{fresh}/numba",
                                    BRAILLE_SIM_PULSE_LIBRARY=f"{fresh}/pulses"))
        with tempfile.TemporaryDirectory() as cache:      # cold: each command on its own
            env = dict(os.environ, BRAILLE_SIM_CACHE=cache)
            cold = wall(argv, env)
            warm = min(wall(argv, env) for _ in range(args.repeat))
        print(f"{'braille-sim ' + ' '.join(argv):<28} {first:8.2f} {cold:8.2f} {warm:8.2f}",
              flush=True)

if __name__ == "__main__":
    main()
