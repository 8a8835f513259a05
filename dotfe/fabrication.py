"""Step 1 of the paper: fabricate the shell by pushing a clamped plate's edge radially inward.

A plate of radius a0 = (1 + lambda) D / 2, its edge face clamped (u_z = 0) and moved in to D / 2
in load steps, buckles into a bump. A small reference imperfection (0.01 t at the pole, paper
section 5.2) picks the bump; once the bump exists the imperfection is removed (the converged state
is carried to the perfectly flat reference and re-equilibrated), so the ON and OFF states are
exact mirror images and the later steps see a perfect plate. Should the plate fall onto the dimple
anyway, its mirror image is the bump.
"""
from dataclasses import dataclass

import numpy as np

from dotfe.continuation import ContinuationFailure, NewtonOptions, Problem, newton, step_parameter
from dotfe.mesh import build_plate_mesh
from dotfe.model import DotModel
from dotfe.stability import critical_mode


class NoBump(ContinuationFailure):
    """The push converged, but not to a usable bump: a result, not a numerical failure."""


@dataclass
class Fabricated:
    """A fabricated dot: the model on the flat reference and its ON (bump) state."""
    design: object
    material: object
    mesh_spec: object
    model: DotModel
    u_on: np.ndarray

    @property
    def plate(self):
        return self.model.plate

    def clamped_problem(self, tangent):
        """A problem with the fabricated boundary held: axis u_r = 0, edge pushed in and clamped."""
        return clamped_problem(self.model, self.design, tangent, fraction=1.0)

    def mirror(self, u):
        """The mirror image z -> -z of a state (maps ON to OFF and back), re-equilibrated.

        The dof locations are mirror-symmetric but the triangles' diagonals are not, so the
        mirrored state is re-converged on this mesh (a few Newton iterations).
        """
        held = self.clamped_problem(_elastic(self.model))
        return newton(held, mirror_state(self.plate, u), 0.0)[0]

    @property
    def u_off(self):
        """The OFF (dimple) state: the mirror image of the bump."""
        if getattr(self, "_u_off", None) is None:
            self._u_off = self.mirror(self.u_on)
        return self._u_off

    def pole_deflection(self, u, face="mid"):
        """Current z of the pole on the given face minus its clamp-level reference z."""
        i = self.plate.pole(face)
        return float(u[self.plate.z_dofs[i]])

    def heights(self, u=None):
        """(mid-surface rise at the pole, top-surface rise at the pole), in m."""
        u = self.u_on if u is None else u
        return self.pole_deflection(u, "mid"), self.pole_deflection(u, "top")

    def profile(self, u=None, face="mid"):
        """Current (r, z) of a face (mid, top or bottom) from axis to clamp, sorted by R."""
        u = self.u_on if u is None else u
        plate = self.plate
        R, Z = plate.locations
        z_face = {"mid": 0.0, "top": plate.thickness / 2, "bottom": -plate.thickness / 2}[face]
        # the element count through t is even, so a row of nodes lies on the mid-surface
        idx = np.nonzero(np.isclose(Z, z_face, atol=1e-6 * plate.thickness))[0]
        idx = idx[np.argsort(R[idx])]
        return np.vstack([R[idx] + u[plate.r_dofs[idx]], Z[idx] + u[plate.z_dofs[idx]]])


def clamped_problem(model, design, tangent, fraction):
    """Held dofs: u_r = 0 on the axis; on the edge u_z = 0 and u_r = -lam (a0 - D/2)."""
    plate = model.plate
    axis, edge = plate.axis(), plate.edge_face()
    push = design.plate_radius - design.clamp_radius
    fixed = np.concatenate([plate.r_dofs[axis], plate.r_dofs[edge], plate.z_dofs[edge]])
    move = np.concatenate([np.zeros(len(axis)), -push * np.ones(len(edge)), np.zeros(len(edge))])
    pushed_by_lam = fraction is None          # the push is the load parameter
    held = np.zeros(len(fixed)) if pushed_by_lam else fraction * move
    return Problem(tangent, model.ndofs, fixed, held, move if pushed_by_lam else None,
                   u_scale=design.thickness, lam_scale=1.0,
                   force_scale=model.material.youngs_modulus * design.thickness ** 2,
                   band_order=model.band_order)


