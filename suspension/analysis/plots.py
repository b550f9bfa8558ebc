"""PNG figures of the analysis results (matplotlib, no pyplot state).

Each function takes a result of effects/surface/sensitivity/pareto (or the
tables they read), writes one PNG and returns its path. Figures are built on
:class:`matplotlib.figure.Figure` directly, which renders with Agg without
touching pyplot's global backend, so reports can be made from worker
processes and tests in parallel. Every figure's footer repeats the exclusion
record of its input, so a picture never hides lost runs.
"""
from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .effects import level_label
from .table import describe_excluded

_SIGNAL_LABELS = {"wheel_y_mm": "wheel centre height [mm]", "wheel_ay_ms2": "wheel centre acc. [m/s^2]",
                  "tire_fz_N": "tire normal load [N]", "shock_length_mm": "shock length [mm]"}


def _grid(n: int, width: float = 4.2, height: float = 3.4, max_cols: int = 3):
    cols = min(n, max_cols)
    rows = math.ceil(n / cols)
    # At least 6.4 in wide, so titles and the exclusion footer fit one panel.
    fig = Figure(figsize=(max(width * cols, 6.4), height * rows + 0.6))
    axes = [fig.add_subplot(rows, cols, i + 1) for i in range(n)]
    return fig, axes


def _title(fig: Figure, text: str) -> None:
    """Figure title wrapped to the figure's width (long response names must not be cut)."""
    fig.suptitle(textwrap.fill(text, int(fig.get_figwidth() * 11)), fontsize=10.5)


def _save(fig: Figure, path, footer: str | None = None) -> str:
    lines = 0
    if footer:
        width_chars = int(fig.get_figwidth() * 16)
        footer = textwrap.fill(footer, width_chars)
        lines = footer.count("\n") + 1
        fig.text(0.01, 0.005, footer, fontsize=7, color="0.35", va="bottom")
    fig.tight_layout(rect=(0, 0.11 * lines / fig.get_figheight() + 0.01 if footer else 0, 1, 1))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    return str(path)


def _positions(levels) -> tuple[np.ndarray, list | None]:
    """x positions of levels: numeric as is, categories at 0, 1, ... with tick labels."""
    values = list(levels)
    if all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) for v in values):
        return np.asarray(values, dtype=float), None
    cats = list(dict.fromkeys(map(str, values)))
    return np.array([cats.index(str(v)) for v in values], dtype=float), cats


def _groups(frame: pd.DataFrame, by: str | None):
    return [(None, frame)] if by is None or by not in frame.columns else list(frame.groupby(by, sort=True))


def _colours(frame: pd.DataFrame, by: str | None) -> dict:
    """One fixed colour per group (suspension) across all panels of a figure."""
    keys = [None] if by is None or by not in frame.columns else sorted(frame[by].astype(str).unique())
    return {k: f"C{i % 10}" for i, k in enumerate(keys)}


