"""The suspensions side by side: every metric per design point, absolute and Δ %.

Δ % is :func:`suspension.core.delta.delta_pct` against the reference suspension's
row at the same point. Whether a difference favours a suspension follows the
metric's direction in :mod:`suspension.core.names`; a difference smaller than the
metric's accuracy (the solver's step-convergence error) is "≈", not a win.
"""
from __future__ import annotations

from typing import Any, Iterable, Mapping

import math
from numbers import Real

import numpy as np
import pandas as pd

from suspension.core import names
from suspension.core.delta import delta_pct
from suspension.analysis.columns import factor_columns, response_columns, varying
from suspension.analysis.table import OK, AnalysisError, mask_foreign_factors

BY = "suspension"
SAME, BETTER, WORSE = "≈", "better", "worse"
#: Shown for the reference itself and where no direction or no value allows a verdict.
NO_VERDICT = ""


def reference_name(runs: pd.DataFrame, preferred: str | None = None) -> str:
    """The suspension others are compared with: ``preferred``, else ``reference``, else the first."""
    present = list(dict.fromkeys(runs[BY].astype(str)))
    if preferred is not None:
        if preferred not in present:
            raise AnalysisError(f"--reference {preferred}: not a suspension of this study "
                                f"({', '.join(present)})")
        return preferred
    return "reference" if "reference" in present else present[0]


def compared_metrics(runs: pd.DataFrame) -> list[str]:
    """Metrics with a value in some ok row, in the display table's order."""
    ok = runs[runs["status"].astype(str) == OK]
    have = [c for c in response_columns(runs) if ok[c].notna().any()]
    known = [c for c in names.RESULTS if c in have]
    return known + [c for c in have if c not in known]


def verdict(metric: str, value: float, ref: float) -> str:
    """``≈`` within accuracy, else better/worse by the metric's direction ('' without one)."""
    if not (math.isfinite(value) and math.isfinite(ref)):
        return NO_VERDICT
    acc = names.accuracy(metric, ref)
    if value == ref or (acc is not None and abs(value - ref) < acc):
        return SAME
    direction = names.better(metric)
    if direction is None or value == ref:
        return NO_VERDICT
    lower = value < ref
    return BETTER if lower == (direction == "lower") else WORSE


def compare(runs: pd.DataFrame, metrics: Iterable[str] | None = None, *, reference: str | None = None) -> pd.DataFrame:
    """Long table: one row per (point, metric, suspension other than the reference).

    Parameters
    ----------
    runs : DataFrame
        A study's result table (two or more suspensions).
    metrics : list of str, optional
        Default :func:`compared_metrics`.
    reference : str, optional
        Default :func:`reference_name`.

    Returns
    -------
    DataFrame
        ``point, <varying factors>, metric, suspension, value, reference_value,
        delta_pct, verdict``; ``attrs["reference"]``, ``attrs["factors"]``,
        ``attrs["excluded"]`` (points without an ok row of both).
    """
    if BY not in runs.columns or runs[BY].nunique() < 2:
        raise AnalysisError("compare: the study has one suspension; nothing to compare")
    ref = reference_name(runs, reference)
    metrics = list(metrics) if metrics else compared_metrics(runs)
    runs = mask_foreign_factors(runs)
    ok = runs[runs["status"].astype(str) == OK]
    # Scenario and solver factors are the point's conditions; a suspension's own factor
    # is shown with its suspension's rows only.
    factors = varying(runs, [f for f in factor_columns(runs) if f != BY])
    rows, lost = [], 0
    for point, g in runs.groupby("point", sort=True):
        # Replicates (random roads) of a point are averaged before they are compared.
        good = ok[ok["point"] == point].groupby(BY, sort=False)[metrics].mean()
        if ref not in good.index:
            lost += 1
            continue
        base = good.loc[ref]
        conditions = {f: g[f].dropna().iloc[0] if g[f].notna().any() else np.nan for f in factors}
        for name in good.index:
            if name == ref:
                continue
            for m in metrics:
                v, r = float(good.loc[name, m]), float(base[m])
                rows.append({"point": point, **conditions, "metric": m, BY: name, "value": v,
                             "reference_value": r, "delta_pct": delta_pct(v, r),
                             "verdict": verdict(m, v, r)})
    out = pd.DataFrame(rows, columns=["point", *factors, "metric", BY, "value", "reference_value",
                                      "delta_pct", "verdict"])
    out.attrs.update(reference=ref, factors=factors, metrics=metrics,
                     excluded={"points without an ok reference row": lost} if lost else {})
    return out


