"""The 3-D model's costs: compiled assembly and the sparse direct solvers, per mesh size.

    OMP_NUM_THREADS=1 nice -n 10 python benchmarks/bench_solid3d.py [--large] [--solvers ...]

For each O-grid mesh (half model, t = 0.2 mm, lambda = 0.15) it prints the unknowns, the
tangent's nonzeros, one residual + tangent assembly, and per solver the first factorization
(ordering included), a refactorization of the same pattern and one solve, with the residual
of that solve. SuperLU runs on the full matrix with the COLAMD (scipy's default) and
minimum-degree-of-A^T+A orderings; PARDISO (if pypardiso is installed) on the upper triangle.
"""
import argparse
import functools
import time

import numpy as np

from dotfe.design import DotDesign, Material
from dotfe.solid3d.linsolve import SuperLU, LinearSolver, pardiso_available
from dotfe.solid3d.mesh import Mesh3DSpec, build_mesh
from dotfe.solid3d.model import Solid3D

print = functools.partial(print, flush=True)   # noqa: A001 (progress in a pipe)

MESHES = {"coarse": Mesh3DSpec(16, 3, 1), "medium": Mesh3DSpec(32, 6, 2),
          "production": Mesh3DSpec(48, 10, 3)}
LARGE = {"fine": Mesh3DSpec(64, 12, 3)}


def tangent(spec, upper):
    d = DotDesign(thickness=0.2e-3, prestretch=0.15)
    mesh = build_mesh(spec, d.plate_radius, d.thickness)
    model = Solid3D(mesh, Material(), "radial", upper=upper)
    fixed = np.zeros(mesh.ndofs, bool)
    fixed[3 * mesh.edge_nodes()[:, None] + np.arange(3)] = True
    fixed[3 * mesh.symmetry_nodes() + 1] = True
    # a smooth bump of 0.1 t: the sparsity and scale of a shell's tangent
    R = np.hypot(mesh.X[:, 0], mesh.X[:, 1])
    u = np.zeros(mesh.ndofs)
    u[2::3] = 0.1 * d.thickness * np.cos(0.5 * np.pi * R / d.plate_radius)
    model.residual(u, fixed)          # compile / load the cache
    t0 = time.perf_counter()
    r, K = model.residual(u, fixed)
    return K, r, time.perf_counter() - t0, len(mesh.elements)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def full(K_upper):
    import scipy.sparse as sp
    return (K_upper + sp.triu(K_upper, 1).T).tocsr()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--large", action="store_true", help="also the fine mesh")
    ap.add_argument("--solvers", nargs="*", default=["superlu-colamd", "superlu-mmd", "pardiso"])
    args = ap.parse_args()
    meshes = dict(MESHES, **(LARGE if args.large else {}))
    print("machine: 2-core x86_64 VM, Python 3.11.7; OMP/MKL threads as set in the environment")
    for name, spec in meshes.items():
        K, r, t_asm, ne = tangent(spec, upper=True)
        Kf = full(K)
        b = np.random.default_rng(1).standard_normal(K.shape[0])
        print(f"\n{name}: {spec}: {ne} hexes, {K.shape[0]} unknowns, {Kf.nnz} nonzeros; "
              f"residual + tangent assembly {t_asm:.2f} s")
        for s in args.solvers:
            if s == "pardiso" and not pardiso_available():
                print("  pardiso: not installed")
                continue
            if s.startswith("superlu"):
                order = "COLAMD" if s.endswith("colamd") else "MMD_AT_PLUS_A"
                limit = 30000 if order == "COLAMD" else 10000
                if K.shape[0] > limit:
                    print(f"  {s}: skipped above {limit} unknowns (minutes)")
                    continue
                _, t1 = timed(lambda: SuperLU(Kf, order))
                f, t2 = timed(lambda: SuperLU(Kf, order))
                nf = f.lu.L.nnz + f.lu.U.nnz
            else:
                ls = LinearSolver("pardiso")
                _, t1 = timed(lambda: ls.factorize(K))
                f, t2 = timed(lambda: ls.factorize(K))
                nf = int(ls._pardiso.iparm[17])
            x, t3 = timed(lambda: f.solve(b))
            res = np.linalg.norm(Kf @ x - b) / np.linalg.norm(b)
            print(f"  {s:15s} first {t1:6.2f} s  refactor {t2:6.2f} s  solve {t3:5.3f} s  "
                  f"factor nnz {nf / 1e6:6.1f} M  rel. residual {res:.1e}")


if __name__ == "__main__":
    main()
