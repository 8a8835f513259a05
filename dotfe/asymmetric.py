"""Wrinkling and asymmetric snapping: the Fourier-mode check (``azimuthal``) along the paths.

- Fabrication: the fabricated ON state, and the push traced back from it (the bump followed
  down in compression on the flat reference), checked against n = 1..N: a mode unstable at the
  fabricated state means the plate wrinkles instead of forming a smooth shell.
- Writing, suction and reading paths: along the axisymmetric path up to its limit point, the
  first state at which some n >= 1 goes unstable. The critical load is then where that mode's
  eigenvalue crosses zero (located on states solved between path points) and the axisymmetric
  value is only an upper bound. Each n is checked along the path from its first point, by the
  sign of a Cholesky of K_n (M_n is positive definite, so by Sylvester's inertia K_n is
  positive definite exactly when every omega^2 > 0), until it first turns indefinite; then the
  skipped points before are bisected. Checking the fold alone is not enough: a mode can go
  unstable and stable again before the fold (at t = 0.1 mm, lambda = 0.15 n = 3 is unstable on
  the writing path from 443.6 mT and stable again at the 506.3 mT fold; the 3-D model snaps at
  445.0 mT). The points checked are spaced by at least CHECK_SPACING of the fold's load, and
  the scan stops where no later crossing can come before an onset found; a window narrower
  than the spacing is not seen.
- There the eigenvalue nearest zero tells what turned it: negative, the mode itself has just
  crossed zero (an onset); not negative, the negative eigenvalue lies far below zero, a mode
  confined to the first element at the axis of the compressed concave face, which the
  shift-invert solve for the eigenvalue nearest zero does not see. Such face modes are reported
  apart (``surface_mode``), not taken as the snap's onset, since their wavelength is the mesh's.
  Past one, n is followed by the number of negative eigenvalues of K_n (the inertia of its
  LDL^T): one more than the face's is a mode that has crossed zero behind it, classified the
  same way (a shell mode's onset, or another face mode).
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from dotfe.azimuthal import FourierModes
from dotfe.continuation import ContinuationFailure, step_parameter
from dotfe.fabrication import _elastic, clamped_problem
from dotfe.reading import _Indenter
from dotfe.stability import participation_ratio

DEFAULT_MODES = tuple(range(1, 9))
# A Fourier mode confined to the first element at the axis of the concave face has a
# participation ratio of 0.003-0.006 (measured at t = 0.2, lambda = 0.15 and t = 0.325,
# lambda = 0.2); the least spread onset of a mode that spans the shell measured so far, 0.014
# (n = 1 under suction at t = 0.275, lambda = 0.175; 0.27-0.29 at t = 0.2). Below this, a
# mode is the face's: reported, not an onset (a lower bar than the axisymmetric folds' 0.05,
# so that such an onset counts: the device is judged on the lower threshold)
FACE_MODE_PARTICIPATION = 0.01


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
    # (0, 0 where the path's first state has it already). Not an onset of the snap: reported
    # where it comes before the first onset (past that the path is not the dot's).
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


CROSSING_TOL = 1e-7       # the crossing's load: converged when an estimate moves less (relative)
CROSSING_POINTS = 8       # most states solved between two path points to locate a crossing


def _crossing(path, tracer, probe, n, lo, hi):
    """The load where mode n's eigenvalue crosses zero between the adjacent path points lo
    (stable) and hi (not), narrowed on states the path's tracer converges between them
    (``Tracer.bracket``): the load is interpolated linearly between the bracket's ends, and
    converged once that estimate moves by less than CROSSING_TOL (relative). Without a tracer,
    between the two path points."""
    ends = ((path[lo], probe.eigenvalue(lo, n)), (path[hi], probe.eigenvalue(hi, n)))
    if not ends[0][1] > 0 > ends[1][1]:
        # past a face mode the eigenvalue nearest zero at lo may not be the one that crosses:
        # the last state known stable in n stands for the onset (the lower bound)
        return path[lo].lam
    if tracer is None:
        return _interpolated(*ends)
    known = {id(p): v for p, v in ends}
    estimate = [_interpolated(*ends)]

    def value(point):
        if id(point) not in known:
            known[id(point)] = probe.eigenvalue_at(point, n)
        return known[id(point)]

    def moved_little(f, ends, a, b):
        previous, estimate[0] = estimate[0], _interpolated(*ends)
        return abs(estimate[0] - previous) <= CROSSING_TOL * abs(estimate[0])

    ends, _ = tracer.bracket(path[lo], path[hi], value, moved_little,
                             max_points=CROSSING_POINTS)
    return _interpolated(*ends)


def _interpolated(end_a, end_b):
    """The load where a value crosses zero, linearly between two (PathPoint, value) of
    opposite signs."""
    (pa, fa), (pb, fb) = end_a, end_b
    w = fa / (fa - fb)
    return (1 - w) * pa.lam + w * pb.lam


class _PathModes:
    """Mode n's stiffness along one checked path, at its points (cached by index) or at states
    solved between them: the state, the pressure and the indenter's contact that K_n needs."""

    def __init__(self, fab, fm, snap, load, pressure):
        self.fm, self.path, self.ndofs = fm, snap.path, fab.model.ndofs
        # ``critical_load`` drives the pressure against the state: dP = -sign(pole) lam
        against = -np.sign(fab.pole_deflection(self.path[0].u[: self.ndofs]))
        self.pressure_of = ((lambda p: against * p.lam) if load == "pressure"
                            else (lambda p: pressure))
        self.indenter = _Indenter(fab, pressure) if load == "force" else None
        self.cache = {}

    def args(self, point, n, k=None):
        """(u, n, pressure, contact) of K_n at a path point (path index k: its contact kept)."""
        extra = None
        if self.indenter is not None:
            if k is None:
                extra = contact_stiffness(self.fm, self.indenter, point.u)
            else:
                if ("contact", k) not in self.cache:
                    self.cache[("contact", k)] = contact_stiffness(self.fm, self.indenter,
                                                                   point.u)
                extra = self.cache[("contact", k)]
        return point.u[: self.ndofs], n, self.pressure_of(point), extra

    def _at(self, what, k, n, compute):
        if (what, k, n) not in self.cache:
            self.cache[(what, k, n)] = compute(*self.args(self.path[k], n, k))
        return self.cache[(what, k, n)]

    def definite(self, k, n):
        """Whether K_n at path point k is positive definite (one Cholesky)."""
        return self._at("definite", k, n, self.fm.stiffness_positive_definite)

    def eigenvalue(self, k, n):
        """The omega^2 nearest zero of mode n at path point k."""
        return self._at("eigenvalue", k, n, self.fm.lowest_eigenvalue)

    def shell_mode_unstable(self, k, n):
        """Whether the omega^2 nearest zero of mode n at path point k is negative and its mode
        is not confined to the face (participation at least FACE_MODE_PARTICIPATION)."""
        def unstable(*args):
            value, phi = self.fm.lowest_mode(*args)
            self.cache.setdefault(("eigenvalue", k, n), value)   # the crossing needs it too
            return value < 0 and participation_ratio(phi) >= FACE_MODE_PARTICIPATION
        return self._at("shell", k, n, unstable)

    def negative_count(self, k, n):
        """How many eigenvalues of K_n at path point k are negative (None: not known)."""
        return self._at("count", k, n, self.fm.stiffness_negative_eigenvalues)

    def eigenvalue_at(self, point, n):
        return self.fm.lowest_eigenvalue(*self.args(point, n))

    def definite_at(self, point, n):
        return self.fm.stiffness_positive_definite(*self.args(point, n))