def mirror_state(plate, u):
    perm = plate.mirror_permutation()
    v = np.empty_like(u)
    v[plate.r_dofs] = u[plate.r_dofs[perm]]
    v[plate.z_dofs] = -u[plate.z_dofs[perm]]
    return v


def _elastic(model):
    def tangent(u, lam, with_tangent=True):
        r, K = model.residual(u, with_tangent=with_tangent)
        return r, K, np.zeros_like(r)
    return tangent


def buckling_onset_strain(design):
    """Thin-plate radial strain at which a clamped plate buckles: N_cr = 14.68 D_flex / a^2
    (Timoshenko and Gere), i.e. 14.68 t^2 / (12 (1 + nu) a^2) with nu = 1/2."""
    return 14.68 * design.thickness ** 2 / (18.0 * design.plate_radius ** 2)


def can_buckle(design):
    """Whether ``fabricate`` takes the design: a pre-stretch that cannot buckle the plate is
    refused. Transverse shear makes thick plates buckle somewhat below the thin-plate strain,
    so only less than half of it is refused."""
    return design.edge_compression_strain >= 0.5 * buckling_onset_strain(design)


def _check_buckles(design):
    """Refuse a pre-stretch that cannot buckle the plate (``can_buckle``)."""
    onset = buckling_onset_strain(design)
    if not can_buckle(design):
        raise ValueError(
            f"prestretch {design.prestretch:g} cannot buckle a {design.thickness * 1e3:g} mm plate: "
            f"its edge strain {design.edge_compression_strain:.3g} is below half the buckling "
            f"strain {onset:.3g} (thin-plate theory)")


def fabricate(design, material, mesh_spec, steps=16, newton_iterations=14):
    """Run the fabrication step; returns a ``Fabricated`` on the flat reference, in the ON state.

    ``steps`` and ``newton_iterations`` set how carefully the push is stepped and the transfer
    to the flat reference converged (``characterize`` retries a failed run more carefully)."""
    _check_buckles(design)
    w0 = mesh_spec.imperfection_ratio * design.thickness
    imperfect = DotModel(build_plate_mesh(design, mesh_spec, imperfection=w0), material)
    problem = clamped_problem(imperfect, design, _elastic(imperfect), fraction=None)
    # enter the buckling in small steps: the thin-plate onset strain, as a fraction of the push
    onset = buckling_onset_strain(design) / design.edge_compression_strain
    opts = NewtonOptions(max_iterations=newton_iterations)
    u = step_parameter(problem, np.zeros(imperfect.ndofs), 0.0, 1.0, steps=steps, opts=opts,
                       bifurcation=onset)
    # carry the current positions to the flat reference: u_flat = x - X_flat at every dof location
    flat = DotModel(build_plate_mesh(design, mesh_spec), material)
    plate = flat.plate
    lift = np.zeros(flat.ndofs)
    lift[plate.z_dofs] = imperfect.plate.basis.doflocs[1, plate.z_dofs] - plate.locations[1]
    held = clamped_problem(flat, design, _elastic(flat), fraction=1.0)
    u_flat, _ = newton(held, u + lift, 0.0, opts)
    fab = Fabricated(design, material, mesh_spec, flat, u_flat)
    if fab.pole_deflection(u_flat) < 0:
        fab.u_on, _ = newton(held, mirror_state(plate, u_flat), 0.0, opts)
    ev, participation = critical_mode(held, fab.u_on, 0.0)
    if ev <= 0:
        raise NoBump(
            f"the fabricated shell is unstable (tangent eigenvalue {ev:.3g}, mode participation "
            f"{participation:.2f}): not a usable bump")
    pole = fab.pole_deflection(fab.u_on)
    peak = float(np.max(np.abs(fab.u_on[plate.z_dofs])))
    if pole < 0.5 * w0 + 0.05 * design.thickness:
        if peak > 0.5 * design.thickness:   # buckled, but not into one bump
            raise NoBump(
                f"the plate buckled into a higher mode, not one bump (pole rise "
                f"{pole * 1e3:.4f} mm, largest rise {peak * 1e3:.4f} mm)")
        raise NoBump(
            f"the plate did not buckle: pole rise {pole * 1e3:.4f} mm "
            f"at prestretch {design.prestretch:g}")
    return fab
