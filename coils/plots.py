"""PNG plots of the drive transients: coil current, the field at the own dot, the rail."""
from pathlib import Path




def write_pulse_plots(directory, budget, runs):
    """Write coil_pulse.png (current and own-dot field of one coil alone and in the largest
    group) and coil_rail.png (rail voltage); returns the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    k_own = budget["coil"]["own_field_per_ampere_mT_per_A"]
    fig, (ax_i, ax_b) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    fig_rail, ax_v = plt.subplots(figsize=(7, 3.5))
    for m in sorted({1, max(runs)}):
        _, w, _ = runs[m]
        t_us, current = w["time"] * 1e6, w["i_vcoil0"]
        label = "alone" if m == 1 else f"{m} coils at once"
        ax_i.plot(t_us, current, label=label)
        ax_b.plot(t_us, k_own * current, label=label)
        ax_v.plot(t_us, w["v_rail"], label=label)
    ax_b.axhline(budget["pulse"]["critical_field_mT"], color="k", ls="--", lw=1,
                 label="critical field")
    ax_i.set_ylabel("coil current (A)")
    ax_b.set_ylabel("field at own dot (mT)")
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
    return paths


