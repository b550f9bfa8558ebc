"""Pareto front (non-dominated rows) of a result table over several responses.

A row dominates another when it is at least as good in every objective and
strictly better in one. Rows that tie in every objective do not dominate each
other, so duplicates on the front are all kept. Which way is better comes from
one table, :mod:`suspension.core.names` (``better``); a response it gives no
direction (the sag, a shock travel) must be given one explicitly.
Limits (``{"kin_max_error_pct": "<= 3.8"}``, see :mod:`.limits`) keep rows
that break them off the front, and the exclusion record says how many each removed.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from suspension.core import names
from suspension.analysis.limits import Limit, apply_limits
from suspension.analysis.table import AnalysisError, split_usable, stamp


def non_dominated(f: np.ndarray, chunk: int = 512) -> np.ndarray:
    """Boolean mask of the non-dominated rows of ``f`` (n, m), every column minimised."""
    n = len(f)
    keep = np.ones(n, dtype=bool)
    for start in range(0, n, chunk):
        block = f[start:start + chunk]                    # (c, m)
        # le[i, j]: row j is <= row i everywhere; lt: strictly < somewhere.
        le = np.all(f[None, :, :] <= block[:, None, :], axis=2)
        lt = np.any(f[None, :, :] < block[:, None, :], axis=2)
        keep[start:start + chunk] = ~np.any(le & lt, axis=1)
    return keep


def senses(objectives: Sequence[str] | Mapping[str, str]) -> dict[str, str]:
    """``{response: "min" | "max"}`` of a list of responses (directions from names.py) or a dict.

    Raises
    ------
    AnalysisError
        A listed response without a direction in :mod:`suspension.core.names`, or a
        dict value other than ``"min"`` / ``"max"``.
    """
    if isinstance(objectives, str):
        raise AnalysisError("pareto: give a list of responses or a {response: 'min'|'max'} dict, "
                            f"not one name ({objectives!r})")
    if isinstance(objectives, Mapping):
        out = dict(objectives)
    else:
        out = {}
        for name in objectives:
            sense = names.sense(name)
            if sense is None:
                raise AnalysisError(f"pareto: {name!r} has no better direction in suspension/core/names.py; "
                                    f"give it explicitly, e.g. {{{name!r}: 'min'}}")
            out[name] = sense
    for name, sense in out.items():
        if sense not in ("min", "max"):
            raise AnalysisError(f"pareto: objective {name!r} must be 'min' or 'max', got {sense!r}")
    return out


def pareto(df: pd.DataFrame, objectives: Sequence[str] | Mapping[str, str],
           limits: Mapping[str, str] | Sequence[Limit] | None = None) -> pd.DataFrame:
    """The non-dominated rows of ``df`` for ``objectives``, among the rows that meet ``limits``.

    Parameters
    ----------
    df : DataFrame
        Tidy result table (all suspensions compete on one front; filter first
        for a front per suspension).
    objectives : list of str or dict
        At least two responses: ``["wheel_acc_max_ms2", "tire_load_min_ratio"]``
        (each one's direction from :func:`suspension.core.names.sense`), or
        ``{response: "min" | "max"}`` for responses without one.
    limits : dict or list of Limit, optional
        ``{column: "<= X" | ">= X" | "LOW .. HIGH"}`` (the grammar of a study's
        ``analysis.constraints``) or :func:`.limits.parse_limits`' result: only
        rows meeting every limit compete.

    Returns
    -------
    DataFrame
        The front rows (all columns), sorted by the first objective, best
        first. ``attrs``: ``excluded`` (with the rows each limit removed),
        ``n_used`` (rows compared), ``objectives``, ``limits``.
    """
    objectives = senses(objectives)
    if len(objectives) < 2:
        raise AnalysisError("pareto: give at least two objectives (responses, or {response: 'min'|'max'})")
    used, excluded = split_usable(df, list(objectives))
    used, removed, applied = apply_limits(used, limits or {})
    excluded.update(removed)
    sign = np.array([1.0 if s == "min" else -1.0 for s in objectives.values()])
    f = used[list(objectives)].to_numpy(dtype=float) * sign
    front = used[non_dominated(f)] if len(used) else used
    first, sense = next(iter(objectives.items()))
    front = front.sort_values(first, ascending=(sense == "min"), kind="stable")
    return stamp(front, excluded, len(used), objectives=dict(objectives), limits=applied)
