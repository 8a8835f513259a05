"""Snap dynamics of a dot: one degree of freedom along the FE's equilibrium path.

The coordinate is x = pole travel / h_mid: 0 is ON (bump), 1 the flat, unstable mirror-symmetric
state, 2 OFF (dimple). The surface gives the static path b(x) = B_eq(x) / B_c (the field that
holds the dot at x, over its dP = 0 critical field) from ON past the fold (b = 1). Beyond the
last computed point the unstable branch is continued linearly to b(1) = 0 (by mirror symmetry
the flat state needs no field), and b(2 - x) = -b(x) gives the OFF half. The dot then moves as

    x'' = (omega_0^2 / b'(0)) (beta(t) - b(x)) - 2 zeta omega_0 x'

with beta the drive toward OFF in units of B_c: the coil field (down is toward OFF) plus the
pressure's equivalent field beta_p(dP) = 1 - B_c(dP) / B_c(0) on the ON side (suction pushes
toward OFF) and its mirror on the OFF side. The linearization at x = 0 is the FE's lowest
vibration mode, omega_0 (``dotfe.dynamics``), and every static threshold is the surface's
effective one: the fold of b sits at 1, B_c the lower of the axisymmetric fold and the first
asymmetric onset (where the onset comes first the path is cut there, ``onset_path``), and
beta_p reaches 1 at the effective dP = -P_cr. What it neglects: the mode shape
changes along the path (one degree of freedom), the unstable branch beyond the computed path is
a straight line, the equivalent field of the pressure is taken as independent of x, the air's
inertia and squeeze film, and the damping ratio zeta is a parameter, not a computed number.
"""
from dataclasses import dataclass

import numba
import numpy as np

from dotfe.surface_file import REFERENCE_DENSITY

STEPS_PER_PERIOD = 40        # explicit integration: 40 steps per natural period (error < 1e-3)
SETTLE_PERIODS = 12          # after a pulse, dots are followed this many natural periods
FLAT = 1.0                   # x of the flat state: x < FLAT is ON (the bump's well), above OFF


def onset_path(x_path, b_path, ratio):
    """The path a dot follows where an asymmetric mode goes unstable before the fold: the
    axisymmetric path b(x) up to the point x_a where it first reaches ``ratio`` (the writing
    onset over the fold, B_a / B_c), there the new fold, and in units of B_a (b / ratio), on the
    same number of points. Past x_a the axisymmetric path is no longer the dot's equilibrium: a
    mode that breaks the symmetry grows, and the dot snaps. ``complete_path`` then continues it
    from x_a as it continues the unstable branch of a path whose fold is axisymmetric. The
    static threshold of the model is therefore the onset, B_a, exactly; what this neglects is
    the asymmetric route itself (its barrier and its inertia), which the one degree of freedom
    cannot hold. ``ratio`` >= 1: the axisymmetric path as it is."""
    if not ratio < 1.0:
        return x_path, b_path
    if not ratio > 0.0:
        raise ValueError(f"onset ratio {ratio:g}: expected in (0, 1]")
    k = int(np.argmax(b_path >= ratio))          # first point at or past the onset
    w = (ratio - b_path[k - 1]) / (b_path[k] - b_path[k - 1])
    x_a = x_path[k - 1] + w * (x_path[k] - x_path[k - 1])
    x = np.linspace(x_path[0], x_a, len(x_path))
    return x, np.interp(x, x_path[:k + 1], b_path[:k + 1]) / ratio


def complete_path(x_path, b_path, points=24):
    """The path over [0, 2]: computed part, linear unstable branch to (1, 0), and its mirror."""
    x_end, b_end = x_path[-1], b_path[-1]
    if not 0 < x_end < 1:
        raise ValueError(f"field path ends at x = {x_end:g}: expected inside (0, 1)")
    x_unstable = np.linspace(x_end, 1.0, points)[1:]
    b_unstable = b_end * (1.0 - x_unstable) / (1.0 - x_end)
    x_half = np.r_[x_path, x_unstable]
    b_half = np.r_[b_path, b_unstable]
    x = np.r_[x_half, 2.0 - x_half[-2::-1]]
    b = np.r_[b_half, -b_half[-2::-1]]
    return x, b


