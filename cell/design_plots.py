"""Design-space figures in the manner of the paper's Figures 3a-e and 4a-c (PNG, matplotlib)."""
from pathlib import Path

import numpy as np

from dotfe.design import MAX_CRITICAL_FIELD_MT, MIN_BLOCKING_FORCE_MN

_PRESSURE_THICKNESS_MM = (0.1, 0.15, 0.2, 0.25, 0.3)   # curves of Figure 4a-b
_PRESSURE_PRESTRETCH = 0.15                              # the paper's Figure 4 pre-stretch


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _series(space, prestretch, name):
    pts = [p for p in space.points if np.isclose(p.prestretch, prestretch) and p.status == "done"]
    pts.sort(key=lambda p: p.thickness_mm)
    return [p.thickness_mm for p in pts], [getattr(p, name) for p in pts]


def figure_against_thickness(space, plt):
    """Fig. 3a-c: h, B_c and F against t, one curve per lambda, the spec limits dashed."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    panels = (("height_top_mm", "top-surface height h (mm)", space.height_range_mm),
              ("critical_field_mT", "critical field B_c (mT)", (MAX_CRITICAL_FIELD_MT,)),
              ("blocking_force_mN", "blocking force F (mN)", (MIN_BLOCKING_FORCE_MN,)))
    for ax, (name, label, limits) in zip(axes, panels):
        for lam in space.axis("prestretch"):
            t, y = _series(space, lam, name)
            if t:
                ax.plot(t, y, "o-", ms=3, label=f"lambda = {lam:g}")
        for y in limits:
            ax.axhline(y, color="k", ls="--", lw=0.8)
        ax.set_xlabel("thickness t (mm)")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7)
    fig.suptitle("dot response at dP = 0 (Fig. 3a-c)")
    return fig


def figure_field_against_force(space, plt):
    """Fig. 3d: B_c against F, the feasible box shaded; filled markers meet the height spec."""
    fig, ax = plt.subplots(figsize=(6, 5))
    done = [p for p in space.points if p.status == "done"]
    f_max = max([p.blocking_force_mN for p in done] + [2 * MIN_BLOCKING_FORCE_MN])
    ax.fill_between([MIN_BLOCKING_FORCE_MN, f_max * 1.05], 0, MAX_CRITICAL_FIELD_MT,
                    color="tab:green", alpha=0.15, label="F >= 50 mN, B_c <= 500 mT")
    for lam in space.axis("prestretch"):
        pts = [p for p in done if np.isclose(p.prestretch, lam)]
        if not pts:
            continue
        line = ax.plot([p.blocking_force_mN for p in pts], [p.critical_field_mT for p in pts],
                       "-", lw=0.8, label=f"lambda = {lam:g}")[0]
        for p in pts:
            ax.plot(p.blocking_force_mN, p.critical_field_mT, "o", color=line.get_color(),
                    mfc=line.get_color() if p.height_ok else "none", ms=5)
    ax.set_xlabel("blocking force F (mN)")
    ax.set_ylabel("critical field B_c (mT)")
    ax.set_title("B_c against F (Fig. 3d; filled: height in spec)")
    ax.legend(fontsize=7)
    return fig


# a failed design whose first reason says the plate has no second state: not an FE failure
_NOT_BISTABLE = ("did not buckle", "cannot buckle", "not bistable")

# fig. 3e's categories, each drawn once per design it holds: (label, marker, colour, size)
MAP_CATEGORIES = (
    ("feasible at dP = 0", "*", "k", 12),
    ("feasible with assist", "+", "tab:green", 12),
    ("wrinkles at fabrication (no axisymmetric threshold holds)", "v", "tab:brown", 8),
    ("not bistable (no second state)", "_", "0.3", 10),
    ("FE failed", "x", "tab:red", 7),
    ("not computed / not checked", ".", "0.6", 6))


def map_category(p):
    """The one fig. 3e category of design point ``p`` (a label of MAP_CATEGORIES), or None
    for a done, smooth design that is infeasible (only its constraint marks are drawn)."""
    if p.status in ("missing", "unchecked"):
        return "not computed / not checked"
    if p.status == "failed":
        bistable = not any(k in (p.reason or "") for k in _NOT_BISTABLE)
        return "FE failed" if bistable else "not bistable (no second state)"
    if p.wrinkled:
        return "wrinkles at fabrication (no axisymmetric threshold holds)"
    if p.feasible:
        return "feasible at dP = 0"
    return "feasible with assist" if p.feasible_with_assist else None


def design_map_values(space):
    """What fig. 3e draws: {category label: [(lambda, t mm)]} and, for the smooth done
    designs only (a wrinkled plate's axisymmetric numbers do not hold), {"meets height" |
    "meets blocking force" | "meets critical field": [(lambda, t mm)]}."""
    cats = {label: [] for label, *_ in MAP_CATEGORIES}
    meets = {f"meets {n}": [] for n in ("height", "blocking force", "critical field")}
    for p in space.points:
        where = (p.prestretch, p.thickness_mm)
        category = map_category(p)
        if category:
            cats[category].append(where)
        if p.status == "done" and not p.wrinkled:
            for name in ("height", "blocking force", "critical field"):
                if name not in p.binding():
                    meets[f"meets {name}"].append(where)
    return {"categories": cats, "meets": meets}


def figure_design_map(space, plt):
    """Fig. 3e: the (t, lambda) map, each constraint's region and the feasible designs;
    returns (figure, ``design_map_values``)."""
    fig, ax = plt.subplots(figsize=(7.5, 5))
    v = design_map_values(space)
    marks = {"meets height": ("s", "tab:blue", 11), "meets blocking force": ("D", "tab:orange", 8),
             "meets critical field": ("o", "tab:red", 5)}
    for name, (m, c, size) in marks.items():
        pts = v["meets"][name]
        ax.plot([x for x, _ in pts], [y for _, y in pts], m, mfc="none", mec=c, ms=size,
                label=name + " (smooth designs)")
    for label, m, c, size in MAP_CATEGORIES:
        pts = v["categories"][label]
        if pts:
            ax.plot([x for x, _ in pts], [y for _, y in pts], m, color=c, ms=size, label=label)
    ax.set_xlabel("pre-stretch lambda")
    ax.set_ylabel("thickness t (mm)")
    ax.set_title("design map (Fig. 3e)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return fig, v


def figure_pressure(space, surface, plt):
    """Fig. 4a-c: B_c (erase, ON -> OFF) and F against dP at lambda = 0.15; the assist map."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for t in _PRESSURE_THICKNESS_MM:
        try:
            dot = surface.dot(t, _PRESSURE_PRESTRETCH)
        except ValueError:
            continue                        # outside the grid or next to a failed design
        pcr = dot.critical_pressure
        for ax, fn, s_range in ((axes[0], lambda p: dot.critical_field(p, "on_to_off") * 1e3,
                                 (-0.9, 0.9)),
                                (axes[1], lambda p: dot.blocking_force(p) * 1e3, (0.0, 0.9))):
            dp = np.linspace(*s_range, 37) * pcr
            vals = []
            for p in dp:
                try:
                    vals.append(fn(p))
                except ValueError:
                    vals.append(np.nan)
            ax.plot(dp / 1e3, vals, "-", label=f"t = {t:g} mm")
    axes[0].axhline(MAX_CRITICAL_FIELD_MT, color="k", ls="--", lw=0.8)
    axes[1].axhline(MIN_BLOCKING_FORCE_MN, color="k", ls="--", lw=0.8)
    axes[0].set(xlabel="dP (kPa)", ylabel="B_c ON -> OFF (mT)",
                title=f"critical field vs pressure, lambda = {_PRESSURE_PRESTRETCH:g} (Fig. 4a)")
    axes[1].set(xlabel="dP (kPa)", ylabel="blocking force F (mN)",
                title=f"blocking force vs pressure (Fig. 4b)")
    axes[0].legend(fontsize=7)
    _assist_map(space, axes[2], fig)
    fig.tight_layout()
    return fig


