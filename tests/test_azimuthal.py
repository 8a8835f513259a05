"""The azimuthal Fourier-mode stability check (dotfe.azimuthal, dotfe.asymmetric).

Against: the axisymmetric tangent and natural frequency (n = 0 is the same operator), finite
differences of the 3-D neo-Hookean energy (the sin-group tangent), a rigid translation (zero
energy at n = 1), the mirror symmetry of ON and OFF, and the buckling of a clamped circular
plate under edge compression, whose modes n need (k a)^2 = j_{n+1,1}^2 (Timoshenko and Gere,
Theory of Elastic Stability, 2nd ed., section 9.2 for n = 0; the n-th mode of the clamped plate
solves J_{n+1}(k a) = 0)."""
import numpy as np
import pytest
import scipy.sparse.linalg as spla
from scipy.special import jn_zeros

from dotfe.azimuthal import FourierModes, SIN_GROUP, full_gradient, sin_group_tangent
from dotfe.continuation import newton
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.dynamics import natural_frequency
from dotfe.fabrication import _elastic, buckling_onset_strain, clamped_problem
from dotfe.mesh import build_plate_mesh
from dotfe.model import DotModel


def _components(basis, k):
    return np.concatenate([basis.nodal_dofs[k], basis.facet_dofs[k]])


def test_mode_zero_is_the_axisymmetric_tangent(default_dot):
    """K_0 (elastic + pressure) on the (a, c) dofs equals DotModel's tangent (round-off)."""
    fm, model, u = FourierModes(default_dot.model), default_dot.model, default_dot.u_on
    k0 = fm.stiffness(u, 0, pressure=10e3)
    _, kax = model.residual(u, 0.0, 10e3)
    mine = np.concatenate([_components(fm.basis, 0), _components(fm.basis, 2)])
    theirs = np.concatenate([_components(model.plate.basis, 0), _components(model.plate.basis, 1)])
    a, b = k0[mine][:, mine].toarray(), kax[theirs][:, theirs].toarray()
    assert np.abs(a - b).max() <= 1e-12 * np.abs(b).max()


def test_k_n_in_powers_of_n_is_the_direct_assembly(default_dot):
    """K_n = P + n Q + n^2 S (B_n linear in n) equals K_n assembled from B_n itself (round-off,
    under a pressure too), and its sign on the full dofs (held ones skipped) is the reduced
    K_n's, along the writing path where the modes' margins differ."""
    from dotfe.loading import critical_load
    fm, ndofs = FourierModes(default_dot.model), default_dot.model.ndofs
    snap = critical_load(default_dot, default_dot.u_on, "field")
    signs = set()
    for point in snap.path[::4]:
        u = point.u[:ndofs]
        for n in range(1, 9):
            direct = fm.stiffness_by_mode(u, n, 5e3)
            assert abs(fm.stiffness(u, n, 5e3) - direct).max() <= 1e-13 * abs(direct).max()
            reduced = fm._band_layout(n).positive_definite(fm._reduced_stiffness(u, n, 0.0, None))
            assert fm.stiffness_positive_definite(u, n) == reduced
            signs.add(reduced)
    assert signs == {True, False}          # both signs met: the comparison can fail


def test_mode_zero_frequency_is_the_natural_frequency(default_dot):
    fm = FourierModes(default_dot.model)
    assert fm.lowest_frequency(default_dot.u_on, 0) == pytest.approx(
        natural_frequency(default_dot), rel=1e-8)


def _energy3(F, G, K):
    J = np.linalg.det(F)
    return 0.5 * G * (J ** (-2 / 3) * np.sum(F * F) - 3) + 0.5 * K * (J - 1) ** 2


