"""What numba buys: the material kernel (P and A at every quadrature point) against the same
formulas in plain numpy, and the fused element loop (``dotfe.assembly``) against the einsum
assembly it replaced, on the default dot and on a thin one (t = 0.05 mm, 4x the dofs).

    .venv/bin/python benchmarks/bench_material.py
"""
import dataclasses
import time

import scipy.sparse as sp

import numpy as np

from controller.config import load_config
from dotfe.fabrication import fabricate
from dotfe.material import stress_and_tangent


def numpy_stress_and_tangent(F, G, K):
    """Reference: the kernel's formulas in vectorized numpy (same results to round-off)."""
    frr, frz, fzr, fzz, ftt = F
    det2 = frr * fzz - frz * fzr
    J = det2 * ftt
    I1 = np.sum(F * F, axis=0)
    dJ = np.array([fzz * ftt, -fzr * ftt, -frz * ftt, frr * ftt, det2])
    Jm23 = J ** (-2.0 / 3.0)
    c_da = -2.0 / 3.0 * Jm23 / J
    P = G * Jm23 * F + 0.5 * G * I1 * c_da * dJ + K * (J - 1.0) * dJ
    c_dd = 10.0 / 9.0 * Jm23 / (J * J)
    A = (0.5 * G * (2 * c_da * (F[:, None] * dJ[None] + dJ[:, None] * F[None])
                    + I1 * c_dd * dJ[:, None] * dJ[None]) + K * dJ[:, None] * dJ[None])
    for a in range(5):
        A[a, a] += G * Jm23
    s = 0.5 * G * I1 * c_da + K * (J - 1.0)
    for a, b, v in ((0, 3, ftt), (1, 2, -ftt), (0, 4, fzz), (3, 4, frr), (1, 4, -fzr), (2, 4, -frz)):
        A[a, b] += s * v
        A[b, a] += s * v
    return P, A


def _time(fn, *args, repeat=20):
    fn(*args)
    t0 = time.perf_counter()
    for _ in range(repeat):
        fn(*args)
    return (time.perf_counter() - t0) / repeat


def einsum_internal(model, u):
    """Reference: the numpy assembly the fused loop replaced (einsum contractions, COO -> CSR)."""
    F = model.deformation_gradient(u)
    P, A = stress_and_tangent(F, model.G, model.K)
    f_local = np.einsum("cieq,ceq->ie", model.B, P * model.dV)
    f = np.bincount(model.dofs.ravel(), f_local.ravel(), minlength=model.ndofs)
    AB = np.einsum("cdeq,djeq->cjeq", A * model.dV, model.B)
    k_local = np.einsum("cieq,cjeq->ije", model.B, AB)
    nb = model.B.shape[1]
    rows = np.repeat(model.dofs[:, None, :], nb, axis=1).ravel()
    cols = np.repeat(model.dofs[None, :, :], nb, axis=0).ravel()
    return f, sp.coo_matrix((k_local.ravel(), (rows, cols)), shape=(model.ndofs,) * 2).tocsr()


def assembly(cfg, design):
    fab = fabricate(design, cfg.material, cfg.mesh)
    model, u = fab.model, fab.u_on
    f0, K0 = einsum_internal(model, u)
    f1, K1 = model.internal(u)
    assert np.allclose(f0, f1, atol=1e-12 * abs(f0).max())
    assert abs(K0 - K1).max() <= 1e-12 * abs(K0).max()
    t_einsum, t_fused = _time(einsum_internal, model, u), _time(model.internal, u)
    print(f"  t = {design.thickness * 1e3:g} mm ({model.ndofs} dofs): einsum assembly "
          f"{t_einsum * 1e3:6.2f} ms, fused numba {t_fused * 1e3:6.2f} ms "
          f"({t_einsum / t_fused:.1f}x faster)")


def main():
    cfg = load_config()
    print("internal force and tangent, one assembly:")
    for t in (cfg.dot.thickness, 0.05e-3):
        assembly(cfg, dataclasses.replace(cfg.dot, thickness=t))
    fab = fabricate(cfg.dot, cfg.material, cfg.mesh)
    model, u = fab.model, fab.u_on
    F = model.deformation_gradient(u)
    G, K = model.G, model.K
    P0, A0 = stress_and_tangent(F, G, K)
    P1, A1 = numpy_stress_and_tangent(F, G, K)
    assert np.allclose(P0, P1) and np.allclose(A0, A1)
    t_numba = _time(stress_and_tangent, F, G, K)
    t_numpy = _time(numpy_stress_and_tangent, F, G, K)
    t_asm = _time(model.internal, u)
    print(f"production mesh: {model.ndofs} dofs, {F[0].size} quadrature points")
    print(f"  material kernel, numba   {t_numba * 1e3:7.3f} ms")
    print(f"  material kernel, numpy   {t_numpy * 1e3:7.3f} ms   (numba is {t_numpy / t_numba:.1f}x faster)")
    print(f"  whole internal assembly  {t_asm * 1e3:7.3f} ms   (kernel share {t_numba / t_asm:.0%})")


if __name__ == "__main__":
    main()
