"""Pareto front (non-dominated rows) of a result table over several responses.

A row dominates another when it is at least as good in every objective and
strictly better in one. Rows that tie in every objective do not dominate each
other, so duplicates on the front are all kept.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from .table import AnalysisError, split_usable, stamp

#: Better direction of responses where it is "max"; every other response is minimised
#: (accelerations, rises, RMS, VDV, load coefficient, lift-off time, kinematic error).
MAXIMISE = frozenset({"tire_load_min_N"})


def default_sense(response: str) -> str:
    """``"max"`` for responses where more is better (minimum tire load), else ``"min"``."""
    return "max" if response in MAXIMISE else "min"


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


def pareto(df: pd.DataFrame, objectives: dict) -> pd.DataFrame:
    """The non-dominated rows of ``df`` for ``objectives``.

    Parameters
    ----------
    df : DataFrame
        Tidy result table (all suspensions compete on one front; filter first
        for a front per suspension).
    objectives : dict
        ``{response: "min" | "max"}``, at least two, e.g.
        ``{"wheel_acc_rms_ms2": "min", "tire_load_min_N": "max"}``.

    Returns
    -------
    DataFrame
        The front rows (all columns), sorted by the first objective, best
        first. ``attrs``: ``excluded``, ``n_used`` (rows compared),
        ``objectives``.
    """
    if len(objectives) < 2:
        raise AnalysisError("pareto: give at least two objectives {response: 'min'|'max'}")
    for name, sense in objectives.items():
        if sense not in ("min", "max"):
            raise AnalysisError(f"pareto: objective {name!r} must be 'min' or 'max', got {sense!r}")
    used, excluded = split_usable(df, list(objectives))
    sign = np.array([1.0 if s == "min" else -1.0 for s in objectives.values()])
    f = used[list(objectives)].to_numpy(dtype=float) * sign
    front = used[non_dominated(f)] if len(used) else used
    first, sense = next(iter(objectives.items()))
    front = front.sort_values(first, ascending=(sense == "min"), kind="stable")
    return stamp(front, excluded, len(used), objectives=dict(objectives))