def _fmt(v: float) -> str:
    return "–" if not math.isfinite(v) else f"{v:.4g}"


def _fmt_delta(d: float, verdict_: str) -> str:
    if verdict_ == SAME:
        return SAME
    if not math.isfinite(d):
        return "–"
    return f"{d:+.2f} %" if abs(d) < 1.0 else f"{d:+.1f} %"


def point_table(cmp: pd.DataFrame, point: object) -> pd.DataFrame:
    """Display table of one point: metric label, each suspension's value, Δ % per other one.

    The better value carries ``▲``/``▼`` (the direction that is better), a value
    within accuracy of the reference gets no mark.
    """
    ref = cmp.attrs["reference"]
    sub = cmp[cmp["point"] == point]
    others = list(dict.fromkeys(sub[BY]))
    table = []
    for m, g in sub.groupby("metric", sort=False):
        row = {"metric": names.label(m), ref: _fmt(g["reference_value"].iloc[0])}
        marks = []
        for o in others:
            line = g[g[BY] == o].iloc[0]
            mark = {BETTER: " ✓", WORSE: ""}.get(line["verdict"], "")
            row[o] = _fmt(line["value"]) + mark
            row[f"Δ % {o}"] = _fmt_delta(line["delta_pct"], line["verdict"])
            marks.append(line["verdict"])
        if others and all(v == WORSE for v in marks):
            row[ref] += " ✓"
        row["better is"] = names.better(m) or "–"
        table.append(row)
    return pd.DataFrame(table)


def describe_point(cmp: pd.DataFrame, point: object) -> list[str]:
    """One plain sentence per non-reference suspension at ``point``."""
    ref = cmp.attrs["reference"]
    sub = cmp[cmp["point"] == point]
    where = conditions_text(sub.iloc[0], cmp.attrs["factors"]) if len(sub) else ""
    lines = []
    for o, g in sub.groupby(BY, sort=False):
        parts = []
        for v, word in ((BETTER, "better"), (WORSE, "worse")):
            hit = g[g["verdict"] == v]
            if len(hit):
                items = ", ".join(f"{names.name(m).lower()} {_fmt_delta(d, v)}"
                                  for m, d in zip(hit["metric"], hit["delta_pct"]))
                parts.append(f"{word} on {len(hit)} ({items})")
        same = int((g["verdict"] == SAME).sum())
        if same:
            parts.append(f"the same within accuracy on {same}")
        text = "; ".join(parts) if parts else "no metric with a direction to judge"
        lines.append(f"Point {point}{where}: {o} against {ref}: {text}.")
    return lines


def conditions_text(row: Mapping[str, Any] | pd.Series, factors: Iterable[str]) -> str:
    """``" (Bench speed 45 km/h, ...)"`` of a comparison row; "" without factors."""
    bits = []
    for f in factors:
        v = row.get(f, np.nan)
        if isinstance(v, float) and math.isnan(v):
            continue
        q = names.factor(f)
        bits.append(f"{q.name} {v:g}{' ' + q.unit if q.unit else ''}" if isinstance(v, Real)
                    else f"{q.name} {v}")
    return f" ({', '.join(bits)})" if bits else ""


def delta_overview(cmp: pd.DataFrame) -> pd.DataFrame:
    """Per (suspension, metric) over all points: median, min, max Δ % and verdict counts."""
    rows = []
    for (o, m), g in cmp.groupby([BY, "metric"], sort=False):
        d = g["delta_pct"].dropna()
        counts = g["verdict"].value_counts()
        rows.append({"metric": names.label(m), BY: o,
                     "median Δ %": d.median() if len(d) else np.nan,
                     "min Δ %": d.min() if len(d) else np.nan, "max Δ %": d.max() if len(d) else np.nan,
                     "better": int(counts.get(BETTER, 0)), "worse": int(counts.get(WORSE, 0)),
                     SAME: int(counts.get(SAME, 0)), "points": int(g["point"].nunique())})
    return pd.DataFrame(rows)


def default_points(cmp: pd.DataFrame, limit: int = 4) -> list:
    """Up to ``limit`` compared points spread evenly over the design (first and last included)."""
    pts = sorted(cmp["point"].unique())
    if len(pts) <= limit:
        return pts
    idx = np.linspace(0, len(pts) - 1, limit).round().astype(int)
    return [pts[i] for i in dict.fromkeys(idx)]
