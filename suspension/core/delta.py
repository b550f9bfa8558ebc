"""Differences between suspensions: the one rule every table, report and optimisation uses.

Δ % = 100 (x - x_ref) / x_ref, where x_ref is the reference suspension's value at
the same design point. A reference value of 0 gives NaN (no relative change of
nothing), as does a missing reference row. Pure pandas/numpy, no other project
imports, so every floor can use it.

>>> import pandas as pd
>>> runs = pd.DataFrame({"point": [0, 0, 1, 1],
...                      "suspension": ["reference", "eccentric", "reference", "eccentric"],
...                      "wheel_acc_max_ms2": [200.0, 190.0, 250.0, 260.0]})
>>> delta_table(runs, ["wheel_acc_max_ms2"], by="point")
   point suspension  wheel_acc_max_ms2
0      0  reference                0.0
1      0  eccentric               -5.0
2      1  reference                0.0
3      1  eccentric                4.0
>>> round(delta_pct(37.45, 36.96), 3)
1.326
"""
from __future__ import annotations

from typing import Iterable, overload

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

#: Name of the suspension the differences are taken against, unless told otherwise.
REFERENCE = "reference"


@overload
def delta_pct(x: float, x_ref: float) -> float: ...
@overload
def delta_pct(x: ArrayLike, x_ref: ArrayLike) -> float | np.ndarray: ...
def delta_pct(x: ArrayLike, x_ref: ArrayLike) -> float | np.ndarray:
    """Relative difference 100 (x - x_ref) / x_ref [%], NaN where x_ref is 0 or NaN.

    Parameters
    ----------
    x, x_ref : float or array_like
        Value of a suspension and of the reference at the same design point.

    Returns
    -------
    float or ndarray
    """
    x, x_ref = np.asarray(x, dtype=float), np.asarray(x_ref, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(x_ref != 0.0, 100.0 * (x - x_ref) / np.where(x_ref != 0.0, x_ref, 1.0), np.nan)
    return float(out) if out.ndim == 0 else out


def delta_table(df: pd.DataFrame, columns: Iterable[str], *, by: str | Iterable[str] | None = None,
                reference: str = REFERENCE,
                suspension_col: str = "suspension") -> pd.DataFrame:
    """Δ % of ``columns`` for every row against the reference row at the same point.

    Parameters
    ----------
    df : DataFrame
        One row per (design point, suspension), e.g. ``runs.parquet``.
    columns : list of str
        Numeric columns to compare.
    by : str or list of str, optional
        Columns that identify a design point; None: all rows are one point.
    reference : str
        Value of ``suspension_col`` on the reference rows.
    suspension_col : str
        Column naming the suspension.

    Returns
    -------
    DataFrame
        ``by`` columns, ``suspension_col`` and one Δ % column per name in ``columns``,
        in the rows and index of ``df`` (the reference rows read 0, NaN where the
        point has no reference row or the reference value is 0).

    Raises
    ------
    ValueError
        If a point has more than one reference row.
    """
    keys = [] if by is None else ([by] if isinstance(by, str) else list(by))
    columns = list(columns)
    ref = df[df[suspension_col] == reference]
    if keys and ref.duplicated(keys).any() or not keys and len(ref) > 1:
        raise ValueError(f"delta_table: more than one {reference!r} row at a point")
    if keys:
        ref_vals = ref.set_index(keys)[columns]
        aligned = ref_vals.reindex(pd.MultiIndex.from_frame(df[keys]) if len(keys) > 1 else df[keys[0]])
        aligned.index = df.index
    else:
        row = ref[columns].iloc[0] if len(ref) else pd.Series(np.nan, index=columns)
        aligned = pd.DataFrame([row.values] * len(df), index=df.index, columns=columns)
    out = df[keys + [suspension_col]].copy()
    for c in columns:
        out[c] = delta_pct(df[c].to_numpy(dtype=float), aligned[c].to_numpy(dtype=float))
    return out
