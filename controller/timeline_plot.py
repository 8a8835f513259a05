"""The refresh timeline as PNG: chamber pressure, coil currents and dot states over time."""
from pathlib import Path

import numpy as np


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def timeline_data(results, step=2e-5):
    """(t s, gauge kPa, total |coil current| A, dot states (len t, n)) of the refreshes, one
    after the other; the time-stepped runs are needed (they hold the chamber and the currents)."""
    if any(r.run is None for r in results):
        raise ValueError("--plot needs the time-stepped model (--model stepped)")
    ts, gauge, current, states, offset = [], [], [], [], 0.0
    for r in results:
        end = max(r.record.end, step)
        t = np.arange(0.0, end, step)
        ts.append(offset + t)
        gauge.append(np.interp(t, r.run.chamber.t, r.run.pressure) / 1e3)
        current.append(np.abs(r.run.coil_currents(t)).sum(axis=1))
        states.append(r.run.states_over(t))
        offset += end
    return np.concatenate(ts), np.concatenate(gauge), np.concatenate(current), np.vstack(states)


def check_plot_path(path):
    path = Path(path)
    if path.is_dir() or not path.parent.is_dir():
        raise ValueError(f"--plot {path}: needs a file name in an existing directory")
    return path


def plot_timeline(results, display, path):
    """Write the timeline of ``results`` (display.RefreshResult) to PNG ``path``."""
    path = check_plot_path(path)
    t, gauge, current, states = timeline_data(results)
    plt = _pyplot()
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(10, 8), sharex=True,
                                  gridspec_kw={"height_ratios": [1, 1, 2]})
    a.plot(t * 1e3, gauge)
    a.set_ylabel("chamber dP (kPa)")
    b.plot(t * 1e3, current)
    b.set_ylabel("coil current, sum (A)")
    c.imshow(states.T, aspect="auto", interpolation="nearest", cmap="Greys",
             extent=(t[0] * 1e3, t[-1] * 1e3, states.shape[1] - 0.5, -0.5))
    c.set_ylabel("dot (6 per cell); black = ON")
    c.set_xlabel("time (ms)")
    fig.suptitle(f"{len(results)} refresh(es) of a {display.cells_per_line}-cell line")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
