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
from scipy.sparse.linalg import splu
from skfem import Basis, BilinearForm, ElementTriP2, LinearForm, MeshTri

# The tangent is symmetric (Newton on an energy): a minimum-degree ordering of A^T + A makes
# SuperLU 2.5x faster than its default COLAMD at the 65 k dofs of the default coil (measured);
# ``_newton`` factorizes with it.

from coils.field import MU0
from coils.geometry import coil_properties

RADIUS_FACTOR = 8.0


def _graded(breaks, fine, far, growth=1.25):
    """Sorted coordinates: spacing ``fine`` between ``breaks``, growing to ``far``."""
    pts = []
    for lo, hi in zip(breaks, breaks[1:]):
        n = max(2, int(np.ceil((hi - lo) / fine)))
        pts.append(np.linspace(lo, hi, n + 1)[:-1])
    pts.append([breaks[-1]])
    x, step = breaks[-1], fine
    while x < far:
        step *= growth
        x += step
        pts.append([x])
    return np.concatenate(pts)


def core_mesh(config, fine=50e-6):
    g, c = config.coil, config.core
    far = RADIUS_FACTOR * max(g.length, g.outer_radius)
    r_breaks = sorted({0.0, c.radius, g.inner_radius, g.outer_radius,
                       g.outer_radius + 2.5e-3})
    r = _graded(r_breaks, fine, far)
    top = [0.0, g.gap_to_dot, g.gap_to_dot + 1e-3]
    z_up = _graded(top, fine, far)
    z_down = -_graded(sorted({0.0, c.length, g.length, g.length + 1e-3}), fine, far)[::-1]
    return MeshTri.init_tensor(r, np.unique(np.concatenate([z_down, z_up])))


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
    b_r, b_z = _flux_density(w.prev.grad, w.prev, r)
    return (w.nu * (bu_r * bv_r + bu_z * bv_z)
            + 2 * w.dnu * (b_r * bu_r + b_z * bu_z) * (b_r * bv_r + b_z * bv_z)) * r


@LinearForm
def _residual(v, w):
    r = w.x[0]
    b_r, b_z = _flux_density(w.prev.grad, w.prev, r)
    bv_r, bv_z = _flux_density(v.grad, v, r)
    return (w.J * v - w.nu * (b_r * bv_r + b_z * bv_z)) * r


class CoreSolution:
    """A solved field: ``field(rho, z, current)`` (T) scaled from the solved current (exact
    for a linear core, the chord value for a saturating one) and the chord inductance."""

    def __init__(self, basis, a, current, inductance, probes=None):
        self.basis, self.a, self.current, self.inductance = basis, a, current, inductance
        # point-evaluation matrices by point set: finding the elements costs a second per
        # footprint, the product a millisecond; solutions on one mesh may share them
        self._probes = {} if probes is None else probes

    def _probe(self, points):
        key = points.tobytes()
        if key not in self._probes:
            self._probes[key] = self.basis.probes(points)
        return self._probes[key]

    def _potential(self, rho, z):
        """A at points (shape of rho); zero beyond the far boundary (where the model puts it)."""
        shape = np.shape(rho)
        rho, z = np.ravel(rho), np.ravel(z)
        p = self.basis.mesh.p
        inside = ((rho < p[0].max()) & (z > p[1].min()) & (z < p[1].max()))
        out = np.zeros(rho.size)
        if inside.any():
            out[inside] = self._probe(np.vstack([rho[inside], z[inside]])) @ self.a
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


def _problem(config, current):
    """(basis, current density per quadrature point at ``current``, core mask, fixed dofs)."""
    g, c = config.coil, config.core
    mesh = core_mesh(config)
    basis = Basis(mesh, ElementTriP2())
    mid = mesh.p[:, mesh.t].mean(axis=1)
    in_coil = ((mid[0] > g.inner_radius) & (mid[0] < g.outer_radius)
               & (mid[1] > -g.length) & (mid[1] < 0))
    in_core = (mid[0] < c.radius) & (mid[1] > -c.length) & (mid[1] < 0) & c.enabled
    n = coil_properties(g).turns
    j_cells = np.where(in_coil, n * current / ((g.outer_radius - g.inner_radius) * g.length), 0)
    j = np.repeat(j_cells[:, None], basis.X.shape[1], axis=1)  # per quadrature point
    return basis, j, in_core, basis.get_dofs().all()


CHORD_CONTRACTION = 0.5    # keep the factors while each step is under this times the last


