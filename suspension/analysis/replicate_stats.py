"""Replicated designs: per-point statistics and the paired comparison of suspensions.

With ``design.replicates: N`` every design point is run on N random roads,
replicate k on the same road at every point and for every suspension (common
random numbers). Two questions follow:

* how large is a response at a point, and how sure are we: mean, standard
  deviation, n and a Student-t confidence interval of the mean over the
  replicates;
* how much better is a suspension than the reference at that point: the
  **paired** comparison. Replicate k of the suspension is compared with
  replicate k of the reference -- the same road -- as
  Δ %_k = 100 (x_k - x_ref,k) / x_ref,k, and the mean of the Δ %_k gets a
  Student-t interval (n_pairs - 1 degrees of freedom). Because the road's
  roughness moves both runs of a pair together, the spread of Δ %_k is much
  smaller than that of either response, which is what common random numbers
  buy. The unpaired interval (Welch's, on the difference of the two means,
  divided by the reference mean) is given beside it for comparison.

Nothing is dropped silently: a replicate that did not finish ok (or has no
value) is counted per row in ``n_failed`` and in ``attrs["excluded"]``; a
pair with a lost member is counted in ``pairs_lost``.
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd
from scipy import stats

from suspension.core.delta import delta_pct  # the project's one Δ % (NaN against a zero reference)
from suspension.analysis.columns import factor_columns
from suspension.analysis.table import OK, STATUSES, AnalysisError, mask_foreign_factors, require, stamp

#: Name of the suspension every other one is compared with.
REFERENCE = "reference"
CONFIDENCE = 0.95


def t_interval(values: ArrayLike, confidence: float = CONFIDENCE) -> tuple[float, float, float, float, int]:
    """``mean, std, ci_low, ci_high, n`` of ``values`` with a Student-t interval of the mean.

    ``std`` is the sample standard deviation (ddof 1); with fewer than two
    values the interval (and with none, the mean) is NaN.
    """
    v = np.asarray(values, dtype=float)
    n = int(v.size)
    if n == 0:
        return math.nan, math.nan, math.nan, math.nan, 0
    mean = float(v.mean())
    if n < 2:
        return mean, math.nan, math.nan, math.nan, n
    std = float(v.std(ddof=1))
    half = float(stats.t.ppf(0.5 + confidence / 2.0, n - 1)) * std / math.sqrt(n)
    return mean, std, mean - half, mean + half, n


def welch_half_width(a: ArrayLike, b: ArrayLike, confidence: float = CONFIDENCE) -> float:
    """Half width of Welch's t interval for mean(a) - mean(b) (NaN under two values each)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.size < 2 or b.size < 2:
        return math.nan
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    se = math.sqrt(va + vb)
    if se == 0.0:
        return 0.0
    dof = (va + vb) ** 2 / (va ** 2 / (a.size - 1) + vb ** 2 / (b.size - 1))
    return float(stats.t.ppf(0.5 + confidence / 2.0, dof)) * se


