"""The wrinkling phase diagram of the paper's scaled-up system (Fig. 2a), by the Fourier-mode check.

Abbasi et al. (section 3.1, Fig. 2a) push clamped plates in by lambda = 0.1 at D = 12.5 to 30 mm,
t = 0.18 to 1.08 mm, and find smooth shells above t = 0.02 D and wrinkled ones below. Here each
design is fabricated by our axisymmetric model and its fabricated state is checked against
azimuthal modes n = 1..N (``dotfe.azimuthal``): a mode with a negative squared frequency means
the axisymmetric shell is unstable, so the plate wrinkles. The elastic problem is scale free (no
field acts in fabrication): only D/t and lambda matter, so the boundary is a slenderness.

    .venv/bin/python examples/wrinkling_phase_diagram.py [--plot FILE] [--quick]

Prints each design's verdict and lowest mode, and our boundary against the paper's t = 0.02 D.
"""
import argparse
import sys

import numpy as np

from dotfe.azimuthal import FourierModes
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.fabrication import fabricate

PAPER_THICKNESSES_MM = (0.18, 0.25, 0.29, 0.35, 0.44, 0.56, 0.66, 0.77, 0.93, 1.08)  # sec. 3.1
PAPER_DIAMETERS_MM = (12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 27.5, 30.0)                # SI Fig. S1
PAPER_BOUNDARY = 0.02          # t = 0.02 D (paper section 3.1, Fig. 2a)
PRESTRETCH = 0.1
MODES = range(1, 25)           # wrinkles of the thinnest plates have n near 20
MESH = MeshSpec(2, 1.0)        # 2 -> 4 elements through t moves no verdict at D/t 30-50


def verdict(diameter_mm, thickness_mm):
    """(wrinkled, n of the lowest mode, its signed frequency Hz) of one fabricated plate."""
    design = DotDesign(thickness=thickness_mm * 1e-3, prestretch=PRESTRETCH,
                       diameter=diameter_mm * 1e-3)
    fab = fabricate(design, Material(), MESH)
    fm = FourierModes(fab.model)
    freqs = [fm.lowest_frequency(fab.u_on, n) for n in MODES]
    k = int(np.argmin(freqs))
    return freqs[k] < 0, MODES[k], freqs[k]


def boundary(results):
    """Our smooth/wrinkled slenderness: midway between the stockiest wrinkled design and the
    slenderest smooth one below it (None when the designs do not straddle it)."""
    wrinkled = [d / t for (d, t), (w, _, _) in results.items() if w]
    if not wrinkled:
        return None
    smooth = [d / t for (d, t), (w, _, _) in results.items() if not w and d / t < min(wrinkled)]
    return 0.5 * (max(smooth) + min(wrinkled)) if smooth else None


def plot(results, path, ours):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for wrinkled, marker, label in ((False, "o", "smooth (all n stable)"),
                                    (True, "x", "wrinkled (some n unstable)")):
        pts = [(d, t) for (d, t), (w, _, _) in results.items() if w == wrinkled]
        if pts:
            ax.scatter(*zip(*pts), marker=marker, label=label)
    d = np.linspace(12.5, 30, 10)
    ax.plot(d, PAPER_BOUNDARY * d, "k--", label="paper: t = 0.02 D")
    if ours:
        ax.plot(d, d / ours, "r-", label=f"ours: t = D / {ours:.1f}")
    ax.set(xlabel="D (mm)", ylabel="t (mm)", title=f"lambda = {PRESTRETCH}: wrinkling")
    ax.legend(fontsize=8, loc="upper left", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(quick=False, plot_path=None):
    pairs = ([(20.0, 20.0 / 30), (20.0, 20.0 / 45)] if quick else
             [(d, t) for d in PAPER_DIAMETERS_MM for t in PAPER_THICKNESSES_MM])
    results = {}
    for k, (d, t) in enumerate(sorted(pairs, key=lambda p: p[0] / p[1])):
        results[(d, t)] = verdict(d, t)
        w, n, f = results[(d, t)]
        print(f"[{k + 1}/{len(pairs)}] D = {d:5.1f} mm, t = {t:5.3f} mm, D/t = {d / t:6.1f}: "
              f"{'WRINKLED' if w else 'smooth  '} lowest mode n = {n:2d} at {f:9.1f} Hz",
              flush=True)
    ours = boundary(results)
    if ours:
        print(f"our boundary: D/t = {ours:.1f} (t = {1 / ours:.4f} D); paper: D/t = "
              f"{1 / PAPER_BOUNDARY:.0f} (t = {PAPER_BOUNDARY} D)")
    if plot_path:
        plot(results, plot_path, ours)
        print(f"wrote {plot_path}")
    return results, ours


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plot", metavar="FILE", help="write the phase diagram as PNG")
    ap.add_argument("--quick", action="store_true", help="two designs only")
    args = ap.parse_args()
    main(args.quick, args.plot)
    sys.exit(0)
