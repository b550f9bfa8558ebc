"""Drawing a suspension's linkage: which points are joined, and the mechanism at chosen WT.

Shared by the static drawing (paper Fig. 3-4 style: full extension, sag, full
bump) and the animation of a multibody run, so both draw the same links the
kinetostatics solves. Coordinates are the frame's: x forward, y up, origin at
the swing-arm pivot O, mm.
"""
from __future__ import annotations

from typing import Any

import matplotlib
from suspension.core.out_files import write_figure

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from suspension import kinetostatics  # noqa: E402
from suspension.core.names import label  # noqa: E402

#: Links of each mechanism as pairs of point names, and what each link is. The
#: eccentric's damper: the lower body C-H carries D, the upper body slides in
#: it at H and ends at G (eye to eye C-G is the shock length).
LINKS = {
    "reference": {("O", "B"): "swing arm", ("O", "C"): "swing arm", ("C", "A"): "shock"},
    "eccentric": {("O", "B"): "swing arm", ("O", "C"): "swing arm", ("C", "H"): "shock",
                  ("H", "G"): "shock slider", ("D", "E"): "rod", ("E", "F"): "eccentric",
                  ("F", "G"): "eccentric"},
}
_STYLE = {"swing arm": dict(lw=5.0, color="0.35"), "shock": dict(lw=7.0, color="tab:red", alpha=0.75),
          "shock slider": dict(lw=3.0, color="tab:red"), "rod": dict(lw=2.5, color="tab:blue"),
          "eccentric": dict(lw=3.5, color="tab:green")}


def points_at(params: dict, wt_mm) -> dict[str, np.ndarray]:
    """Every mechanism point at each WT [mm], pivot O included: ``{name: (n, 2) mm}``."""
    sol = kinetostatics.positions(params, wt_mm)
    pts = {k: np.array(v, dtype=float) for k, v in sol["points"].items()}
    pts["O"] = np.zeros_like(pts["B"])
    return pts


def frame_points(pts: dict[str, np.ndarray], tol_mm: float = 1e-6) -> list[str]:
    """Names of the points that do not move over the given positions: the frame's joints."""
    return sorted(k for k, v in pts.items() if v.shape[0] > 1 and np.ptp(v, axis=0).max() < tol_mm)


class LinkageArtist:
    """Matplotlib lines for one mechanism, updated in place (cheap enough for an animation)."""

    def __init__(self, ax, kind: str, *, alpha: float = 1.0, labels: bool = True, linestyle: str = "-"):
        self.kind = kind
        self.lines = {}
        for link, role in LINKS[kind].items():
            style: dict[str, Any] = dict(_STYLE[role])
            style["alpha"] = style.get("alpha", 1.0) * alpha
            (self.lines[link],) = ax.plot([], [], ls=linestyle, solid_capstyle="round", zorder=3, **style)
        (self.joints,) = ax.plot([], [], "o", ms=4.5, mfc="white", mec="black", zorder=4, alpha=alpha)
        self.names = [ax.annotate(n, (0, 0), textcoords="offset points", xytext=(5, 4), fontsize=8, zorder=5)
                      for n in self._names()] if labels else []

    def _names(self):
        return sorted({n for link in LINKS[self.kind] for n in link})

    def update(self, pts: dict[str, np.ndarray]) -> list:
        """Move the lines to ``pts`` (``{name: (2,) mm}``); returns the changed artists."""
        for (a, b), line in self.lines.items():
            line.set_data([pts[a][0], pts[b][0]], [pts[a][1], pts[b][1]])
        names = self._names()
        self.joints.set_data([pts[n][0] for n in names], [pts[n][1] for n in names])
        for text, n in zip(self.names, names):
            text.xy = (pts[n][0], pts[n][1])
        return [*self.lines.values(), self.joints, *self.names]


def colour_key(ax, kind: str) -> list:
    """Legend handles of the link colours of ``kind``: each role once, with the links it draws."""
    joined: dict[str, list[str]] = {}
    for (a, b), role in LINKS[kind].items():
        joined.setdefault(role, []).append(f"{a}{b}")
    handles = []
    for role, links in joined.items():
        style = {k: v for k, v in _STYLE[role].items() if k != "lw"}
        (h,) = ax.plot([], [], lw=3.0, label=f"{role} ({', '.join(links)})", **style)
        handles.append(h)
    (frame,) = ax.plot([], [], marker="^", ms=9, ls="none", color="0.6", label="frame joint")
    return [*handles, frame]


def _ground_marks(ax, pts, names):
    for n in names:
        x, y = pts[n][0]
        ax.plot([x], [y], marker="^", ms=13, color="0.6", zorder=2)
        ax.plot([x - 14, x + 14], [y - 9, y - 9], color="0.4", lw=1.5, zorder=2)


def mechanism_figure(templates, path: str, *, radius_mm: dict[str, float] | None = None) -> None:
    """Each suspension at full extension, static sag and full bump (paper Fig. 3-4 style).

    One column per suspension: the whole swing arm with the wheel on top, and
    below it a close-up of the shock and its links, where the eccentric's
    motion is a few centimetres.

    Parameters
    ----------
    templates : list of Template
        Loaded suspension templates (``config.templates.load_suspension``).
    path : str
        PNG to write.
    radius_mm : dict, optional
        Unloaded tire radius per template name [mm]; the wheel is drawn as that circle.
    """
    fig, axes = plt.subplots(2, len(templates), figsize=(6.4 * len(templates), 10.5), squeeze=False,
                             gridspec_kw={"height_ratios": [1.0, 1.1]})
    for col, t in enumerate(templates):
        p = t.params
        sag = kinetostatics.sag_mm(p)
        travel = p["travel.wheel_travel_mm"]
        wts = [0.0, sag if np.isfinite(sag) else 0.5 * travel, travel]
        names = ["full extension", "static sag", "full bump"]
        pts = points_at(p, wts)
        close = [n for n in pts if n not in ("O", "B")]
        for row, ax in enumerate(axes[:, col]):
            _ground_marks(ax, pts, frame_points(pts))
            for i, (what, ls, alpha) in enumerate(zip(names, (":", "-", "--"), (0.5, 1.0, 0.5))):
                art = LinkageArtist(ax, t.kind, alpha=alpha, labels=i == 1, linestyle=ls)
                art.update({k: v[i] for k, v in pts.items()})
                r = (radius_mm or {}).get(t.name)
                if r and row == 0:
                    ax.add_patch(plt.Circle(pts["B"][i], r, fill=False, ls=ls, lw=1.0, alpha=0.6 * alpha,
                                            color="0.2"))
                ax.plot([], [], color="black", ls=ls, alpha=alpha, label=f"{what}, WT {wts[i]:.0f} mm")
            ax.set(aspect="equal", xlabel=label("pivot_x_mm"),
                   ylabel=label("pivot_y_mm"))
            ax.grid(True, alpha=0.3)
        xy = np.concatenate([pts[n] for n in close])
        lo, hi = xy.min(axis=0) - 30.0, xy.max(axis=0) + 30.0
        axes[1, col].set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), title=f"{t.name}: shock and links, close-up")
        axes[0, col].set_title(f"{t.name}: linkage over the travel")
        axes[0, col].legend(fontsize=8, loc="upper right")
        axes[1, col].legend(handles=colour_key(axes[1, col], t.kind), fontsize=8, loc="upper left",
                            bbox_to_anchor=(1.03, 1.0), borderaxespad=0.0, title="links", title_fontsize=8)
    fig.tight_layout()
    write_figure(fig, path, 100)
    plt.close(fig)
