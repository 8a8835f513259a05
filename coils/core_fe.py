"""A soft-magnetic core: axisymmetric magnetostatics by finite elements (scikit-fem).

Unknown: the azimuthal vector potential A(r, z), B = curl(A e_phi), so B_r = -dA/dz and
B_z = dA/dr + A/r. Weak form of curl(nu curl A) = J_phi, with the 2 pi r of the volume:
int nu(|B|) B(A) . B(v) r dr dz = int J v r dr dz, A = 0 on the axis and on a far boundary
(RADIUS_FACTOR coil lengths away: the dipole field there is ~1e-4 of the near field).
Quadratic triangles on a tensor mesh whose lines follow the coil, core and dot-plane edges
and grow geometrically outwards. The core's B-H curve saturates (arctangent law)
    B = mu0 H + J_s (2/pi) atan(pi (mu_r - 1) mu0 H / (2 J_s)),
initial permeability mu_r, saturation polarization J_s; Newton's method on the full
tangent (nu + 2 dnu/d|B|^2 B (x) B). With mu_r = 1 the model is the air-core coil, which the
tests compare with the exact loop sums."""
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.linalg import splu
from skfem import Basis, BilinearForm, ElementTriP2, LinearForm

# The tangent is symmetric (Newton on an energy): a minimum-degree ordering of A^T + A makes
# SuperLU 2.5x faster than its default COLAMD at the 65 k dofs of the default coil (measured);
# ``_newton`` factorizes with it.

from coils.core_mesh import TensorProbes, core_mesh
from coils.field import MU0
from coils.geometry import coil_properties

def reluctivity(b, mu_r, j_s, iterations=40):
    """(nu, dnu/d(B^2)) of the arctangent B-H law at flux densities ``b`` (T, array)."""
    b = np.maximum(np.asarray(b, float), 1e-12)
    a = np.pi * (mu_r - 1) * MU0 / (2 * j_s)
    h = b / (MU0 * mu_r)                   # linear start: below the curve, Newton is monotone
    for _ in range(iterations):
        f = MU0 * h + j_s * 2 / np.pi * np.arctan(a * h) - b
        slope = MU0 + j_s * 2 / np.pi * a / (1 + (a * h) ** 2)
        step = f / slope
        h = h - step
        if np.all(np.abs(step) <= 1e-13 * np.abs(h)):    # converged to rounding: stop
            break
    slope = MU0 + j_s * 2 / np.pi * a / (1 + (a * h) ** 2)   # dB/dH
    nu = h / b
    return nu, (1 / slope - nu) / (2 * b * b)


def _flux_density(grad, value, r):
    return -grad[1], grad[0] + value / r


@BilinearForm
def _tangent(u, v, w):
    r = w.x[0]
    bu_r, bu_z = _flux_density(u.grad, u, r)
    bv_r, bv_z = _flux_density(v.grad, v, r)
    return (w.nu * (bu_r * bv_r + bu_z * bv_z)
            + 2 * w.dnu * (w.b_r * bu_r + w.b_z * bu_z) * (w.b_r * bv_r + w.b_z * bv_z)) * r


@BilinearForm
def _vacuum_tangent(u, v, w):
    """The tangent where nu = 1/mu0 (air, copper): constant."""
    r = w.x[0]
    bu_r, bu_z = _flux_density(u.grad, u, r)
    bv_r, bv_z = _flux_density(v.grad, v, r)
    return (bu_r * bv_r + bu_z * bv_z) * r / MU0


@LinearForm
def _magnetic_load(v, w):
    """int nu B(a) . B(v) r: the field's part of the residual (B of the potential given)."""
    bv_r, bv_z = _flux_density(v.grad, v, w.x[0])
    return w.nu * (w.b_r * bv_r + w.b_z * bv_z) * w.x[0]


@LinearForm
def _source(v, w):
    return w.J * v * w.x[0]


