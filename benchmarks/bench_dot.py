"""Time one full dot characterization step by step at the production mesh, with its counts.

Prints, for each step (fabrication, P_cr, B_c both ways, F, the Fourier checks), the time, the
Newton iterations (and of them, those a chord check ended, of the checks tried:
``continuation._chord_check``), the tangent assemblies, the factorizations of the free-dof
tangent and the eigen-solves; then optional pressure sweeps. Step times are CPU times of this
one-threaded process (the machine is shared: wall times vary with its load; the wall total is
printed too).
Run on one core:
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_dot.py [--thickness-mm 0.2]
        [--prestretch 0.15] [--modes 8] [--workers] [--surface-record] [--sweep-levels 0]
The counts come from wrapping the solver's entry points here, so the library carries no
instrumentation; a factorization is one Cholesky or LU of a free-dof tangent, those inside an
eigen-solve not included.
"""
import argparse
import os
import platform
import time
from collections import Counter
from contextlib import contextmanager

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import scipy.sparse.linalg as spla  # noqa: E402

import dotfe.continuation as continuation  # noqa: E402
from controller.config import load_config  # noqa: E402
from dotfe import characterize  # noqa: E402
from dotfe.asymmetric import on_state_frequencies, path_stability  # noqa: E402
from dotfe.azimuthal import FourierModes  # noqa: E402
from dotfe.design import DotDesign  # noqa: E402
from dotfe.dynamics import natural_frequency  # noqa: E402
from dotfe.fabrication import fabricate  # noqa: E402
from dotfe.loading import critical_load, pressurize  # noqa: E402
from dotfe.model import DotModel  # noqa: E402
from dotfe.reading import blocking_force  # noqa: E402

COUNTS = Counter()


def _counting(owner, name, key, when=None):
    original = getattr(owner, name)

    def wrapped(*args, **kwargs):
        if when is None or when(*args, **kwargs):
            COUNTS[key] += 1
        return original(*args, **kwargs)
    setattr(owner, name, wrapped)


def _counting_chord(owner, name):
    """A chord check (``continuation``) is an iteration where it ends the solve; where it
    does not, Newton's iteration from the same state follows and is the one counted."""
    original = getattr(owner, name)

    def wrapped(*args, **kwargs):
        before = COUNTS["iterations"]
        out = original(*args, **kwargs)
        COUNTS["iterations"] = before + (out is not None)
        COUNTS["chord checks"] += 1
        COUNTS["chord"] += out is not None
        return out
    setattr(owner, name, wrapped)


def _install_counters():
    _counting(continuation, "_converged", "iterations")        # called once per iteration
    if hasattr(continuation, "_chord_check"):                   # and once per chord check
        _counting_chord(continuation, "_chord_check")
    _counting(DotModel, "internal", "assemblies",
              when=lambda self, u, with_tangent=True: with_tangent)
    _counting(spla, "eigsh", "eigen-solves")
    for name in ("splu", "spsolve"):
        _counting(spla, name, "factorizations")
    try:                                   # the banded factorization, where the code has one
        from dotfe import linear
        _counting(linear.Factorized, "__init__", "factorizations")
    except ImportError:
        pass
    from dotfe import azimuthal             # the Fourier checks' band tests of a combined K_n
    for name in ("band_positive_definite", "band_negative_eigenvalues"):
        if hasattr(azimuthal, name):
            _counting(azimuthal, name, "factorizations")


ROWS = []


@contextmanager
def step(label):
    COUNTS.clear()
    t0 = time.process_time()
    yield
    ROWS.append((label, time.process_time() - t0, COUNTS["iterations"], COUNTS["chord"],
                 COUNTS["chord checks"], COUNTS["assemblies"], COUNTS["factorizations"],
                 COUNTS["eigen-solves"]))


def _table():
    """Newton: iterations, of which chord: ended on the last factorization by a chord check
    (of the checks tried); assemb: tangent assemblies; factor: factorizations."""
    print(f"  {'step':<34} {'cpu s':>7} {'Newton':>7} {'chord':>11} {'assemb':>7} "
          f"{'factor':>7} {'eigsh':>6}")
    for label, dt, its, chord, tried, asm, fac, eig in ROWS:
        print(f"  {label:<34} {dt:7.2f} {its:7d} {f'{chord}/{tried}':>11} {asm:7d} {fac:7d} "
              f"{eig:6d}")
    total = [sum(r[k] for r in ROWS) for k in range(1, 8)]
    print(f"  {'total':<34} {total[0]:7.2f} {total[1]:7d} {f'{total[2]}/{total[3]}':>11} "
          f"{total[4]:7d} {total[5]:7d} {total[6]:6d}")


