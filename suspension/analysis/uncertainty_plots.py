"""Figures of a tolerance study: ECDFs with the limits, and the inputs' contributions to the spread.

Built on :class:`matplotlib.figure.Figure` like :mod:`.plots` (no pyplot
state); labels and units from :mod:`suspension.core.names`.
"""
from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suspension.core import names
from suspension.analysis.table import OK
from suspension.analysis.uncertainty import SAMPLE

#: Lines per ECDF panel before the rest are left out (a legend of more is unreadable).
MAX_LINES = 8


def input_label(column: str) -> str:
    """A factor column for people: ``uncertainty.X`` is the tolerance (width) on X."""
    if column.startswith("uncertainty."):
        key = column[len("uncertainty."):]
        unit = names.unit(key)
        return f"tolerance on {names.name(key)}" + (f" [{unit}]" if unit else "")
    return names.label(column)


def ecdf_plot(runs: pd.DataFrame, responses: list, limits: list, labels: dict, path) -> str:
    """One panel per response: the ECDF of the ok draws per group, the nominal value (o) and the limit.

    ``labels``: ``{(point, suspension): legend text}``, in the order drawn.
    The side of the limit a draw breaks is shaded.
    """
    n = len(responses)
    cols = min(n, 2)
    rows = math.ceil(n / cols)
    fig = Figure(figsize=(6.2 * cols, 4.2 * rows + 0.4))
    colours = [f"C{i}" for i in range(10)]
    for i, r in enumerate(responses):
        ax = fig.add_subplot(rows, cols, i + 1)
        for j, ((point, susp), text) in enumerate(list(labels.items())[:MAX_LINES]):
            g = runs[(runs["point"] == point) & (runs["suspension"] == susp)]
            v = pd.to_numeric(g.loc[(g[SAMPLE] >= 0) & (g["status"] == OK), r], errors="coerce").dropna()
            if v.empty:
                continue
            x = np.sort(v.to_numpy(float))
            ax.step(x, np.arange(1, x.size + 1) / x.size, where="post", color=colours[j % 10], lw=1.3,
                    label=text)
            nominal = pd.to_numeric(g.loc[g[SAMPLE] < 0, r], errors="coerce").dropna()
            if len(nominal):  # on its own curve: the share of the draws at or below the nominal value
                x0 = float(nominal.iloc[0])
                ax.plot([x0], [float((x <= x0).mean())], "o", color=colours[j % 10], ms=5, mfc="white")
        for lim in (x for x in limits if x.response == r):
            ax.axvline(lim.bound, color="crimson", lw=1.2, ls="--")
            lo, hi = ax.get_xlim()
            ax.axvspan(lim.bound, max(hi, lim.bound), color="crimson", alpha=0.07) if lim.op == "<=" else \
                ax.axvspan(min(lo, lim.bound), lim.bound, color="crimson", alpha=0.07)
            ax.set_xlim(lo, hi)
            ax.text(lim.bound, 0.96, f" limit {lim.op} {lim.bound:g}", color="crimson", fontsize=7, va="top")
        ax.set_xlabel(names.label(r), fontsize=8)
        ax.set_ylabel(names.label("ecdf_share"), fontsize=8)
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=7)
        if i == 0:
            ax.legend(fontsize=7, loc="lower right")
    shown = min(len(labels), MAX_LINES)
    more = f" (first {shown} of {len(labels)} groups)" if len(labels) > shown else ""
    import textwrap

    # wrapped to the figure's width (about 11 characters an inch at this size), never clipped
    fig.suptitle(textwrap.fill("Scatter of each response over the draws" + more + "; o: the nominal design; "
                               "shaded: beyond the limit", int(11 * 6.2 * cols)), fontsize=10)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    return str(path)


def contributions_plot(contrib: dict, labels: dict, path) -> str:
    """First-order indices ± their intervals: one panel per response, bars per group.

    ``contrib``: ``{response: tolerance_contributions(...)}``.
    """
    n = len(contrib)
    bars = max(len(set(c["input"])) * min(MAX_LINES, c.groupby(["point", "suspension"]).ngroups)
               for c in contrib.values())
    fig = Figure(figsize=(6.4 * min(n, 2), (1.6 + 0.16 * bars + 0.18 * min(len(labels), MAX_LINES))
                          * math.ceil(n / 2)))
    for i, (r, c) in enumerate(contrib.items()):
        ax = fig.add_subplot(math.ceil(n / 2), min(n, 2), i + 1)
        inputs = list(dict.fromkeys(c["input"]))
        groups = [k for k in labels if ((c["point"] == k[0]) & (c["suspension"] == k[1])).any()][:MAX_LINES]
        height = 0.8 / max(1, len(groups))
        for j, key in enumerate(groups):
            g = c[(c["point"] == key[0]) & (c["suspension"] == key[1])].set_index("input")
            y = np.arange(len(inputs)) + (j - (len(groups) - 1) / 2) * height
            g = g.reindex(inputs)
            s1 = g["s1"].to_numpy(float)
            err = np.clip(np.vstack([s1 - g["s1_low"].to_numpy(float), g["s1_high"].to_numpy(float) - s1]), 0, None)
            ax.barh(y, s1, height=height * 0.9, xerr=err, capsize=2, color=f"C{j % 10}", label=labels[key])
        ax.axvline(0, color="0.3", lw=0.8)
        ax.set_xlim(-0.1, 1.0)  # an index without effect scatters around 0, either side
        ax.set_yticks(np.arange(len(inputs)))
        ax.set_yticklabels([textwrap.fill(input_label(x), 28) for x in inputs], fontsize=7)
        ax.invert_yaxis()
        ax.set_xlabel(names.label("first_order_index"), fontsize=8)
        ax.set_title(names.name(r), fontsize=9)
        ax.grid(alpha=0.3, axis="x")
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.12 - 0.3 / max(1, len(inputs))),
                  ncol=1, frameon=False)
    fig.suptitle("Which tolerance drives the spread (bars: 95 % intervals)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return str(path)
