"""Paper Fig. 6 (WL/WT comparison) and Fig. 4 (mechanism over the travel) in one PNG."""
from __future__ import annotations

import matplotlib
from ..out_files import write_figure

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .mechanism import LINKS  # noqa: E402


def curves_figure(templates, sols, path: str, n_positions: int = 5) -> None:
    """Wheel load and lever ratio against WT, and each mechanism at several WT."""
    fig, axes = plt.subplots(1, 2 + len(templates), figsize=(5.2 * (2 + len(templates)), 4.8))
    ax_wl, ax_lr = axes[0], axes[1]
    for t, sol in zip(templates, sols):
        ax_wl.plot(sol["wt_mm"], sol["wheel_load_N"], label=t.name)
        ax_lr.plot(sol["wt_mm"], sol["lever_ratio"], label=t.name)
    ax_wl.set(xlabel="wheel travel WT [mm]", ylabel="wheel load WL [N]", title="WL/WT (paper Fig. 6)")
    ax_lr.set(xlabel="wheel travel WT [mm]", ylabel="lever ratio dWO/dl [-]", title="lever ratio")
    for ax in (ax_wl, ax_lr):
        ax.grid(True, alpha=0.3)
        ax.legend()
    for ax, t, sol in zip(axes[2:], templates, sols):
        _mechanism(ax, t, sol, n_positions)
    fig.tight_layout()
    write_figure(fig, path, 110)
    plt.close(fig)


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
    ax.set(aspect="equal", xlabel="x [mm]", ylabel="y [mm]", title=f"{template.name} (paper Fig. 4)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