@numba.njit(cache=True)
def _path_value(xs, bs, x):
    if x <= xs[0]:
        return bs[0] + (bs[1] - bs[0]) / (xs[1] - xs[0]) * (x - xs[0])
    n = xs.shape[0]
    if x >= xs[n - 1]:
        return bs[n - 1] + (bs[n - 1] - bs[n - 2]) / (xs[n - 1] - xs[n - 2]) * (x - xs[n - 1])
    lo = _segment(xs, x)
    w = (x - xs[lo]) / (xs[lo + 1] - xs[lo])
    return (1.0 - w) * bs[lo] + w * bs[lo + 1]


@numba.njit(cache=True)
def _segment(xs, x):
    """The k with xs[k] <= x < xs[k + 1], for xs[0] < x < xs[-1] (bisection)."""
    lo, hi = 0, xs.shape[0] - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo


@numba.njit(cache=True)
def _step(xs, bs, gain, damping, x, v, a, beta, dt):
    """One velocity-Verlet step to drive ``beta`` (damping = zeta omega): (x, v, a) after it."""
    x_new = x + v * dt + 0.5 * a * dt * dt
    v_half = v + 0.5 * a * dt
    f = gain * (beta - _path_value(xs, bs, x_new))
    # implicit in the damping term: stable for any zeta at this step
    v_new = (v_half + 0.5 * dt * f) / (1.0 + damping * dt)
    return x_new, v_new, f - 2 * damping * v_new


