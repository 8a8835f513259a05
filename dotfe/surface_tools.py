"""What a user does with response-surface files besides building them: read a grid file,
measure a surface's interpolation error, add the azimuthal stability to its designs.

``braille-sim surface`` calls these; the finite-element parts are imported only when run.
"""
import dataclasses
import difflib

import numpy as np
import yaml

from dotfe.surface_file import SurfaceGrid
from dotfe.units import ConfigError

GRID_KEYS = tuple(f.name for f in dataclasses.fields(SurfaceGrid))   # defaults: SurfaceGrid
CHECKED = ("height", "critical_pressure", "critical_field", "blocking_force")


def load_grid(path):
    """A grid YAML file: any of thickness_mm, prestretch, diameter_mm (lists) and pressure_levels."""
    try:
        with open(path) as fh:
            data = yaml.safe_load(fh) or {}
    except yaml.YAMLError as err:
        raise ConfigError(f"{path}: not valid YAML ({str(err).splitlines()[0]})") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a grid file is a mapping of {', '.join(GRID_KEYS)}")
    for key in data:
        if key not in GRID_KEYS:
            close = difflib.get_close_matches(str(key), GRID_KEYS, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise ConfigError(f"{path}: unknown grid key '{key}'{hint}")
    return {k: (tuple(v) if isinstance(v, list) else v) for k, v in data.items()}


def surface_grid(grid_file=None, **values):
    """The ``SurfaceGrid`` of a grid file (optional) with ``values`` (``GRID_KEYS``; None: not
    given) taking precedence over it; what neither gives keeps ``SurfaceGrid``'s default."""
    grid = {}
    if grid_file:
        grid.update(load_grid(grid_file))
    for key in GRID_KEYS:
        value = values.get(key)
        if value is not None:
            grid[key] = value
    return SurfaceGrid(**grid)


def add_stability_to_file(path, workers=1, progress=None):
    """Add the azimuthal-mode stability to the designs of surface file ``path`` that lack it,
    with the material and mesh the file was built with: the ON state's modes and the dP = 0
    writing onset, then the asymmetric onsets along every path at every pressure level
    (designs nearest the shipped dot first). Returns the number of designs checked."""
    from dotfe.design import DotDesign, Material, MeshSpec
    from dotfe.surface_file import read_surface
    from dotfe.surface_stability import add_onsets, add_stability
    from dotfe.units import section_from_mapping
    payload = read_surface(path)
    material = section_from_mapping(Material, payload["material"])
    mesh = section_from_mapping(MeshSpec, payload["mesh"])
    count = add_stability(path, material, mesh, workers, progress)
    shipped = DotDesign()
    return count + add_onsets(path, material, mesh, workers, progress,
                              near=(shipped.thickness * 1e3, shipped.prestretch))


def check_points(surface, points, min_thickness_mm=0.0):
    """``points`` centres of grid cells (of plates at least ``min_thickness_mm`` thick) whose
    four corners are computed, spread evenly over the grid."""
    from dotfe.surface_check import cell_centres
    centres = [c for c in cell_centres(surface) if c[0] >= min_thickness_mm]
    if not centres or points < 1:
        raise ValueError("no grid cell with four computed corners to check" if not centres
                         else "--points must be at least 1")
    pick = np.unique(np.linspace(0, len(centres) - 1, min(points, len(centres))).round())
    return [centres[int(i)] for i in pick]


def interpolation_report(path=None, points=8, min_thickness_mm=0.0, workers=1, progress=None):
    """The interpolation error of surface file ``path`` (default: the shipped one) at
    ``points`` cell centres, as a text table: fresh FE runs against the surface, the worst over
    the pressure levels per quantity, relative to the fresh run."""
    from dotfe.surface import ResponseSurface
    from dotfe.surface_check import interpolation_errors
    surface = ResponseSurface.load(path)
    chosen = check_points(surface, points, min_thickness_mm)
    rows = interpolation_errors(surface, chosen, workers, progress)
    out = [f"interpolation error of {surface.path} at {len(chosen)} cell centres (worst over "
           "the pressure levels; relative to the fresh FE run)",
           "  t (mm)  lambda  " + "".join(f"{n:>19}" for n in CHECKED)]
    worst = {n: 0.0 for n in CHECKED}
    for (t, lam, _), err in rows:
        if err is None:
            out.append(f"  {t:6g}  {lam:6g}  fresh FE run failed: not compared")
            continue
        out.append(f"  {t:6g}  {lam:6g}  " + "".join(f"{100 * err[n]:>18.2f}%" for n in CHECKED))
        worst = {n: max(worst[n], err[n]) for n in CHECKED}
    out.append("  worst           " + "".join(f"{100 * worst[n]:>18.2f}%" for n in CHECKED))
    return "\n".join(out)
