"""Wrinkling and asymmetric snapping: the Fourier-mode check (``azimuthal``) along the paths.

- Fabrication: the fabricated ON state, and the push traced back from it (the bump followed
  down in compression on the flat reference), checked against n = 1..N: a mode unstable at the
  fabricated state means the plate wrinkles instead of forming a smooth shell.
- Writing, suction and reading paths: along the axisymmetric path up to its limit point, the
  first state at which some n >= 1 goes unstable. The critical load is then where that mode's
  eigenvalue crosses zero (linear between path points) and the axisymmetric value is only an
  upper bound. A path is checked at its fold (the point of largest load) first; only a mode
  found unstable there is searched for by bisection over the path (eigenvalues fall
  monotonically along a loading path; where they do not, an earlier crossing could be missed).
- The concave face near the pole, compressed past a surface instability, can make K_n (n >= 2)
  indefinite by a mode confined to the first element at the axis, with an eigenvalue far below
  zero that the shift-invert solve for the one nearest zero does not see. The sign of a
  Cholesky does (Sylvester's inertia): such modes are reported apart (``surface_mode``), not
  taken as the snap's onset, since their wavelength is the mesh's.
"""
import functools
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from dotfe.azimuthal import FourierModes
from dotfe.continuation import ContinuationFailure, step_parameter
from dotfe.fabrication import _elastic, clamped_problem
from dotfe.reading import _Indenter

DEFAULT_MODES = tuple(range(1, 9))


def wrinkled(lowest):
    """The wrinkling rule: a fabricated plate wrinkles instead of forming a smooth shell where
    some azimuthal mode of its ON state is unstable, a negative lowest eigenvalue or (signed)
    frequency in ``lowest``, one per mode."""
    return any(value < 0 for value in lowest)


def on_state_frequencies(fm, u_on, modes):
    """The ON state's lowest frequency (Hz, signed: negative is unstable) per mode n of
    ``modes``, to 0.01 Hz as the characterization and the surface keep them."""
    return [round(fm.lowest_frequency(u_on, n), 2) for n in modes]


@dataclass
class FabricationStability:
    """Lowest omega^2 (rad^2/s^2) per n at the fabricated state, and along the push."""
    at_fabricated: dict                  # n -> eigenvalue
    push_fractions: list                 # fractions of the push checked (1 = fabricated)
    along_push: dict                     # n -> eigenvalues at push_fractions

    @property
    def wrinkled(self):
        return wrinkled(self.at_fabricated.values())

    @property
    def first_unstable(self):
        """(n, push fraction) of the mode unstable at the least compression, or None."""
        found = []
        for n, evs in self.along_push.items():
            bad = [f for f, ev in zip(self.push_fractions, evs) if ev < 0]
            if bad:
                found.append((min(bad), n))
        if not found:
            return None
        fraction, n = min(found)
        return n, fraction


def fabrication_stability(fab, modes=DEFAULT_MODES, fractions=(1.0, 0.8, 0.6)):
    """The fabricated shell, and the push followed back from it (natural-parameter stepping
    with cut-backs, on the flat reference), against modes n at the given push fractions."""
    fm = FourierModes(fab.model)
    at = {n: fm.lowest_eigenvalue(fab.u_on, n) for n in modes}
    along, kept, u, f_prev = {n: [] for n in modes}, [], fab.u_on, 1.0
    problem = clamped_problem(fab.model, fab.design, _elastic(fab.model), fraction=None)
    for f in sorted(fractions, reverse=True):
        if f < f_prev:
            try:
                u = step_parameter(problem, u, f_prev, f, steps=8)
            except (ContinuationFailure, FloatingPointError):
                break                   # the bump is lost near the onset: stop there
            f_prev = f
        kept.append(float(f))
        for n in modes:
            along[n].append(at[n] if f == f_prev == 1.0 else fm.lowest_eigenvalue(u, n))
    return FabricationStability(at, kept, along)