def replicate_summary(df: pd.DataFrame, response: str, *, reference: str = REFERENCE,
                      confidence: float = CONFIDENCE) -> pd.DataFrame:
    """Mean ± CI per design point and suspension, and the paired Δ % against the reference.

    Parameters
    ----------
    df : DataFrame
        A replicated study's result table (columns ``point, suspension,
        replicate, status`` and ``response``).
    response : str
        Response column, e.g. ``"frame_acc_wk_rms_ms2"``.
    reference : str
        Suspension the others are compared with.
    confidence : float
        Confidence level of every interval (0.95: 95 %).

    Returns
    -------
    DataFrame
        One row per (point, suspension), with the point's factor columns and

        ``n, n_failed``
            replicates with a value / without (failed, infeasible, timeout, NaN);
        ``mean, std, ci_low, ci_high``
            of the response over the replicates [its unit];
        ``delta_pct, delta_ci_low_pct, delta_ci_high_pct, n_pairs, pairs_lost``
            paired Δ % against the reference at the same point (mean of the
            per-road Δ %, Student-t interval); NaN on the reference's rows;
        ``delta_unpaired_pct, delta_unpaired_half_pct``
            Δ % of the two means and the half width of its unpaired (Welch)
            interval, for comparison.

        ``attrs["excluded"]`` counts the replicates without a value by reason.
    """
    require(df, ["point", "suspension", "replicate", "status", response])
    if not 0.0 < confidence < 1.0:
        raise AnalysisError(f"confidence must be between 0 and 1, got {confidence!r}")
    df = mask_foreign_factors(df)
    if reference not in set(df["suspension"].astype(str)):
        raise AnalysisError(f"no rows of the reference suspension {reference!r}; suspensions are "
                            f"{', '.join(sorted(set(df['suspension'].astype(str))))}")
    value = pd.to_numeric(df[response], errors="coerce")
    status = df["status"].astype(str)
    ok = (status == OK) & value.notna()
    reasons = pd.Series(np.where(status != OK, "status=" + status, f"missing {response}"), index=df.index)[~ok]
    excluded = {k: int(v) for k, v in reasons.value_counts().items()}
    excluded = dict(sorted(excluded.items(), key=lambda kv: (
        STATUSES.index(kv[0][7:]) if kv[0][7:] in STATUSES else 99, kv[0])))
    factors = [f for f in factor_columns(df) if f != "suspension"]
    work = df.assign(_value=value, _ok=ok)

    rows = []
    for (point, susp), g in work.groupby(["point", "suspension"], sort=True):
        mean, std, lo, hi, n = t_interval(g.loc[g["_ok"], "_value"], confidence)
        row = {"point": point, "suspension": susp,
               **{f: g[f].dropna().iloc[0] if g[f].notna().any() else math.nan for f in factors},
               "n": n, "n_failed": int((~g["_ok"]).sum()), "mean": mean, "std": std,
               "ci_low": lo, "ci_high": hi}
        row.update(_paired(work[(work["point"] == point) & (work["suspension"] == reference)], g,
                           susp == reference, confidence))
        rows.append(row)
    out = pd.DataFrame(rows)
    return stamp(out, excluded, int(ok.sum()), unit="replicate runs", confidence=confidence,
                 reference=reference, response=response)


def _paired(ref: pd.DataFrame, g: pd.DataFrame, is_reference: bool, confidence: float) -> dict:
    empty = dict.fromkeys(("delta_pct", "delta_ci_low_pct", "delta_ci_high_pct", "delta_unpaired_pct",
                           "delta_unpaired_half_pct"), math.nan)
    if is_reference:
        return {**empty, "n_pairs": 0, "pairs_lost": 0}
    a = g.set_index("replicate")
    b = ref.drop_duplicates("replicate").set_index("replicate")
    both = a.index.intersection(b.index)
    good = both[a.loc[both, "_ok"].to_numpy() & b.loc[both, "_ok"].to_numpy()]
    d = delta_pct(a.loc[good, "_value"], b.loc[good, "_value"])
    mean, _, lo, hi, n = t_interval(d, confidence)
    x, x_ref = a.loc[a["_ok"], "_value"], b.loc[b["_ok"], "_value"]
    ref_mean = float(x_ref.mean()) if len(x_ref) else math.nan
    unpaired = float(delta_pct(x.mean(), ref_mean)) if len(x) and len(x_ref) else math.nan
    half = 100.0 * welch_half_width(x, x_ref, confidence) / abs(ref_mean) if len(x_ref) else math.nan
    return {"delta_pct": mean, "delta_ci_low_pct": lo, "delta_ci_high_pct": hi, "n_pairs": n,
            "pairs_lost": int(len(a.index.union(b.index)) - n), "delta_unpaired_pct": unpaired,
            "delta_unpaired_half_pct": half}
