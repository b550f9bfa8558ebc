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

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from suspension.core import names
from suspension.analysis.effects import level_label
from suspension.analysis.table import describe_excluded
from suspension.core.out_files import write_figure

#: A legend longer than this covers the plot: levels of a numeric factor get a colour bar instead.
MAX_LEGEND = 10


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


def _in_text(column: str) -> str:
    """A display name inside a sentence: first letter lowered, acronyms (RMS, ISO) and Wk kept."""
    text = names.name(column)
    return text if text[:2].isupper() else text[:1].lower() + text[1:]


def _save(fig: Figure, path, footer: str | None = None) -> str:
    lines = 0
    if footer:
        width_chars = int(fig.get_figwidth() * 16)
        footer = textwrap.fill(footer, width_chars)
        lines = footer.count("\n") + 1
        fig.text(0.01, 0.005, footer, fontsize=7, color="0.35", va="bottom")
    fig.tight_layout(rect=(0, 0.11 * lines / fig.get_figheight() + 0.01 if footer else 0, 1, 1))
    write_figure(fig, path, 90)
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
    """The fixed colour of each group (suspension), the same in every figure of every report."""
    keys = [None] if by is None or by not in frame.columns else sorted(frame[by].astype(str).unique())
    return {k: "C0" if k is None else names.colour(k) for k in keys}


def _level_colours(fig: Figure, ax, levels, factor: str):
    """Colour per level: a colour bar for numeric levels, else a legend (see :data:`MAX_LEGEND`).

    Returns (level -> colour, whether the caller should draw a legend).
    """
    levels = list(levels)
    numeric = all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)
                  for v in levels)
    if numeric and len(levels) > 1:
        import matplotlib as mpl

        lo, hi = float(min(levels)), float(max(levels))
        norm = mpl.colors.Normalize(lo, hi if hi > lo else lo + 1.0)
        cmap = mpl.colormaps["viridis"]
        fig.colorbar(mpl.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label=names.label(factor))
        return {v: cmap(norm(float(v))) for v in levels}, False
    return {v: f"C{i % 10}" for i, v in enumerate(levels)}, len(levels) <= MAX_LEGEND


def _flat(values, scale: float) -> bool:
    """True when ``values`` do not move beyond round-off of ``scale``."""
    v = np.asarray(values, dtype=float)
    return bool(np.all(np.isnan(v))) or float(np.nanmax(v) - np.nanmin(v)) <= 1e-9 * max(scale, 1e-300)


def _effect_panels(effects: pd.DataFrame, by: str | None) -> tuple[list[str], dict, list[str]]:
    """Factors to draw, ``{factor: [factors whose means are the same]}``, and factors with no effect."""
    scale = float(np.nanmax(np.abs(effects["mean"].to_numpy(dtype=float)))) if len(effects) else 1.0
    keys = [by] if by in effects.columns else []
    signature: dict[str, tuple] = {}
    draw: list[str] = []
    same: dict[str, list[str]] = {}
    flat: list[str] = []
    for f in dict.fromkeys(effects["factor"]):
        sub = effects[effects["factor"] == f]
        if all(_flat(g["mean"], scale) for _, g in (sub.groupby(keys) if keys else [(None, sub)])):
            flat.append(f)
            continue
        sig = tuple((str(k), tuple(np.round(g["mean"].to_numpy(dtype=float) / scale, 9)))
                    for k, g in (sub.groupby(keys) if keys else [(None, sub)]))
        twin = next((d for d, s_ in signature.items() if s_ == sig), None)
        if twin is not None:
            same.setdefault(twin, []).append(f)
            continue
        signature[f] = sig
        draw.append(f)
    return draw, same, flat


