"""Kinetostatic curves of every run: computed with its pre-pass, stored per run, compacted long.

``results/NAME/curves.parquet`` holds, per row of ``runs.parquet``, the curves
of :func:`suspension.kinetostatics.solve` over the travel in long form
``run_id, point, suspension, wt_mm, quantity, value`` so that curves of any
number of runs stack in one table and ``analysis.curve_effects`` can average
them per factor level.

A curve is a function of the suspension params alone (cheap with numpy), not
of the dynamic run. A run's curve comes from the solve that judged its
geometry, on the worker (:mod:`.worker_prepass`; this module is
therefore part of the model's hash); the driver computes it from the stored
params for runs stored before curves existed and for runs whose record came
back without it (a timeout, a dead worker). Infeasible runs have no curves:
their loop does not close over the travel.

The grid is coarse on purpose: :data:`STEP_MM` = 2 mm (86 points over 170 mm).
The curves are smooth (lever ratio and wheel load vary on a scale of tens of
mm), so a 2 mm grid draws them and locates their extremes to within 1 mm.

This module is the study layer's (the analysis reads the tables only).
"""
from __future__ import annotations

import hashlib
import json
from typing import Any, Mapping

import numpy as np

from suspension.kinetostatics import KinematicSolution

#: Curve quantities stored per run, as named in the kinetostatics solution.
QUANTITIES = ("lever_ratio", "wheel_load_N", "wheel_rate_N_per_mm")
COLUMNS = ("run_id", "point", "suspension", "wt_mm", "quantity", "value")
#: WT step of the stored curves (mm).
STEP_MM = 2.0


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
    rows: list[dict[str, Any]] = []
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


def curve_columns(run_id: str, point: int, suspension: str, curve: dict) -> dict[str, np.ndarray]:
    """The rows of :func:`curves_records` as columns (same order), for building big tables fast."""
    wt = np.asarray(curve["wt_mm"], dtype=float)
    n, q = wt.size, len(QUANTITIES)
    return {
        "run_id": np.full(n * q, str(run_id), dtype=object),
        "point": np.full(n * q, int(point), dtype=np.int64),
        "suspension": np.full(n * q, str(suspension), dtype=object),
        "wt_mm": np.tile(wt, q),
        "quantity": np.repeat(np.array(QUANTITIES, dtype=object), n),
        "value": np.concatenate([np.asarray(curve[k], dtype=float) for k in QUANTITIES]),
    }


def solve_curves(params: dict) -> dict | None:
    """``wt_mm`` and :data:`QUANTITIES` as float lists on the :data:`STEP_MM` grid, or None.

    None when the geometry cannot move over its travel (InfeasibleError) and,
    deliberately, for any other error: curves are an extra output, and a
    suspension whose curves cannot be computed must not fail the study; its
    row simply has none (``curve_effects`` counts such runs as excluded).
    """
    from suspension import kinetostatics

    try:
        return curve_of(kinetostatics.solve(params, step_mm=STEP_MM))
    except Exception:  # noqa: BLE001 -- see docstring
        return None


def judged_curve(params: dict) -> tuple[str | None, dict | None]:
    """The kinetostatic verdict on the curves' grid: (why it cannot move over its travel, or None; curve).

    One solve gives both, so a feasible geometry's curves come from the solve that
    judged it. The curve is None when infeasible, and also when a feasible
    solution is not finite (:func:`curve_of`); callers decide what that means.
    """
    from suspension import kinetostatics

    verdict, sol = kinetostatics.check_with_curves(params, step_mm=STEP_MM)
    if not verdict.feasible:
        at = f" at WT {verdict.wt_mm:.1f} mm" if verdict.wt_mm is not None else ""
        return verdict.reason + at, None
    return None, curve_of(sol)


def curve_of(sol: KinematicSolution | None) -> dict | None:
    """The stored form of a kinetostatic solution (float lists), or None if not finite."""
    if sol is None:
        return None
    table: Mapping[str, Any] = sol
    out = {k: np.asarray(table[k], dtype=float) for k in ("wt_mm", *QUANTITIES)}
    if not all(np.all(np.isfinite(v)) for v in out.values()):
        return None
    return {k: v.tolist() for k, v in out.items()}


def stored_text(curve: dict) -> tuple[str, str]:
    """(JSON text, its sha1) of a stored-form curve: what ``Store.write_curves`` stores and keys it by."""
    text = json.dumps(curve)
    return text, hashlib.sha1(text.encode()).hexdigest()


def geometry_key(params: dict) -> str:
    """One text per distinct suspension: runs sharing it share their kinetostatics."""
    return json.dumps(params, sort_keys=True, default=str)


def params_of(row: dict) -> dict:
    """The resolved suspension params of a planned row (the spec's, else the plan's)."""
    spec = row.get("spec")
    return spec["params"] if spec is not None else row["params"]
