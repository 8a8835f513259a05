"""The fast paths of the FE (issue 15) against their plain definitions.

- ``linear``: the banded Cholesky / LU of the free-dof tangent against a dense solve (round-off
  of the condition number), its positive-definiteness against the dense eigenvalues, and the
  indenter's border dof (Schur complement) against the dense bordered matrix.
- The tangents are symmetric (second derivatives of a potential): the banded Cholesky reads the
  upper triangle only, so this is what makes it right.
- ``assembly.element_arrays`` (the loops over B's non-zeros) against the einsum contraction
  F = I + B u, f = B^T P dV, k = B^T A B dV with the material's own P and A.
- ``azimuthal``'s compiled volume Hessian of mode n against the skfem form.
- Fabrication's push (``continuation.step_parameter`` with ``bifurcation``) against the old
  stepping: the same dot to the Newton tolerance, in fewer assemblies.
- ``newton``'s chord check (its last iteration on the factorization before it) against
  Newton's last iteration: the same iterations and state, one factorization fewer.
"""
import numpy as np
import pytest

from dotfe.azimuthal import FourierModes
from dotfe.kinematics import deformation_gradient
from dotfe.loading import _tangent
from dotfe.material import stress_and_tangent
from dotfe.reading import _Indenter
from dotfe.continuation import Problem
from dotfe.design import DotDesign, Material, MeshSpec


def _dense_free(problem, K):
    free = problem.free
    return K.toarray()[np.ix_(free, free)]


@pytest.fixture(scope="module")
def pressed(default_dot):
    """The ON state's clamped problem under field and suction, with its tangent."""
    problem = default_dot.clamped_problem(_tangent(default_dot.model, pressure=-20e3, field=-0.2))
    _, K, _ = problem.linearized(default_dot.u_on, 0.0)
    return problem, K


def test_banded_solve_matches_a_dense_solve(pressed):
    problem, K = pressed
    A = _dense_free(problem, K)
    b = np.random.default_rng(1).standard_normal((len(problem.free), 2))
    x = problem.factorize(K).solve(b)
    cond = np.linalg.cond(A)
    assert np.abs(x - np.linalg.solve(A, b)).max() <= 1e-15 * cond * np.abs(x).max()


def test_positive_definite_is_the_sign_of_the_lowest_eigenvalue(pressed):
    """Stable ON state: Cholesky succeeds; shifted past its lowest eigenvalue the tangent is
    indefinite, Cholesky fails, and the LU that takes over still solves it."""
    problem, K = pressed
    A = _dense_free(problem, K)
    lowest = np.linalg.eigvalsh(A)[0]
    assert lowest > 0 and problem.factorize(K).positive_definite
    shifted = K.copy().tolil()
    for i in problem.free:
        shifted[i, i] -= 2 * lowest
    shifted = shifted.tocsr()
    factors = problem.factorize(shifted)
    assert not factors.positive_definite
    b = np.ones(len(problem.free))
    B = A - 2 * lowest * np.eye(len(A))
    x = factors.solve(b)
    assert np.abs(B @ x - b).max() <= 1e-15 * np.linalg.cond(B) * np.abs(b).max()


def test_the_band_follows_each_matrix_whatever_the_last_one_was():
    """The layout remembers the last matrix's half-width; a wider matrix (an entry outside that
    band) or a narrower one is factorized on its own band: its solve is a dense solve's, to
    round-off, in either order."""
    from dotfe.linear import BandLayout
    rng = np.random.default_rng(3)
    n = 40
    layout = BandLayout(n, np.arange(n))

    def banded(w):
        A = np.zeros((n, n))
        for k in range(w + 1):
            v = rng.uniform(0.1, 0.2, n - k)
            A += np.diag(v, k) + (np.diag(v, -k) if k else 0)
        return A + 4 * w * np.eye(n)

    import scipy.sparse as sp
    b = rng.standard_normal(n)
    for w in (3, 9, 2):
        A = banded(w)
        factors = layout.factorize(sp.csr_matrix(A))
        assert factors.w == w and layout.half_width == w
        assert np.abs(factors.solve(b) - np.linalg.solve(A, b)).max() <= 1e-12