def _newton(config, basis, j, in_core, fixed, a, tol, max_newton):
    """Newton's method from the potential ``a``, the factors of the full tangent kept while
    they converge: a step with the old factors (a chord step) is one back substitution,
    about 20 times cheaper than assembling and factorizing. A chord step that is not under
    CHORD_CONTRACTION times the last is not taken: the tangent is rebuilt where it stands,
    so every step taken is a Newton step or a contracting chord step. The solved potential;
    RuntimeError after ``max_newton`` Newton steps without convergence."""
    c = config.core
    a = a.copy()
    free = np.setdiff1d(np.arange(basis.N), fixed)
    factors, last, newton_steps = None, None, 0
    while newton_steps < max_newton:
        prev = basis.interpolate(a)
        b_r, b_z = _flux_density(prev.grad, np.asarray(prev), basis.global_coordinates().value[0])
        # the B-H law only where the iron is (a few per cent of the elements)
        nu, dnu = np.full(b_r.shape, 1 / MU0), np.zeros(b_r.shape)
        nu[in_core], dnu[in_core] = reluctivity(np.hypot(b_r[in_core], b_z[in_core]),
                                                c.relative_permeability,
                                                c.saturation_polarization)
        fresh = factors is None
        if fresh:
            k = _tangent.assemble(basis, prev=prev, nu=nu, dnu=dnu)
            factors = splu(k[free][:, free].tocsc(), permc_spec="MMD_AT_PLUS_A")
            newton_steps += 1
        res = _residual.assemble(basis, prev=prev, nu=nu, J=j)
        da = np.zeros(basis.N)
        da[free] = factors.solve(res[free])
        step = np.linalg.norm(da)
        if not fresh and step > CHORD_CONTRACTION * last:
            factors = None                 # not contracting: a Newton step from here instead
            continue
        a += da
        if step <= tol * max(np.linalg.norm(a), 1e-30):
            return a
        last = step
    raise RuntimeError(f"the core's magnetostatic Newton iteration did not converge in "
                       f"{max_newton} steps")


def _linkage(basis, j, a):
    """int J A dV / (2 pi) over the winding (J at the solved current)."""
    return LinearForm(lambda v, w: w.J * v * w.x[0]).assemble(basis, J=j) @ a


def solve_core(config, current=1.0, tol=1e-8, max_newton=30):
    """Solve the coil with its core at ``current`` A; a ``CoreSolution``."""
    basis, j, in_core, fixed = _problem(config, current)
    a = _newton(config, basis, j, in_core, fixed, np.zeros(basis.N), tol, max_newton)
    inductance = 2 * np.pi * _linkage(basis, j, a) / current ** 2
    return CoreSolution(basis, a, current, inductance)


def solutions_along(config, currents, tol=1e-8, max_newton=30):
    """The ``CoreSolution`` at each of the positive, increasing ``currents`` (A), on one mesh;
    each Newton solve starts from the previous current's potential scaled (continuation)."""
    currents = np.asarray(currents, float)
    if currents.size == 0 or np.any(currents <= 0) or np.any(np.diff(currents) <= 0):
        raise ValueError("currents: must be positive and increasing")
    basis, j_unit, in_core, fixed = _problem(config, 1.0)
    a, last, probes = np.zeros(basis.N), None, {}
    for current in currents:
        start = a * (current / last) if last else a
        a = _newton(config, basis, j_unit * current, in_core, fixed, start, tol, max_newton)
        linkage = 2 * np.pi * _linkage(basis, j_unit, a)
        yield CoreSolution(basis, a, current, linkage / current, probes)
        last = current


def flux_linkage_curve(config, currents, tol=1e-8, max_newton=30):
    """Flux linkage psi(i) (Wb-turns) of the coil with its core at each of the positive,
    increasing ``currents`` (A): psi = int J A dV / i = N times the winding's mean flux, so
    the magnetic energy of the (hysteresis-free) core is int i dpsi."""
    return np.array([s.inductance * s.current
                     for s in solutions_along(config, currents, tol, max_newton)])


def own_field_curve(config, currents, tol=1e-8, max_newton=30):
    """The effective field (T, ``coils.effective``) at the coil's own dot at each of the
    positive, increasing ``currents`` (A): the saturating core's field, not the chord."""
    from coils.effective import effective_field
    layout = config.layout
    return np.array([effective_field(s.field_per_ampere, [0.0], config.coil.gap_to_dot,
                                     layout.dot_diameter / 2, layout.weighting,
                                     current=s.current)[0]
                     for s in solutions_along(config, currents, tol, max_newton)])
