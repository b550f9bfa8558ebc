"""Main effects, two-factor interactions, failure rates and curve effects.

All functions take the tidy result table (one row per design point and
suspension) and return a long DataFrame stamped with the exclusion record of
:mod:`suspension.analysis.table` (``attrs["excluded"]``, ``attrs["n_used"]``,
``attrs["not_applicable"]``).

Main effects and interactions are meant for grid designs. A numeric factor
with more than ``max_levels`` distinct values (a sampled design) is binned
into ``bins`` quantile bins, each shown at the mean factor value of its rows;
the binned factors are listed in ``attrs["binned"]`` so nobody mistakes a
binned mean for a grid level.
"""
from __future__ import annotations

from typing import Any, Iterable

import itertools

import numpy as np
import pandas as pd

from suspension.analysis.columns import is_numeric, resolve_factors
from suspension.analysis.table import (OK, SHARED, STATUSES, AnalysisError, dedupe_shared, mask_foreign_factors, require,
                    split_usable, stamp)


def _levels(series: pd.Series, bins: int, max_levels: int) -> tuple[pd.Series, bool]:
    """Level of each row, binned when a numeric factor has too many values."""
    if is_numeric(series) and series.nunique() > max_levels:
        codes = pd.qcut(series, bins, labels=False, duplicates="drop")
        return series.groupby(codes).transform("mean"), True
    return series, False


def _sorted(frame: pd.DataFrame, keys) -> pd.DataFrame:
    """Sort by ``keys`` where possible; mixed-type level columns keep group order."""
    try:
        return frame.sort_values(list(keys), kind="stable").reset_index(drop=True)
    except TypeError:
        return frame.reset_index(drop=True)


def by_keys(by: str | None) -> list[str]:
    """``[by]``, or ``[]`` without a split column."""
    return [] if by is None else [by]


def factor_levels(used: pd.DataFrame, factors: Iterable[str], bins: int, max_levels: int) -> tuple[dict, list[str]]:
    """Level of every row for each factor (NaN where it has none) and the binned factors."""
    levels, binned = {}, []
    for f in factors:
        present = used[f].notna()
        level, was_binned = _levels(used.loc[present, f], bins, max_levels)
        levels[f] = level.reindex(used.index)
        if was_binned:
            binned.append(f)
    return levels, binned


def split_groups(used: pd.DataFrame, by: str | None) -> list[tuple[Any, pd.DataFrame]]:
    """``[(key, rows)]`` per ``by`` group, or one ``(None, rows)``."""
    return [(None, used)] if by is None else list(used.groupby(by, sort=True))


def _model(sub: pd.DataFrame, response: str, levels: dict, focus, factors, cache: dict, pairs=()):
    """The model of ``sub`` (rows with every ``focus`` factor) over the factors complete there."""
    from suspension.analysis.linear_model import Model

    rows = sub.index[np.all([levels[f].loc[sub.index].notna() for f in focus], axis=0)] \
        if focus else sub.index
    terms = [f for f in factors if f in focus or levels[f].loc[rows].notna().all()]
    key = (tuple(rows), tuple(terms), tuple(pairs))
    if key not in cache:
        cache[key] = Model(sub.loc[rows, response], {f: levels[f].loc[rows] for f in terms}, pairs)
    return cache[key], rows


def group_name(key: object) -> str:
    """The key of a group in ``attrs`` records (``"all"`` without a split)."""
    return "all" if key is None else str(key)


