"""Long rows of ``curves.parquet`` from a kinetostatic solution (the store calls this).

``results/NAME/curves.parquet`` holds, per run, the curves of
:func:`suspension.kinetostatics.solve` over the travel in long form
``run_id, point, suspension, wt_mm, quantity, value`` so that curves of any
number of runs stack in one table and ``curve_effects`` can average them per
factor level.
"""
from __future__ import annotations

import numpy as np

#: Curve quantities stored per run, as named in the kinetostatics solution.
QUANTITIES = ("lever_ratio", "wheel_load_N", "wheel_rate_N_per_mm")
COLUMNS = ("run_id", "point", "suspension", "wt_mm", "quantity", "value")


def curves_records(run_id: str, point: int, suspension: str, sol: dict) -> list[dict]:
    """Rows of ``curves.parquet`` for one run.

    Parameters
    ----------
    run_id, point, suspension
        The run's keys, as in ``runs.parquet``.
    sol : dict
        ``kinetostatics.solve(params)``: equal-length arrays ``wt_mm`` and each
        of :data:`QUANTITIES` (other keys are ignored).

    Returns
    -------
    list of dict
        ``len(wt_mm) * len(QUANTITIES)`` plain-Python rows (str, int, float
        only, so they cross process boundaries and pickle cheaply), quantity-major.

    Raises
    ------
    ValueError
        A quantity is missing or its length differs from ``wt_mm``.
    """
    wt = np.asarray(sol["wt_mm"], dtype=float).ravel()
    rows = []
    for q in QUANTITIES:
        if q not in sol:
            raise ValueError(f"curves_records: solution has no {q!r}")
        values = np.asarray(sol[q], dtype=float).ravel()
        if values.shape != wt.shape:
            raise ValueError(f"curves_records: {q} has {values.size} values for {wt.size} WT points")
        rows.extend({"run_id": str(run_id), "point": int(point), "suspension": str(suspension),
                     "wt_mm": float(w), "quantity": q, "value": float(v)}
                    for w, v in zip(wt, values))
    return rows
