"""Curves of stored runs that lack them, filled by the driver while it plans.

The pre-pass of the runs to execute is the workers' (:mod:`.worker_prepass`);
a run stored before curves existed gets its curves here, without a simulation.
"""
from __future__ import annotations

from suspension.study.store import curve_records
from suspension.study.run.plan import PLAN_CACHE
from typing import TYPE_CHECKING


if TYPE_CHECKING:
    from suspension.study.store.store import Store


def fill_curve(store: Store, run_id: str, row: dict, solved: dict) -> None:
    """Store the curves of a planned, stored run that lacks them; ``solved`` keeps each geometry's (bounded)."""
    params = curve_records.params_of(row)
    key = curve_records.geometry_key(params)
    if key not in solved:
        if len(solved) > PLAN_CACHE:
            solved.clear()
        solved[key] = curve_records.solve_curves(params)
    if solved[key] is not None:
        store.write_curves(run_id, solved[key])