def _assist_map(space, ax, fig):
    lams, ts = space.axis("prestretch"), space.axis("thickness_mm")
    grid = np.full((len(ts), len(lams)), np.nan)
    for p in space.points:
        if p.assist_kPa is not None:
            grid[ts.index(p.thickness_mm), lams.index(p.prestretch)] = p.assist_kPa
    dl = (lams[1] - lams[0]) / 2 if len(lams) > 1 else 0.0125
    dt = (ts[1] - ts[0]) / 2 if len(ts) > 1 else 0.0125
    im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis",
                   extent=(lams[0] - dl, lams[-1] + dl, ts[0] - dt, ts[-1] + dt))
    fig.colorbar(im, ax=ax, label="smallest |dP| that makes it work (kPa)")
    ax.set(xlabel="pre-stretch lambda", ylabel="thickness t (mm)",
           title="pneumatic assist needed (Fig. 4c; blank: none suffices)")


def plot_design_space(space, directory, surface=None):
    """Write the four figures into ``directory``; returns their paths."""
    from dotfe.surface import ResponseSurface
    plt = _pyplot()
    surface = surface or ResponseSurface.load(space.surface_path)
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    figures = {"fig3abc_against_thickness.png": figure_against_thickness(space, plt),
               "fig3d_field_against_force.png": figure_field_against_force(space, plt),
               "fig3e_design_map.png": figure_design_map(space, plt)[0],
               "fig4_pressure.png": figure_pressure(space, surface, plt)}
    paths = []
    for name, fig in figures.items():
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        paths.append(out / name)
    return paths
