"""Build a response surface: characterize every design of a grid, in parallel, resumably.

Each design is one ``characterize`` run (fabrication, P_cr, B_c both ways, F, the indentation
curve) plus its pressure dependence at fixed fractions of its own P_cr. Designs run on a local
process pool (``workers``) or on an existing Dask cluster (``dask_address``), through
``engine.Engine``. The file is rewritten atomically after every finished design, so an
interrupted build, rerun with the same grid and configuration, computes only what is missing.

The OFF -> ON critical field under pressure comes from the mirror relation of
``design.on_to_off_pressure`` (B_c^{OFF->ON}(dP) = B_c^{ON->OFF}(-dP), exact but for the top and
bottom faces' areas); at dP = 0 both directions are computed.
"""
import sys
import time
from importlib import metadata
from pathlib import Path

from dotfe.surface_file import (UNITS, SurfaceFileError, SurfaceGrid, design_key, mirror_levels,
                               missing_record, read_surface, write_surface)
from dotfe.units import section_to_mapping
from dotfe.characterize import characterize, pressure_level
from dotfe.design import DotDesign
from dotfe.fabrication import can_buckle
from dotfe.engine import Engine
from dotfe import surface_stability as stability

NOTES = [
    "critical_field_off_to_on_mT at dP != 0 is critical_field_on_to_off_mT at -dP (mirror "
    "relation; exact but for the top/bottom face areas, 0.5 % in tests); at dP = 0 it equals "
    "critical_field_on_to_off_mT (the discrete problem is its own mirror image: the two snaps "
    "traced separately agree to 5e-13)",
    "height_top_mm is the top-surface rise of the pole, what a finger feels",
    "blocking_force_mN is null at dP < 0 (the read phase uses overpressure)",
    "field_path_*: the ON -> OFF equilibrium path at dP = 0 (field against pole rise), from the "
    "ON state past the snap; the snap dynamics of cell reduce to one degree of freedom along it",
    "natural_frequency_Hz: lowest vibration mode of the ON state at a density of 1000 kg/m^3; it "
    "scales as sqrt(1000 kg/m^3 / rho)",
    "swept_volume_mm3: the volume under the bottom face, ON minus OFF: the air a snap moves",
    "quadrant_departure_over_thickness: the largest axial n = 4 departure of the paper's "
    "four-quadrant remanence (which the axisymmetric model replaces by its radial equivalent) "
    "from the axisymmetric state at 0.99 of the effective B_c ON -> OFF at dP = 0, to first "
    "order, in units of t (null: not computed, or that B_c is 0); in 3-D the quadrants cost "
    "B_c 0.8-0.9 % where it is 0.1 t (t = 0.2 mm) and 36-37 % where it is 1.5 t (t = 0.1 mm)",
    stability.NOTE,
    stability.ONSET_NOTE,
]


def package_version():
    try:
        return metadata.version("braille-sim")
    except metadata.PackageNotFoundError:
        return "unknown (not installed)"


def design_record(point, material, mesh, fractions):
    """The surface's record of one design (plain JSON data), never an exception for FE trouble."""
    t_mm, lam, d_mm = point
    record = {"thickness_mm": t_mm, "prestretch": lam, "diameter_mm": d_mm}
    try:
        design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam, diameter=d_mm * 1e-3)
        res = characterize(design, material, mesh, sweep_fractions=fractions,
                           azimuthal_modes=stability.MODES)
    except (ValueError, ArithmeticError, RuntimeError) as err:
        return {**record, "status": "failed", "failures": [f"fabrication: {err}"]}
    core = (res.height_top_mm, res.critical_pressure_kPa, res.critical_field_mT,
            res.critical_field_off_to_on_mT, res.blocking_force_mN)
    # done: every dP = 0 value exists; a failed pressure level leaves a null and its reason
    record.update(status="done" if None not in core else "failed", failures=list(res.failures),
                  height_mid_mm=res.height_mid_mm, height_top_mm=res.height_top_mm,
                  critical_pressure_kPa=res.critical_pressure_kPa,
                  pole_stretch_min_on=res.pole_stretch_min_on,
                  pole_stretch_min_writing=res.pole_stretch_min_writing,
                  indentation_travel_mm=res.indentation_travel_mm,
                  indentation_force_mN=res.indentation_force_mN,
                  swept_volume_mm3=res.swept_volume_mm3,
                  natural_frequency_Hz=res.natural_frequency_Hz,
                  field_path_field_mT=res.field_path_field_mT,
                  field_path_pole_mm=res.field_path_pole_mm,
                  quadrant_departure_over_thickness=res.quadrant_departure_over_thickness)
    record.update(_pressure_arrays(res, fractions))
    record.update(stability.from_characterization(res))
    record.update(stability.onset_keys(res, fractions))
    if res.retried:
        record["retried"] = list(res.retried)      # steps that passed on a careful second try
    return record