def main_effects_plot(effects: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """One panel per factor: adjusted (least-squares) mean per level, one line per ``by`` group.

    A factor whose means do not move is not drawn but named in the footer ("no
    effect"); factors whose means are the same line (two rates that move
    together) share one panel, titled with the others.
    """
    response = effects.attrs.get("response", "response")
    factors, same, flat = _effect_panels(effects, by)
    if not factors and flat:   # nothing moves: one flat panel shows it better than an empty figure
        factors, flat = flat[:1], flat[1:]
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
        else:
            ax.xaxis.set_major_locator(MaxNLocator(5))  # bin centres are long numbers: keep ticks apart
        ax.set(xlabel=names.label(f), ylabel=names.label(response))
        notes = (["binned into ranges"] if f in effects.attrs.get("binned", []) else []) + \
            [f"the same as {names.name(g)}" for g in same.get(f, [])]
        if notes:
            ax.set_title(textwrap.fill("; ".join(notes), 48), fontsize=8)
        ax.grid(True, alpha=0.3)
        if by in sub.columns and sub[by].nunique() <= MAX_LEGEND:
            ax.legend(fontsize=8)
    _title(fig, f"Main effects on {_in_text(response)} (least-squares mean per level)")
    footer = describe_excluded(effects.attrs)
    if flat:
        footer = f"no effect on {_in_text(response)}: {', '.join(names.name(f) for f in flat)}; " + footer
    return _save(fig, path, footer)


def _merged_lines(g: pd.DataFrame, scale: float) -> list[tuple[list, pd.DataFrame]]:
    """Lines of ``level_b`` with their levels; lines on top of each other are one, with every level."""
    out: list[tuple[list, pd.DataFrame]] = []
    for lb, line in g.groupby("level_b", sort=True):
        y = line["mean"].to_numpy(dtype=float)
        for levels, kept in out:
            other = kept["mean"].to_numpy(dtype=float)
            if len(other) == len(y) and np.allclose(other, y, rtol=0, atol=1e-9 * max(scale, 1e-300)) \
                    and list(kept["level_a"]) == list(line["level_a"]):
                levels.append(lb)
                break
        else:
            out.append(([lb], line))
    return out


def interaction_plot(inter: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """One panel per factor pair (and group): response against level_a, a line per level_b.

    Lines that coincide (a factor that changes nothing at any level of the
    other) are drawn once, labelled with every level they stand for.
    """
    response = inter.attrs.get("response", "response")
    panels = [(a, b, key, g) for (a, b), pair in inter.groupby(["factor_a", "factor_b"], sort=False)
              for key, g in _groups(pair, by)]
    scale = float(np.nanmax(np.abs(inter["mean"].to_numpy(dtype=float)))) if len(inter) else 1.0
    fig, axes = _grid(max(len(panels), 1))
    for ax, (a, b, key, g) in zip(axes, panels):
        lines = _merged_lines(g, scale)
        merged = any(len(levels) > 1 for levels, _ in lines)
        colour, legend = _level_colours(fig, ax, sorted(g["level_b"].unique()), b)
        for levels, line in lines:
            x, cats = _positions(line["level_a"])
            text = ", ".join(level_label(v) for v in levels)
            ax.plot(x, line["mean"], marker="o", color="0.3" if len(levels) > 1 else colour[levels[0]],
                    label=f"{names.name(b)} = {text}")
            if cats:
                ax.set_xticks(range(len(cats)), cats)
        ax.set(xlabel=names.label(a), ylabel=names.label(response), title=None if key is None else str(key))
        ax.grid(True, alpha=0.3)
        if legend or merged:
            ax.legend(fontsize=7)
    _title(fig, f"Interactions on {_in_text(response)} (least-squares cell means; "
                "parallel lines: no interaction)")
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
    fig.colorbar(cs, ax=ax, label=names.label(surface.response))
    if data is not None and {x, y} <= set(data.columns):
        ax.scatter(data[x], data[y], s=24, c="w", edgecolors="k", linewidths=0.8, label="runs",
                   clip_on=False, zorder=3)
        ax.legend(fontsize=8, loc="upper right")
    ax.set(xlabel=names.label(x), ylabel=names.label(y), title=f"{names.name(surface.response)}, order "
           f"{surface.order}: R² {surface.r2:.3f}, Q² {surface.q2:.3f}")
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
        ax.set_xticks(pos, [names.name(f) for f in g["factor"]], rotation=20, ha="right")
        ax.set(title=None if key is None else str(key), xlabel=names.label("factor"),
               ylabel=names.label("sobol_index" if sobol else "morris_effect"))
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    name = "Sobol indices" if sobol else "Morris screening"
    note = "" if sens.attrs.get("complete", True) else " (INCOMPLETE design: lost blocks dropped)"
    response = _in_text(sens.attrs.get("response", ""))
    _title(fig, f"{name} of {response}{note}" + (" (bars: 95 % confidence intervals)" if sobol else ""))
    return _save(fig, path, describe_excluded(sens.attrs))


def pareto_plot(used: pd.DataFrame, front: pd.DataFrame, path, by: str | None = "suspension",
                competing: pd.DataFrame | None = None) -> str:
    """Scatter of the first two objectives, the front marked and joined.

    ``competing``: the rows meeting the study's limits (default all of ``used``);
    the others are drawn as grey crosses, "breaks a limit".
    """
    (a, sa), (b, sb) = list(front.attrs["objectives"].items())[:2]
    fig = Figure(figsize=(6.4, 5.0))
    ax = fig.add_subplot(1, 1, 1)
    colour = _colours(used, by)
    if competing is not None and len(competing) < len(used):
        out = used.loc[used.index.difference(competing.index)]
        ax.scatter(out[a], out[b], s=16, marker="x", color="0.6", label=f"breaks a limit ({len(out)})")
        used = competing
    for key, g in _groups(used, by):
        ax.scatter(g[a], g[b], s=14, alpha=0.6, color=colour[None if key is None else str(key)],
                   label=f"runs{'' if key is None else f' ({key})'}")
    line = front.sort_values(a)
    ax.plot(line[a], line[b], "k-", lw=1, alpha=0.7)
    ax.scatter(front[a], front[b], s=60, facecolors="none", edgecolors="r", linewidths=1.5,
               label=f"Pareto front ({len(front)})")
    word = {"min": "lower", "max": "higher"}
    ax.set(xlabel=names.label(a), ylabel=names.label(b))
    ax.set_title(textwrap.fill(f"Pareto front: {word.get(sa, sa)} {_in_text(a)}, "
                               f"{word.get(sb, sb)} {_in_text(b)}", 60), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path, describe_excluded(front.attrs))


def curves_plot(ceff: pd.DataFrame, path, by: str | None = "suspension") -> str:
    """Mean curve per factor level against WT, one panel per ``by`` group (WL/WT per level)."""
    factor, quantity = ceff.attrs.get("factor", ""), ceff.attrs.get("quantity", "")
    # Curves by suspension: one panel, each suspension in its own colour.
    groups = [(None, ceff)] if factor == by else _groups(ceff, by)
    fig, axes = _grid(len(groups), width=5.0, max_cols=2)
    for ax, (key, g) in zip(axes, groups):
        levels = sorted(g["level"].unique(), key=lambda v: (str(type(v)), v))
        if factor == by:
            colour, legend = {v: names.colour(v) for v in levels}, len(levels) <= MAX_LEGEND
        else:
            colour, legend = _level_colours(fig, ax, levels, factor)
        for level, line in g.groupby("level", sort=True):
            ax.plot(line["wt_mm"], line["mean"], color=colour[level], label=level_label(level))
        ax.set(xlabel=names.label("wt_mm"), ylabel=names.label(quantity),
               title=None if key is None else str(key))
        ax.grid(True, alpha=0.3)
        if legend:
            ax.legend(title=names.name(factor), fontsize=7, title_fontsize=7)
    _title(fig, f"{names.name(quantity)} by {names.name(factor)}")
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
            ax.plot(line["t_s"], line["value"], label=label, color=names.colour(str(label).split(" ")[0]))
        ax.set(xlabel=names.label("t_s"), ylabel=names.label(sig))
        ax.grid(True, alpha=0.3)
        if len(runs) <= MAX_LEGEND:
            ax.legend(fontsize=8)
    _title(fig, "Fig. 10/11: " + " and ".join(_in_text(s_) for s_ in signals))
    return _save(fig, path)