class CoreProblem:
    """The discrete problem on one mesh. Air and copper are linear (nu = 1/mu0), so their part
    of the tangent is a constant matrix, assembled once; only the iron's elements (a few per
    cent) are assembled at each Newton step, on their own basis."""

    def __init__(self, config):
        g, c = config.coil, config.core
        mesh = core_mesh(config)
        self.config, self.basis = config, Basis(mesh, ElementTriP2())
        mid = mesh.p[:, mesh.t].mean(axis=1)
        in_coil = ((mid[0] > g.inner_radius) & (mid[0] < g.outer_radius)
                   & (mid[1] > -g.length) & (mid[1] < 0))
        in_core = (mid[0] < c.radius) & (mid[1] > -c.length) & (mid[1] < 0) & c.enabled
        air = Basis(mesh, ElementTriP2(), elements=np.nonzero(~in_core)[0])
        self.air_stiffness = _vacuum_tangent.assemble(air)
        self.iron = None               # an air coil: the problem is linear
        if in_core.any():
            self.iron = Basis(mesh, ElementTriP2(), elements=np.nonzero(in_core)[0])
            self._iron_radius = np.asarray(self.iron.global_coordinates())[0]
        n = coil_properties(g).turns
        j_unit = np.where(in_coil, n / ((g.outer_radius - g.inner_radius) * g.length), 0.0)
        self.source_per_ampere = _source.assemble(self.basis, J=np.repeat(
            j_unit[:, None], self.basis.X.shape[1], axis=1))      # per quadrature point
        self.free = np.setdiff1d(np.arange(self.basis.N), self.basis.get_dofs().all())

    def iron_state(self, a):
        """(B_r, B_z, nu, dnu/d(B^2)) at the iron's quadrature points for the potential a."""
        if self.iron is None:
            return None
        prev = self.iron.interpolate(a)
        b_r, b_z = _flux_density(prev.grad, np.asarray(prev), self._iron_radius)
        c = self.config.core
        nu, dnu = reluctivity(np.hypot(b_r, b_z), c.relative_permeability,
                              c.saturation_polarization)
        return b_r, b_z, nu, dnu

    def residual(self, a, current, state):
        res = current * self.source_per_ampere - self.air_stiffness @ a
        if state is None:
            return res
        b_r, b_z, nu, _ = state
        return res - _magnetic_load.assemble(self.iron, nu=nu, b_r=b_r, b_z=b_z)

    def iron_tangent(self, state):
        """The iron elements' part of the tangent (the rest is ``air_stiffness``)."""
        if state is None:
            return None
        b_r, b_z, nu, dnu = state
        return _tangent.assemble(self.iron, nu=nu, dnu=dnu, b_r=b_r, b_z=b_z)

    def linkage(self, a):
        """int J A dV / (2 pi) per ampere of the winding's current."""
        return self.source_per_ampere @ a


class CoreSolution:
    """A solved field: ``field(rho, z, current)`` (T) scaled from the solved current (exact
    for a linear core, the chord value for a saturating one) and the chord inductance."""

    def __init__(self, basis, a, current, inductance, probes=None):
        self.basis, self.a, self.current, self.inductance = basis, a, current, inductance
        # point evaluation (``TensorProbes``): solutions on one mesh may share it
        self._probes = TensorProbes(basis) if probes is None else probes

    def _potential(self, rho, z):
        """A at points (shape of rho); zero beyond the far boundary (where the model puts it)."""
        shape = np.shape(rho)
        rho, z = np.ravel(rho), np.ravel(z)
        p = self.basis.mesh.p
        inside = ((rho < p[0].max()) & (z > p[1].min()) & (z < p[1].max()))
        out = np.zeros(rho.size)
        if inside.any():
            out[inside] = self._probes.matrix(np.vstack([rho[inside], z[inside]])) @ self.a
        return out.reshape(shape)

    def field_per_ampere(self, rho, z, current=1.0, h=2e-6):
        """(B_rho, B_z) by central differences of A (h = 2 um) at points off the axis."""
        rho, z = np.broadcast_arrays(np.asarray(rho, float), np.asarray(z, float))
        r = np.maximum(rho, h)
        d_az = (self._potential(r, z + h) - self._potential(r, z - h)) / (2 * h)
        d_ra = ((r + h) * self._potential(r + h, z)
                - (r - h) * self._potential(r - h, z)) / (2 * h)
        scale = current / self.current
        return (-d_az * scale).reshape(rho.shape), (d_ra / r * scale).reshape(rho.shape)


class _CondensedTangent:
    """The Newton steps' linear solves by static condensation of the linear region. Only the
    iron's dofs I see the B-H law; the other free dofs O (air, copper, far field) enter a
    constant block. So K_OO is factorized once, and with the iron's boundary dofs J (the only
    ones K_OI couples to) the constant C = K_JO K_OO^-1 K_OJ is formed once. A Newton step
    then factorizes the iron's Schur complement S = K_II - C (a few thousand dofs; some
    milliseconds) and costs two back substitutions of K_OO: exact Newton steps (the same
    solution as factorizing the whole tangent, to rounding) at a fraction of the cost."""

    def __init__(self, problem):
        basis, free = problem.basis, problem.free
        touched = np.zeros(basis.N, bool)
        if problem.iron is not None:
            touched[problem.iron.element_dofs.ravel()] = True
        self.free_iron, self.free_other = free[touched[free]], free[~touched[free]]
        k = problem.air_stiffness.tocsr()
        o, i = self.free_other, self.free_iron
        self.k_ii_air = k[i][:, i]
        self.k_oi = k[o][:, i].tocsc()
        self.k_oo = splu(k[o][:, o].tocsc(), permc_spec="MMD_AT_PLUS_A")
        boundary = np.nonzero(np.diff(self.k_oi.indptr))[0]   # local to I: K_OI's columns
        if not len(i):
            return
        coupling = self.k_oi[:, boundary].toarray()
        block = coupling.T @ self.k_oo.solve(coupling)
        rows, cols = np.meshgrid(boundary, boundary, indexing="ij")
        self.coupled = coo_matrix((block.ravel(), (rows.ravel(), cols.ravel())),
                                  shape=(len(i),) * 2).tocsr()

    def solve(self, iron_tangent, res):
        """The step da (on all dofs, 0 where fixed) for the iron's tangent (assembled on its
        elements alone) and the residual ``res``."""
        i, o = self.free_iron, self.free_other
        da = np.zeros(len(res))
        if iron_tangent is None:                   # no iron: K_OO is the whole tangent
            da[o] = self.k_oo.solve(res[o])
            return da
        schur = splu((self.k_ii_air + iron_tangent.tocsr()[i][:, i] - self.coupled).tocsc(),
                     permc_spec="MMD_AT_PLUS_A")
        y = self.k_oo.solve(res[o])
        da[i] = schur.solve(res[i] - self.k_oi.T @ y)
        da[o] = self.k_oo.solve(res[o] - self.k_oi @ da[i])
        return da