@numba.njit(cache=True)
def _integrate(xs, bs, gain, omega, zeta, x, v, beta, dt, record_every):
    """Velocity Verlet with linear damping for every dot; beta (n_steps, n_dots)."""
    n_steps, n_dots = beta.shape
    out = np.empty((n_steps // record_every + 1, n_dots))
    out[0] = x
    k = 1
    for d in range(n_dots):
        a = gain[d] * (beta[0, d] - _path_value(xs[d], bs[d], x[d])) - 2 * zeta[d] * omega[d] * v[d]
        for s in range(1, n_steps):
            x[d], v[d], a = _step(xs[d], bs[d], gain[d], zeta[d] * omega[d], x[d], v[d], a,
                                  beta[s, d], dt)
            x_new = x[d]
            if s % record_every == 0:
                out[s // record_every, d] = x_new
    return out[:k + (n_steps - 1) // record_every]


DECIDE_EVERY = 8             # steps between the early-decision checks of ``outcome_from_rest``
CLIMB_MARGIN = 0.9           # ... decided when the kinetic energy is under this share of the climb


@numba.njit(cache=True)
def _potential_nodes(xs, bs, beta):
    """U at the path's nodes for a constant drive beta, per unit gain: int (b - beta) dx from
    the first node (b is linear between nodes, so the trapezoid is exact)."""
    u = np.empty(xs.shape[0])
    u[0] = 0.0
    for j in range(1, xs.shape[0]):
        u[j] = u[j - 1] + (xs[j] - xs[j - 1]) * (0.5 * (bs[j] + bs[j - 1]) - beta)
    return u


@numba.njit(cache=True)
def _potential_at(xs, bs, u, beta, x):
    """U(x) per unit gain on the same terms, the path's end slopes continued outside it."""
    n = xs.shape[0]
    lo = 0
    if x >= xs[n - 1]:
        lo = n - 1
    elif x > xs[0]:
        lo = _segment(xs, x)
    return u[lo] + (x - xs[lo]) * (0.5 * (bs[lo] + _path_value(xs, bs, x)) - beta)


@numba.njit(cache=True)
def _decided(xs, u, x, energy, u_x):
    """Whether a dot at x with energy ``energy`` (per unit gain) can no longer cross FLAT:
    some node between it and FLAT (FLAT included) stands higher than the energy by more than
    the margin. Its energy only falls once the drive is constant (damping), so its side is
    then the side it ends on."""
    for j in range(xs.shape[0]):
        between = (x < xs[j] <= FLAT) if x < FLAT else (FLAT <= xs[j] < x)
        if between and energy - u_x < CLIMB_MARGIN * (u[j] - u_x):
            return True
    return False


@numba.njit(cache=True)
def _outcome(xs, bs, gain, omega, zeta, x, v, beta, dt, constant_from):
    """``_integrate``'s dynamics without the history, each dot stopped as soon as its side is
    decided (``_decided``) once the drive is constant (from step ``constant_from``); the x at
    which each stopped."""
    n_steps, n_dots = beta.shape
    for d in range(n_dots):
        beta_end = beta[n_steps - 1, d]
        u = _potential_nodes(xs[d], bs[d], beta_end)
        a = gain[d] * (beta[0, d] - _path_value(xs[d], bs[d], x[d])) - 2 * zeta[d] * omega[d] * v[d]
        for s in range(1, n_steps):
            x[d], v[d], a = _step(xs[d], bs[d], gain[d], zeta[d] * omega[d], x[d], v[d], a,
                                  beta[s, d], dt)
            x_new, v_new = x[d], v[d]
            if s >= constant_from and s % DECIDE_EVERY == 0:
                u_x = _potential_at(xs[d], bs[d], u, beta_end, x_new)
                if _decided(xs[d], u, x_new, 0.5 * v_new * v_new / gain[d] + u_x, u_x):
                    break
    return x


@dataclass
class SnapModel:
    """The dynamics of n dots: paths (n, m) over a common length m, and their rates."""
    path_x: np.ndarray
    path_b: np.ndarray
    omega: np.ndarray          # rad/s, lowest mode at the device's density
    zeta: np.ndarray

    @classmethod
    def from_responses(cls, responses, density, damping_ratio):
        """From ``dotfe.surface.DotResponse`` objects (frequencies scaled to ``density``); each
        path cut at its writing onset where that comes before the fold (``onset_path``), so
        the path's fold is the effective B_c(0), the unit of the drive."""
        if any(r.path_travel is None or r.natural_frequency is None for r in responses):
            raise ValueError("the response surface has no field paths or natural frequencies "
                             "(made by an older braille-sim): rebuild it")
        ratios = [r.critical_field(0.0) / r.critical_field(0.0, threshold="axisymmetric")
                  for r in responses]
        unstable = [r.design for r, q in zip(responses, ratios) if not q > 0]
        if unstable:
            raise ValueError(f"a dot of design {unstable[0]} is unstable to an asymmetric mode "
                             "at rest (its effective B_c at dP = 0 is 0): it has no snap dynamics")
        paths = [complete_path(*onset_path(r.path_travel, r.path_field, q))
                 for r, q in zip(responses, ratios)]
        if len({len(p[0]) for p in paths}) != 1:
            raise ValueError("field paths of unequal length")   # the surface blends to one length
        xs = np.array([p[0] for p in paths])
        bs = np.array([p[1] for p in paths])
        f = np.array([r.natural_frequency for r in responses]) * np.sqrt(REFERENCE_DENSITY / density)
        return cls(xs, bs, 2 * np.pi * f, np.full(len(responses), float(damping_ratio)))

    def subset(self, index):
        """The model of the dots ``index``."""
        return SnapModel(self.path_x[index], self.path_b[index], self.omega[index],
                         self.zeta[index])

    @property
    def gain(self):
        slope = (self.path_b[:, 1] - self.path_b[:, 0]) / (self.path_x[:, 1] - self.path_x[:, 0])
        return self.omega ** 2 / slope

    def time_step(self):
        return float(2 * np.pi / self.omega.max() / STEPS_PER_PERIOD)

    def settle_time(self):
        """How long the dots are followed after a pulse's current has decayed (s):
        SETTLE_PERIODS natural periods of the slowest one."""
        return SETTLE_PERIODS * 2 * np.pi / self.omega.min()

    def integrate(self, x0, v0, beta, dt, record_every=1):
        """Advance every dot through the drive beta (n_steps, n_dots) with step dt (s).

        Returns (x history (n_steps // record_every + 1, n_dots), final x, final v)."""
        x, v = np.array(x0, dtype=float), np.array(v0, dtype=float)
        beta = np.ascontiguousarray(beta, dtype=float)
        hist = _integrate(self.path_x, self.path_b, self.gain, self.omega, self.zeta, x, v,
                          beta, float(dt), int(record_every))
        return hist, x, v

    def equilibrium(self, beta_p, side):
        """The static x of each dot under the pressure's equivalent field beta_p on ``side``
        (0 ON, 2 OFF), or NaN where beta_p exceeds that side's threshold (it has snapped)."""
        out = np.full(len(beta_p), np.nan)
        for d, (xs, bs) in enumerate(zip(self.path_x, self.path_b)):
            half = xs <= 1.0
            xh, bh = xs[half], bs[half]
            fold = int(np.argmax(bh))
            target = beta_p[d] if side[d] == 0 else -beta_p[d]
            if target <= bh[fold]:
                slope = (bh[1] - bh[0]) / (xh[1] - xh[0])
                x_on = target / slope if target < 0 else np.interp(target, bh[: fold + 1],
                                                                   xh[: fold + 1])
                out[d] = x_on if side[d] == 0 else 2.0 - x_on
        return out


def rest_position(model, beta_p, on):
    """The static x of each dot of ``model`` at rest in its well (``on``: the ON well, else the
    OFF well) under the pressure's drive ``beta_p`` (n_dots,), or NaN where that drive alone
    has snapped it out of the well."""
    return model.equilibrium(np.asarray(beta_p, float), np.where(on, 0, 2))


def start_position(model, beta_p, on):
    """Where ``run_from_rest`` starts each dot: ``rest_position``, or the well's bottom
    (x = 0 or 2) where the pressure's drive alone has snapped it out of its well."""
    x0 = rest_position(model, beta_p, on)
    return np.where(np.isnan(x0), np.where(on, 0.0, 2.0), x0)


def run_from_rest(model, beta_field, beta_p, on, dt, record_every=1):
    """The one-DOF drive-and-integrate of dots under a pulse (the line, the slot model and the
    margins all run a pulse through this): each dot of ``model`` starts at rest in its well
    (``on``, (n_dots,) bool) and moves under beta = beta_field + beta_p on a grid of step dt.

    ``beta_field`` (n_steps, n_dots): the coils' drive toward OFF in units of B_c(0) (the
    up-positive field over B_c(0), negated); ``beta_p``: the pressure's drive, (n_dots,) held
    over the run or (n_steps, n_dots). The start is ``rest_position`` at the first step's
    pressure, the well's bottom (x = 0 or 2) where that pressure alone has snapped the dot
    (pressure snaps are the caller's to find). Returns (x every ``record_every`` steps, final
    x, ON after the run: final x < FLAT)."""
    beta_p = np.asarray(beta_p, float)
    x0 = start_position(model, beta_p if beta_p.ndim == 1 else beta_p[0], on)
    hist, x, _ = model.integrate(x0, np.zeros(len(x0)), beta_field + beta_p, dt,
                                 record_every=record_every)
    return hist, x, x < FLAT


def outcome_from_rest(model, beta_field, beta_p, on, dt, start=None):
    """The dots' states after the run ``run_from_rest`` makes (its ``now_on``), without its
    history: a dot is followed until its side of FLAT is decided, not to the end of the run.
    Once the drive is constant its energy (kinetic plus the path's potential) can only fall,
    so a dot that cannot climb the potential between it and FLAT stays on its side
    (``CLIMB_MARGIN`` leaves a tenth of the climb for the integrator's energy error, which at
    STEPS_PER_PERIOD is ~0.3 %). The slot model's bisections run it some thousand times, at
    one pressure each from the same ``start`` (``start_position``; computed when not given)."""
    beta_p = np.asarray(beta_p, float)
    x = start_position(model, beta_p if beta_p.ndim == 1 else beta_p[0], on) if start is None \
        else np.array(start, float)
    beta = np.ascontiguousarray(beta_field + beta_p, dtype=float)
    varying = np.nonzero(np.any(beta != beta[-1], axis=1))[0]
    constant_from = int(varying[-1]) + 1 if varying.size else 0
    x = _outcome(model.path_x, model.path_b, model.gain, model.omega, model.zeta, x,
                 np.zeros(len(x)), beta, float(dt), constant_from)
    return x < FLAT
