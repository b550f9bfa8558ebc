"""The report's limits and Pareto front: which rows compete, and the best of those that do.

Directions come from :mod:`suspension.core.names` only. The study's
``analysis: {constraints: ...}`` limits decide which rows may be on the front
or be a best row; the Study section says how many rows each limit removed.
"""
from __future__ import annotations

import pandas as pd

from suspension.core import names
from suspension.analysis import html as h
from suspension.analysis import plots
from suspension.analysis.limits import Limit, apply_limits, parse_limits
from suspension.analysis.pareto import pareto
from suspension.analysis.table import AnalysisError, describe_excluded, split_usable

BY = "suspension"
#: Two responses ranking the runs this alike (|Spearman|) are one question asked twice: a front of
#: the pair is the best few runs, so the default front takes the next response instead.
SAME_ORDER = 0.99


def study_limits(w) -> tuple[list[Limit], list[str]]:
    """The study's limits on columns the table has, and the texts of those it cannot apply."""
    declared = (w.study.get("analysis") or {}).get("constraints") or {}
    limits = parse_limits(declared)
    have = [lim for lim in limits if lim.column in w.runs.columns]
    return have, [lim.text for lim in limits if lim.column not in w.runs.columns]


def limits_note(w, s: list) -> None:
    """One line in the Study section: each limit and the ok rows it removes."""
    try:
        limits, absent = study_limits(w)
    except AnalysisError as err:
        s.append(h.para(f"analysis.constraints: not applied: {err}", "warn"))
        return
    if not limits and not absent:
        return
    used, _ = split_usable(w.runs, [])
    kept, removed, _ = apply_limits(used, limits)
    text = (f"Limits (analysis.constraints): {', '.join(lim.text for lim in limits) or 'none applicable'}; "
            f"{len(kept)} of {len(used)} ok rows meet them"
            + ("; removed: " + ", ".join(f"{k} {v}" for k, v in removed.items()) if removed else "")
            + ". Fronts and best rows use only those rows.")
    s.append(h.para(text, "note"))
    if len(used) and not len(kept):
        s.append(h.para(nothing_meets(used, limits), "warn"))
    if absent:
        s.append(h.para("Not applied (no such column in this table): " + ", ".join(absent), "warn"))


def nothing_meets(used: pd.DataFrame, limits: list[Limit]) -> str:
    """Why a front is empty: every ok row breaks a limit; the value nearest to each limit."""
    closest = []
    for lim in limits:
        values = pd.to_numeric(used[lim.column], errors="coerce").dropna()
        if len(values):
            near = values.min() if lim.op == "<=" else values.max()
            closest.append(f"{lim.column} {near:.4g} (limit {lim.op} {lim.bound:g})")
    return ("No ok row meets the limits, so there is no front and no best row: the design's box holds no "
            "such design. Nearest: " + ", ".join(closest) + ".")


def default_objectives(w) -> tuple[dict, list[str]]:
    """The first two responses with a direction, skipping one that orders the runs as an earlier one does."""
    chosen: list[str] = []
    skipped = []
    used, _ = split_usable(w.runs, [])
    for r in w.responses:
        if names.sense(r) is None:
            continue
        twin = next((c for c in chosen if _same_order(used, c, r)), None)
        if twin is not None:
            skipped.append(f"{names.name(r)} (ranks the runs as {names.name(twin).lower()} does)")
            continue
        chosen.append(r)
        if len(chosen) == 2:
            break
    return {r: names.sense(r) for r in chosen}, skipped


def _same_order(used: pd.DataFrame, a: str, b: str) -> bool:
    pair = used[[a, b]].dropna()
    if len(pair) < 3 or pair[a].nunique() < 2 or pair[b].nunique() < 2:
        return False
    return abs(float(pair[a].rank().corr(pair[b].rank()))) >= SAME_ORDER


def best_rows(front: pd.DataFrame, objectives: dict) -> pd.DataFrame:
    """The front's best row in each objective (the best of every row meeting the limits)."""
    rows = []
    for r, sense in objectives.items():
        i = front[r].idxmin() if sense == "min" else front[r].idxmax()
        rows.append(front.loc[i].to_frame().T.assign(best_in=names.name(r)))
    return pd.concat(rows, ignore_index=True)


def pareto_section(w, objectives: dict | None) -> None:
    """Front of two responses over the rows meeting the study's limits, and the best rows."""
    skipped: list[str] = []
    if not objectives:
        objectives, skipped = default_objectives(w)
    if len(objectives) < 2 or not w.factors:
        return  # without a factor the "front" is one run per suspension
    s = w.page.section("Pareto front")

    def one():
        limits, _ = study_limits(w)
        front = pareto(w.runs, objectives, limits=limits)
        used, _ = split_usable(w.runs, list(objectives))
        competing, _, _ = apply_limits(used, limits)
        w.figure(s, "pareto", plots.pareto_plot, used, front, competing=competing)
        words = {"min": "lower is better", "max": "higher is better"}
        s.append(h.para(", ".join(f"{names.name(k)}: {words[v]}" for k, v in objectives.items()) + "; "
                        + describe_excluded(front.attrs), "note"))
        if limits and not len(competing) and len(used):
            s.append(h.para(nothing_meets(used, limits), "warn"))
        if skipped:
            s.append(h.para("Not on the default front: " + "; ".join(skipped) + ".", "note"))
        cols = ["run_id", "point", BY, *w.factors, *objectives, *(lim.column for lim in limits)]
        if len(front):
            s.append(h.table(front[[c for c in dict.fromkeys(cols) if c in front.columns]]))
            best = best_rows(front, objectives)
            s.append(h.para("Best row in each objective" + (" among the rows meeting the limits" if limits else "")
                            + ":"))
            s.append(h.table(best[[c for c in dict.fromkeys(["best_in", *cols]) if c in best.columns]]))
    w.guarded(s, "Pareto front", one)