@dataclass
class PathStability:
    """The writing path's check: the mode that goes unstable first, and at which load."""
    mode: int = None                 # None: no n >= 1 unstable before the axisymmetric fold
    load: float = None               # the load (T, Pa or N) where its eigenvalue crosses zero
    unstable_at_start: tuple = ()    # modes already unstable at the path's first state
    # a mode confined to the compressed face near the pole: K_n indefinite far below zero while
    # the eigenvalue nearest zero is not negative (``FourierModes.stiffness_positive_definite``);
    # the first such n along the path and the loads of the last path point without it and the first with it
    # (0, 0 where the path's first state has it already). Not an onset of the snap: reported.
    surface_mode: int = None
    surface_load: tuple = None

    @property
    def asymmetric(self):
        return self.mode is not None


def contact_stiffness(fm, indenter, U):
    """The indenter's contact in mode n >= 1: each top-face node is a ring whose penalty
    energy k s(r) H(g) is the ring average of the 3-D one, so a perturbation c cos(n theta) of
    its gap (and a cos(n theta) of its radius, through the rim weight s) costs half the
    axisymmetric second derivative. The rigid, guided indenter does not tilt: for n >= 1 its
    height couples to nothing (cos(n theta) averages to zero). Left out: the second-order change
    of a rim node's radius by b sin(n theta) e_theta (b^2 / 2r, through the rim weight s(r))."""
    r, z = indenter.current(U)
    g = z - U[indenter.n]
    act = (g > 0) & (r < indenter.radius)
    s, ds, d2s = indenter._rim(r[act])
    h, dh, H = indenter._contact(g[act])
    plate, k = indenter.plate, indenter.k
    a = fm.from_axisymmetric(0)[plate.r_dofs[indenter.top[act]]]
    c = fm.from_axisymmetric(1)[plate.z_dofs[indenter.top[act]]]
    rows = np.r_[c, a, a, c]
    cols = np.r_[c, a, c, a]
    vals = 0.5 * k * np.r_[s * dh, d2s * H, ds * h, ds * h]
    N = fm.basis.N
    return sp.coo_matrix((vals, (rows, cols)), shape=(N, N)).tocsr()


def _crossing(path, ev, stable, n, lo, hi):
    """Bisect path indices [lo stable, hi unstable] for mode n by ``stable`` (one Cholesky where
    K_n is definite), then the zero crossing's load between the last two, from their eigenvalues."""
    lo, hi = _bisect(lambda k: stable(k, n), lo, hi)
    e_lo, e_hi = ev(lo, n), ev(hi, n)
    w = e_lo / (e_lo - e_hi)
    return (1 - w) * path[lo].lam + w * path[hi].lam


