"""Analysis of variance of a design: which factors move a response, and by how much.

The table every DoE tool shows first (Minitab, JMP, Design-Expert): per term
its type II sum of squares, its share of the total variation (% contribution),
degrees of freedom, and F and p against the residual where one is left.
"""
from __future__ import annotations

import itertools

import pandas as pd

from suspension.analysis.effects import by_keys, group_name, split_groups, factor_levels
from suspension.analysis.columns import resolve_factors
from suspension.analysis.table import split_usable, stamp


def _crossed(levels: dict, a: str, b: str, rows) -> bool:
    """Whether every level of ``a`` meets every level of ``b`` in ``rows``."""
    la, lb = levels[a].loc[rows], levels[b].loc[rows]
    return len(set(zip(la, lb))) == la.nunique() * lb.nunique()


def anova(df: pd.DataFrame, response: str, factors=None, by: str | None = None, *,
          interactions: bool | None = None, bins: int = 5, max_levels: int = 12) -> pd.DataFrame:
    """Type II ANOVA of ``response`` on the design's factors, per ``by`` group.

    Parameters
    ----------
    df : DataFrame
        The tidy result table.
    response : str
        Response column.
    factors : list of str, optional
        Factor columns; default every varying recognised factor (except ``by``).
        Continuous factors with more than ``max_levels`` values are binned into
        ``bins`` levels, as in :func:`~suspension.analysis.effects.main_effects`.
    by : str, optional
        Split column (typically ``"suspension"``): one table per group.
    interactions : bool, optional
        Add every two-way term. Default: when each pair of factors is fully
        crossed in the group's rows and a residual degree of freedom is left
        (a full factorial without replicates keeps its two-way terms only when
        three or more factors leave room for them).

    Returns
    -------
    DataFrame
        ``[by], term, sum_sq, df, contribution_pct, F, p``: terms (factor
        columns, ``"a x b"`` for a two-way term) by sum of squares, largest
        first, then ``Residual``. ``contribution_pct`` is 100 SS / SS_total
        (on an unbalanced design type II terms need not add up to 100 %).
        F and p are NaN without a residual (or when the model is exact).
        ``attrs``: ``excluded``, ``n_used``, ``binned``, ``r2`` ``{group: R²}``,
        ``interactions`` ``{group: bool}``.
    """
    from suspension.analysis.linear_model import Model

    used, excluded = split_usable(df, [response] + by_keys(by))
    used = used.reset_index(drop=True)
    factors = resolve_factors(used, factors, exclude=by_keys(by))
    levels, binned = factor_levels(used, factors, bins, max_levels)
    frames, r2, with_pairs = [], {}, {}
    for key, group in split_groups(used, by):
        terms = [f for f in factors if levels[f].loc[group.index].notna().all()
                 and levels[f].loc[group.index].nunique() > 1]
        if not terms:
            continue
        rows = group.index
        pairs = list(itertools.combinations(terms, 2))
        wanted = interactions
        if wanted is None:
            k = 1 + sum(levels[f].loc[rows].nunique() - 1 for f in terms)
            k += sum((levels[a].loc[rows].nunique() - 1) * (levels[b].loc[rows].nunique() - 1) for a, b in pairs)
            wanted = bool(pairs) and all(_crossed(levels, a, b, rows) for a, b in pairs) and len(rows) > k
        model = Model(group[response], {f: levels[f].loc[rows] for f in terms}, pairs if wanted else ())
        table = model.anova()
        if by is not None:
            table.insert(0, by, key)
        frames.append(table)
        r2[group_name(key)] = model.r2
        with_pairs[group_name(key)] = bool(wanted and model.pairs)
    cols = [*by_keys(by), "term", "sum_sq", "df", "contribution_pct", "F", "p"]
    result = pd.concat(frames, ignore_index=True)[cols] if frames else pd.DataFrame(columns=cols)
    return stamp(result, excluded, len(used), binned=binned, response=response, r2=r2,
                 interactions=with_pairs)