def _pressure_arrays(res, fractions):
    """Values at each pressure fraction (None where not computed or failed)."""
    pcr = res.critical_pressure_kPa
    def at(pressures, values, zero_value):
        table = dict(zip(pressures, values))
        out = []
        for s in fractions:
            if s == 0:
                out.append(zero_value)
            else:
                out.append(table.get(pressure_level(s, pcr)) if pcr else None)
        return out
    b_down = at(res.field_sweep_pressure_kPa, res.field_sweep_critical_field_mT,
                res.critical_field_mT)
    b_up = [res.critical_field_off_to_on_mT if s == 0 else b_down[j]
            for s, j in zip(fractions, mirror_levels(fractions))]
    force = at(res.force_sweep_pressure_kPa, res.force_sweep_blocking_force_mN,
               res.blocking_force_mN)
    force = [f if s >= 0 else None for s, f in zip(fractions, force)]
    return {"height_top_vs_pressure_mm": at(res.height_sweep_pressure_kPa,
                                            res.height_sweep_top_mm, res.height_top_mm),
            "critical_field_on_to_off_mT": b_down, "critical_field_off_to_on_mT": b_up,
            "blocking_force_mN": force}


def build_command(grid, config_path=None):
    """The command line that rebuilds a surface (options that define it only)."""
    def values(xs):
        return ",".join(f"{x:g}" for x in xs)
    cmd = (f"braille-sim surface build --thickness-mm {values(grid.thickness_mm)} "
           f"--prestretch {values(grid.prestretch)} --diameter-mm {values(grid.diameter_mm)} "
           f"--pressure-levels {grid.pressure_levels}")
    return cmd + (f" --config {config_path}" if config_path else "")


def new_payload(grid, material, mesh, command):
    return {"made_by": {"package": "braille-sim", "version": package_version(),
                        "command": command},
            "units": UNITS, "grid": grid.to_dict(),
            "material": section_to_mapping(material), "mesh": section_to_mapping(mesh),
            "notes": NOTES, "designs": [missing_record(p) for p in grid.points()]}


def _resume(path, fresh, say):
    """The payload to continue: the file's, if it was made for the same surface; or, for a grid
    that differs but with the same material, mesh and pressure levels, the new grid with every
    design the file has already computed carried over (a grid extension loses nothing)."""
    if not Path(path).exists():
        return fresh
    old = read_surface(path)
    for key in ("material", "mesh"):
        if old[key] != fresh[key]:
            raise SurfaceFileError(f"{path} holds a surface of another {key}; give another "
                                   "--out (the file was left as it is)")
    if old["grid"] == fresh["grid"]:
        return old
    if old["grid"]["pressure_fraction"] != fresh["grid"]["pressure_fraction"]:
        raise SurfaceFileError(f"{path} holds a surface of other pressure levels; give another "
                               "--out (the file was left as it is)")
    known = {design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]): r
             for r in old["designs"] if r["status"] != "missing"}
    designs = [known.get(design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]), r)
               for r in fresh["designs"]]
    kept = sum(r["status"] != "missing" for r in designs)
    missing_from_new = len(known) - kept
    if missing_from_new:
        raise SurfaceFileError(f"{path}: the new grid leaves out {missing_from_new} computed "
                               "designs of the file; give another --out (the file was left as "
                               "it is)")
    say(f"{path}: a new grid; {kept} computed designs carried over from the file, none lost")
    return {**fresh, "designs": designs}


def _order(points):
    """Thick plates first: they are cheap and hold the feasible region; thin ones take longest."""
    return sorted(points, key=lambda p: (-p[0], p[1], p[2]))


