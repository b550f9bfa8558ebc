"""Which rows of a result table an analysis may use, and how it says what it left out.

The convention every analysis function follows
----------------------------------------------
A result is a :class:`pandas.DataFrame` (or an object with an ``attrs`` dict,
like :class:`~suspension.analysis.surface.Surface`) whose ``attrs`` hold

``excluded``
    ``{reason: row count}`` of the rows the analysis did not use, e.g.
    ``{"status=failed": 3, "status=infeasible": 2, "missing wheel_acc_max_ms2": 1}``.
    Empty when every row was used. Reasons are ``status=<status>`` for runs
    that did not finish ok, then ``missing <column>`` for ok runs without a
    value the analysis needs (first missing column named), then
    :data:`SHARED` for rows repeating a simulation another row already counts.
``n_used``
    Rows that entered the computation (``attrs["unit"]`` says when the unit
    is another: ``runs`` for curves, ``points`` for sensitivity).
``not_applicable`` (where factors are involved)
    ``{factor: rows}``: ok rows where a factor is NaN because it belongs to
    another suspension. Those rows are not lost, they just have no level.

Nothing is dropped without being counted here; report.py prints these
counts next to every table and figure.
"""
from __future__ import annotations

from typing import Any, Iterable, TypeVar

import pandas as pd

from suspension.core.errors import SuspensionError

T = TypeVar("T", pd.DataFrame, pd.Series)

OK = "ok"
STATUSES = ("ok", "failed", "infeasible", "timeout")
#: Reason for rows that repeat a shared simulation (see :func:`dedupe_shared`).
SHARED = "shared run (same run_id at another point, counted once)"


class AnalysisError(SuspensionError):
    """A table cannot support the analysis asked for (wrong design, lost runs, ...)."""


def require(df: pd.DataFrame, columns: Iterable[str]) -> None:
    """Raise AnalysisError naming every column of ``columns`` the table lacks."""
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise AnalysisError(f"result table has no column {', '.join(map(repr, missing))}; "
                            f"columns are {', '.join(map(str, df.columns))}")


def split_usable(df: pd.DataFrame, needed: Iterable[str]) -> tuple[pd.DataFrame, dict]:
    """Rows with status ok and a value in every column of ``needed``.

    Returns
    -------
    used : DataFrame
        The usable rows (a copy, original index kept).
    excluded : dict
        ``{reason: count}`` as described in the module docstring.
    """
    needed = list(dict.fromkeys(needed))
    require(df, ["status", *needed])
    excluded: dict[str, int] = {}
    df, shared = dedupe_shared(mask_foreign_factors(df))
    status = df["status"].astype(str)
    counts = status[status != OK].value_counts()
    # Known statuses in contract order, then any other, so captions read the same every time.
    for s in sorted(counts.index, key=lambda s: (STATUSES.index(s) if s in STATUSES else 99, s)):
        excluded[f"status={s}"] = int(counts[s])
    keep = status == OK
    for col in needed:
        missing = keep & df[col].isna()
        if missing.any():
            excluded[f"missing {col}"] = int(missing.sum())
            keep &= ~missing
    if shared:
        excluded[SHARED] = shared
    return df[keep].copy(), excluded


def mask_foreign_factors(df: pd.DataFrame) -> pd.DataFrame:
    """NaN in every factor cell that belongs to another suspension.

    A factor ``<owner>.<key>`` whose owner is one of the table's suspensions
    only acts on that suspension's rows. Stores may write NaN there (the
    contract) or the design value (which the run ignores); masking here makes
    both read the same, so a reference row never gets a level of an eccentric
    factor that did not change it.
    """
    if "suspension" not in df.columns:
        return df
    names = set(df["suspension"].astype(str))
    owned = [c for c in df.columns if isinstance(c, str) and "." in c and c.split(".", 1)[0] in names]
    foreign = {c: df["suspension"].astype(str) != c.split(".", 1)[0] for c in owned}
    if not any(m.any() and df.loc[m, c].notna().any() for c, m in foreign.items()):
        return df
    df = df.copy()
    for c, m in foreign.items():
        if m.any():
            df[c] = df[c].where(~m)   # where() keeps the dtype's NaN (float) semantics
    return df


def dedupe_shared(df: pd.DataFrame) -> tuple[pd.DataFrame, int]:
    """Keep one row per shared run; return the table and the number of rows removed.

    The store gives every (point, suspension) a row, and points that differ
    only in another suspension's factor share one simulation (one run_id,
    identical factor values: the other suspension's are NaN). Counting such a
    run once per point would weight it several times in means and fake
    agreement in leave-one-out checks, so analyses count it once.
    """
    if "run_id" not in df.columns:
        return df, 0
    keys = ["run_id", *(c for c in df.columns if c == "suspension" or (isinstance(c, str) and "." in c))]
    dup = df.duplicated(subset=keys)
    return (df[~dup], int(dup.sum())) if dup.any() else (df, 0)


def stamp(result: T, excluded: dict, n_used: int, **extra: Any) -> T:
    """Attach the exclusion record to ``result`` and return it."""
    result.attrs["excluded"] = dict(excluded)
    result.attrs["n_used"] = int(n_used)
    for key, value in extra.items():
        result.attrs[key] = value
    return result


def describe_excluded(attrs: dict) -> str:
    """One line for captions: ``"40 rows used; excluded: status=failed 3"``."""
    excluded = attrs.get("excluded") or {}
    text = f"{attrs.get('n_used', '?')} {attrs.get('unit', 'rows')} used"
    if excluded:
        text += "; excluded: " + ", ".join(f"{k} {v}" for k, v in excluded.items())
    else:
        text += "; none excluded"
    na = attrs.get("not_applicable") or {}
    if any(na.values()):
        text += "; no level (other suspension's factor): " + ", ".join(
            f"{k} {v}" for k, v in na.items() if v)
    return text