def path_stability(fab, snap, load, pressure=0.0, modes=DEFAULT_MODES, fm=None):
    """Check a ``SnapResult`` from ``loading.critical_load`` (load "field" or "pressure") or
    ``reading.blocking_force`` (load "force", the indenter pressing at ``pressure``);
    ``fm``: the design's FourierModes, if the caller has one."""
    path = snap.path
    probe = _PathModes(fab, fm or FourierModes(fab.model), snap, load, pressure)
    tracer = getattr(snap, "tracer", None)            # states between path points, if any
    if tracer is not None and path[0].tangent_u is None:
        tracer = None
    fold = int(np.argmax([abs(p.lam) for p in path]))
    result, onsets, faces = PathStability(), [], []
    # the least |load| at or past each point: no crossing after point k can come below it
    floor = np.minimum.accumulate([abs(p.lam) for p in path[fold::-1]])[::-1]
    checked = _spaced(path, fold)
    scan = _Scan(probe, modes)
    for before, k in zip([0] + checked[:-1], checked):
        # a crossing between the checked points before and k lies at or above floor[before]
        if onsets and floor[before] >= min(max(abs(path[lo].lam), abs(path[hi].lam))
                                           for lo, hi, _ in onsets):
            break                                   # no later onset can come first
        for n in [n for n in scan.pending if scan.turned(k, n)]:
            lo, hi = (0, 0) if k == 0 else _bisect(lambda j: not scan.turned(j, n), before, k)
            scan.classify(n, lo, hi, result, onsets, faces)
        scan.settle(k)
    _first_onset(result, path, tracer, probe, onsets)
    _earliest_face(result, path, tracer, probe, faces)
    return result


CHECK_SPACING = 0.025     # path points checked at least this far apart in load (of the fold's)


def _spaced(path, fold, spacing=CHECK_SPACING):
    """The path indices up to the fold that the check factorizes at: the first, the fold, and
    between them each point whose load lies at least ``spacing`` of the fold's load from the
    last one kept (the points of a path crowd where its steps are cut, near the fold and where
    the indenter's contact grows). A window in which a mode is unstable that is narrower than
    the spacing can pass between them unseen."""
    step = spacing * abs(path[fold].lam)
    kept = [0]
    for k in range(1, fold):
        if abs(path[k].lam - path[kept[-1]].lam) >= step:
            kept.append(k)
    return kept + ([fold] if fold else [])