def test_sin_group_tangent_matches_finite_differences():
    """d2W/dF_a dF_b over the sin group at an axisymmetric F: central differences of the 3-D
    energy, relative 1e-5 (the step's truncation)."""
    G, K = 1.0, 100.0
    F5 = np.array([1.08, 0.21, -0.17, 0.93, 1.04])
    A = sin_group_tangent(F5[:, None], G, K)[..., 0]
    F0, h = full_gradient(F5[:, None])[..., 0], 1e-4
    for p, (i, k) in enumerate(SIN_GROUP):
        for q, (j, l) in enumerate(SIN_GROUP):
            def W(si, sj):
                F = F0.copy()
                F[i, k] += si * h
                F[j, l] += sj * h
                return _energy3(F, G, K)
            fd = (W(1, 1) - W(1, -1) - W(-1, 1) + W(-1, -1)) / (4 * h * h)
            assert fd == pytest.approx(A[p, q], rel=1e-5, abs=1e-5 * np.abs(A).max())


def test_a_rigid_translation_costs_no_energy_at_n1(default_dot):
    """u = e_x = cos(theta) e_r - sin(theta) e_theta is a = 1, b = -1, c = 0: K_1 u = 0 at the
    deformed ON state (elastic part, no boundary conditions), to round-off."""
    fm = FourierModes(default_dot.model)
    k1 = fm.stiffness(default_dot.u_on, 1)
    v = np.zeros(k1.shape[0])
    v[_components(fm.basis, 0)], v[_components(fm.basis, 1)] = 1.0, -1.0
    assert np.linalg.norm(k1 @ v) <= 1e-9 * spla.norm(k1) * np.linalg.norm(v)


def test_off_state_mirrors_on_state(default_dot):
    """At dP = 0 the OFF state is the ON state's mirror: the same mode frequencies."""
    fm = FourierModes(default_dot.model)
    for n in (1, 2, 4):
        assert fm.lowest_frequency(default_dot.u_off, n) == pytest.approx(
            fm.lowest_frequency(default_dot.u_on, n), rel=1e-6)


def _plate_buckling_fractions(modes):
    """Critical edge push (fraction of lambda's) per mode of a thin flat clamped plate
    (D / t = 48), by linear buckling: K_n(0) + mu (K_n(f) - K_n(0)) / f singular."""
    design = DotDesign(thickness=0.03e-3, prestretch=0.15)
    model = DotModel(build_plate_mesh(design, MeshSpec(2, 1.0)), Material())
    fm = FourierModes(model)
    onset = buckling_onset_strain(design) / design.edge_compression_strain
    f1 = 0.5 * onset
    u1, _ = newton(clamped_problem(model, design, _elastic(model), fraction=f1),
                   np.zeros(model.ndofs), 0.0)
    out = {}
    for n in modes:
        k0 = fm.reduce(fm.stiffness(np.zeros(model.ndofs), n), n)
        kg = (fm.reduce(fm.stiffness(u1, n), n) - k0) / f1
        guess = onset * jn_zeros(n + 1, 1)[0] ** 2 / jn_zeros(1, 1)[0] ** 2
        mu = spla.eigsh(k0, k=1, M=-kg, sigma=guess, mode="buckling", return_eigenvectors=False)
        out[n] = float(mu[0])
    return onset, out


def test_clamped_plate_buckling_modes_match_bessel_zeros():
    """n = 0 at the thin-plate strain 14.68 D / (N a^2) within 1 %; the modes n = 1, 2, 3 at
    j_{n+1,1}^2 / j_{1,1}^2 = 1.796, 2.773, 3.922 times it within 0.5 % (measured 0.06, 0.11,
    0.13 %; the rest is transverse shear at D / t = 48 and the mesh)."""
    onset, crit = _plate_buckling_fractions((0, 1, 2, 3))
    assert crit[0] == pytest.approx(onset, rel=0.01)
    j1 = jn_zeros(1, 1)[0] ** 2
    for n in (1, 2, 3):
        assert crit[n] / crit[0] == pytest.approx(jn_zeros(n + 1, 1)[0] ** 2 / j1, rel=0.005)