def main_effects(df: pd.DataFrame, response: str, factors: str | Iterable[str] | None = None, by: str | None = None,
                 *, bins: int = 5, max_levels: int = 12) -> pd.DataFrame:
    """Least-squares (adjusted) mean response per level of each factor, and the plain mean.

    ``mean`` is the estimated marginal mean of an additive model of every
    factor (categorical levels, fitted per ``by`` group; see
    :mod:`suspension.analysis.linear_model`): what the level's mean would be
    had every combination of the other factors been run equally often.
    ``raw_mean`` is the plain mean of the level's rows. They agree on a
    balanced design; on an unbalanced one (lost runs, a list design) only
    ``mean`` compares levels fairly.

    Parameters
    ----------
    df : DataFrame
        The tidy result table.
    response : str
        Response column, e.g. ``"wheel_acc_max_ms2"``.
    factors : list of str, optional
        Factor columns; default every varying recognised factor (except ``by``).
    by : str, optional
        Column to split by (typically ``"suspension"``): one effect per group.

    Returns
    -------
    DataFrame
        Columns ``factor, [by], level, mean, raw_mean, std, count`` (``std`` and
        ``count`` of the level's rows); rows where the factor is NaN (another
        suspension's factor) get no level and are counted in
        ``attrs["not_applicable"]``. ``attrs["r2"]``: ``{group: R²}`` of each
        group's additive model (``"all"`` without ``by``), ``attrs["models"]``
        its formula terms.
    """
    used, excluded = split_usable(df, [response] + by_keys(by))
    used = used.reset_index(drop=True)   # rows are looked up by label below: labels must be unique
    factors = resolve_factors(used, factors, exclude=by_keys(by))
    levels, binned = factor_levels(used, factors, bins, max_levels)
    frames: list[pd.DataFrame] = []
    r2: dict[str, float] = {}
    models: dict[str, list[str]] = {}
    not_applicable = {f: int(levels[f].isna().sum()) for f in factors}
    for key, group in split_groups(used, by):
        cache: dict = {}
        for f in factors:
            sub = group[levels[f].loc[group.index].notna()]
            if sub.empty:
                continue
            model, rows = _model(group, response, levels, [f], factors, cache)
            level = levels[f].loc[rows]
            g = sub.loc[rows].assign(level=level).groupby("level", sort=False)[response]
            out = g.agg(raw_mean="mean", std="std", count="count").reset_index()
            if model.has(f):
                out["mean"] = model.marginal_means([f], [(v,) for v in out["level"]])
            else:   # one level here: nothing to adjust it against
                out["mean"] = out["raw_mean"]
            if by is not None:
                out.insert(0, by, key)
            out.insert(0, "factor", f)
            frames.append(_sorted(out, by_keys(by) + ["level"]))
        if cache:
            widest = max(cache.values(), key=lambda m: (m.n, len(m.factors)))
            r2[group_name(key)] = widest.r2
            models[group_name(key)] = widest.factors
    cols = ["factor", *by_keys(by), "level", "mean", "raw_mean", "std", "count"]
    result = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=cols)
    return stamp(result[cols], excluded, len(used), not_applicable=not_applicable,
                 binned=binned, response=response, r2=r2, models=models)


def interactions(df: pd.DataFrame, response: str, factors: str | Iterable[str] | None = None, by: str | None = None,
                 *, bins: int = 5, max_levels: int = 12) -> pd.DataFrame:
    """Least-squares mean response per pair of levels of every pair of factors.

    For each pair ``a, b`` the model is additive in every factor plus the
    ``a:b`` term, and ``mean`` is its estimated marginal mean at the cell
    (averaged over the other factors' levels); ``raw_mean`` is the cell's
    plain mean. Parallel lines of ``mean`` across ``b`` mean no interaction.

    Returns
    -------
    DataFrame
        Columns ``factor_a, factor_b, [by], level_a, level_b, mean, raw_mean,
        std, count``; ``attrs["not_applicable"]`` counts, per pair ``"a x b"``,
        ok rows where either factor is NaN; ``attrs["r2"]``: ``{"a x b": {group: R²}}``.
    """
    used, excluded = split_usable(df, [response] + by_keys(by))
    used = used.reset_index(drop=True)
    factors = resolve_factors(used, factors, exclude=by_keys(by))
    frames, not_applicable, binned = [], {}, set[str]()
    r2: dict[str, dict[str, float]] = {}
    for a, b in itertools.combinations(factors, 2):
        levels, was = factor_levels(used[used[a].notna() & used[b].notna()], factors, bins, max_levels)
        levels = {f: s.reindex(used.index) for f, s in levels.items()}
        not_applicable[f"{a} x {b}"] = int((levels[a].isna() | levels[b].isna()).sum())
        binned.update(f for f in was if f in (a, b))
        for key, group in split_groups(used, by):
            sub = group[levels[a].loc[group.index].notna() & levels[b].loc[group.index].notna()]
            if sub.empty:
                continue
            model, rows = _model(group, response, levels, [a, b], factors, {}, pairs=[(a, b)])
            g = sub.loc[rows].assign(level_a=levels[a].loc[rows], level_b=levels[b].loc[rows]).groupby(
                ["level_a", "level_b"], sort=False)[response]
            out = g.agg(raw_mean="mean", std="std", count="count").reset_index()
            targets = [f for f in (a, b) if model.has(f)]
            cells = [tuple(row[f"level_{'a' if f == a else 'b'}"] for f in targets) for _, row in out.iterrows()]
            out["mean"] = model.marginal_means(targets, cells) if targets else out["raw_mean"]
            r2.setdefault(f"{a} x {b}", {})[group_name(key)] = model.r2
            if by is not None:
                out.insert(0, by, key)
            out.insert(0, "factor_b", b)
            out.insert(0, "factor_a", a)
            frames.append(_sorted(out, by_keys(by) + ["level_a", "level_b"]))
    cols = ["factor_a", "factor_b", *by_keys(by), "level_a", "level_b", "mean", "raw_mean", "std", "count"]
    result = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=cols)
    return stamp(result[cols], excluded, len(used), not_applicable=not_applicable,
                 binned=sorted(binned), response=response, r2=r2)