def build_surface(path, grid, material, mesh, workers=1, dask_address=None, command=None,
                  progress=None, on_saved=None, retry_failed=False):
    """Compute every missing design of ``grid`` into the surface file ``path``.

    Returns the number of designs computed in this call. ``on_saved(record)`` runs after each
    design is written (the tests interrupt a build there). ``retry_failed`` also recomputes
    every design whose record lists a failure (after the FE has learnt to retry a step).
    """
    grid = grid if isinstance(grid, SurfaceGrid) else SurfaceGrid(**grid)
    say = progress or (lambda text: None)
    payload = _resume(path, new_payload(grid, material, mesh, command or build_command(grid)), say)
    index = {design_key(r["thickness_mm"], r["prestretch"], r["diameter_mm"]): i
             for i, r in enumerate(payload["designs"])}
    def wanted(record):
        return record["status"] == "missing" or (retry_failed and record.get("failures"))
    todo = _order([p for p in grid.points() if wanted(payload["designs"][index[design_key(*p)]])])
    total, done0 = len(index), len(index) - len(todo)
    say(f"{path}: {total} designs, {done0} already computed, {len(todo)} to go")
    if not todo:
        write_surface(path, payload)
        return 0
    fractions = grid.pressure_fraction
    engine, t0, failed = Engine(workers, dask_address), time.perf_counter(), 0
    clock = TimeLeft(todo, fractions, workers)
    say(f"{path}: ~{_minutes(clock.left())} to compute at {max(workers, 1)} worker(s) (estimate "
        "from measured costs per design; refined as designs finish)")
    try:
        jobs = [(p, material, mesh, fractions) for p in todo]
        for n, (record, seconds) in enumerate(engine.run(timed_design_record, jobs), start=1):
            payload["designs"][index[design_key(record["thickness_mm"], record["prestretch"],
                                                record["diameter_mm"])]] = record
            write_surface(path, payload)
            failed += record["status"] == "failed"
            clock.finished(record, seconds)
            say(_progress_line(record, done0 + n, total, failed, time.perf_counter() - t0,
                               clock.left()))
            if on_saved is not None:
                on_saved(record)
    finally:
        engine.close()
    return len(todo)


def timed_design_record(point, material, mesh, fractions):
    """(``design_record``, the seconds it took in its worker)."""
    t0 = time.perf_counter()
    record = design_record(point, material, mesh, fractions)
    return record, time.perf_counter() - t0


class TimeLeft:
    """The time-left estimate of a build, from measured per-design costs.

    A design's cost is its weight (D/t)^1.4 (the dofs grow as D/t, the continuation steps about
    as (D/t)^0.4: t = 0.05 mm costs ~7 times t = 0.2 mm at D = 1.45 mm, bench_dot.py) times the
    seconds per weight unit and pressure level, measured on the designs finished so far that
    went past fabrication, and before any has, ``SECONDS_PER_WEIGHT`` (this machine). A design
    whose pre-stretch cannot buckle its plate is refused before any work and weighs nothing; a
    finished design's weight leaves the sum whatever its outcome. The old estimate, elapsed
    time scaled by the weight done, read the thick plates that fail at once in fabrication as
    work done and was ~300 times short at the start (issue 19)."""

    # measured: the t = 0.2 mm, lambda = 0.15, D = 1.45 mm design (weight 16) with the Fourier
    # check at 5 pressure levels, 7.8 s on one core of the 2-core x86_64 VM (bench_dot.py
    # --surface-record): 0.1 s per weight unit and level
    SECONDS_PER_WEIGHT = 0.1

    def __init__(self, todo, fractions, workers=1):
        self.levels = max(len(fractions), 1)
        self.workers = max(workers, 1)
        self.weights = {design_key(*p): design_weight(p) for p in todo}
        self.weight_done = self.seconds_done = 0.0

    def finished(self, record, seconds):
        """A design finished after ``seconds`` in its worker."""
        weight = self.weights.pop(design_key(record["thickness_mm"], record["prestretch"],
                                             record["diameter_mm"]), 0.0)
        fabricated = not any(f.startswith("fabrication") for f in record.get("failures") or ())
        if weight and fabricated:
            self.weight_done += weight
            self.seconds_done += seconds

    def rate(self):
        """Seconds per weight unit of one design with all its pressure levels."""
        if self.weight_done:
            return self.seconds_done / self.weight_done
        return self.SECONDS_PER_WEIGHT * self.levels

    def left(self):
        """Seconds of wall time left: the designs' costs shared over the workers."""
        left = sum(self.weights.values())
        busy = min(self.workers, max(len(self.weights), 1))
        return left * self.rate() / busy


def design_weight(point):
    """Relative cost of a design (``TimeLeft``); 0 for one the FE refuses before any work."""
    t_mm, lam, d_mm = point
    try:
        design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam, diameter=d_mm * 1e-3)
    except ValueError:
        return 0.0
    return (d_mm / t_mm) ** 1.4 if can_buckle(design) else 0.0


def _progress_line(record, done, total, failed, elapsed, left):
    status = record["status"] if record["status"] == "done" else \
        f"FAILED ({record['failures'][0][:80]})"
    return (f"[{done}/{total}] t = {record['thickness_mm']:g} mm, lambda = "
            f"{record['prestretch']:g}, D = {record['diameter_mm']:g} mm: {status}; "
            f"{failed} failed, {_minutes(elapsed)} elapsed, ~{_minutes(left)} left")


def _minutes(seconds):
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.0f} min"


def stderr_progress(text):
    print(f"  ... {text}", file=sys.stderr, flush=True)