def test_the_negative_eigenvalue_count_is_sylvesters_inertia():
    """``BandLayout.negative_eigenvalues`` counts the negative pivots of an LDL^T: by
    Sylvester's law of inertia the number of negative eigenvalues. Against numpy's dense
    eigenvalues on random symmetric band matrices with none, a few and many below zero, in
    a band order that is not the identity; and a vanishing first pivot (a matrix whose
    inertia it cannot give) is None, not a guess."""
    import scipy.sparse as sp
    from dotfe.linear import BandLayout
    rng = np.random.default_rng(5)
    n, w = 120, 6
    order = np.arange(n)[::-1]                  # the band read backwards: the same band
    counts = []
    for shift in (3.0, 1.0, 0.0, -1.0):
        A = np.zeros((n, n))
        for k in range(w + 1):
            v = rng.standard_normal(n - k)
            A += np.diag(v, k) + (np.diag(v, -k) if k else 0)
        A += shift * w * np.eye(n)
        expected = int(np.sum(np.linalg.eigvalsh(A) < 0))
        counts.append(expected)
        assert BandLayout(n, np.arange(n), order).negative_eigenvalues(sp.csr_matrix(A)) \
            == expected
    assert counts[0] == 0 and 0 < counts[1] < counts[2] < counts[3]
    swap = sp.csr_matrix(np.array([[0.0, 1.0], [1.0, 0.0]]))      # eigenvalues -1 and 1
    assert BandLayout(2, np.arange(2)).negative_eigenvalues(swap) is None


def test_the_indenters_height_is_eliminated_exactly(default_dot):
    """The indenter's height, outside the band, by its Schur complement: the bordered solve
    equals the dense one and the definiteness is the whole matrix's."""
    ind = _Indenter(default_dot, 0.0)
    base = default_dot.clamped_problem(ind.shell)
    problem = Problem(ind.tangent, ind.n + 1, base.fixed, base.fixed0,
                      band_order=default_dot.model.band_order)
    U = np.append(default_dot.u_on, np.max(ind.gaps(np.append(default_dot.u_on, 0.0))) - 1e-7)
    _, K, _ = problem.linearized(U, 1e-3)
    factors = problem.factorize(K)
    assert factors.ne == 1
    A = _dense_free(problem, K)
    b = np.random.default_rng(2).standard_normal(len(problem.free))
    x = factors.solve(b)
    assert np.abs(A @ x - b).max() <= 1e-15 * np.linalg.cond(A) * np.abs(b).max()
    assert factors.positive_definite == (np.linalg.eigvalsh(A)[0] > 0)


def test_tangents_are_symmetric(default_dot, pressed):
    """Field, pressure and contact tangents are Hessians of one potential: symmetric to
    round-off (1e-12 of the largest entry)."""
    _, K = pressed
    ind = _Indenter(default_dot, 5e3)
    U = np.append(default_dot.u_on, np.max(ind.gaps(np.append(default_dot.u_on, 0.0))) - 1e-6)
    _, Kc, _ = ind.tangent(U, 1e-3)
    for M in (K, Kc):
        assert abs(M - M.T).max() <= 1e-12 * abs(M).max()


def test_element_loops_match_the_einsum_contraction(default_dot):
    model, u = default_dot.model, default_dot.u_on
    F = deformation_gradient(model.B, u[model.dofs])
    P, A = stress_and_tangent(F, model.G, model.K)
    f_e = np.einsum("cieq,ceq,eq->ie", model.B, P, model.dV)
    k_e = np.einsum("cieq,cdeq,djeq,eq->eij", model.B, A, model.B, model.dV, optimize=True)
    f = np.bincount(model.dofs.ravel(), f_e.ravel(), minlength=model.ndofs)
    K = model._pattern.matrix(np.ascontiguousarray(k_e))
    f_fast, K_fast = model.internal(u)
    assert np.abs(f_fast - f).max() <= 1e-12 * np.abs(f).max()
    assert abs(K_fast - K).max() <= 1e-12 * abs(K).max()


@pytest.mark.parametrize("n", [0, 1, 3])
def test_mode_volume_hessian_matches_the_form(default_dot, n):
    fm = FourierModes(default_dot.model)
    fast = fm._volume_hessian(default_dot.u_on, n)
    form = fm.volume_hessian_by_form(default_dot.u_on, n)
    assert abs(fast - form).max() <= 1e-12 * abs(form).max()


