"""Four designs in 3-D beside the axisymmetric model and its Fourier check (issue 16's table).

For (t, lambda) = (0.1, 0.15), (0.175, 0.15), (0.2, 0.15), (0.15, 0.175) at D = 1.45 mm: the
3-D protocol of ``braille-sim dot3d`` (quadrant remanence, field tilted 1 degree, 48 x 10 x 3
27-node hexes, half model; ``dotfe.solid3d.characterize``) and the axisymmetric
characterization on its production mesh: h, B_c ON -> OFF at dP = 0 and at dP = -0.45 P_cr (the
axisymmetric P_cr: the 3-D P_cr on 3 cells is a mesh's), P_cr and F, with the axisymmetric fold
and the first Fourier onset beside each 3-D number. A 3-D run takes 22-42 minutes here, so the 3-D side
is read from saved ``braille-sim dot3d --json`` outputs by default:

    braille-sim dot3d --thickness-mm T --prestretch L --assist-pressure-kPa P --json \
        > DIR/d3_T_L.json
    OMP_NUM_THREADS=1 python examples/dot_3d_designs.py --from DIR [--plot DIR]
    OMP_NUM_THREADS=1 python examples/dot_3d_designs.py --run [--quick]    # computes them (hours)

(P = -0.45 x the axisymmetric P_cr in kPa, which the table prints.) ``--plot DIR`` writes
dot3d_designs.png: each design's B_c at dP = 0 in 3-D against the axisymmetric fold and the
Fourier onset. The measured table is in issue 16's closing note and the README.

Measured (2-core x86_64 VM, PARDISO, 2026-12-19; 3-D vs the first Fourier onset at dP = 0):
(0.175, 0.15) 580.9 mT vs 579.7 (n = 1); (0.2, 0.15) 569.7 vs 550.7 (n = 1); (0.15, 0.175)
609.7 vs 612.5 (n = 2; the 3-D relaxation stops short of the dimple); (0.1, 0.15) 279.7 mT
(short of the dimple) where the Fourier check finds no onset before the 506.3 mT fold. On
48 x 10 x 6 (``--mesh-3d 48 10 6 --no-pressure --no-indenter``, 2026-12-20): 551.9, 533.4,
554.7 (short of the dimple) and 268.7 mT (into the dimple), 3.1-9.4 % below the onsets. Under
the assist on 48 x 10 x 6 (2026-12-22): 273.4, 265.3 (both into the dimple), 206.9 and 39.7 mT
(short of it) at -28.04, -32.70, -26.90 and -11.53 kPa, 3.9, 3.4, 5.7 and 8.5 % below the onsets.
"""
import argparse
import dataclasses
import json
from pathlib import Path

from dotfe.characterize import characterize
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.solid3d.characterize import characterize3d
from dotfe.solid3d.mesh import Mesh3DSpec

DESIGNS = ((0.1, 0.15), (0.175, 0.15), (0.2, 0.15), (0.15, 0.175))
ASSIST_FRACTION = -0.45                # dP / P_cr of the assisted writing (paper, section 5.3)
QUICK_3D, QUICK_AXI = Mesh3DSpec(16, 3, 1), MeshSpec(4, 2.0)


def axisymmetric(t_mm, lam, quick=False):
    """The axisymmetric numbers of one design: a dict (mm, mT, kPa, mN)."""
    design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam)
    r = characterize(design, Material(), QUICK_AXI if quick else MeshSpec(), azimuthal_modes=8,
                     sweep_fractions=(ASSIST_FRACTION,))
    assisted = dict(zip(r.field_sweep_pressure_kPa, r.field_sweep_critical_field_mT))
    level = min(assisted, key=lambda p: abs(p - ASSIST_FRACTION * r.critical_pressure_kPa))
    onset = next((o["load"] for o in r.asymmetric_onsets
                  if o["path"] == "writing" and o["pressure_kPa"] == level), None)
    return {"h_mid_mm": r.height_mid_mm, "h_top_mm": r.height_top_mm,
            "B_c_fold_mT": r.critical_field_mT, "B_c_onset_mT": r.critical_field_asymmetric_mT,
            "assist_kPa": level, "B_c_assisted_fold_mT": assisted[level],
            "B_c_assisted_onset_mT": onset, "P_cr_fold_kPa": r.critical_pressure_kPa,
            "P_cr_onset_kPa": r.critical_pressure_asymmetric_kPa, "F_mN": r.blocking_force_mN}


def three_d(t_mm, lam, assist_kPa, source=None, quick=False):
    """The 3-D numbers of one design: read from ``source``/d3_T_L.json, else computed."""
    if source:
        return json.loads((Path(source) / f"d3_{t_mm:g}_{lam:g}.json").read_text())
    design = DotDesign(thickness=t_mm * 1e-3, prestretch=lam)
    c = characterize3d(design, Material(), QUICK_3D if quick else Mesh3DSpec(48, 10, 3),
                       assist_pressure_kPa=assist_kPa, say=print)
    return dataclasses.asdict(c)