def main_effects_plot(effects: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """One panel per factor: mean response per level, one line per ``by`` group."""
    response = effects.attrs.get("response", "response")
    factors = list(dict.fromkeys(effects["factor"]))
    fig, axes = _grid(max(len(factors), 1))
    colour = _colours(effects, by)
    for ax, f in zip(axes, factors):
        sub = effects[effects["factor"] == f]
        cats = None
        for key, g in _groups(sub, by):
            x, cats = _positions(g["level"])
            # No std bars: the spread at a level is mostly the other factors' effects.
            ax.plot(x, g["mean"], marker="o", color=colour[None if key is None else str(key)],
                    label=None if key is None else str(key))
        if cats:
            ax.set_xticks(range(len(cats)), cats)
        ax.set(xlabel=f + (" (binned)" if f in effects.attrs.get("binned", []) else ""), ylabel=response)
        ax.grid(True, alpha=0.3)
        if by in sub.columns:
            ax.legend(fontsize=8)
    _title(fig, f"Main effects on {response} (mean per level)")
    return _save(fig, path, describe_excluded(effects.attrs))


def interaction_plot(inter: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """One panel per factor pair (and group): response against level_a, a line per level_b."""
    response = inter.attrs.get("response", "response")
    panels = [(a, b, key, g) for (a, b), pair in inter.groupby(["factor_a", "factor_b"], sort=False)
              for key, g in _groups(pair, by)]
    fig, axes = _grid(max(len(panels), 1))
    for ax, (a, b, key, g) in zip(axes, panels):
        for lb, line in g.groupby("level_b", sort=True):
            x, cats = _positions(line["level_a"])
            ax.plot(x, line["mean"], marker="o", label=f"{b} = {level_label(lb)}")
            if cats:
                ax.set_xticks(range(len(cats)), cats)
        ax.set(xlabel=a, ylabel=response, title=None if key is None else str(key))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    _title(fig, f"Interactions on {response} (parallel lines: no interaction)")
    return _save(fig, path, describe_excluded(inter.attrs))


def surface_contour(surface, x: str, y: str, path, data: pd.DataFrame | None = None, n: int = 60) -> str:
    """Contour of a fitted surface over two numeric factors, the others at their centre.

    A categorical factor not plotted is held at its first (sorted) level;
    ``data`` (the usable rows) is scattered on top.
    """
    cx, cy = surface.coding[x], surface.coding[y]
    if cx[0] != "numeric" or cy[0] != "numeric":
        raise ValueError("surface_contour: both axes must be numeric factors")
    gx = np.linspace(cx[1] - cx[2], cx[1] + cx[2], n)
    gy = np.linspace(cy[1] - cy[2], cy[1] + cy[2], n)
    mx, my = np.meshgrid(gx, gy)
    grid = pd.DataFrame({x: mx.ravel(), y: my.ravel()})
    held = []
    for f, code in surface.coding.items():
        if f not in (x, y):
            grid[f] = code[1] if code[0] == "numeric" else code[1][0]
            held.append(f"{f} = {level_label(grid[f].iloc[0])}")
    z = surface.predict(grid).reshape(mx.shape)
    fig = Figure(figsize=(6.4, 5.2))
    ax = fig.add_subplot(1, 1, 1)
    cs = ax.contourf(mx, my, z, levels=14, cmap="viridis")
    ax.contour(mx, my, z, levels=14, colors="k", linewidths=0.4, alpha=0.5)
    fig.colorbar(cs, ax=ax, label=surface.response)
    if data is not None and {x, y} <= set(data.columns):
        ax.scatter(data[x], data[y], s=24, c="w", edgecolors="k", linewidths=0.8, label="runs",
                   clip_on=False, zorder=3)
        ax.legend(fontsize=8, loc="upper right")
    ax.set(xlabel=x, ylabel=y, title=f"{surface.response}, order {surface.order}: "
           f"R² {surface.r2:.3f}, Q² {surface.q2:.3f}")
    footer = describe_excluded(surface.attrs) + ("; held: " + ", ".join(held) if held else "")
    return _save(fig, path, footer)


def sensitivity_plot(sens: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """Bars of S1 and ST (Sobol) or mu* and sigma (Morris) with confidence intervals."""
    sobol = "S1" in sens.columns
    pairs = ([("S1", "S1_conf"), ("ST", "ST_conf")] if sobol
             else [("mu_star", "mu_star_conf"), ("sigma", None)])
    groups = _groups(sens, by)
    fig, axes = _grid(len(groups), width=max(4.5, 1.1 * sens["factor"].nunique() + 2), max_cols=2)
    for ax, (key, g) in zip(axes, groups):
        pos = np.arange(len(g))
        for k, (col, conf) in enumerate(pairs):
            ax.bar(pos + (k - 0.5) * 0.38, g[col], width=0.38, label=col,
                   yerr=None if conf is None else g[conf], capsize=3)
        ax.set_xticks(pos, [f.split(".", 1)[-1] for f in g["factor"]], rotation=20, ha="right")
        ax.set(title=None if key is None else str(key), ylabel="index" if sobol else "elementary effect")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    name = "Sobol indices" if sobol else "Morris screening"
    note = "" if sens.attrs.get("complete", True) else " (INCOMPLETE design: lost blocks dropped)"
    _title(fig, f"{name} of {sens.attrs.get('response', '')}{note}")
    return _save(fig, path, describe_excluded(sens.attrs))


def pareto_plot(used: pd.DataFrame, front: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """Scatter of the first two objectives, the front marked and joined."""
    (a, sa), (b, sb) = list(front.attrs["objectives"].items())[:2]
    fig = Figure(figsize=(6.4, 5.0))
    ax = fig.add_subplot(1, 1, 1)
    colour = _colours(used, by)
    for key, g in _groups(used, by):
        ax.scatter(g[a], g[b], s=14, alpha=0.6, color=colour[None if key is None else str(key)],
                   label=f"runs{'' if key is None else f' ({key})'}")
    line = front.sort_values(a)
    ax.plot(line[a], line[b], "k-", lw=1, alpha=0.7)
    ax.scatter(front[a], front[b], s=60, facecolors="none", edgecolors="r", linewidths=1.5,
               label=f"Pareto front ({len(front)})")
    ax.set(xlabel=f"{a} ({sa})", ylabel=f"{b} ({sb})", title="Pareto front")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path, describe_excluded(front.attrs))


def curves_plot(ceff: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """Mean curve per factor level against WT, one panel per ``by`` group (WL/WT per level)."""
    groups = _groups(ceff, by)
    fig, axes = _grid(len(groups), width=5.0, max_cols=2)
    for ax, (key, g) in zip(axes, groups):
        for level, line in g.groupby("level", sort=True):
            ax.plot(line["wt_mm"], line["mean"], label=level_label(level))
        ax.set(xlabel="wheel travel WT [mm]", ylabel=ceff.attrs.get("quantity", ""),
               title=None if key is None else str(key))
        ax.grid(True, alpha=0.3)
        ax.legend(title=ceff.attrs.get("factor"), fontsize=7, title_fontsize=7)
    _title(fig, f"{ceff.attrs.get('quantity')} per level of {ceff.attrs.get('factor')}")
    attrs = dict(ceff.attrs)
    return _save(fig, path, describe_excluded(attrs))


def timeseries_plot(ts: pd.DataFrame, runs: dict, path,
                    signals=("wheel_y_mm", "wheel_ay_ms2")) -> str:
    """Paper Fig. 10/11: chosen signals over time, one line per run.

    ``runs`` maps run_id -> legend label (e.g. the suspension name).
    """
    fig, axes = _grid(len(signals), width=6.0, max_cols=1)
    for ax, sig in zip(axes, signals):
        for run_id, label in runs.items():
            line = ts[(ts["run_id"] == run_id) & (ts["signal"] == sig)].sort_values("t_s")
            ax.plot(line["t_s"], line["value"], label=label)
        ax.set(xlabel="time [s]", ylabel=_SIGNAL_LABELS.get(sig, sig))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    _title(fig, "Fig. 10/11: " + " and ".join(signals))
    return _save(fig, path)
