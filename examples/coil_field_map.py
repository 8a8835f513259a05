"""Field map of the default coil: |B| and B_z around it in the (r, z) plane, and the field per
ampere at its own dot and at the neighbours. ``main()`` returns the own-dot field in mT/A."""
import sys

import numpy as np

from coils.config import CoilSystemConfig
from coils.effective import effective_field
from coils.field import AirCoreCoil
from coils.geometry import coil_properties


def main(png=None):
    config = CoilSystemConfig()
    g = config.coil
    coil = AirCoreCoil.from_geometry(g, coil_properties(g).turns)
    distances = np.array([0.0, config.layout.dot_pitch, np.sqrt(2) * config.layout.dot_pitch,
                          config.layout.cell_pitch - config.layout.dot_pitch,
                          config.layout.line_pitch])
    per_amp = effective_field(coil.field, distances, g.gap_to_dot,
                              0.5 * config.layout.dot_diameter, config.layout.weighting) * 1e3
    for d, b in zip(distances, per_amp):
        print(f"dot at {d * 1e3:5.2f} mm: {b:+9.4f} mT/A")
    if png:
        _plot(coil, g, png)
    return float(per_amp[0])


def _plot(coil, g, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    r = np.linspace(0, 4e-3, 120)
    z = np.linspace(-6e-3, 3e-3, 180)
    rr, zz = np.meshgrid(r, z)
    b_r, b_z = coil.field(rr, zz)
    fig, ax = plt.subplots(figsize=(5, 7))
    mesh = ax.pcolormesh(rr * 1e3, zz * 1e3, np.hypot(b_r, b_z) * 1e3, shading="auto",
                         vmax=60)
    ax.streamplot(r * 1e3, z * 1e3, b_r, b_z, color="w", density=1.0, linewidth=0.5)
    ax.add_patch(plt.Rectangle((g.inner_radius * 1e3, -g.length * 1e3),
                               (g.outer_radius - g.inner_radius) * 1e3, g.length * 1e3,
                               fill=False, ec="r"))
    ax.axhline(g.gap_to_dot * 1e3, color="y", ls="--", lw=1)
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    fig.colorbar(mesh, label="|B| per ampere (mT/A)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
