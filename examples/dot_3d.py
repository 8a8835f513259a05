"""The paper's protocol in 3-D for one dot, beside the axisymmetric model and its Fourier check.

t = 0.2 mm, lambda = 0.15, D = 1.45 mm (issue 16). The 3-D dot (27-node hexes on an O-grid,
half model) is fabricated by the radial push, then written ON -> OFF by a field tilted by a
few angles, with the radial-equivalent remanence (the same load as the axisymmetric model for
an axisymmetric state) and with the paper's four quadrants. Printed: h, B_c per tilt, the
first loss of stability on each path (PARDISO's inertia), beside the axisymmetric fold and
the n = 1 onset of the Fourier check. Figures (with --plot DIR): the pole against the field,
and the shell just before and just after the snap (mid-surface deflection).

    OMP_NUM_THREADS=1 nice -n 10 python examples/dot_3d.py [--quick] [--plot DIR]
        [--mesh AROUND RADIAL THROUGH] [--tilts 0 0.25 0.5 1 2] [--loads]

With --loads (stage 4): P_cr by suction alone, the blocking force of the flat indenter, and
B_c ON -> OFF (radial and quadrant, 1 deg) at the axisymmetric dP = -0.45 P_cr, beside the
axisymmetric numbers (``dotfe.solid3d.suction``, ``indenter``; about 30 more minutes on the
production mesh).

B_c is read by ``dotfe.solid3d.writing.field_ramp``: the largest field with a stable state,
then the jump by damped relaxation.

Measured (2-core x86_64 VM, Python 3.11.7, PARDISO, production 3-D mesh 48 x 10 x 3, 27,405
unknowns; axisymmetric production mesh 6 x 26 P2): h 0.4474 / 0.4193 mm (mid / top) against
0.4502 / 0.4219 (-0.6 %); radial remanence: loss of stability at 0 deg 582.2 mT, snap at
0.25 / 0.5 / 1 / 2 deg 579.1 / 577.5 / 574.7 / 570.3 mT (the drop follows Koiter's tilt^(2/3)
law of an unstable-symmetric bifurcation: 3.1, 4.7, 7.5, 11.9 mT, x 1.59 per doubling,
2^(2/3) = 1.587); quadrant remanence at 1 deg 569.7 mT (0.9 % below the radial one: the n = 4
harmonic's share). Axisymmetric fold 691.9 mT, Fourier n = 1 onset 550.7 mT. Through the
thickness the 3-D snap is still converging (2026-12-20, radial remanence, 1 deg, 48 x 10 x N):
N = 3 / 4 / 5 / 6 cells (27,405 / 35,235 / 43,065 / 50,895 unknowns) give 574.7 / 555.3 /
544.4 / 537.8 mT, h_mid 0.4474 / - / 0.4499 / 0.4503 mm (2 cells, 32 x 6: loss of stability at
641 mT); the axisymmetric n = 1 onset with N = 4 / 6 / 8 / 12 elements through t falls the
same way, 568.0 / 550.75 / 543.8 / 538.2 mT (fold 701.9 / 691.9 / 686.8 / 681.5), and at
equal N the 3-D snap at 1 deg lies 2.2-2.4 % below it (N = 4, 6). Radially and around it is converged
(2026-12-19, quadrants, 1 deg, `braille-sim dot3d --mesh-3d ... --no-pressure --no-indenter`):
48 x 10 x 3 569.7 mT, 48 x 14 x 3 (35,637 unknowns) 568.75 (-0.16 %), 64 x 10 x 3 (39,081)
569.7 (0.0 %), h within 0.04 %; through t it is not (3 -> 4 cells: -3.4 %). Fabrication
290-560 s, one writing ramp 170-520 s (the machine's load varied 3-7 on 2 cores).

Stage 4 (--loads), same production mesh, radial remanence unless named, load average 5-7:
blocking force 59.43 mN against the axisymmetric 60.50 (-1.77 %), peak at 0.21 mm of travel
(0.217), no local snap, 338 s. B_c ON -> OFF at the axisymmetric dP = -0.45 P_cr = -32.70 kPa,
1 deg: 298.1 mT radial, 296.9 mT quadrant (axisymmetric fold 381.9, Fourier n = 1 onset
274.6), 405-523 s; at the 3-D model's own -0.45 P_cr = -26.51 kPa: 350.6 mT radial. Suction
alone loses the state at P_cr = 58.91 kPa (bracket 58.906-58.938 kPa, 775 s), the symmetric
branch included (no state past it with the stability unchecked either), 19 % below the
axisymmetric fold (72.68 kPa) and 10 % below its n = 1 onset (65.27): not yet validated.
There the two softest modes are the global n = 1 and one confined to the bottom face's pole
node, which also stops the 32 x 6 x 2 mesh at 36 kPa (33.6 with core 0.35), while 32 x 6 x 3
loses stability at 62.0 kPa and folds at 75.0 (+3.2 %) and 24 x 6 x 2 at 74.0 / 76.4: a
discretization mode at the pole, not mesh-converged; the relaxation past it did not settle in
300 steps. See tests/test_solid3d_loads.py.
"""
import argparse
import time
from pathlib import Path

