"""PNG plots of the drive transients: coil current, the field at the own dot, the rail.

The field is the coil's saturating field curve at each instant's current (``own_field``, as
the budget's ``field delivered``), not the 1 A chord scaled; the rail plot carries the droop
limit, the rail's start in the largest group less the configured ``max_rail_droop``. The
function returns what it drew, so a test can hold it against the budget and the config.
"""
from pathlib import Path


def rail_values(budget, runs):
    """What the rail plot draws besides the waveforms: the largest group's rail start (V),
    the droop limit (V, from the budget's "rail droop" limit) and the lowest rail allowed."""
    limit = next(lim for lim in budget["limits"] if lim["name"] == "rail droop")["limit"]
    start = runs[max(runs)][2].rail_start
    return {"rail_start_V": start, "droop_limit_V": limit, "lowest_allowed_V": start - limit,
            "rail_min_V": runs[max(runs)][2].rail_min}


def write_pulse_plots(directory, budget, runs, own_field=None):
    """Write coil_pulse.png (current and own-dot field of one coil alone and in the largest
    group) and coil_rail.png (rail voltage, with the droop limit); returns (paths, the rail
    values drawn). ``own_field(current A) -> T`` is the coil's field curve (default: the 1 A
    chord, linear)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    if own_field is None:
        k_own = budget["coil"]["own_field_per_ampere_mT_per_A"] * 1e-3
        own_field = lambda i: k_own * i          # noqa: E731 (linear: an air coil's)
    fig, (ax_i, ax_b) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    fig_rail, ax_v = plt.subplots(figsize=(7, 3.5))
    for m in sorted({1, max(runs)}):
        _, w, _ = runs[m]
        t_us, current = w["time"] * 1e6, w["i_vcoil0"]
        label = "alone" if m == 1 else f"{m} coils at once"
        ax_i.plot(t_us, current, label=label)
        ax_b.plot(t_us, own_field(abs(current)) * 1e3, label=label)
        ax_v.plot(t_us, w["v_rail"], label=label)
    ax_b.axhline(budget["pulse"]["critical_field_mT"], color="k", ls="--", lw=1,
                 label="critical field")
    rail = rail_values(budget, runs)
    ax_v.axhline(rail["lowest_allowed_V"], color="tab:red", ls="--", lw=1,
                 label=f"droop limit: {rail['droop_limit_V']:g} V below the rail's start")
    ax_i.set_ylabel("coil current (A)")
    ax_b.set_ylabel("|field| at own dot (mT)")
    ax_b.set_xlabel("time (us)")
    ax_v.set_ylabel("rail (V)")
    ax_v.set_xlabel("time (us)")
    for ax in (ax_i, ax_b, ax_v):
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    fig.suptitle(f"{budget['pulse']['mode']} pulse, {budget['pulse']['width_us']:.0f} us")
    paths = [directory / "coil_pulse.png", directory / "coil_rail.png"]
    fig.tight_layout()
    fig.savefig(paths[0], dpi=110)
    fig_rail.tight_layout()
    fig_rail.savefig(paths[1], dpi=110)
    plt.close(fig)
    plt.close(fig_rail)
    return paths, rail
