"""Time one full dot characterization and its pressure sweeps at the production mesh.

Prints the time of each step and the mesh used; run on one core:
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_dot.py [--sweep-levels 10]
"""
import argparse
import os
import platform
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from controller.config import load_config  # noqa: E402
from dotfe import characterize  # noqa: E402
from dotfe.fabrication import fabricate  # noqa: E402
from dotfe.loading import critical_load, pressurize  # noqa: E402
from dotfe.reading import blocking_force  # noqa: E402


def _timed(label, fn, *args, **kwargs):
    t0 = time.perf_counter()
    out = fn(*args, **kwargs)
    print(f"  {label:<34} {time.perf_counter() - t0:7.2f} s")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sweep-levels", type=int, default=10)
    args = ap.parse_args()
    cfg = load_config()
    design, material, mesh = cfg.dot, cfg.material, cfg.mesh
    print(f"machine: {platform.machine()} {os.cpu_count()} cores, {platform.python_version()}")
    print(f"design t = {design.thickness * 1e3:g} mm, lambda = {design.prestretch:g}; mesh "
          f"{mesh.elements_through_thickness} x {mesh.elements_along_radius(design)} P2 cells")
    characterize(design, material, mesh)  # warm-up: numba compiles or loads its cache
    t0 = time.perf_counter()
    fab = _timed("fabrication", fabricate, design, material, mesh)
    print(f"  ({fab.model.ndofs} dofs)")
    pcr = _timed("critical pressure", critical_load, fab, fab.u_on, "pressure").critical_load
    _timed("critical field (dP = 0)", critical_load, fab, fab.u_on, "field")
    _timed("blocking force (dP = 0)", blocking_force, fab, fab.u_on)
    print(f"  {'full characterization':<34} {time.perf_counter() - t0:7.2f} s")
    n = args.sweep_levels
    t1 = time.perf_counter()
    for k in range(n):
        dp = (-0.9 + 1.8 * k / max(n - 1, 1)) * pcr
        u = pressurize(fab, fab.u_on, dp)
        critical_load(fab, u, "field", dp)
    print(f"  {f'B_c sweep, {n} levels':<34} {time.perf_counter() - t1:7.2f} s")
    t2 = time.perf_counter()
    for k in range(n):
        dp = 0.9 * pcr * k / max(n - 1, 1)
        blocking_force(fab, pressurize(fab, fab.u_on, dp), dp)
    print(f"  {f'F sweep, {n} levels':<34} {time.perf_counter() - t2:7.2f} s")


if __name__ == "__main__":
    main()