def path_stability(fab, snap, load, pressure=0.0, modes=DEFAULT_MODES, fm=None):
    """Check a ``SnapResult`` from ``loading.critical_load`` (load "field" or "pressure") or
    ``reading.blocking_force`` (load "force", the indenter pressing at ``pressure``);
    ``fm``: the design's FourierModes, if the caller has one."""
    fm = fm or FourierModes(fab.model)
    path, ndofs = snap.path, fab.model.ndofs
    fold = int(np.argmax([abs(p.lam) for p in path]))
    # ``critical_load`` drives the pressure against the state: dP = -sign(pole) lam
    against = -np.sign(fab.pole_deflection(path[0].u[:ndofs]))
    pressure_of = (lambda p: against * p.lam) if load == "pressure" else (lambda p: pressure)
    contact = {}
    if load == "force":
        indenter = _Indenter(fab, pressure)

    def arguments(k):
        """Mode n's state, pressure and contact matrix at path point k (the contact built once
        a point)."""
        extra = None
        if load == "force":
            if k not in contact:
                contact[k] = contact_stiffness(fm, indenter, path[k].u)
            extra = contact[k]
        return path[k].u[:ndofs], pressure_of(path[k]), extra

    @functools.cache
    def ev(k, n):
        """Lowest omega^2 of mode n at path point k."""
        u, p, extra = arguments(k)
        return fm.lowest_eigenvalue(u, n, p, extra)

    @functools.cache
    def definite(k, n):
        """Whether K_n at path point k is positive definite (one Cholesky)."""
        u, p, extra = arguments(k)
        return fm.stiffness_positive_definite(u, n, p, extra)

    def stable(k, n):
        """Whether mode n's eigenvalue nearest zero is >= 0 at point k: a positive definite K_n
        says so by one Cholesky; only where that fails is the eigenvalue solved for, since a
        mode confined to the pole's compressed face can make K_n indefinite far below zero,
        where the shift-invert solve (and so this check) does not look (``FourierModes``)."""
        return definite(k, n) or ev(k, n) >= 0

    result, first, face_candidates = PathStability(), None, []
    for n in modes:
        if stable(fold, n):
            if not definite(fold, n):       # stable, yet K_n indefinite: a face mode
                face_candidates.append(n)
            continue
        if not stable(0, n):            # unstable from the start: not an onset on this path
            result.unstable_at_start += (n,)
            continue
        value = _crossing(path, ev, stable, n, 0, fold)
        if first is None or abs(value) < abs(first[1]):
            first = (n, value)
    if first:
        result.mode, result.load = first
    _earliest_face_mode(result, path, definite, face_candidates, fold)
    return result


def _earliest_face_mode(result, path, definite, modes, fold):
    """Set ``result.surface_mode`` and ``surface_load`` from the earliest face mode of
    ``modes`` (each indefinite at the fold): each n is searched only below the earliest found so
    far, the lower n kept on a tie. Like the onsets, it assumes K_n stays indefinite once it is."""
    best = None                                  # (n, lo, hi): path indices
    for n in modes:
        if best is not None and (best[2] == 0 or definite(best[1], n)):
            continue                             # not earlier than the one found
        best = (n, *_first_indefinite(definite, n, fold if best is None else best[1]))
    if best:
        n, lo, hi = best
        result.surface_mode = n
        result.surface_load = (0.0, 0.0) if hi == 0 else (float(path[lo].lam), float(path[hi].lam))


def _first_indefinite(definite, n, end):
    """Path indices (last where K_n is definite, first where it is not) below ``end``, where it
    is not, bisected by Cholesky alone; (0, 0) where it is not definite at the start."""
    if not definite(0, n):
        return 0, 0
    return _bisect(lambda k: definite(k, n), 0, end)


def _bisect(holds, lo, hi):
    """Adjacent path indices (lo, hi), ``holds`` true at lo and false at hi, bisected from such
    a pair."""
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if holds(mid):
            lo = mid
        else:
            hi = mid
    return lo, hi


def face_modes_at_rest(fm, u_on, modes, frequencies):
    """The n of ``modes`` whose K_n at the ON state is indefinite although their frequency (the
    eigenvalue nearest zero, ``on_state_frequencies``) is not negative: modes confined to the
    compressed concave face near the pole."""
    return [n for n, f in zip(modes, frequencies)
            if f >= 0 and not fm.stiffness_positive_definite(u_on, n)]


def onset(ps, pressure_helps=True):
    """The first non-axisymmetric onset along a checked path (a ``PathStability``), as the
    surface records it: (mode, |load|) where a mode goes unstable before the fold, (0, None)
    where none does. Where mode n is already unstable at the path's first state: (n, 0.0) if
    the chamber pressure pushes the way the load does (``pressure_helps``: it has taken the dot
    past its asymmetric threshold alone), else (n, None): the state the pressure holds is
    itself unstable there, and what the load then does is not known from this check."""
    if ps.unstable_at_start:
        return ps.unstable_at_start[0], (0.0 if pressure_helps else None)
    if ps.asymmetric:
        return ps.mode, abs(ps.load)
    return 0, None