def test_the_push_starts_along_its_tangent_and_lands_on_the_same_dot(monkeypatch):
    """Fabrication's push (``step_parameter`` with ``bifurcation``) starts along the path's
    tangent, crosses the buckling onset in eighths of it and then grows its steps after 4
    Newton iterations as well as 3. The dot it makes is the same equilibrium as the old
    stepping's (the first step predicted as zero and capped at half the onset, steps growing
    after 3 iterations only): within the Newton tolerance (1e-8 t per correction; 1e-7 t
    allowed for the two solves), in fewer residual assemblies."""
    import dotfe.continuation as continuation
    from dotfe import fabrication
    assemblies = []
    linearized = continuation.Problem.linearized

    def counted(self, *args):
        assemblies.append(1)
        return linearized(self, *args)
    monkeypatch.setattr(continuation.Problem, "linearized", counted)

    def old_stepping(*args, bifurcation, **kwargs):
        return continuation.step_parameter(*args, first=0.5 * bifurcation, **kwargs)
    design, runs = DotDesign(thickness=0.1e-3), []
    for stepping in (old_stepping, continuation.step_parameter):
        monkeypatch.setattr(fabrication, "step_parameter", stepping)
        assemblies.clear()
        fab = fabrication.fabricate(design, Material(), MeshSpec(4, 2.0))
        runs.append((fab.u_on, len(assemblies)))
    (u_old, n_old), (u_new, n_new) = runs
    assert np.max(np.abs(u_new - u_old)) <= 1e-7 * design.thickness
    assert n_new < 0.8 * n_old


def test_the_chord_check_ends_newton_where_newton_would(default_dot, monkeypatch):
    """Newton from the ON state to its equilibrium under a field and suction, with and without
    the chord check: the same iteration count, the same state within 1e-12 t (the chord's last
    step differs from Newton's by about chord_step of a step already below the tolerance,
    1e-8 t), and one factorization fewer (the last iteration's)."""
    from dotfe.continuation import NewtonOptions, newton
    problem = default_dot.clamped_problem(_tangent(default_dot.model, pressure=-20e3, field=-0.2))
    made, runs, factorize = [], [], Problem.factorize

    def counted(self, K):
        made.append(1)
        return factorize(self, K)
    monkeypatch.setattr(Problem, "factorize", counted)
    for opts in (NewtonOptions(chord_step=0.0), NewtonOptions()):
        made.clear()
        u, its = newton(problem, default_dot.u_on, 0.0, opts)
        runs.append((u, its, len(made)))
    (u_newton, its_newton, made_newton), (u_chord, its_chord, made_chord) = runs
    assert its_chord == its_newton >= 3
    assert np.max(np.abs(u_chord - u_newton)) <= 1e-12 * default_dot.design.thickness
    assert made_chord == made_newton - 1


def test_a_rejected_chord_check_leaves_newtons_path_as_it_was(monkeypatch):
    """At a degenerate root, r = (u - 1)^3, Newton converges only linearly (its error falls by
    2/3 an iteration), as where a contact ramp's stiffness vanishes: once its steps are small
    the chord check is tried, but its step (8/81 of the error against Newton's 1/3) has not
    contracted quadratically, so each try is rejected and Newton's iteration follows from the
    same state: the same iterations and the same state to the last bit as without it."""
    import scipy.sparse as sp
    import dotfe.continuation as continuation
    from dotfe.continuation import NewtonOptions, newton

    def tangent(u, lam, with_tangent=True):
        r = np.array([u[0], (u[1] - 1.0) ** 3])
        K = sp.csr_matrix(np.diag([1.0, 3 * (u[1] - 1.0) ** 2])) if with_tangent else None
        return r, K, np.zeros(2)
    # the residual test at 1e-20: the steps are tried down to an error of 2e-7
    problem = Problem(tangent, 2, np.array([0]), np.array([0.0]), force_scale=1e-12)
    tried, check = [], continuation._chord_check

    def counted(*args):
        tried.append(check(*args))
        return tried[-1]
    monkeypatch.setattr(continuation, "_chord_check", counted)
    runs = [newton(problem, np.array([0.0, 2.0]), 0.0, NewtonOptions(max_iterations=80,
                                                                      chord_step=step))
            for step in (0.0, 1e-4)]
    assert len(tried) >= 10 and all(done is None for done in tried)
    assert runs[1][1] == runs[0][1] and np.array_equal(runs[1][0], runs[0][0])
    assert runs[0][0][1] == pytest.approx(1.0, abs=1e-6)
