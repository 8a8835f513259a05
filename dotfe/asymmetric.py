"""Wrinkling and asymmetric snapping: the Fourier-mode check (``azimuthal``) along the paths.

- Fabrication: the fabricated ON state, and the push traced back from it (the bump followed
  down in compression on the flat reference), checked against n = 1..N: a mode unstable at the
  fabricated state means the plate wrinkles instead of forming a smooth shell.
- Writing (field or pressure): along the axisymmetric path up to its limit point, the first
  state at which some n >= 1 goes unstable. The critical load is then where that mode's
  eigenvalue crosses zero (linear between path points) and the axisymmetric value is only an
  upper bound. A path is checked at its last point before the fold first; only a mode found
  unstable there is searched for by bisection over the path (eigenvalues fall monotonically
  along a loading path; where they do not, an earlier crossing could be missed: said here).
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from dotfe.azimuthal import FourierModes
from dotfe.continuation import ContinuationFailure, step_parameter
from dotfe.fabrication import _elastic, clamped_problem

DEFAULT_MODES = tuple(range(1, 9))


@dataclass
class FabricationStability:
    """Lowest scaled eigenvalue per n at the fabricated state, and along the push."""
    at_fabricated: dict                  # n -> eigenvalue
    push_fractions: list                 # fractions of the push checked (1 = fabricated)
    along_push: dict                     # n -> eigenvalues at push_fractions

    @property
    def wrinkled(self):
        return any(ev < 0 for ev in self.at_fabricated.values())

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
            along[n].append(at[n] if f == 1.0 else fm.lowest_eigenvalue(u, n))
    return FabricationStability(at, kept, along)


@dataclass
class PathStability:
    """The writing path's check: the mode that goes unstable first, and at which load."""
    mode: int = None                 # None: no n >= 1 unstable before the axisymmetric fold
    load: float = None               # the load (T or Pa) where its eigenvalue crosses zero
    axisymmetric_load: float = None
    eigenvalues_at_fold: dict = None

    @property
    def asymmetric(self):
        return self.mode is not None


def contact_stiffness(fm, indenter, U, n):
    """The indenter's contact in mode n >= 1: each top-face node is a ring whose penalty
    energy k s(r) H(g) is the ring average of the 3-D one, so a perturbation c cos(n theta) of
    its gap (and a cos(n theta) of its radius, through the rim weight s) costs half the
    axisymmetric second derivative. The rigid, guided indenter does not tilt: for n >= 1 its
    height couples to nothing (cos(n theta) averages to zero)."""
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


def _crossing(path, fm, n, pressure_of, lo, hi, extra_of=lambda p, n: None):
    """Bisect path indices [lo stable, hi unstable] for mode n; the zero crossing's load."""
    ev = lambda k: fm.lowest_eigenvalue(path[k].u[:fm.model.ndofs], n,   # noqa: E731
                                        pressure_of(path[k]), extra_of(path[k], n))
    e_lo, e_hi = ev(lo), ev(hi)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        e_mid = ev(mid)
        if e_mid < 0:
            hi, e_hi = mid, e_mid
        else:
            lo, e_lo = mid, e_mid
    w = e_lo / (e_lo - e_hi)
    return (1 - w) * path[lo].lam + w * path[hi].lam


def path_stability(fab, snap, load, pressure=0.0, modes=DEFAULT_MODES):
    """Check a ``SnapResult`` from ``loading.critical_load`` (load "field" or "pressure") or
    ``reading.blocking_force`` (load "force", the indenter pressing at ``pressure``)."""
    fm = FourierModes(fab.model)
    path = snap.path
    fold = int(np.argmax([abs(p.lam) for p in path]))
    # ``critical_load`` drives the pressure against the state: dP = -sign(pole) lam
    against = -np.sign(fab.pole_deflection(path[0].u[:fab.model.ndofs]))
    pressure_of = (lambda p: against * p.lam) if load == "pressure" else (lambda p: pressure)
    extra_of = lambda p, n: None                                      # noqa: E731
    if load == "force":
        from dotfe.reading import _Indenter
        indenter = _Indenter(fab, pressure)
        extra_of = lambda p, n: contact_stiffness(fm, indenter, p.u, n)   # noqa: E731
    ev = lambda p, n: fm.lowest_eigenvalue(p.u[:fab.model.ndofs], n,   # noqa: E731
                                           pressure_of(p), extra_of(p, n))
    at_fold = {n: ev(path[fold], n) for n in modes}
    result = PathStability(axisymmetric_load=snap.critical_load if load != "force"
                           else snap.blocking_force, eigenvalues_at_fold=at_fold)
    first = None
    for n in (n for n in modes if at_fold[n] < 0):
        if ev(path[0], n) < 0:
            continue                    # unstable from the start: not an onset on this path
        value = _crossing(path, fm, n, pressure_of, 0, fold, extra_of)
        if first is None or abs(value) < abs(first[1]):
            first = (n, value)
    if first:
        result.mode, result.load = first
    return result
