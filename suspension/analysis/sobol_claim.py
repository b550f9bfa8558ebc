"""The Sobol block of the docs: what drives a Saltelli study's responses, from its results.

:func:`sobol_table` runs the report's own Sobol analysis (:func:`.sensitivity.sensitivity`,
complete base samples only, 95 % intervals) on every response of a Saltelli
study and keeps one row per (response, factor) with the blocks it used;
:func:`markdown_block` words it for the docs page (the studies page holds the
block of ``eccentric_sobol_10k`` between two ``<!-- sobol_claim -->`` lines),
ranking the factors by their total index. ``suspension claim NAME`` writes the
table to ``claims/NAME.csv`` and the block to the page; a test holds the two equal.
"""
from __future__ import annotations

import pandas as pd

from suspension.core import names
from suspension.analysis.table import AnalysisError
from suspension.analysis.sensitivity import sensitivity

MARKER = "<!-- sobol_claim -->"
COLUMNS = ("response", "factor", "S1", "S1_conf", "ST", "ST_conf", "blocks_used", "blocks_total", "runs")
#: A factor whose total index is below this is named as one that does not drive the response.
DRIVES_ST = 0.05


def sobol_table(runs: pd.DataFrame, design: dict, responses: list[str]) -> pd.DataFrame:
    """Rows ``COLUMNS``, one per (response, factor), factors in the design's order.

    Parameters
    ----------
    runs : DataFrame
        ``runs.parquet`` of a Saltelli study of one suspension.
    design : dict
        The study's resolved ``design`` block (from its manifest).
    responses : list of str
        The metrics to analyse (the study's ``responses``).
    """
    if design.get("method") != "saltelli":
        raise AnalysisError(f"not a Saltelli study (design method {design.get('method', 'full_factorial')!r})")
    if runs["suspension"].nunique() != 1:
        raise AnalysisError("a Sobol block is of one suspension; this study has "
                            + ", ".join(sorted(map(str, runs["suspension"].unique()))))
    frames = []
    for r in responses:
        res = sensitivity(runs, r, "sobol", design=design, by=None, missing="drop")
        (group,) = res.attrs["groups"].values()
        frames.append(res[["factor", "S1", "S1_conf", "ST", "ST_conf"]].assign(
            response=r, blocks_used=int(group["blocks_used"]), blocks_total=int(group["blocks_total"]),
            runs=len(runs)))
    return pd.concat(frames, ignore_index=True)[list(COLUMNS)]


def _pm(value: float, conf: float) -> str:
    return f"{value:.2f} ± {conf:.2g}"


def _factor(f: str) -> str:
    return f"`{f.split('.', 1)[1] if f.count('.') >= 2 else f}`"


def markdown_block(table: pd.DataFrame, study: str) -> str:
    """The docs page's text and table of a :func:`sobol_table` (indices to 2 decimals, half-widths to 2 digits)."""
    first = table.iloc[0]
    lines = [f"Measured on `{study}`: {int(first['runs'])} runs, {int(first['blocks_used'])} of "
             f"{int(first['blocks_total'])} base samples complete (one with a lost run, such as an infeasible "
             "geometry, is dropped), "
             "95 % intervals (± half-width). A factor drives a response when its total index ST "
             f"is {DRIVES_ST:g} or more; S1 is its share alone, ST - S1 its share through interactions.", ""]
    for r, g in table.groupby("response", sort=False):
        g = g.sort_values("ST", ascending=False)
        drive, rest = g[g["ST"] >= DRIVES_ST], g[g["ST"] < DRIVES_ST]
        text = f"- {names.label(r)} (`{r}`): driven by " + (", ".join(
            f"{_factor(f)} (ST {_pm(st, stc)}, S1 {_pm(s1, s1c)})"
            for f, st, stc, s1, s1c in zip(drive["factor"], drive["ST"], drive["ST_conf"], drive["S1"],
                                           drive["S1_conf"])) or "no factor alone")
        if len(rest):
            text += ("; " + ", ".join(map(_factor, rest["factor"])) + f" below {DRIVES_ST:g} (ST at most "
                     f"{rest['ST'].max():.3f}, ± {rest['ST_conf'].max():.2g} at most)")
        lines.append(text + ".")
    lines += ["", "| response | factor | S1 | ST |", "|---|---|---|---|"]
    for _, row in table.iterrows():
        lines.append(f"| `{row['response']}` | {_factor(row['factor'])} | {_pm(row['S1'], row['S1_conf'])} | "
                     f"{_pm(row['ST'], row['ST_conf'])} |")
    return "\n".join(lines) + "\n"