def _newton(problem, current, a, tol, max_newton, linear=None):
    """Newton's method from the potential ``a``, each step's linear solve by ``linear`` (a
    ``_CondensedTangent`` of the problem, built if not given). The solved potential;
    RuntimeError after ``max_newton`` steps without convergence."""
    a = a.copy()
    linear = linear or _CondensedTangent(problem)
    for _ in range(max_newton):
        state = problem.iron_state(a)
        da = linear.solve(problem.iron_tangent(state), problem.residual(a, current, state))
        a += da
        if np.linalg.norm(da) <= tol * max(np.linalg.norm(a), 1e-30):
            return a
    raise RuntimeError(f"the core's magnetostatic Newton iteration did not converge in "
                       f"{max_newton} steps")


def solve_core(config, current=1.0, tol=1e-8, max_newton=30):
    """Solve the coil with its core at ``current`` A; a ``CoreSolution``."""
    return next(solutions_along(config, [current], tol, max_newton))


def solutions_along(config, currents, tol=1e-8, max_newton=30):
    """The ``CoreSolution`` at each of the positive, increasing ``currents`` (A), on one mesh;
    each Newton solve starts from the previous current's potential scaled (continuation)."""
    currents = np.asarray(currents, float)
    if currents.size == 0 or np.any(currents <= 0) or np.any(np.diff(currents) <= 0):
        raise ValueError("currents: must be positive and increasing")
    problem = CoreProblem(config)
    a, last, probes = problem.basis.zeros(), None, TensorProbes(problem.basis)
    linear = _CondensedTangent(problem)
    for current in currents:
        start = a * (current / last) if last else a
        a = _newton(problem, current, start, tol, max_newton, linear)
        inductance = 2 * np.pi * problem.linkage(a) / current      # the chord psi / i
        yield CoreSolution(problem.basis, a, current, inductance, probes)
        last = current


def flux_linkage_curve(config, currents, tol=1e-8, max_newton=30):
    """Flux linkage psi(i) (Wb-turns) of the coil with its core at each of the positive,
    increasing ``currents`` (A): psi = int J A dV / i = N times the winding's mean flux, so
    the magnetic energy of the (hysteresis-free) core is int i dpsi."""
    return np.array([s.inductance * s.current
                     for s in solutions_along(config, currents, tol, max_newton)])


def own_effective_field(config, solution):
    """The effective field (T, ``coils.effective``) a ``CoreSolution`` puts on the coil's own
    dot at its solved current: the saturating core's field, not the chord."""
    from coils.effective import effective_field
    layout = config.layout
    return effective_field(solution.field_per_ampere, [0.0], config.coil.gap_to_dot,
                           layout.dot_diameter / 2, layout.weighting,
                           current=solution.current)[0]


def own_field_curve(config, currents, tol=1e-8, max_newton=30):
    """``own_effective_field`` at each of the positive, increasing ``currents`` (A)."""
    return np.array([own_effective_field(config, s)
                     for s in solutions_along(config, currents, tol, max_newton)])


def chord_and_field_curve(config, currents, tol=1e-8, max_newton=30):
    """(the ``CoreSolution`` at 1 A, ``own_field_curve`` at ``currents``, the flux linkage
    (Wb-turns, ``flux_linkage_curve``) at ``currents``) from one continuation, 1 A taking its
    place among the currents: one mesh and one condensation for the coil model's chord (its
    field maps and inductance), its field's saturation and its flux linkage's."""
    currents = np.asarray(currents, float)
    along = np.union1d(currents, [1.0])
    chord, field, linkage = None, {}, {}
    for s in solutions_along(config, along, tol, max_newton):
        if s.current == 1.0:
            chord = s
        if s.current in currents:
            field[s.current] = own_effective_field(config, s)
            linkage[s.current] = s.inductance * s.current
    return (chord, np.array([field[c] for c in currents]),
            np.array([linkage[c] for c in currents]))