def _surface_record(design, material, mesh):
    from dotfe.surface_file import SurfaceGrid
    from dotfe.surface_stability import MODES
    fractions = SurfaceGrid((0.2,), (0.15,)).pressure_fraction
    t0, w0 = time.process_time(), time.perf_counter()
    characterize(design, material, mesh, sweep_fractions=fractions, azimuthal_modes=MODES)
    print(f"  {f'surface record ({len(fractions)} levels)':<34} {time.process_time() - t0:7.2f} "
          f"cpu s, {time.perf_counter() - w0:.2f} s wall")


def _workers(design, material, mesh, modes):
    """The whole characterize() on one process and on two (the steps after fabrication forked,
    ``dotfe.forked``): wall times, as ``braille-sim dot`` prints them."""
    for workers in (1, 2):
        r = characterize(design, material, mesh, azimuthal_modes=modes, workers=workers)
        print(f"  {f'characterize(), {workers} worker(s), wall':<34} {r.wall_seconds:7.2f} s")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--thickness-mm", type=float, default=0.2)
    ap.add_argument("--prestretch", type=float, default=0.15)
    ap.add_argument("--modes", type=int, default=8, help="Fourier modes checked (0: none)")
    ap.add_argument("--sweep-levels", type=int, default=0)
    ap.add_argument("--off-to-on", action="store_true",
                    help="also trace OFF -> ON at dP = 0 (before issue 15's last step the "
                         "characterization did; it is ON -> OFF's mirror image)")
    ap.add_argument("--workers", action="store_true",
                    help="also time the whole characterize() on 1 and on 2 processes")
    ap.add_argument("--surface-record", action="store_true",
                    help="also time one design as a surface build computes it (its pressure "
                         "levels and the Fourier check at each)")
    args = ap.parse_args()
    cfg = load_config()
    material, mesh = cfg.material, cfg.mesh
    design = DotDesign(thickness=args.thickness_mm * 1e-3, prestretch=args.prestretch,
                       diameter=cfg.dot.diameter)
    print(f"machine: {platform.machine()} {os.cpu_count()} cores, Python "
          f"{platform.python_version()}")
    print(f"design t = {design.thickness * 1e3:g} mm, lambda = {design.prestretch:g}; mesh "
          f"{mesh.elements_through_thickness} x {mesh.elements_along_radius(design)} P2 cells")
    characterize(DotDesign(), material, mesh)  # warm-up: numba compiles or loads its cache
    _install_counters()
    modes = tuple(range(1, args.modes + 1))
    t0 = time.perf_counter()
    with step("fabrication"):
        fab = fabricate(design, material, mesh)
    with step("natural frequency"):
        natural_frequency(fab)
    with step("critical pressure"):
        suction = critical_load(fab, fab.u_on, "pressure")
    with step("critical field ON->OFF (dP = 0)"):
        writing = critical_load(fab, fab.u_on, "field")
    if args.off_to_on:          # the mirror of ON -> OFF: characterize does not trace it
        with step("critical field OFF->ON (dP = 0)"):
            critical_load(fab, fab.u_off, "field")
    with step("blocking force (dP = 0)"):
        reading = blocking_force(fab, fab.u_on)
    if modes:
        fm = FourierModes(fab.model)
        with step("Fourier: ON state"):
            on_state_frequencies(fm, fab.u_on, modes)
        for name, snap, load in (("writing", writing, "field"), ("suction", suction, "pressure"),
                                 ("reading", reading, "force")):
            with step(f"Fourier: {name} path"):
                path_stability(fab, snap, load, 0.0, modes, fm)
    print(f"  ({fab.model.ndofs} dofs)")
    _table()
    print(f"  {'full characterization, wall':<34} {time.perf_counter() - t0:7.2f} s")
    if args.workers:
        _workers(design, material, mesh, args.modes)
    if args.surface_record:
        _surface_record(design, material, mesh)
    n = args.sweep_levels
    if not n:
        return
    pcr = suction.critical_load
    t1 = time.perf_counter()
    for k in range(n):
        dp = (-0.9 + 1.8 * k / max(n - 1, 1)) * pcr
        critical_load(fab, pressurize(fab, fab.u_on, dp), "field", dp)
    print(f"  {f'B_c sweep, {n} levels':<34} {time.perf_counter() - t1:7.2f} s")
    t2 = time.perf_counter()
    for k in range(n):
        dp = 0.9 * pcr * k / max(n - 1, 1)
        blocking_force(fab, pressurize(fab, fab.u_on, dp), dp)
    print(f"  {f'F sweep, {n} levels':<34} {time.perf_counter() - t2:7.2f} s")


if __name__ == "__main__":
    main()
