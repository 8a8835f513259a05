"""The paper's scaled-up system: fit the scaling exponents of height, critical field and force.

Abbasi et al. (section 3.1, Fig. 2b-d) validate their FE on centimetre dots, lambda = 0.1,
D = 12.5 to 30 mm, t = 0.18 to 1.08 mm, and find, over the smooth (unwrinkled) shells,

    h/t ~ (D/t)^(2/3),   B_c B^r / (E mu0) ~ (D/t)^(-1),   F D / (E t^3) ~ (D/t)^(3/2).

This example runs our axisymmetric model on the paper's (D, t) pairs that are smooth by the
paper's empirical boundary t > 0.02 D (D/t < 50), fits the three exponents by least squares in
log-log, and prints them beside the paper's. Nothing is tuned to agree.

    .venv/bin/python examples/scaling_exponents.py [--plot DIR]
"""
import argparse
import sys

import numpy as np

from dotfe.characterize import characterize
from dotfe.design import DotDesign, Material, MeshSpec
from dotfe.units import MU0

PAPER_THICKNESSES_MM = (0.18, 0.25, 0.29, 0.35, 0.44, 0.56, 0.66, 0.77, 0.93, 1.08)  # sec. 3.1
PAPER_DIAMETERS_MM = (12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 27.5, 30.0)                # SI Fig. S1
PAPER_EXPONENTS = {"height": 2 / 3, "critical_field": -1.0, "blocking_force": 1.5}
WRINKLE_SLENDERNESS = 50.0   # t = 0.02 D, the paper's empirical smooth/wrinkled boundary


def smooth_designs(quick=False):
    """(D, t) pairs of the paper's grid below the wrinkling boundary, spread over D/t."""
    pairs = [(D, t) for D in PAPER_DIAMETERS_MM for t in PAPER_THICKNESSES_MM
             if D / t < WRINKLE_SLENDERNESS]
    pairs.sort(key=lambda p: p[0] / p[1])
    count = 3 if quick else 8
    idx = np.unique(np.round(np.linspace(0, len(pairs) - 1, count)).astype(int))
    return [pairs[i] for i in idx]


def dimensionless(result, material):
    """(D/t, h/t, B_c B^r/(E mu0), F D/(E t^3)) of one characterization (mid-surface h)."""
    D, t = result.diameter_mm * 1e-3, result.thickness_mm * 1e-3
    E, Br = material.youngs_modulus, material.remanence
    h = result.height_mid_mm * 1e-3 if result.height_mid_mm is not None else np.nan
    b = result.critical_field_mT * 1e-3 * Br / (E * MU0) if result.critical_field_mT else np.nan
    f = result.blocking_force_mN * 1e-3 * D / (E * t ** 3) if result.blocking_force_mN else np.nan
    return D / t, h / t, b, f


def fit_exponent(x, y):
    ok = np.isfinite(y) & (y > 0)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0])


def main(quick=False, plot_dir=None, mesh=MeshSpec(4, 1.0)):
    material = Material()
    rows = []
    for D, t in smooth_designs(quick):
        r = characterize(DotDesign(thickness=t * 1e-3, prestretch=0.1, diameter=D * 1e-3),
                         material, mesh)
        rows.append(dimensionless(r, material))
        print(f"D = {D:5.1f} mm  t = {t:4.2f} mm  D/t = {rows[-1][0]:6.2f}  h/t = {rows[-1][1]:6.3f}"
              f"  BcBr/(E mu0) = {rows[-1][2]:.3e}  FD/(Et^3) = {rows[-1][3]:8.3f}"
              + ("" if r.converged else f"  (failures: {r.failures})"), file=sys.stderr)
    x, h, b, f = (np.array(c) for c in zip(*rows))
    exponents = {"height": fit_exponent(x, h), "critical_field": fit_exponent(x, b),
                 "blocking_force": fit_exponent(x, f)}
    for name, value in exponents.items():
        paper = PAPER_EXPONENTS[name]
        print(f"{name:<15} exponent {value:+.3f}   paper {paper:+.3f}   "
              f"difference {value - paper:+.3f}")
    if plot_dir:
        _plot(x, h, b, f, plot_dir)
    return exponents


def _plot(x, h, b, f, directory):
    from pathlib import Path
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    for a, y, label in zip(ax, (h, b, f), ("h/t", "B_c B^r/(E mu0)", "F D/(E t^3)")):
        a.loglog(x, y, "o-")
        a.set(xlabel="D/t", ylabel=label)
    fig.tight_layout()
    Path(directory).mkdir(parents=True, exist_ok=True)
    fig.savefig(Path(directory) / "scaling.png", dpi=120)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--plot", metavar="DIR")
    a = ap.parse_args()
    main(a.quick, a.plot)