class _Scan:
    """Which modes are still followed along a path, and how: by the sign of K_n (its Cholesky)
    until it first turns indefinite; past a mode of the concave face, by the number of its
    negative eigenvalues (``FourierModes.stiffness_negative_eigenvalues``), so that a shell
    mode going unstable behind the face's is seen (at t = 0.325 mm, lambda = 0.2 the ON state
    has face modes in n = 2-5; under suction n = 3, then n = 2, gain a second negative
    eigenvalue whose mode is spread wider than the face's, participation near the crossing
    0.02-0.03 and 0.09-0.16 against the face's 0.005; n = 2's crossing lies at 0.34, 0.48 and
    0.39 P_cr on meshes of 1, 4 and 16 times the production mesh's unknowns)."""

    def __init__(self, probe, modes):
        self.probe = probe
        self.pending = list(modes)
        self.faces = {}            # n -> how many negative eigenvalues its face modes account for

    def turned(self, k, n):
        """Whether mode n has changed at path point k since it was last classified: K_n
        indefinite, or past a face mode more negative eigenvalues than the face's."""
        if n not in self.faces:
            return not self.probe.definite(k, n)
        count = self.probe.negative_count(k, n)
        return count is not None and count > self.faces[n]

    def settle(self, k):
        """At checked path point k: a face mode that has turned stable again no longer counts
        (a shell mode going unstable later would otherwise hide in its place)."""
        for n, count in list(self.faces.items()):
            now = self.probe.negative_count(k, n) if n in self.pending else None
            if now is not None and now < count:
                self.faces[n] = now

    def classify(self, n, lo, hi, result, onsets, faces):
        """Mode n turned between path points lo and hi (or at the path's first point, lo = hi =
        0): a negative eigenvalue nearest zero whose mode spans the shell is the mode's own,
        just crossed (an onset, or unstable at the start); otherwise it is a mode of the
        compressed face (confined to a few elements, or far below zero while the one nearest
        zero is not negative): recorded, and n followed on by its count of negative
        eigenvalues (where a vanishing pivot leaves it unknown, n is left)."""
        if self.probe.shell_mode_unstable(hi, n):
            self.pending.remove(n)
            if hi == 0:
                result.unstable_at_start += (n,)    # not an onset on this path
            else:
                onsets.append((lo, hi, n))
            return
        faces.append((lo, hi, n))
        count = self.probe.negative_count(hi, n)
        if count is None:
            self.pending.remove(n)
        else:
            self.faces[n] = count


def _first_onset(result, path, tracer, probe, onsets):
    """The earliest of the onsets' crossings (the lower n on a tie), each (lo, hi, n) located
    only where it can come before those found."""
    first = None
    for lo, hi, n in sorted(onsets):
        if first is not None and abs(path[lo].lam) >= abs(first[1]):
            break                                   # a crossing past path[lo] is not the first
        value = _crossing(path, tracer, probe, n, lo, hi)
        if first is None or abs(value) < abs(first[1]):
            first = (n, value)
    if first:
        result.mode, result.load = first


def _earliest_face(result, path, tracer, probe, faces):
    """The earliest face mode of ``faces`` ((lo, hi, n) between path points), its bracket
    narrowed on states between them where there is a tracer."""
    earliest = None                                 # (first state with it, n, last without)
    for lo, hi, n in sorted(faces):
        if earliest is not None and abs(path[lo].lam) >= abs(earliest[0].lam):
            break                                   # cannot come before the one found
        if hi == 0:
            earliest = (path[0], n, path[0])
            break
        a, b = path[lo], path[hi]
        if tracer is not None:
            a, b = _narrowed(tracer, a, b, lambda point: probe.definite_at(point, n))
        if earliest is None or abs(b.lam) < abs(earliest[0].lam):
            earliest = (b, n, a)
    if earliest is not None:
        b, result.surface_mode, a = earliest
        result.surface_load = (0.0, 0.0) if b is path[0] else (float(a.lam), float(b.lam))


FACE_TOL = 1e-3            # a face mode's onset bracket, relative to its load


def _narrowed(tracer, lo, hi, holds, rel_tol=FACE_TOL):
    """The last state where ``holds`` and the first where it does not, between the PathPoints lo
    (holds) and hi (does not): bisected in arclength on states the tracer converges, until
    their loads are within ``rel_tol`` (or a state does not converge)."""
    a, b = 0.0, tracer.distance(lo, hi)
    pa, pb = lo, hi
    while abs(pb.lam - pa.lam) > rel_tol * abs(pb.lam):
        s = 0.5 * (a + b)
        try:
            point, _ = tracer.point_at(lo, s)
        except (FloatingPointError, RuntimeError, ValueError):
            break
        if holds(point):
            a, pa = s, point
        else:
            b, pb = s, point
    return pa, pb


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
