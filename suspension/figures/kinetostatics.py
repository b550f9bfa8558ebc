"""Paper Fig. 6 (WL/WT comparison) and Fig. 4 (mechanism over the travel) in one PNG."""
from __future__ import annotations

import matplotlib
from suspension.core.out_files import write_figure

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from suspension.core import names  # noqa: E402
from suspension.figures.mechanism import LINKS  # noqa: E402


def curves_figure(templates, sols, path: str, n_positions: int = 5, drives=None, chains=None) -> None:
    """Wheel load, lever ratio, anti-squat and the axle path over WT, and each mechanism at several WT.

    ``drives``: per template, its chain-drive curves over ``sol``'s WT
    (``kinetostatic_table.drive_curves_of``) or None; ``chains``: per template,
    its chain at sag (``kinetostatic_table.chain_at_sag``) or None. Without
    them the anti-squat and axle-path panels say so.
    """
    drives = drives or [None] * len(templates)
    chains = chains or [None] * len(templates)
    fig = plt.figure(figsize=(20.8, 9.6))
    grid = fig.add_gridspec(2, 1)
    top = grid[0].subgridspec(1, 4)
    ax_wl, ax_lr, ax_as, ax_path = (fig.add_subplot(top[0, i]) for i in range(4))
    bottom = grid[1].subgridspec(1, 1 + len(templates), width_ratios=(2.0, *[1.0] * len(templates)))
    styles = ("-", "--", ":", "-.")
    for k, (t, sol, drive) in enumerate(zip(templates, sols, drives)):
        ax_wl.plot(sol["wt_mm"], sol["wheel_load_N"], label=t.name)
        ax_lr.plot(sol["wt_mm"], sol["lever_ratio"], label=t.name)
        b = sol["points"]["B"]
        # Suspensions sharing a swing arm share these two curves: line styles keep both visible.
        ax_path.plot(b[:, 0], b[:, 1], styles[k % 4], lw=2.0, label=t.name)
        if drive is not None:
            ax_as.plot(sol["wt_mm"], drive["anti_squat_pct"], styles[k % 4], lw=2.0, label=t.name)
    ax_wl.set(xlabel="Wheel travel WT [mm]", ylabel="Wheel load WL [N]", title="WL/WT (paper Fig. 6)")
    ax_lr.set(xlabel="Wheel travel WT [mm]", ylabel="Lever ratio dWO/dl", title="Lever ratio")
    ax_as.axhline(100.0, color="0.5", lw=0.8, ls="--")
    ax_as.set(xlabel="Wheel travel WT [mm]", ylabel="Anti-squat [%]",
              title="Anti-squat (100 %: chain pull balances load transfer)")
    ax_path.set(xlabel="Axle x forward from the swing-arm pivot [mm]", ylabel="Axle y up from the swing-arm pivot [mm]",
                title="Axle path B over the travel")
    for ax in (ax_wl, ax_lr, ax_as, ax_path):
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend()
    if not any(d is not None for d in drives):
        ax_as.text(0.5, 0.5, "no chain drive in these templates", ha="center", transform=ax_as.transAxes)
    _chain_at_sag(fig.add_subplot(bottom[0, 0]), templates, sols, chains)
    for i, (t, sol) in enumerate(zip(templates, sols)):
        _mechanism(fig.add_subplot(bottom[0, 1 + i]), t, sol, n_positions)
    fig.tight_layout()
    write_figure(fig, path, 110)
    plt.close(fig)


def _chain_at_sag(ax, templates, sols, chains) -> None:
    """The first template's chain at sag: sprockets, tension run, swing arm, squat point I and the line P-I,
    over its axle path."""
    chain = next((c for c in chains if c is not None), None)
    ax.set(aspect="equal", xlabel=names.label("pivot_x_mm"), ylabel=names.label("pivot_y_mm"))
    if chain is None:
        ax.set_title("Chain at sag")
        ax.text(0.5, 0.5, "no chain drive in these templates", ha="center", transform=ax.transAxes)
        return
    name, sol = next((t.name, sol) for t, sol, c in zip(templates, sols, chains) if c is not None)
    ax.set_title(f"Chain and squat lines at sag, {name} (WT {chain['sag_mm']:.0f} mm)")
    angle = np.linspace(0.0, 2.0 * np.pi, 181)
    for centre, r in ((chain["sprocket"], chain["r_front_mm"]), (chain["axle"], chain["r_rear_mm"])):
        ax.plot(centre[0] + r * np.cos(angle), centre[1] + r * np.sin(angle), color="0.6", lw=0.8)
    o, b, p, i = np.zeros(2), chain["axle"], chain["contact"], chain["squat"]
    tf, tr = chain["t_front"], chain["t_rear"]
    path = sol["points"]["B"]
    ax.plot(path[:, 0], path[:, 1], color="#9467bd", lw=2.0, label="axle path over the travel")
    ax.plot([tr[0], tf[0]], [tr[1], tf[1]], color="k", lw=1.5, label="chain tension run")
    ax.plot([b[0], o[0]], [b[1], o[1]], "-o", color="#2ca02c", ms=3, lw=1.5, label="swing arm O-B")
    if np.all(np.isfinite(i)):
        ax.plot([tf[0], i[0]], [tf[1], i[1]], ":", color="k", lw=1)
        ax.plot([o[0], i[0]], [o[1], i[1]], ":", color="#2ca02c", lw=1)
        ax.plot([p[0], i[0]], [p[1], i[1]], "--", color="#d62728", lw=1.2,
                label=f"anti-squat line P-I ({chain['anti_squat_pct']:.0f} %)")
        ax.annotate("I", i, textcoords="offset points", xytext=(4, 4), fontsize=9)
    ax.plot(*p, "v", color="#d62728", ms=6)
    for label, xy, off in (("P", p, (4, -12)), ("S", chain["sprocket"], (4, 4)), ("O", o, (-10, -12)),
                           ("B", b, (4, 4))):
        ax.annotate(label, xy, textcoords="offset points", xytext=off, fontsize=9)
    ax.axhline(p[1], color="0.4", lw=0.8)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")


def _mechanism(ax, template, sol, n_positions):
    idx = np.linspace(0, sol["wt_mm"].size - 1, n_positions).round().astype(int)
    colors = plt.cm.viridis(np.linspace(0, 0.9, n_positions))
    for i, c in zip(idx, colors):
        pts = {k: v[i] for k, v in sol["points"].items()}
        pts["O"] = np.zeros(2)
        for a, b in LINKS[template.kind]:
            ax.plot([pts[a][0], pts[b][0]], [pts[a][1], pts[b][1]], "-o", color=c, ms=3, lw=1.5)
        ax.plot([], [], color=c, label=f"WT {sol['wt_mm'][i]:.0f} mm")
    last = {k: v[idx[-1]] for k, v in sol["points"].items()}
    for name, xy in last.items():
        ax.annotate(name, xy, textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.annotate("O", (0, 0), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set(aspect="equal", xlabel=names.label("pivot_x_mm"), ylabel=names.label("pivot_y_mm"),
           title=f"{template.name} (paper Fig. 4)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