def _num(v, digits=1):
    return "-" if v is None else f"{v:.{digits}f}"


def _pct(a, b):
    return f"{100 * (a / b - 1):+.1f} %" if a is not None and b else "-"


def _row(t_mm, lam, d3, ax):
    return [f"t = {t_mm:g} mm, lambda = {lam:g} (3-D mesh {d3['mesh'].split(',')[0]})",
            f"  h mid / top      {d3['height_mid_mm']:.4f} / {d3['height_top_mm']:.4f} mm  "
            f"axisymmetric {ax['h_mid_mm']:.4f} / {ax['h_top_mm']:.4f}  "
            f"({_pct(d3['height_mid_mm'], ax['h_mid_mm'])} / "
            f"{_pct(d3['height_top_mm'], ax['h_top_mm'])})",
            f"  B_c dP = 0       {d3['critical_field_mT']:.1f} mT  fold {ax['B_c_fold_mT']:.1f} "
            f"({_pct(d3['critical_field_mT'], ax['B_c_fold_mT'])}), Fourier onset "
            f"{_num(ax['B_c_onset_mT'])} ({_pct(d3['critical_field_mT'], ax['B_c_onset_mT'])})",
            f"  B_c at {ax['assist_kPa']:g} kPa  "
            + (f"{d3['critical_field_assisted_mT']:.1f} mT" if d3.get('critical_field_assisted_mT')
               else "-") + f"  fold {ax['B_c_assisted_fold_mT']:.1f} "
            f"({_pct(d3.get('critical_field_assisted_mT'), ax['B_c_assisted_fold_mT'])}), onset "
            f"{_num(ax['B_c_assisted_onset_mT'])} "
            f"({_pct(d3.get('critical_field_assisted_mT'), ax['B_c_assisted_onset_mT'])})",
            f"  P_cr             {d3.get('critical_pressure_kPa') or float('nan'):.2f} kPa "
            f"(path fold {d3.get('pressure_fold_kPa') or float('nan'):.2f})  fold "
            f"{ax['P_cr_fold_kPa']:.2f}, onset {_num(ax['P_cr_onset_kPa'], 2)}  "
            "(3-D on 3 cells: a mesh's)",
            f"  F                {d3.get('blocking_force_mN') or float('nan'):.2f} mN  "
            f"axisymmetric {ax['F_mN']:.2f} ({_pct(d3.get('blocking_force_mN'), ax['F_mN'])})"]


def plot(out, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    x = range(len(rows))
    ax.plot(x, [ax_["B_c_fold_mT"] for _, _, ax_ in rows], "s", label="axisymmetric fold")
    ax.plot(x, [ax_["B_c_onset_mT"] or float("nan") for _, _, ax_ in rows], "^",
            label="Fourier check: first onset")
    for snapped, style, label in ((True, "o", "3-D, quadrants, tilt 1 deg: snaps to the dimple"),
                                  (False, "o", "3-D: loses the state, not to the dimple")):
        pts = [(i, d3["critical_field_mT"]) for i, (_, d3, _) in enumerate(rows)
               if bool(d3["snapped"]) == snapped]
        if pts:
            ax.plot(*zip(*pts), style, color="C2", mfc="C2" if snapped else "none", label=label)
    ax.axhline(500, color="grey", ls=":", label="paper: B_c < 500 mT")
    ax.set_xticks(list(x), [f"t {k[0]:g}\nlambda {k[1]:g}" for k, _, _ in rows])
    ax.set_ylabel("B_c ON -> OFF at dP = 0 (mT)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "dot3d_designs.png", dpi=120)
    plt.close(fig)


def main(source=None, quick=False, designs=DESIGNS, plot_dir=None):
    rows = []
    for t_mm, lam in designs:
        ax = axisymmetric(t_mm, lam, quick)
        d3 = three_d(t_mm, lam, ax["assist_kPa"], source, quick)
        rows.append(((t_mm, lam), d3, ax))
        print("\n".join(_row(t_mm, lam, d3, ax)), flush=True)
    if plot_dir:
        plot(plot_dir, rows)
    return rows


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--from", dest="source", metavar="DIR",
                     help="read the 3-D results from DIR/d3_T_L.json (braille-sim dot3d --json)")
    src.add_argument("--run", action="store_true", help="compute the 3-D results (hours)")
    ap.add_argument("--quick", action="store_true", help="coarse meshes (with --run: minutes)")
    ap.add_argument("--plot", metavar="DIR", help="write dot3d_designs.png into DIR")
    a = ap.parse_args()
    main(a.source, a.quick, plot_dir=a.plot)