def failure_rates(df: pd.DataFrame, factors: str | Iterable[str] | None = None, by: str | None = None,
                  *, bins: int = 5, max_levels: int = 12) -> pd.DataFrame:
    """Run counts by status and the fraction not ok, per factor level.

    Every run is the subject here, so nothing is excluded but rows repeating a
    shared run (counted once); rows where the factor is NaN are counted in
    ``not_applicable``.

    Returns
    -------
    DataFrame
        ``factor, [by], level, n, n_<status> for each status present,
        frac_<status> for each status other than ok, frac_not_ok``.
    """
    require(df, ["status"] + by_keys(by))
    df, shared = dedupe_shared(mask_foreign_factors(df))
    factors = resolve_factors(df, factors, exclude=by_keys(by))
    present = set(df["status"].astype(str))
    statuses = [OK, *(s for s in STATUSES[1:] if s in present), *sorted(present - set(STATUSES))]
    frames, not_applicable, binned = [], {}, []
    for f in factors:
        sub = df[df[f].notna()]
        not_applicable[f] = int(len(df) - len(sub))
        if sub.empty:
            continue
        level, was_binned = _levels(sub[f], bins, max_levels)
        if was_binned:
            binned.append(f)
        counts = pd.crosstab([sub[k] for k in by_keys(by)] + [level.rename("level")],
                             sub["status"].astype(str))
        counts = counts.reindex(columns=statuses, fill_value=0)
        out = pd.DataFrame({"n": counts.sum(axis=1)})
        for s in statuses:
            out[f"n_{s}"] = counts[s]
        for s in statuses[1:]:
            out[f"frac_{s}"] = counts[s] / out["n"]
        out["frac_not_ok"] = 1.0 - counts[OK] / out["n"]
        out = out.reset_index()
        out.insert(0, "factor", f)
        frames.append(_sorted(out, by_keys(by) + ["level"]))
    result = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    return stamp(result, {SHARED: shared} if shared else {}, len(df),
                 not_applicable=not_applicable, binned=binned)


