"""The chamber pressure in 3-D: a dot pressurized, and the critical pressure P_cr (paper step 4).

P_cr is the pressure difference that snaps an ON dot on its own ("the critical pressure,
P_cr, required to snap the shell on its own, following the same procedure used to measure the
critical magnetic field", paper section 5.2): suction (dP < 0) on a bump. It is read like the
critical field (``ramp.load_ramp``: steps, each state's stability by PARDISO's inertia, the
bracket bisected), so it is the first loss of stability on the way, which in 3-D may be an
asymmetric bifurcation before the path's fold. The fold itself, the number the axisymmetric
model returns (``dotfe.loading.critical_load``, which sees no asymmetric mode), is found too:
from the last stable state the ramp goes on with the stability unchecked until Newton finds
no state. Pressure alone is axisymmetric, so the state stays on the symmetric branch there.
"""
from dataclasses import dataclass, field

import numpy as np

from dotfe.solid3d.ramp import load_ramp, ramp_segment
from dotfe.solid3d.solver import Path, step_parameter

PRESSURE_SCALE = 1e4     # Pa: the path's load scale (as ``dotfe.loading.PRESSURE_SCALE``)


def pressure_path(dot, sign, field_vector=(0.0, 0.0, 0.0)):
    """lam = |dP|, dP = sign lam, at a fixed applied field (T, a 3-vector)."""
    model, fixed, held = dot.model, dot.fixed, dot.held

    def tangent(u, lam):
        r, K, g = model.residual_and_volume_gradient(u, fixed, field_vector, sign * lam)
        return r, K, -sign * g

    def impose(u, lam):
        u = u.copy()
        u[fixed] = held[fixed]
        return u
    t, E = dot.design.thickness, dot.material.youngs_modulus
    return Path(tangent, impose, u_scale=t, lam_scale=PRESSURE_SCALE, force_scale=E * t ** 2,
                solver=dot.solver,
                energy=lambda u, lam: model.energy(u, field_vector, sign * lam))


def pressurize(dot, u, pressure, steps=4):
    """Equilibrium of state u under the pressure difference ``pressure`` (Pa), stepped up
    from zero (as ``dotfe.loading.pressurize``)."""
    if pressure == 0.0:
        return u
    path = pressure_path(dot, float(np.sign(pressure)))
    return step_parameter(path, u, 0.0, abs(pressure), steps=steps)


@dataclass
class PressureSnap3D:
    critical_pressure: float          # Pa (a magnitude): the jump that takes the dot over
    fold_pressure: float              # Pa: the path's fold, stability unchecked (None: not run)
    pressures: np.ndarray             # accepted (stable) states: |dP| (Pa) ...
    pole: np.ndarray                  # ... pole mid-surface deflection (m)
    tilt_x: np.ndarray                # ... pole x displacement (m): an n = 1 mode's amplitude
    jumps: list                       # every jump: (|dP| Pa, pole before m, pole after m)
    snapped: bool                     # the last jump ended in the other state
    resolution: float                 # Pa: the bracket of each jump
    states: list = field(default_factory=list, repr=False)
    landed: bool = True               # the relaxation past the last jump settled

    @property
    def bifurcates_first(self):
        """The dot loses stability before the fold (by more than the bracket)."""
        return (self.fold_pressure is not None
                and self.fold_pressure > self.critical_pressure + 2 * self.resolution)


def critical_pressure(dot, u_start, step=4e3, resolution=50.0, max_pressure=1e6,
                      fold=True, keep_states=True, relax_steps=300):
    """P_cr of the state ``u_start`` (ON or OFF: the pressure grows against it); with ``fold``
    also the fold of the path past any loss of stability. A ``PressureSnap3D``."""
    sign = -float(np.sign(dot.pole_deflection(u_start)))
    path = pressure_path(dot, sign)
    r = load_ramp(dot, path, u_start, step, resolution, max_pressure, keep_states=keep_states,
                  relax_steps=relax_steps)
    fold_pressure = None
    if fold:
        lam0, u0 = r.last_stable
        segment, _ = ramp_segment(path, lam0, u0, step, resolution, max_pressure,
                                  check_stability=False)
        fold_pressure = float(segment[-1][0])
    return PressureSnap3D(r.critical_load, fold_pressure, r.loads, r.pole, r.tilt_x, r.jumps,
                          r.snapped, resolution, r.states, r.landed)