import numpy as np

from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.solid3d.mesh import Mesh3DSpec
from dotfe.solid3d.protocol import dot_from_state, fabricate3d
from dotfe.solid3d.indenter import blocking_force
from dotfe.solid3d.suction import critical_pressure, pressurize
from dotfe.solid3d.writing import field_ramp

DESIGN = DotDesign(thickness=0.2e-3, prestretch=0.15)
PRODUCTION = (48, 10, 3)
QUICK = (16, 3, 1)


def axisymmetric_reference(quick):
    from dotfe.characterize import characterize
    mesh = MeshSpec(4, 2.0) if quick else MeshSpec()
    return characterize(DESIGN, Material(), mesh, azimuthal_modes=1)


def plot(out, dot, paths, quadrant):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from pathlib import Path
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 4))
    for tilt, s in sorted(paths.items()):
        line, = ax.plot(s.fields * 1e3, s.pole * 1e3, label=f"radial, tilt {tilt:g} deg")
        ax.plot([s.critical_field * 1e3] * 2, [s.pole[-1] * 1e3, s.pole_after * 1e3], ":",
                color=line.get_color())
    ax.plot(quadrant.fields * 1e3, quadrant.pole * 1e3, "k--", label="quadrant, tilt 1 deg")
    ax.plot([quadrant.critical_field * 1e3] * 2, [quadrant.pole[-1] * 1e3,
            quadrant.pole_after * 1e3], "k:")
    ax.set_xlabel("applied field |B| (mT); dotted: the jump at the snap")
    ax.set_ylabel("pole deflection, mid-surface (mm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "dot3d_pole_vs_field.png", dpi=120)
    plt.close(fig)
    mesh = dot.mesh
    mid = mesh.face_nodes("mid")
    X = mesh.X_flat[mid]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
    for ax, u, title in zip(axes, quadrant.states, ("just before the snap", "just after")):
        U = u.reshape(-1, 3)[mid]
        sc = ax.tricontourf(X[:, 0] * 1e3, X[:, 1] * 1e3, U[:, 2] * 1e3, 20, cmap="viridis")
        ax.set_aspect("equal")
        ax.set_title(f"{title}: u_z (mm)", fontsize=9)
        ax.set_xlabel("x (mm)")
        fig.colorbar(sc, ax=ax, shrink=0.8)
    axes[0].set_ylabel("y (mm)")
    fig.tight_layout()
    fig.savefig(out / "dot3d_snap.png", dpi=120)
    plt.close(fig)


def _line(s, t1):
    return (f"B_c {s.critical_field * 1e3:6.1f} mT (bracket {s.resolution * 1e3:.2f} mT); pole "
            f"{s.pole[-1] * 1e3:.4f} mm before, {s.pole_after * 1e3:.4f} mm after "
            f"({'snapped to the dimple' if s.snapped else 'NOT through to the dimple'}; "
            f"local jumps before: {[round(j[0] * 1e3, 1) for j in s.jumps[:-1]]} mT); "
            f"pole x {s.tilt_x[-1] * 1e6:.2f} um; {len(s.fields)} states, "
            f"{time.perf_counter() - t1:.0f} s")


def loads(dot, axi):
    """P_cr, F and the assisted B_c in 3-D beside the axisymmetric model's; a dict (SI)."""
    t1 = time.perf_counter()
    ps = critical_pressure(dot, dot.u_on, keep_states=False)
    print(f"  P_cr {ps.critical_pressure / 1e3:.2f} kPa (fold of the path "
          f"{ps.fold_pressure / 1e3:.2f}; "
          f"{'landed' if ps.landed else 'relaxation did not settle'}) against the axisymmetric "
          f"fold {axi.critical_pressure_kPa:.2f} kPa and its n = {axi.asymmetric_mode_pressure} "
          f"onset {axi.critical_pressure_asymmetric_kPa} kPa; {time.perf_counter() - t1:.0f} s")
    t1 = time.perf_counter()
    ind = blocking_force(dot, dot.u_on)
    print(f"  F {ind.blocking_force * 1e3:.2f} mN (axisymmetric {axi.blocking_force_mN:.2f} mN; "
          f"{ind.ended}; {ind.jumps} local snaps passed); {time.perf_counter() - t1:.0f} s")
    dP = -0.45 * axi.critical_pressure_kPa * 1e3
    u = pressurize(dot, dot.u_on, dP)
    out = {"P_cr_kPa": ps.critical_pressure / 1e3, "P_fold_kPa": ps.fold_pressure / 1e3,
           "F_mN": ind.blocking_force * 1e3}
    for pattern in ("radial", "quadrant"):
        t1 = time.perf_counter()
        s = field_ramp(dot.with_remanence(pattern), u, 1.0, pressure=dP)
        out[f"B_c_assisted_{pattern}_mT"] = s.critical_field * 1e3
        print(f"  {pattern} remanence, 1 deg, dP = {dP / 1e3:.2f} kPa: " + _line(s, t1))
    return out


def main(quick=False, mesh=None, tilts=(0.0, 0.25, 0.5, 1.0, 2.0), plot_dir=None, state=None,
         with_loads=False):
    spec = Mesh3DSpec(*(mesh or (QUICK if quick else PRODUCTION)))
    t0 = time.perf_counter()
    if state:
        dot = dot_from_state(DESIGN, Material(), spec, np.load(state), "radial")
    else:
        dot = fabricate3d(DESIGN, Material(), spec, "radial")
    if plot_dir:
        Path(plot_dir).mkdir(parents=True, exist_ok=True)
        np.save(Path(plot_dir) / "dot3d_u_on.npy", dot.u_on)
    t_fab = time.perf_counter() - t0
    fab_note = "loaded and re-equilibrated" if state else "fabrication"
    axi = axisymmetric_reference(quick)
    h_mid, h_top = dot.heights()

    print(f"3-D mesh {spec.around} around x {spec.radial} ring x {spec.through} through t "
          f"(half model, {dot.model.ndofs} unknowns, {dot.solver.backend}); {fab_note} "
          f"{t_fab:.0f} s")
    print(f"h mid-surface {h_mid * 1e3:.4f} mm (axisymmetric {axi.height_mid_mm:.4f}, "
          f"{100 * (h_mid * 1e3 / axi.height_mid_mm - 1):+.2f} %); top {h_top * 1e3:.4f} mm "
          f"(axisymmetric {axi.height_top_mm:.4f}, {100 * (h_top * 1e3 / axi.height_top_mm - 1):+.2f} %)")
    print(f"axisymmetric fold {axi.critical_field_mT:.1f} mT; Fourier check n = "
          f"{axi.asymmetric_mode_writing} onset {axi.critical_field_asymmetric_mT} mT")
    paths = {}
    for tilt in tilts:
        t1 = time.perf_counter()
        paths[tilt] = s = field_ramp(dot, dot.u_on, tilt)
        print(f"  radial remanence, tilt {tilt:5.2f} deg: " + _line(s, t1))
    t1 = time.perf_counter()
    quadrant = field_ramp(dot.with_remanence("quadrant"), dot.u_on, 1.0)
    print("  quadrant remanence, tilt  1.00 deg: " + _line(quadrant, t1))
    if plot_dir:
        plot(plot_dir, dot, paths, quadrant)
    extra = loads(dot, axi) if with_loads else {}
    return extra | {"h_mid_mm": h_mid * 1e3, "h_top_mm": h_top * 1e3,
            "axisymmetric_h_mid_mm": axi.height_mid_mm,
            "critical_field_mT": {t: s.critical_field * 1e3 for t, s in paths.items()},
            "quadrant_critical_field_mT": quadrant.critical_field * 1e3,
            "axisymmetric_fold_mT": axi.critical_field_mT,
            "fourier_onset_mT": axi.critical_field_asymmetric_mT}


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="coarse meshes (seconds)")
    ap.add_argument("--mesh", nargs=3, type=int, metavar=("AROUND", "RADIAL", "THROUGH"))
    ap.add_argument("--tilts", nargs="*", type=float, default=[0.0, 0.25, 0.5, 1.0, 2.0])
    ap.add_argument("--plot", metavar="DIR", help="write the PNG figures (and the ON state) into DIR")
    ap.add_argument("--state", metavar="NPY", help="start from a saved ON state of this mesh")
    ap.add_argument("--loads", action="store_true",
                    help="also P_cr, the blocking force and B_c at -0.45 P_cr (stage 4)")
    a = ap.parse_args()
    main(a.quick, a.mesh, tuple(a.tilts), a.plot, a.state, a.loads)
