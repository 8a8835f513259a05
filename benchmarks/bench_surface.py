"""Designs per minute of a response-surface build with 1 and 2 local worker processes.

A small grid at the production mesh (the shipped configuration's), every design with its
5-level pressure dependence, built twice into temporary files:
    .venv/bin/python benchmarks/bench_surface.py [--thickness-mm 0.2,0.25,0.3] [--prestretch ...]
Thick designs are cheap and thin ones dear (a design's cost grows about as (D/t)^1.3), so the
rate depends on the grid; the default grid's own build time is printed by the build itself.
"""
import argparse
import os
import platform
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from dotfe.surface_file import SurfaceGrid  # noqa: E402
from controller.cli.surface import value_list  # noqa: E402
from controller.config import load_config  # noqa: E402
from dotfe.surface_build import build_surface  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--thickness-mm", type=value_list("--thickness-mm"), default=(0.2, 0.25, 0.3))
    ap.add_argument("--prestretch", type=value_list("--prestretch"), default=(0.15, 0.175))
    args = ap.parse_args()
    cfg = load_config()
    grid = SurfaceGrid(args.thickness_mm, args.prestretch)
    n = len(grid.points())
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}; mesh {cfg.mesh}; {n} designs, "
          f"{grid.pressure_levels} pressure levels")
    rates = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            build_surface(Path(tmp) / "s.json", grid, cfg.material, cfg.mesh, workers=workers)
            dt = time.perf_counter() - t0
        rates[workers] = n / dt * 60
        print(f"  {workers} worker(s): {dt:6.1f} s, {rates[workers]:5.2f} designs/min, "
              f"{dt / n:5.1f} s per design")
    print(f"  speed-up 2 vs 1 worker: {rates[2] / rates[1]:.2f}")


if __name__ == "__main__":
    main()
