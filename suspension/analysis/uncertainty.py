"""Tolerance studies: the scatter of each response, the chance of breaking a limit, and its drivers.

A study with an ``uncertainty:`` block (:mod:`suspension.study.design.uncertainty`)
has per design point a nominal row (``sample`` -1) and ``samples`` drawn rows
(``sample`` 0..n-1), draw k the same deviates at every point (common random
numbers). Three questions:

* how does a response scatter (:func:`uncertainty_summary`: mean, standard
  deviation, 5/50/95th percentiles, and per limit the probability of
  breaking it with a Clopper-Pearson interval);
* which input drives the spread (:func:`tolerance_contributions`:
  standardised regression coefficients with their intervals);
* is point a more robust than point b (:func:`paired_difference`: the mean of
  the per-draw differences, with its Student-t interval; because draw k
  moves both points alike, it is much narrower than the unpaired one).

Intervals of the probability are binomial (exact Clopper-Pearson), which is
what they are for random draws; for scrambled Sobol draws the error is
usually smaller, so the interval is then conservative. A draw that is
``infeasible`` (its geometry cannot move over the travel, or a drawn value
its key refuses) is a part the workshop cannot assemble: it counts as
breaking every limit (``infeasible="breaks"``) unless ``infeasible="excluded"``
is asked for; failed and timed-out runs are excluded and counted.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Iterable, Mapping

import numpy as np
import pandas as pd
from scipy import stats

from suspension.analysis.replicate_stats import CONFIDENCE, t_interval, welch_half_width
from suspension.analysis.table import OK, AnalysisError, require, stamp

if TYPE_CHECKING:
    from suspension.study.design.uncertainty import Limit

SAMPLE = "sample"
GROUP = ("point", "suspension")
INFEASIBLE = "infeasible"
#: Percentiles the summary gives.
PERCENTILES = (5, 50, 95)


def limits_of(spec: Mapping[str, str] | Iterable[Limit] | None) -> list[Limit]:
    """Limits from ``{response: "<= X"}`` (a study's ``uncertainty.limits``) or a list of Limit objects."""
    from suspension.study.design.uncertainty import Limit, parse_limit

    if spec is None:
        return []
    if isinstance(spec, Mapping):
        out = []
        for response, text in spec.items():
            limit = parse_limit(str(response), text)
            if limit is None:
                raise AnalysisError(f"limit of {response}: must be '<= NUMBER' or '>= NUMBER', got {text!r}")
            out.append(limit)
        return out
    if all(isinstance(x, Limit) for x in spec):
        return list(spec)
    raise AnalysisError("limits must be a mapping response -> '<= X' | '>= X'")


def clopper_pearson(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Exact binomial interval of a probability from ``k`` events in ``n`` trials (NaN for n = 0)."""
    if n <= 0:
        return math.nan, math.nan
    a = 1.0 - confidence
    low = 0.0 if k == 0 else float(stats.beta.ppf(a / 2, k, n - k + 1))
    high = 1.0 if k == n else float(stats.beta.ppf(1 - a / 2, k + 1, n - k))
    return low, high


def drawn(df: pd.DataFrame) -> pd.DataFrame:
    """The drawn rows (``sample`` >= 0) of a tolerance study's table; AnalysisError for another table."""
    if SAMPLE not in df.columns:
        raise AnalysisError("not a tolerance study's table: no 'sample' column (see the uncertainty: block)")
    return df[pd.to_numeric(df[SAMPLE], errors="coerce") >= 0]


def _groups(df: pd.DataFrame, by) -> list[str]:
    cols = list(GROUP) if by is None else ([by] if isinstance(by, str) else list(by))
    require(df, cols)
    return [c for c in cols if c in df.columns]


def uncertainty_summary(df: pd.DataFrame, by: str | list[str] | None = None, *, responses: Iterable[str] | None = None,
                        limits: Mapping[str, str] | Iterable[Limit] | None = None,
                        confidence: float = CONFIDENCE, infeasible: str = "breaks") -> pd.DataFrame:
    """Scatter of each response per design point, and the probability of breaking its limits.

    Parameters
    ----------
    df : DataFrame
        A tolerance study's ``runs.parquet`` (columns ``point, suspension, sample, status``).
    by : str or list of str, optional
        Grouping columns; default ``["point", "suspension"]``.
    responses : list of str, optional
        Responses to summarise; default those named in ``limits``.
    limits : mapping, optional
        ``{response: "<= 3.8" | ">= 3"}`` (a study's ``uncertainty.limits``).
    confidence : float
        Level of the probability intervals.
    infeasible : {"breaks", "excluded"}
        Whether an infeasible draw counts as breaking every limit.

    Returns
    -------
    DataFrame
        One row per group and response: ``n`` (ok draws with a value),
        ``n_infeasible``, ``n_failed``, ``nominal`` (the nominal row's value),
        ``mean, std, p5, p50, p95`` over the ok draws [the response's unit],
        and, for a response with a limit, ``limit``, ``n_broken``, ``n_judged``,
        ``p_break`` with ``p_break_low, p_break_high``. A row ``response``
        ``"any limit"`` per group gives the probability that a draw breaks at
        least one limit (draws judged on every limit).
    """
    if infeasible not in ("breaks", "excluded"):
        raise AnalysisError(f"infeasible must be 'breaks' or 'excluded', got {infeasible!r}")
    if not 0.0 < confidence < 1.0:
        raise AnalysisError(f"confidence must be between 0 and 1, got {confidence!r}")
    limits = limits_of(limits)
    responses = list(responses) if responses is not None else list(dict.fromkeys(x.response for x in limits))
    if not responses:
        raise AnalysisError("nothing to summarise: give responses or limits")
    work = drawn(df)
    require(df, ["status", *responses])
    cols = _groups(df, by)
    nominal = df[pd.to_numeric(df[SAMPLE], errors="coerce") < 0]
    status = work["status"].astype(str)
    excluded = {f"status={k}": int(v) for k, v in status[status != OK].value_counts().items()}
    rows = []
    for key, g in work.groupby(cols, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        ident = dict(zip(cols, key))
        nom = nominal
        for c, v in ident.items():
            nom = nom[nom[c] == v]
        st = g["status"].astype(str)
        broken_any, judged_all = np.zeros(len(g), bool), np.ones(len(g), bool)
        for r in responses:
            value = pd.to_numeric(g[r], errors="coerce")
            ok = (st == OK) & value.notna()
            v = value[ok].to_numpy(float)
            mean, std, _, _, n = t_interval(v, confidence)
            row = {**ident, "response": r, "n": n, "n_infeasible": int((st == INFEASIBLE).sum()),
                   "n_failed": int(((st != OK) & (st != INFEASIBLE)).sum()),
                   "nominal": float(pd.to_numeric(nom[r], errors="coerce").iloc[0]) if len(nom) else math.nan,
                   "mean": mean, "std": std,
                   **{f"p{q}": float(np.percentile(v, q)) if n else math.nan for q in PERCENTILES}}
            for lim in (x for x in limits if x.response == r):
                broken, judged = _judge(lim, value, st, infeasible)
                broken_any |= broken & judged
                judged_all &= judged
                rows.append({**row, **_probability(lim.text, broken, judged, confidence)})
                break
            else:
                rows.append(row)
        if limits:
            texts = " or ".join(x.text for x in limits)
            judged_any = judged_all | broken_any  # breaking one limit decides, the others unknown or not
            any_row = {**ident, "response": "any limit", "n": int(judged_any.sum())}
            rows.append({**any_row, **_probability(texts, broken_any, judged_any, confidence)})
    out = pd.DataFrame(rows)
    return stamp(out, excluded, int((status == OK).sum()), unit="drawn runs", confidence=confidence,
                 infeasible=infeasible, limits=[x.text for x in limits])


def _judge(limit, value: pd.Series, status: pd.Series, infeasible: str) -> tuple[np.ndarray, np.ndarray]:
    """(broken, judged) per draw: ok draws by their value, infeasible ones as broken when so asked."""
    ok = ((status == OK) & value.notna()).to_numpy()
    v = value.to_numpy(float)
    broken = np.zeros(len(v), bool)
    broken[ok] = (v[ok] > limit.bound) if limit.op == "<=" else (v[ok] < limit.bound)
    judged = ok.copy()
    if infeasible == "breaks":
        bad = (status == INFEASIBLE).to_numpy()
        broken |= bad
        judged |= bad
    return broken, judged


def _probability(text: str, broken: np.ndarray, judged: np.ndarray, confidence: float) -> dict:
    k, n = int((broken & judged).sum()), int(judged.sum())
    low, high = clopper_pearson(k, n, confidence)
    return {"limit": text, "n_broken": k, "n_judged": n, "p_break": k / n if n else math.nan,
            "p_break_low": low, "p_break_high": high}


def tolerance_contributions(df: pd.DataFrame, response: str, *, inputs: Iterable[str] | None = None,
                            by: str | list[str] | None = None,
                            confidence: float = CONFIDENCE) -> pd.DataFrame:
    """Which scattered input drives a response's spread: standardised regression coefficients.

    Per group, the ok draws' response is fitted by least squares as linear in
    the inputs' drawn values; the standardised coefficient of input j is
    ``SRC_j = b_j sd(x_j) / sd(y)`` and ``SRC_j²`` its share of the
    response's variance (the shares add up to the fit's R² when the inputs
    are uncorrelated, as independent draws are). The interval is the
    coefficient's Student-t interval scaled alike. A low R² says the response
    is not linear over the scatter: then the ranking is only indicative.

    Beside it, for responses that are not linear (a maximum such as
    ``kin_max_error_pct`` bends where the design was fitted), the first-order
    index ``S1_j = Var(E[y | x_j]) / Var(y)``, the share of the variance the
    input explains alone, estimated from the same draws by binning ``x_j``
    into about sqrt(n)/2 quantile bins (a given-data Sobol estimate: no
    Saltelli design needed). The binned share of an input without effect is
    about ``c = (bins - 1) / (n - 1)`` by chance; ``s1`` is corrected for it,
    ``(share - c) / (1 - c)``, so it may come out slightly negative. Its
    interval is the estimate ± z times its bootstrap standard error over the draws (:data:`BOOTSTRAP`
    resamples, a fixed seed so that a report is reproducible).

    Parameters
    ----------
    df : DataFrame
        A tolerance study's table.
    response : str
        Response column.
    inputs : list of str, optional
        The scattered inputs' columns; default every factor column that
        varies within a group (``<suspension>.<key>`` or ``scenario.<key>``).
    by : str or list of str, optional
        Grouping columns; default ``["point", "suspension"]``.

    Returns
    -------
    DataFrame
        One row per group and varying input: ``input, src, src_low, src_high,
        share, r2, s1, s1_low, s1_high, n``, sorted by ``s1`` within each group.
    """
    require(df, ["status", SAMPLE, response])
    cols = _groups(df, by)
    work = drawn(df)
    candidates = list(inputs) if inputs is not None else [
        c for c in work.columns if "." in c and not c.startswith("uncertainty.")
        and pd.api.types.is_numeric_dtype(work[c])]
    require(work, candidates)
    value = pd.to_numeric(work[response], errors="coerce")
    ok = (work["status"].astype(str) == OK) & value.notna()
    excluded = {k: int(v) for k, v in ("status=" + work.loc[~ok, "status"].astype(str)).value_counts().items()}
    rows = []
    for key, g in work[ok].groupby(cols, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        ident = dict(zip(cols, key))
        x = g[candidates].apply(pd.to_numeric, errors="coerce")
        # nunique, not std > 0: a constant column's std can come out 1e-14 from round-off
        varying = [c for c in candidates if x[c].notna().all() and x[c].nunique() > 1]
        y = pd.to_numeric(g[response], errors="coerce").to_numpy(float)
        rows += _src(ident, x[varying].to_numpy(float), y, varying, confidence)
    out = pd.DataFrame(rows, columns=[*cols, "input", "src", "src_low", "src_high", "share", "r2",
                                      "s1", "s1_low", "s1_high", "n"])
    if len(out):
        out = out.sort_values([*cols, "s1"], ascending=[True] * len(cols) + [False]).reset_index(drop=True)
    return stamp(out, excluded, int(ok.sum()), unit="drawn runs", confidence=confidence, response=response)


def _src(ident: dict, x: np.ndarray, y: np.ndarray, names: list, confidence: float) -> list[dict]:
    n, p = x.shape
    if p == 0:
        return []
    if n <= p + 1:
        raise AnalysisError(f"{n} ok draws cannot fit {p} inputs and an intercept with a residual: raise samples")
    sd_y = float(np.std(y, ddof=1))
    design = np.column_stack([np.ones(n), x])
    coef, *_ = np.linalg.lstsq(design, y, rcond=None)
    resid = y - design @ coef
    dof = n - p - 1
    s2 = float(resid @ resid) / dof
    cov = s2 * np.linalg.pinv(design.T @ design)
    tq = float(stats.t.ppf(0.5 + confidence / 2.0, dof))
    total = float(((y - y.mean()) ** 2).sum())
    r2 = 1.0 - float(resid @ resid) / total if total > 0 else math.nan
    out = []
    for j, name in enumerate(names):
        scale = float(np.std(x[:, j], ddof=1)) / sd_y if sd_y > 0 else math.nan
        b, se = float(coef[j + 1]), math.sqrt(max(float(cov[j + 1, j + 1]), 0.0))
        s1, s1_low, s1_high = _first_order(x[:, j], y, confidence)
        out.append({**ident, "input": name, "src": b * scale, "src_low": (b - tq * se) * scale,
                    "src_high": (b + tq * se) * scale, "share": (b * scale) ** 2, "r2": r2,
                    "s1": s1, "s1_low": s1_low, "s1_high": s1_high, "n": n})
    return out


#: Bootstrap resamples of the first-order index's interval, and their fixed seed.
BOOTSTRAP, BOOTSTRAP_SEED = 200, 20261222


def _bins(n: int) -> int:
    """Quantile bins for a first-order index from ``n`` draws: about sqrt(n)/2, 2 to 32."""
    return int(min(32, max(2, round(math.sqrt(n) / 2))))


def _s1(x: np.ndarray, y: np.ndarray, bins: int) -> float:
    """Binned share of the variance of ``y`` explained by ``x``, less its chance level (see the caller)."""
    order = np.argsort(x, kind="stable")
    parts = np.array_split(y[order], bins)
    total = float(((y - y.mean()) ** 2).sum())
    if total <= 0:
        return math.nan
    share = float(sum(p.size * (p.mean() - y.mean()) ** 2 for p in parts if p.size)) / total
    chance = (bins - 1) / (y.size - 1)
    return (share - chance) / (1.0 - chance)


def _first_order(x: np.ndarray, y: np.ndarray, confidence: float) -> tuple[float, float, float]:
    """First-order index of ``x`` on ``y`` by binning, with a bootstrap standard-error interval."""
    n = y.size
    bins = _bins(n)
    est = _s1(x, y, bins)
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    boot = [_s1(x[i], y[i], bins) for i in (rng.integers(0, n, n) for _ in range(BOOTSTRAP))]
    # est +- z SE: a resample's repeated draws inflate its binned share, so the resamples' spread
    # is used, not their quantiles (a percentile interval would sit beside the estimate).
    half = float(stats.norm.ppf(0.5 + confidence / 2.0)) * float(np.nanstd(boot, ddof=1))
    return est, est - half, est + half


def paired_difference(df: pd.DataFrame, response: str, a: object, b: object, *, column: str = "point",
                      suspension: str | None = None, confidence: float = CONFIDENCE) -> dict:
    """Mean of ``response`` at ``a`` minus at ``b``, paired by draw, with its interval.

    Draw k of both groups (``df[column] == a`` and ``== b``, within
    ``suspension`` when given) moved the inputs alike, so ``d_k = y_a,k - y_b,k``
    is free of most of the scatter; its mean gets a Student-t interval. The
    unpaired difference of means and its Welch half width are given beside it.

    Returns
    -------
    dict
        ``mean_diff, ci_low, ci_high, n_pairs, pairs_lost, unpaired_diff,
        unpaired_half`` [the response's unit].
    """
    require(df, [column, "status", SAMPLE, response])
    work = drawn(df)
    if suspension is not None:
        require(work, ["suspension"])
        work = work[work["suspension"] == suspension]
    sides = []
    for side in (a, b):
        g = work[work[column] == side]
        if g.empty:
            raise AnalysisError(f"no drawn rows with {column} = {side!r}")
        if g[SAMPLE].duplicated().any():
            raise AnalysisError(f"{column} = {side!r} has several rows per sample: name a suspension")
        value = pd.to_numeric(g[response], errors="coerce")
        sides.append(value[(g["status"].astype(str) == OK) & value.notna()].set_axis(
            g.loc[(g["status"].astype(str) == OK) & value.notna(), SAMPLE].to_numpy()))
    ya, yb = sides
    both = ya.index.intersection(yb.index)
    d = ya.loc[both].to_numpy(float) - yb.loc[both].to_numpy(float)
    mean, _, lo, hi, n = t_interval(d, confidence)
    return {"mean_diff": mean, "ci_low": lo, "ci_high": hi, "n_pairs": n,
            "pairs_lost": int(len(ya.index.union(yb.index)) - n),
            "unpaired_diff": float(ya.mean() - yb.mean()) if len(ya) and len(yb) else math.nan,
            "unpaired_half": welch_half_width(ya.to_numpy(float), yb.to_numpy(float), confidence)}
