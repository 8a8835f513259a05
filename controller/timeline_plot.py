"""The refresh timeline as PNG (``type --plot DIR``, ``serve --record FILE``).

Up to ``MAX_PANELS`` time-stepped refreshes: one column of panels a refresh, each on its own
time axis from the refresh's start (chamber pressure, coil currents, dot states), so a refresh
stays readable however many came before it. More refreshes, or refreshes run on the slot model
(which has no waveforms): a summary view, one bar a refresh (its phases' durations, its
coil-pulse energy, the dots it erased and set and any left wrong). Each function returns what
it drew, so a test can hold it against the refreshes.
"""
from pathlib import Path

import numpy as np

MAX_PANELS = 6            # refreshes drawn one column each; more get the summary view
PHASES = ("suction", "erase", "pressure", "set", "settle")
TIMELINE_FILE = "type_timeline.png"


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def refresh_trace(result, step=2e-5):
    """(t s from the refresh's start, gauge kPa, total |coil current| A, dot states (len t, n))
    of one time-stepped refresh (``result.run`` holds the chamber and the currents)."""
    end = max(result.record.end, step)
    t = np.arange(0.0, end, step)
    run = result.run
    return (t, np.interp(t, run.chamber.t, run.pressure) / 1e3,
            np.abs(run.coil_currents(t)).sum(axis=1), run.states_over(t))


def view_of(results):
    """"panels" (one column a refresh) or "summary" (one bar a refresh) for ``results``."""
    stepped = all(r.run is not None for r in results)
    return "panels" if stepped and len(results) <= MAX_PANELS else "summary"


def figure_panels(results, display, plt):
    """One column a refresh; returns (figure, {"view", "panels", "end_ms": each refresh's})."""
    n = len(results)
    fig, axes = plt.subplots(3, n, figsize=(max(5.0, 3.6 * n), 7.5), squeeze=False,
                             gridspec_kw={"height_ratios": [1, 1, 2]})
    ends = []
    for k, r in enumerate(results):
        t, gauge, current, states = refresh_trace(r)
        a, b, c = axes[:, k]
        a.plot(t * 1e3, gauge)
        b.plot(t * 1e3, current)
        c.imshow(states.T, aspect="auto", interpolation="nearest", cmap="Greys",
                 extent=(t[0] * 1e3, t[-1] * 1e3, states.shape[1] - 0.5, -0.5))
        a.set_title(f"refresh {k + 1}: {r.refresh_time * 1e3:.1f} ms, {r.plan.slots} slots"
                    + ("" if r.correct else ", NOT verified"), fontsize=9)
        c.set_xlabel("time in the refresh (ms)")
        ends.append(r.refresh_time * 1e3)
    axes[0, 0].set_ylabel("chamber dP (kPa)")
    axes[1, 0].set_ylabel("coil current, sum (A)")
    axes[2, 0].set_ylabel("dot (6 per cell); black = ON")
    fig.suptitle(f"{n} refresh(es) of a {display.cells_per_line}-cell line")
    fig.tight_layout()
    return fig, {"view": "panels", "panels": n, "end_ms": ends}


def summary_values(results):
    """Per refresh: each phase's duration (ms), the coil-pulse energy (mJ), dots erased, set
    and left wrong."""
    def phase_ms(r, name):
        return sum(b - a for p, a, b in r.record.phases if p == name) * 1e3
    return {"phase_ms": {p: [phase_ms(r, p) for r in results] for p in PHASES},
            "refresh_ms": [r.refresh_time * 1e3 for r in results],
            "energy_mJ": [r.energy * 1e3 for r in results],
            "erased": [sum(len(s) for s in r.plan.erase) for r in results],
            "set": [sum(len(s) for s in r.plan.set) for r in results],
            "wrong": [len(r.wrong) for r in results]}


def figure_summary(results, display, plt):
    """One bar a refresh; returns (figure, the values drawn with "view" and "bars")."""
    v = summary_values(results)
    x = np.arange(1, len(results) + 1)
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(max(7.0, 0.25 * len(x)), 8), sharex=True)
    bottom = np.zeros(len(x))
    for name in PHASES:
        a.bar(x, v["phase_ms"][name], bottom=bottom, label=name)
        bottom += v["phase_ms"][name]
    a.set_ylabel("refresh time (ms)")
    a.legend(fontsize=7, ncol=len(PHASES))
    b.bar(x, v["energy_mJ"], color="tab:orange")
    b.set_ylabel("coil-pulse energy (mJ,\nclosed form)")
    c.bar(x - 0.2, v["erased"], width=0.4, label="erased")
    c.bar(x + 0.2, v["set"], width=0.4, label="set")
    wrong = np.array(v["wrong"])
    if wrong.any():
        c.plot(x[wrong > 0], wrong[wrong > 0], "rx", ms=8, label="left wrong")
    c.set(ylabel="dots", xlabel="refresh")
    c.legend(fontsize=7)
    fig.suptitle(f"{len(results)} refreshes of a {display.cells_per_line}-cell line (summary)")
    fig.tight_layout()
    return fig, {"view": "summary", "bars": len(results), **v}


def plot_timeline(results, display, path):
    """Write the timeline of ``results`` (display.RefreshResult) to PNG ``path``; returns
    (path, what was drawn: ``view_of`` the results and its values)."""
    path = Path(path)
    if not results:
        raise ValueError("no refresh to plot")
    plt = _pyplot()
    draw = figure_panels if view_of(results) == "panels" else figure_summary
    fig, drawn = draw(results, display, plt)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path, drawn
