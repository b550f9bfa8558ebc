"""Recognising factor and response columns in a study's tidy result table.

Factors are named as in the study, ``<owner>.<key path>`` (``scenario.speed_kmh``,
``eccentric.spring.rate_N_per_mm``): a column is a factor when its name
contains a dot. ``suspension`` is a factor like any other. Responses are the
numeric columns that are neither factors nor bookkeeping (``run_id``,
``point``, ``status``, ``wall_s``, ...), e.g. the metrics of
:data:`suspension.signals.metrics.METRIC_NAMES` and ``kin_max_error_pct``.
"""
from __future__ import annotations

from typing import Collection, Iterable

import pandas as pd

from suspension.signals.metrics import METRIC_NAMES
from suspension.analysis.table import AnalysisError, require

#: Columns the runner/store adds that are neither factors nor responses.
BOOKKEEPING = frozenset({"run_id", "point", "suspension", "status", "error", "wall_s",
                         "replicate", "road_seed", "seed", "started", "finished", "host"})

#: Responses a report shows when none are asked for, in this order, if present.
DEFAULT_RESPONSES = ("wheel_acc_max_ms2", "wheel_rise_max_mm", "tire_load_min_N",
                     "kin_max_error_pct")


def factor_columns(df: pd.DataFrame) -> list[str]:
    """All factor columns in table order: ``suspension`` (if present) and dotted names."""
    cols = [c for c in df.columns if isinstance(c, str) and "." in c]
    return (["suspension"] if "suspension" in df.columns else []) + cols


def response_columns(df: pd.DataFrame) -> list[str]:
    """Numeric non-factor, non-bookkeeping columns: metrics first, then the rest."""
    factors = set(factor_columns(df))
    numeric = [c for c in df.columns if c not in factors and c not in BOOKKEEPING
               and pd.api.types.is_numeric_dtype(df[c]) and not pd.api.types.is_bool_dtype(df[c])]
    metrics = [c for c in METRIC_NAMES if c in numeric]
    return metrics + [c for c in numeric if c not in metrics]


def default_responses(df: pd.DataFrame, limit: int = 3) -> list[str]:
    """Responses to show by default: :data:`DEFAULT_RESPONSES` with data, else the first ``limit``."""
    have = [c for c in response_columns(df) if df[c].notna().any()]
    chosen = [c for c in DEFAULT_RESPONSES if c in have]
    return chosen or have[:limit]


def is_numeric(series: pd.Series) -> bool:
    """True for a numeric (not boolean) factor."""
    return pd.api.types.is_numeric_dtype(series) and not pd.api.types.is_bool_dtype(series)


def varying(df: pd.DataFrame, factors: Iterable[str]) -> list[str]:
    """Those of ``factors`` taking more than one non-NaN value in ``df``."""
    return [f for f in factors if df[f].dropna().nunique() > 1]


def resolve_factors(df: pd.DataFrame, factors: str | Iterable[str] | None = None, exclude: Collection[str] = ()) -> list[str]:
    """The factors an analysis uses.

    Given explicitly, they are checked to exist and used as given (a constant
    one is kept: the caller asked for it). Otherwise every recognised factor
    that varies in ``df``, minus ``exclude`` (e.g. a grouping column).
    """
    if factors is not None:
        factors = [factors] if isinstance(factors, str) else list(factors)
        require(df, factors)
        return [f for f in factors if f not in exclude]
    found = varying(df, [f for f in factor_columns(df) if f not in exclude])
    if not found:
        raise AnalysisError("no varying factor column (a column named '<owner>.<key>', "
                            "or 'suspension') in the result table")
    return found
