"""Figures of the half-select margins (PNG, matplotlib): ``braille-sim margins --plot DIR``.

- margins_write.png: for the erase and the set phase, the spread of the scattered dots' B_c at
  the phase's pressure (histogram) against the field the selected dot gets and the worst
  crosstalk field on an unselected dot (vertical lines): the scheme works when the whole
  histogram lies between the two lines.
- margins_read.png: the weakest ON dot's blocking force against the read pressure, the
  finger's force, the read window and the smallest P_cr (beyond it OFF dots pop up).

The lines are the ``Margins`` object's own numbers (the text report's); the histogram and the
force curve are computed from the same line's dots as the margins were. Every plotting function
returns the values it drew, so a test can hold them against the margins.
"""
from pathlib import Path

import numpy as np

from cell.margins import read_pressures, weakest_blocking_force

PHASES = (("erase", "on_to_off", "vacuum_gauge_pressure", "ON -> OFF, field down"),
          ("set", "off_to_on", "supply_gauge_pressure", "OFF -> ON, field up"))


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise RuntimeError("--plot needs matplotlib (a dependency of braille-sim: reinstall "
                           "the package)") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def output_directory(directory):
    """``directory`` as a Path, made if missing; a one-line ValueError if a file is there."""
    out = Path(directory)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--plot: {out} exists and is not a directory")
    out.mkdir(parents=True, exist_ok=True)
    return out


def phase_values(line, margins, config, phase):
    """What the write figure draws for ``phase`` ("erase" or "set"): B_c of every dot whose
    threshold is known (mT), the selected dot's field and the worst crosstalk field (mT)."""
    _, direction, level, _ = next(p for p in PHASES if p[0] == phase)
    m = getattr(margins, phase)
    b_c = line.dots.critical_field(getattr(config.cell.chamber, level), direction) * 1e3
    return {"pressure_kPa": m.pressure_kPa, "critical_field_mT": b_c[~np.isnan(b_c)],
            "unknown": int(np.isnan(b_c).sum()), "selected_field_mT": m.selected_field_mT,
            "worst_crosstalk_field_mT": m.worst_crosstalk_field_mT}


def figure_write(line, margins, config, plt):
    """The erase and set panels; returns (figure, {phase: values drawn})."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    drawn = {}
    for ax, (phase, _, _, label) in zip(axes, PHASES):
        v = drawn[phase] = phase_values(line, margins, config, phase)
        if len(v["critical_field_mT"]):
            ax.hist(v["critical_field_mT"], bins=30, color="tab:gray",
                    label=f"B_c of {len(v['critical_field_mT'])} scattered dots")
        ax.axvline(v["selected_field_mT"], color="tab:green", lw=2,
                   label=f"selected dot's field {v['selected_field_mT']:.1f} mT")
        ax.axvline(v["worst_crosstalk_field_mT"], color="tab:red", lw=2, ls="--",
                   label=f"worst crosstalk {v['worst_crosstalk_field_mT']:.1f} mT")
        unknown = f"; {v['unknown']} dots' B_c unknown" if v["unknown"] else ""
        ax.set(xlabel="field (mT)", ylabel="dots",
               title=f"{phase} at dP = {v['pressure_kPa']:g} kPa ({label}){unknown}")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig, drawn


def read_values(line, margins, config):
    """What the read figure draws: read pressures (kPa), the weakest ON dot's force there (mN,
    NaN where unknown), the finger's force (mN), the read window (kPa) and the smallest P_cr."""
    p = read_pressures(line.dots)
    return {"pressure_kPa": p / 1e3,
            "weakest_force_mN": weakest_blocking_force(line.dots, p) * 1e3,
            "finger_force_mN": config.cell.reading.finger_force * 1e3,
            "window_kPa": margins.read_window_kPa,
            "min_critical_pressure_kPa": margins.min_critical_pressure_kPa}


def figure_read(line, margins, config, plt):
    """The read window; returns (figure, values drawn)."""
    v = read_values(line, margins, config)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(v["pressure_kPa"], v["weakest_force_mN"], "-", color="tab:blue",
            label="weakest ON dot's blocking force")
    ax.axhline(v["finger_force_mN"], color="k", ls="--", lw=1,
               label=f"finger {v['finger_force_mN']:g} mN")
    ax.axvline(v["min_critical_pressure_kPa"], color="tab:red", lw=1.5,
               label=f"smallest effective P_cr {v['min_critical_pressure_kPa']:g} kPa (OFF dots pop up)")
    if v["window_kPa"] is not None:
        ax.axvspan(*v["window_kPa"], color="tab:green", alpha=0.15,
                   label=f"read window {v['window_kPa'][0]:g} to {v['window_kPa'][1]:g} kPa")
    ax.set(xlabel="read pressure dP (kPa)", ylabel="blocking force F (mN)", title="read window",
           xlim=(0, 1.05 * v["min_critical_pressure_kPa"]), ylim=(0, None))
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig, v


def plot_margins(margins, line, config, directory):
    """Write the two figures into ``directory``; returns (paths, {"erase", "set", "read":
    the values drawn})."""
    plt = _pyplot()
    out = output_directory(directory)
    write, drawn = figure_write(line, margins, config, plt)
    read, drawn["read"] = figure_read(line, margins, config, plt)
    paths = []
    for name, fig in (("margins_write.png", write), ("margins_read.png", read)):
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        paths.append(out / name)
    return paths, drawn
