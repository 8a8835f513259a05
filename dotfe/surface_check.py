"""How well a surface interpolates: fresh FE runs at off-grid designs against the surface.

For each design the fresh run (same material, mesh and pressure fractions as the surface) is
compared with ``ResponseSurface.dot`` at equal dP: h, P_cr, B_c both ways at every level, F at
every level >= 0, on the axisymmetric folds (the onsets are not compared yet). Errors are
relative to the fresh value; B_c values under 20 mT (near -P_cr,
where B_c -> 0) are compared as an absolute error over 20 mT instead. A level of the fresh run
that falls outside the interpolated design's tables (its P_cr differs a little) is skipped.
"""
import numpy as np

from dotfe.surface import SurfaceRangeError
from dotfe.surface_file import SurfaceGrid
from dotfe.units import section_from_mapping
from dotfe.design import DIRECTIONS, Material, MeshSpec
from dotfe.engine import Engine
from dotfe.surface_build import design_record

SMALL_FIELD_MT = 20.0


def cell_centres(surface):
    """Centres of the grid cells whose four corners are computed."""
    g = surface.grid
    out = []
    for d in g.diameter_mm:
        for t0, t1 in zip(g.thickness_mm, g.thickness_mm[1:]):
            for l0, l1 in zip(g.prestretch, g.prestretch[1:]):
                corners = [surface.record(t, lam, d) for t in (t0, t1) for lam in (l0, l1)]
                if all(c["status"] == "done" for c in corners):
                    out.append((round((t0 + t1) / 2, 6), round((l0 + l1) / 2, 6), d))
    return out


def surface_config(surface):
    material = section_from_mapping(Material, surface.payload["material"])
    mesh = section_from_mapping(MeshSpec, surface.payload["mesh"])
    return material, mesh


def _relative(interp, fresh, small=None):
    if small is not None and abs(fresh) < small:
        return abs(interp - fresh) / small
    return abs(interp - fresh) / abs(fresh)


def _append(errors, interpolated, fresh, small=None):
    try:
        errors.append(_relative(interpolated(), fresh, small))
    except SurfaceRangeError:
        pass


def compare(surface, record):
    """{quantity: worst relative error} of the surface against one fresh record."""
    if record["status"] != "done":
        return None
    dot = surface.dot(record["thickness_mm"], record["prestretch"], record["diameter_mm"])
    pcr = record["critical_pressure_kPa"] * 1e3
    err = {"height": float(_relative(dot.height * 1e3, record["height_top_mm"])),
           "critical_pressure": float(_relative(dot.critical_pressure, pcr))}
    fields, forces = [], []
    for k, s in enumerate(SurfaceGrid.from_dict(surface.payload["grid"]).pressure_fraction):
        for direction in DIRECTIONS:
            fresh = record[f"critical_field_{direction}_mT"][k]
            if fresh is not None:
                _append(fields, lambda: dot.critical_field(s * pcr, direction, "axisymmetric")
                        * 1e3, fresh, SMALL_FIELD_MT)
        fresh = record["blocking_force_mN"][k]
        if fresh is not None and s >= 0:
            _append(forces, lambda: dot.blocking_force(s * pcr, "axisymmetric") * 1e3, fresh)
    err["critical_field"] = float(max(fields)) if fields else np.nan
    err["blocking_force"] = float(max(forces)) if forces else np.nan
    return err


def interpolation_errors(surface, points, workers=1, progress=None):
    """[(point, errors or None if the fresh FE failed)] for off-grid designs ``points``."""
    material, mesh = surface_config(surface)
    fractions = surface.grid.pressure_fraction
    engine = Engine(workers)
    out = []
    try:
        for record in engine.run(design_record, [(p, material, mesh, fractions) for p in points]):
            point = (record["thickness_mm"], record["prestretch"], record["diameter_mm"])
            out.append((point, compare(surface, record)))
            if progress:
                progress(f"{len(out)}/{len(points)} checked (t = {point[0]:g} mm, "
                         f"lambda = {point[1]:g})")
    finally:
        engine.close()
    return sorted(out)
