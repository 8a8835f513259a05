"""The paper's protocol in 3-D (its section 5.2): fabricate by a radial push, then the field.

Fabrication: a plate of diameter (1 + lambda) D with a 0.01 t out-of-plane perturbation has
its edge face (all nodes at R = a0) pushed radially in to D / 2 and held there (u_z = 0), in
load steps; as in ``dotfe.fabrication`` the converged bump is then carried to the perfectly
flat reference and re-equilibrated, so ON and OFF are exact mirror images (the mesh maps onto
itself under Z -> -Z) and later steps see a perfect plate. The half model holds u_y = 0 on
y = 0 (exact for the quadrant or radial remanence and a field tilted in the x-z plane).
"""
from dataclasses import dataclass

import numpy as np

from dotfe.solid3d.linsolve import LinearSolver, needs_upper
from dotfe.solid3d.mesh import build_mesh
from dotfe.solid3d.model import Solid3D
from dotfe.solid3d.solver import Path, newton, step_parameter


def buckling_onset_strain(design):
    """Thin-plate radial strain at which a clamped plate buckles, 14.68 t^2 / (18 a^2) (nu = 1/2;
    Timoshenko and Gere), copied from ``dotfe.fabrication.buckling_onset_strain``."""
    return 14.68 * design.thickness ** 2 / (18.0 * design.plate_radius ** 2)


def held_dofs(mesh, design):
    """Held dofs (mask) and their values at the full push: edge face u = -(a0 - D/2) e_R,
    u_z = 0; on the half model's mirror plane u_y = 0."""
    fixed = np.zeros(mesh.ndofs, bool)
    values = np.zeros(mesh.ndofs)
    edge = mesh.edge_nodes()
    fixed[3 * edge[:, None] + np.arange(3)] = True
    push = design.plate_radius - design.clamp_radius
    XY = mesh.X_flat[edge, :2]
    values[3 * edge] = -push * XY[:, 0] / design.plate_radius
    values[3 * edge + 1] = -push * XY[:, 1] / design.plate_radius
    if mesh.half:
        sym = mesh.symmetry_nodes()
        fixed[3 * sym + 1] = True
        values[3 * sym + 1] = 0.0
    return fixed, values


@dataclass
class Dot3D:
    """A fabricated dot in 3-D: the model on the flat reference and its ON (bump) state."""
    design: object
    material: object
    spec: object
    model: Solid3D
    fixed: np.ndarray
    held: np.ndarray
    u_on: np.ndarray
    solver: LinearSolver

    @property
    def mesh(self):
        return self.model.mesh

    def pole_deflection(self, u, face="mid"):
        return float(u[3 * self.mesh.pole(face) + 2])

    def heights(self, u=None):
        """(mid-surface rise at the pole, top-surface rise at the pole), m."""
        u = self.u_on if u is None else u
        return self.pole_deflection(u, "mid"), self.pole_deflection(u, "top")

    def elastic_path(self, lam_moves_push=False):
        """The clamped problem with no field: lam is the push fraction if ``lam_moves_push``."""
        model, fixed, held = self.model, self.fixed, self.held
        return clamped_path(model, fixed, held, self.design, self.material, self.solver,
                            lam_moves_push)

    def with_remanence(self, pattern):
        """The same fabricated dot with another remanence pattern (fabrication is field-free,
        so the state carries over): quadrant and radial compared on one mesh and one state."""
        model = Solid3D(self.mesh, self.material, pattern, self.model.pattern.upper)
        return Dot3D(self.design, self.material, self.spec, model, self.fixed, self.held,
                     self.u_on, self.solver)

    def mirror(self, u):
        """The mirror image Z -> -Z of a state (ON <-> OFF), re-equilibrated."""
        u_m, _, _ = newton(self.elastic_path(), mirror_state(self.mesh, self.spec, u), 1.0)
        return u_m


def clamped_path(model, fixed, held, design, material, solver, lam_moves_push):
    def tangent(u, lam):
        r, K = model.residual(u, fixed)
        return r, K, np.zeros_like(r)

    def impose(u, lam):
        u = u.copy()
        u[fixed] = (lam if lam_moves_push else 1.0) * held[fixed]
        return u
    t, E = design.thickness, material.youngs_modulus
    return Path(tangent, impose, u_scale=t, lam_scale=1.0, force_scale=E * t ** 2, solver=solver)


def mirror_state(mesh, spec, u):
    """u of the mirror image: node in layer k -> layer n_l - 1 - k, u_z -> -u_z."""
    nl = 2 * spec.through + 1
    n2 = mesh.nnodes // nl
    perm = ((nl - 1 - np.arange(nl))[:, None] * n2 + np.arange(n2)).ravel()
    v = u.reshape(-1, 3)[perm].copy()
    v[:, 2] *= -1
    return v.ravel()


def dot_from_state(design, material, spec, u_on, remanence="quadrant", backend=None):
    """A ``Dot3D`` from a saved ON state (``fabricate3d``'s ``u_on`` on the same mesh),
    re-equilibrated: the fabrication, minutes at the production mesh, is not repeated."""
    solver = LinearSolver(backend)
    flat = Solid3D(build_mesh(spec, design.plate_radius, design.thickness), material,
                   remanence, needs_upper(solver.backend))
    if len(u_on) != flat.ndofs:
        raise ValueError(f"the saved state has {len(u_on)} dofs, the mesh {flat.ndofs}")
    fixed, held = held_dofs(flat.mesh, design)
    dot = Dot3D(design, material, spec, flat, fixed, held, None, solver)
    dot.u_on, _, _ = newton(dot.elastic_path(), np.asarray(u_on, float), 1.0)
    return dot


def fabricate3d(design, material, spec, remanence="quadrant", backend=None, steps=16,
                on_step=None):
    """Push the plate in (``steps`` load steps) and return a ``Dot3D`` in the ON state."""
    solver = LinearSolver(backend)
    upper = needs_upper(solver.backend)
    w0 = spec.imperfection_ratio * design.thickness
    a0, t = design.plate_radius, design.thickness
    imperfect = Solid3D(build_mesh(spec, a0, t, imperfection=w0), material, remanence, upper)
    fixed, held = held_dofs(imperfect.mesh, design)
    push = clamped_path(imperfect, fixed, held, design, material, solver, lam_moves_push=True)
    first = 0.5 * buckling_onset_strain(design) / design.edge_compression_strain
    u = step_parameter(push, np.zeros(imperfect.ndofs), 0.0, 1.0, steps=steps, first=first,
                       on_step=on_step)
    flat = Solid3D(build_mesh(spec, a0, t), material, remanence, upper)
    lift = (imperfect.mesh.X - flat.mesh.X).ravel()     # u_flat = x - X_flat
    dot = Dot3D(design, material, spec, flat, fixed, held, None, solver)
    u_flat, _, _ = newton(dot.elastic_path(), u + lift, 1.0)
    if dot.pole_deflection(u_flat) < 0:
        u_flat = dot.mirror(u_flat)
    dot.u_on = u_flat
    return dot