def curve_effects(curves: pd.DataFrame, factor: str, quantity: str,
                  runs: pd.DataFrame | None = None, by: str | None = "suspension",
                  max_levels: int | None = None) -> pd.DataFrame:
    """Mean kinetostatic curve per factor level (e.g. WL/WT per spring rate).

    Parameters
    ----------
    curves : DataFrame
        ``curves.parquet`` long form: ``run_id, point, suspension, wt_mm,
        quantity, value``.
    factor : str
        Factor column; taken from ``runs`` (joined on ``run_id``) when
        ``curves`` does not carry it.
    quantity : str
        ``lever_ratio``, ``wheel_load_N`` or ``wheel_rate_N_per_mm``.
    runs : DataFrame, optional
        The run table; needed for the factor values, and used to count the runs
        that have no curves (by status: an infeasible geometry has none).
    by : str or None
        Split column, default ``suspension`` (ignored when it is the factor).
    max_levels : int, optional
        A numeric factor with more distinct values (a sampled design's) is cut
        into this many ranges of about equal run counts, each level the mean of
        its range's values (``attrs["binned"]``: the number of ranges).

    Returns
    -------
    DataFrame
        ``[by], level, wt_mm, mean, std, count`` (count = runs averaged at that WT).
        ``attrs``: ``excluded``, ``n_used`` and ``not_applicable`` count RUNS
        (``unit == "runs"``), except curve points with a NaN value.
        Curves are kinetostatic, hence valid whatever the dynamic run did: a
        run with curves is used even if its status is not ok.
    """
    by = None if by == factor else by
    require(curves, ["run_id", "wt_mm", "quantity", "value"])
    cur = curves[curves["quantity"] == quantity]
    if cur.empty:
        raise AnalysisError(f"curves table has no quantity {quantity!r}; it has "
                            f"{', '.join(map(str, curves['quantity'].unique()))}")
    excluded: dict[str, int] = {}
    if runs is not None:
        require(runs, ["run_id", "status"])
        # isin over the curves' distinct ids: an arrow string isin loops in Python over the values it looks up
        lacking = runs[~runs["run_id"].isin(cur["run_id"].unique())].drop_duplicates("run_id")
        for s, n in lacking["status"].astype(str).value_counts(sort=False).items():
            excluded[f"no curves: status={s}"] = int(n)
    if factor not in cur.columns or (by is not None and by not in cur.columns):
        if runs is None:
            raise AnalysisError(f"curves table has no column {factor!r}; pass runs= to join it")
        keys = [c for c in dict.fromkeys([factor, *by_keys(by)]) if c not in cur.columns]
        require(runs, keys)
        runs = mask_foreign_factors(runs)
        cur = cur.merge(runs[["run_id", *keys]].drop_duplicates("run_id"), on="run_id", how="left")
    # A run shared by several points (same run_id) counts once per level.
    cur = cur.drop_duplicates(["run_id", factor, "wt_mm"])
    no_level = cur[factor].isna()
    not_applicable = {factor: int(cur.loc[no_level, "run_id"].nunique())}
    cur = cur[~no_level]
    missing = cur["value"].isna()
    if missing.any():
        excluded["missing value (curve points)"] = int(missing.sum())
        cur = cur[~missing]
    binned = 0
    if max_levels is not None:
        per_run = cur.drop_duplicates("run_id")[["run_id", factor]]
        centre, was_binned = _levels(per_run[factor], max_levels, max_levels)  # each run's range's mean
        if was_binned:
            cur = cur.assign(**{factor: cur["run_id"].map(dict(zip(per_run["run_id"], centre)))})
            binned = int(centre.nunique())
    g = cur.groupby(by_keys(by) + [factor, "wt_mm"], sort=True)["value"]
    out = g.agg(mean="mean", std="std", count="count").reset_index().rename(columns={factor: "level"})
    return stamp(out, excluded, int(cur["run_id"].nunique()), factor=factor, quantity=quantity,
                 unit="runs", not_applicable=not_applicable, binned=binned)


def curve_spread(ceff: pd.DataFrame) -> float:
    """Largest gap between two levels' mean curves at one WT, over the curves' own range (0: no effect).

    Parameters
    ----------
    ceff : DataFrame
        :func:`curve_effects`' result.
    """
    keys = [c for c in ceff.columns if c not in ("level", "wt_mm", "mean", "std", "count")]
    gaps = ceff.groupby([*keys, "wt_mm"])["mean"].agg(lambda v: float(v.max() - v.min()))
    span = float(ceff["mean"].max() - ceff["mean"].min()) if len(ceff) else 0.0
    return float(gaps.max()) / span if len(gaps) and span > 0 else 0.0


def level_label(value: object) -> str:
    """Short text of a level for legends and tables."""
    if isinstance(value, (float, np.floating)):
        return format(float(value), ".4g")
    return str(value)
