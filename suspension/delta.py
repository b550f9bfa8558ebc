"""Δ % between suspensions: 100 (x - x_ref) / x_ref, against the reference row at the same point.

The one definition every table and summary uses (DESIGN.md, "Results").
"""
from __future__ import annotations

import numpy as np


def delta_pct(value, reference):
    """``100 (value - reference) / reference``; NaN where the reference is 0 or NaN.

    Parameters
    ----------
    value, reference : float or array_like
        The suspension's and the reference suspension's values at the same design point.

    Returns
    -------
    float or ndarray
        Relative difference [%].
    """
    x = np.asarray(value, dtype=float)
    ref = np.asarray(reference, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(ref != 0.0, 100.0 * (x - ref) / ref, np.nan)
    return float(out) if out.ndim == 0 else out