def test_writing_path_goes_asymmetric_where_the_mode_crosses_zero(default_dot):
    """On the coarse t = 0.2 mm dot the n = 1 mode goes unstable before the axisymmetric fold;
    the reported field lies between a path point where it is stable and one where it is not,
    below the axisymmetric critical field."""
    from dotfe.asymmetric import path_stability
    from dotfe.loading import critical_load
    snap = critical_load(default_dot, default_dot.u_on, "field", 0.0)
    ps = path_stability(default_dot, snap, "field", modes=(1, 2))
    assert ps.asymmetric and ps.mode == 1
    assert abs(ps.load) < abs(snap.critical_load)
    fm = FourierModes(default_dot.model)
    before = [p for p in snap.path if abs(p.lam) < abs(ps.load)][-1]
    after = [p for p in snap.path if abs(ps.load) < abs(p.lam) <= abs(snap.critical_load)][0]
    assert fm.lowest_eigenvalue(before.u, 1) > 0 > fm.lowest_eigenvalue(after.u, 1)


def test_the_band_combined_per_n_is_the_scattered_k_n_to_the_last_bit(default_dot):
    """The sign and inertia tests of n >= 2 combine P + n Q + n^2 S - dP (H^0 + n H^1) (plus
    the indenter's contact) on bands scattered once per state (``FourierModes._band``): the
    band equals, entry for entry and bit for bit, the one K_n's csr scatters into, so every
    test gives the answer it gave before; a state change is seen (the cache is keyed by it)."""
    from dotfe.asymmetric import contact_stiffness
    from dotfe.reading import _Indenter, blocking_force
    fm = FourierModes(default_dot.model)
    ind = blocking_force(default_dot, default_dot.u_on)
    indenter, n_shell = _Indenter(default_dot, 0.0), default_dot.model.ndofs
    for U in (ind.path[0].u, ind.path[len(ind.path) // 2].u):
        u, extra = U[:n_shell], contact_stiffness(fm, indenter, U)
        for n, pressure, contact in ((2, 0.0, None), (3, -20e3, None), (8, 5e3, extra)):
            Kn = fm.stiffness(u, n, pressure)
            Kn = Kn if contact is None else Kn + contact
            layout = fm._band_layout(2, full=True)
            assert np.array_equal(fm._band(u, n, pressure, contact), layout.upper_band(Kn)[0])


def test_contact_in_a_mode_is_half_the_axisymmetric_contact(default_dot):
    """The indenter's contact stiffness of mode n >= 1 is the ring average of the axisymmetric
    one: twice it equals the shell block of the axisymmetric contact tangent (round-off)."""
    from dotfe.asymmetric import contact_stiffness
    from dotfe.reading import _Indenter, blocking_force
    ind = blocking_force(default_dot, default_dot.u_on)
    U = ind.path[len(ind.path) // 2].u
    indenter = _Indenter(default_dot, 0.0)
    n = indenter.n
    _, k_all, _ = indenter.tangent(U, 0.0)
    _, k_shell, _ = indenter.shell(U[:n], 0.0)
    contact = (k_all[:n, :n] - k_shell).toarray()
    fm = FourierModes(default_dot.model)
    mode = contact_stiffness(fm, indenter, U)
    plate = default_dot.model.plate
    two = np.r_[plate.r_dofs, plate.z_dofs]
    three = np.r_[fm.from_axisymmetric(0)[plate.r_dofs], fm.from_axisymmetric(1)[plate.z_dofs]]
    assert np.abs(contact).max() > 0
    assert np.allclose(2 * mode[three][:, three].toarray(), contact[np.ix_(two, two)],
                       rtol=0, atol=1e-12 * np.abs(contact).max())


def test_characterize_reports_the_checks_and_round_trips():
    """characterize(..., azimuthal_modes=2) on the coarse t = 0.2 mm dot: the ON state stable
    (smooth), the writing path asymmetric (n = 1) below the axisymmetric field, the reading path
    axisymmetric; the numbers survive the JSON round trip."""
    from dotfe.characterize import Characterization, characterize
    r = characterize(DotDesign(thickness=0.2e-3), Material(), MeshSpec(4, 2.0), azimuthal_modes=2)
    assert r.wrinkled is False and len(r.azimuthal_frequency_on_Hz) == 2
    assert r.asymmetric_mode_writing == 1
    assert r.critical_field_asymmetric_mT < r.critical_field_mT
    assert r.asymmetric_mode_reading is None
    back = Characterization.from_dict(r.to_dict())
    assert back.critical_field_asymmetric_mT == r.critical_field_asymmetric_mT
    assert back.azimuthal_frequency_on_Hz == r.azimuthal_frequency_on_Hz


def test_one_wrinkling_rule_and_one_set_of_record_keys():
    """Wrinkled: some ON-state azimuthal frequency negative; a build's record and a record the
    stability check completes get their keys from ``surface_stability.record_keys``."""
    from dotfe.asymmetric import wrinkled
    from dotfe.characterize import Characterization
    from dotfe.surface_stability import from_characterization, record_keys
    assert wrinkled([9327.0, -9468.7]) and not wrinkled([9327.0, 9468.7])
    assert record_keys([9327.0, -9468.7], 1, 251.5) == {
        "azimuthal_frequency_on_Hz": [9327.0, -9468.7], "wrinkled": True,
        "asymmetric_mode_writing": 1, "critical_field_asymmetric_mT": 251.5}
    not_checked = from_characterization(Characterization(0.2, 0.15, 1.45, 4, 26))
    assert not_checked == dict.fromkeys(("azimuthal_frequency_on_Hz", "wrinkled",
                                         "asymmetric_mode_writing",
                                         "critical_field_asymmetric_mT"))


@pytest.mark.slow
def test_wrinkling_sets_in_part_way_through_the_push():
    """A thin plate (t = 0.025 mm, D/t = 58, lambda = 0.1): the push followed back from the
    fabricated shell finds a mode n >= 4 unstable from part-way through it (measured n = 6 from
    0.6 of the push), and stable below; the default-like t = 0.2 mm dot is smooth throughout."""
    from dotfe.asymmetric import fabrication_stability
    from dotfe.fabrication import fabricate
    fractions = (1.0, 0.8, 0.6, 0.4)
    thin = fabricate(DotDesign(thickness=0.025e-3, prestretch=0.1), Material(), MeshSpec(2, 1.0))
    fs = fabrication_stability(thin, modes=range(1, 9), fractions=fractions)
    assert fs.wrinkled and fs.push_fractions == list(fractions)
    n, onset = fs.first_unstable
    assert n >= 4 and 0.4 < onset < 1.0
    assert fs.along_push[n][fs.push_fractions.index(0.4)] > 0
    thick = fabricate(DotDesign(thickness=0.2e-3), Material(), MeshSpec(4, 2.0))
    assert fabrication_stability(thick, modes=(1, 2, 3), fractions=fractions).first_unstable is None


def test_suction_path_is_checked_at_the_pressure_it_applies(default_dot):
    """critical_load drives suction on a bump (dP = -lam): the check must evaluate each path
    point at that dP (its residual vanishes there, not at +lam), and on the coarse t = 0.2 mm dot
    the n = 1 mode goes unstable before the axisymmetric P_cr."""
    from dotfe.asymmetric import path_stability
    from dotfe.loading import critical_load
    snap = critical_load(default_dot, default_dot.u_on, "pressure")
    p = snap.path[len(snap.path) // 2]
    r_minus, _ = default_dot.model.residual(p.u, 0.0, -p.lam, with_tangent=False)
    r_plus, _ = default_dot.model.residual(p.u, 0.0, p.lam, with_tangent=False)
    free = default_dot.clamped_problem(None).free
    assert np.linalg.norm(r_minus[free]) < 1e-6 * np.linalg.norm(r_plus[free])
    ps = path_stability(default_dot, snap, "pressure", modes=(1,))
    assert ps.asymmetric and ps.mode == 1 and abs(ps.load) < abs(snap.critical_load)


def test_a_mode_confined_to_the_concave_face_is_found_by_the_sign_check():
    """Under suction the concave (bottom) face at the pole is compressed past a surface
    instability: K_n (n >= 2) turns indefinite by a mode confined to the first element at the
    axis, far below zero, where the shift-invert solve for the eigenvalue nearest zero does not
    look (it stays positive). The Cholesky sign check sees it (Sylvester's inertia), and
    ``path_stability`` reports it apart from the snap's onset. Mesh study (t = 0.2 mm,
    lambda = 0.15, elements through t 4 / 6 / 8 / 12: onset of n = 2 at 69.38-69.42 /
    66.44-66.47 / 64.70-64.74 / 63.43-63.68 kPa, between path points 68.0-72.0 / 65.9-66.7 /
    64.6-64.8 / 63.3-63.5 kPa, the smallest pole stretch there 0.514 / 0.553 / 0.555 / 0.475;
    issue 16's note)."""
    from dotfe.asymmetric import FACE_TOL, path_stability
    from dotfe.loading import critical_load
    from dotfe.stability import min_pole_stretch, participation_ratio
    from dotfe.fabrication import fabricate
    fab = fabricate(DotDesign(thickness=0.2e-3), Material(), MeshSpec(4))   # aspect 1, not 2
    snap = critical_load(fab, fab.u_on, "pressure")
    # the snap's own onset is n = 1, at 67.7 kPa on this mesh, and the check follows no mode
    # past the first onset: n = 1 is left out to see the face mode past it
    assert path_stability(fab, snap, "pressure", modes=(1,)).mode == 1
    ps = path_stability(fab, snap, "pressure", modes=(2, 3))
    assert ps.mode is None and ps.surface_mode == 2
    lo, hi = ps.surface_load       # narrowed on states between two path points, to FACE_TOL
    assert 0 < hi - lo <= 1.01 * FACE_TOL * hi
    assert 68.0e3 <= lo < hi <= 72.0e3     # inside the bracket of path points this mesh gave
    k = next(i for i, p in enumerate(snap.path) if p.lam >= hi)    # a path point past it
    u, dP = snap.path[k].u, -snap.path[k].lam
    fm = FourierModes(fab.model)
    assert not fm.stiffness_positive_definite(u, 2, dP) and fm.lowest_eigenvalue(u, 2, dP) > 0
    Kr = fm._reduced_stiffness(u, 2, dP, None).tocsc()
    row = abs(Kr).sum(axis=1).A1
    below = float(np.min(Kr.diagonal() - (row - abs(Kr.diagonal()))))      # Gershgorin
    mu, phi = spla.eigsh(Kr, k=1, sigma=below, which="LM")
    assert mu[0] < 0
    assert participation_ratio(phi[:, 0]) < 0.02
    R, Z = fm._nodes[:, fm._kept[2]]
    i = np.argmax(abs(phi[:, 0]))
    t = fab.design.thickness
    assert Z[i] == pytest.approx(-t / 2, abs=1e-3 * t) and R[i] < 0.3 * t   # bottom face, axis
    assert min_pole_stretch(fab.model, u) < 0.6


def test_a_thick_dot_at_rest_has_the_face_mode_the_frequencies_do_not_show():
    """t = 0.325 mm, lambda = 0.175 (a coarse mesh, 4 elements through t): the ON state's
    concave face is compressed to a smallest stretch near 0.36, past where the face mode appears
    at rest on the production mesh (between 0.51 and 0.55: the README's survey); every frequency
    is positive, yet K_2 is indefinite, and the characterization says so, through its JSON."""
    import json
    from dotfe.characterize import Characterization, characterize
    res = characterize(DotDesign(thickness=0.325e-3, prestretch=0.175), Material(), MeshSpec(4),
                       azimuthal_modes=3)
    assert all(f > 0 for f in res.azimuthal_frequency_on_Hz) and not res.wrinkled
    assert 2 in res.surface_modes_on and 1 not in res.surface_modes_on
    assert res.pole_stretch_min_on < 0.45
    writing = [o for o in res.surface_onsets if o["path"] == "writing"]
    assert writing and writing[0]["load"] == [0, 0]          # from the ON state on
    again = Characterization.from_dict(json.loads(json.dumps(res.to_dict())))
    assert again.surface_modes_on == res.surface_modes_on
    assert again.surface_onsets == res.surface_onsets


@pytest.mark.slow
def test_a_shell_mode_behind_the_face_mode_is_found_by_its_inertia():
    """t = 0.325 mm, lambda = 0.2 (production mesh): the ON state's concave face (smallest
    stretch 0.36) has a face mode in n = 2 and 3 at rest, K_n indefinite with one negative
    eigenvalue far below zero. Under suction a second one crosses zero in n = 3 whose mode
    spans more than the face (participation at least FACE_MODE_PARTICIPATION). The check
    follows n past the face mode by the count of negative eigenvalues (LDL^T inertia, equal to
    the dense count here) and finds that onset below 0.45 P_cr, where the writing check finds
    the pressurized state unstable from its start: the two checks agree. (Before, n was left
    at its face mode and the suction path's effective P_cr was 0.96 P_cr.) Mesh study of the
    crossings (the eigenvalue nearest zero along the path, 1, 4 and 16 times the unknowns):
    n = 2 near 51, 71 and 56 kPa, n = 3 near 34 and 41 kPa (1 and 4 times), of P_cr 149.6, 146.8
    and 145.1 kPa: the mode localizes towards the face as it goes negative, and its crossing
    is not mesh-converged (n = 2 moves by up to 39 %, not monotonically)."""
    from dotfe.asymmetric import FACE_MODE_PARTICIPATION, path_stability
    from dotfe.fabrication import fabricate
    from dotfe.loading import critical_load, pressurize
    from dotfe.stability import participation_ratio
    fab = fabricate(DotDesign(thickness=0.325e-3, prestretch=0.2), Material(), MeshSpec())
    fm, ndofs = FourierModes(fab.model), fab.model.ndofs

    def dense_count(u, n, dP):
        return int(np.sum(np.linalg.eigvalsh(fm._reduced_stiffness(u, n, dP, None).toarray())
                          < 0))
    for n in (2, 3):
        assert fm.lowest_eigenvalue(fab.u_on, n) > 0
        assert fm.stiffness_negative_eigenvalues(fab.u_on, n) == dense_count(fab.u_on, n, 0) == 1
    snap = critical_load(fab, fab.u_on, "pressure")
    p_cr = snap.critical_load
    ps = path_stability(fab, snap, "pressure", modes=(2, 3), fm=fm)
    assert ps.surface_mode == 2 and ps.surface_load == (0.0, 0.0)
    assert ps.mode == 3 and 0 < ps.load < 0.45 * p_cr
    k = next(i for i, p in enumerate(snap.path) if p.lam > ps.load)     # just past the onset
    u, dP = snap.path[k].u[:ndofs], -snap.path[k].lam
    assert fm.stiffness_negative_eigenvalues(u, 3, dP) == dense_count(u, 3, dP) == 2
    w2, phi = fm.lowest_mode(u, 3, dP)
    assert w2 < 0 and participation_ratio(phi) >= FACE_MODE_PARTICIPATION
    level = -0.45 * p_cr
    held = pressurize(fab, fab.u_on, level)
    writing = critical_load(fab, held, "field", level)
    assert path_stability(fab, writing, "field", level, modes=(2, 3), fm=fm).unstable_at_start


@pytest.mark.parametrize("load", ["pressure", "field"])
def test_the_onset_is_at_the_first_path_point_whose_eigenvalue_is_negative(default_dot, load):
    """The check scans the path for the first point where K_1 is indefinite (one Cholesky a
    point). Scanning every path point from the start by the eigenvalue nearest zero instead
    (an eigen-solve a point) finds the same first unstable point, and the located onset lies
    between it and the point before."""
    from dotfe.asymmetric import path_stability
    from dotfe.loading import critical_load
    snap = critical_load(default_dot, default_dot.u_on, load)
    ps = path_stability(default_dot, snap, load, modes=(1,))
    assert ps.mode == 1
    fm = FourierModes(default_dot.model)
    suction = -1.0 if load == "pressure" else 0.0      # dP = -lam drives a suction snap
    k = next(k for k, p in enumerate(snap.path)
             if fm.lowest_eigenvalue(p.u, 1, suction * p.lam) < 0)
    assert snap.path[k - 1].lam < abs(ps.load) < snap.path[k].lam


@pytest.mark.slow
def test_a_mode_unstable_only_before_the_fold_is_found():
    """t = 0.1 mm, lambda = 0.15, writing path: n = 3 goes unstable at about 444 mT and is stable
    again at the 506 mT fold (a window), so a check of the fold alone misses it. The check
    finds it: K_3 is positive definite at the fold, the onset lies between the path points where
    K_3 turns indefinite, and the 3-D dot (radial-equivalent remanence, 1 degree, 48 x 10 x 6:
    6 cells through t as here) snaps into the dimple at 420.3 mT (README), below the onset as
    an imperfect bifurcation does and within 6 % of it (5.2 %; at t = 0.2 mm the 3-D snap lay
    2.2-2.4 % below the n = 1 onset on equal meshes, 3.1 % between the two meshes' limits)."""
    from dotfe.asymmetric import path_stability
    from dotfe.fabrication import fabricate
    from dotfe.loading import critical_load
    fab = fabricate(DotDesign(thickness=0.1e-3, prestretch=0.15), Material(), MeshSpec())
    snap = critical_load(fab, fab.u_on, "field")
    ps = path_stability(fab, snap, "field", modes=tuple(range(1, 9)))
    assert ps.mode == 3
    fm, ndofs = FourierModes(fab.model), fab.model.ndofs
    fold = int(np.argmax(snap.loads))
    assert fm.stiffness_positive_definite(snap.path[fold].u[:ndofs], 3)
    k = next(k for k, p in enumerate(snap.path)
             if not fm.stiffness_positive_definite(p.u[:ndofs], 3))
    assert snap.path[k - 1].lam < ps.load < snap.path[k].lam < snap.critical_load
    assert 0.94 * ps.load < 420.3e-3 < ps.load


def test_the_report_says_when_an_onset_came_behind_a_face_mode():
    """`braille-sim dot` marks an onset whose mode n already had a mode of the concave face
    (at rest, or earlier on the same path): such a crossing moves with the mesh (issue 16's
    mesh study at (0.325, 0.2)); an onset in an n without one is not marked."""
    from dotfe.characterize import Characterization
    from dotfe.report import BEHIND_FACE, dot_report
    r = Characterization(0.325, 0.2, 1.45, 6, 17)
    r.height_mid_mm, r.height_top_mm = 0.57, 0.50
    r.critical_pressure_kPa, r.critical_field_mT, r.blocking_force_mN = 149.6, 692.0, 107.0
    r.azimuthal_modes, r.azimuthal_frequency_on_Hz, r.wrinkled = 3, [8e3, 1e4, 1.7e4], False
    r.surface_modes_on = [2, 3]
    r.asymmetric_mode_pressure, r.critical_pressure_asymmetric_kPa = 3, 33.9
    r.asymmetric_mode_writing, r.critical_field_asymmetric_mT = 1, 359.2
    lines = dot_report(r).splitlines()
    suction = next(line for line in lines if line.strip().startswith("suction:"))
    writing = next(line for line in lines if line.strip().startswith("writing ON->OFF:"))
    assert suction.endswith(BEHIND_FACE) and BEHIND_FACE not in writing
    r.surface_modes_on = []
    r.surface_onsets = [{"path": "writing", "pressure_kPa": 0.0, "mode": 1, "load": [0.2, 0.21]}]
    lines = dot_report(r).splitlines()
    assert BEHIND_FACE in next(line for line in lines if "writing ON->OFF:" in line)
    assert BEHIND_FACE not in next(line for line in lines if line.strip().startswith("suction:"))
