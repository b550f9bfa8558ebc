"""Objective and constraint values of a trial, and its constraint violations.

Optuna's convention: a constraint value <= 0 is satisfied. Ours is relative,
``(value - bound) / |bound|`` for ``value <= bound`` (and the mirror for
``>=``), so that constraints in N, mm and % weigh alike when NSGA-II ranks
infeasible trials by their total violation; a bound of 0 is taken absolutely.
A quantity the trial does not have (the multibody metrics of a trial rejected
in the pre-pass) counts as satisfied: its violation is not known, and the
trial is already infeasible through the constraint that rejected it. A trial
whose geometry cannot move violates everything by :data:`INFEASIBLE`.
"""
from __future__ import annotations

from typing import Any, Iterable, Sequence

import math

from suspension.core.delta import delta_pct
from suspension.kinetostatics.chain_drive import COLUMNS as DRIVE_COLUMNS

#: Columns the pre-pass adds to an optimisation's rows (beside the metrics; see .prepass).
COLUMNS = ("safety_factor_worst", "sag_travel_pct")
#: Everything known before the multibody run: constraints on these reject a trial early
#: (the chain drive's columns too: kinetostatics of the trial's params and tire).
CHEAP = ("kin_max_error_pct", *COLUMNS, *DRIVE_COLUMNS)

#: Violation told for a geometry that cannot move: worse than any design whose loop closes
#: short of breaking a constraint by 100 times its bound.
INFEASIBLE = 100.0


def value_of(quantity: Any, values: dict, reference: dict) -> float:
    """A quantity of a trial from its column ``values`` and the reference row's."""
    x = float(values.get(quantity.column, math.nan))
    if not quantity.delta:
        return x
    return delta_pct(x, float(reference.get(quantity.column, math.nan)))


def bound_of(constraint: Any, params: dict) -> float:
    return constraint.bound if isinstance(constraint.bound, float) else float(params[constraint.bound])


def violation(constraint: Any, values: dict, reference: dict, params: dict) -> float:
    """Relative violation (<= 0: satisfied); 0 for a quantity the trial has not got."""
    x = value_of(constraint.quantity, values, reference)
    if math.isnan(x):
        return 0.0
    b = bound_of(constraint, params)
    excess = x - b if constraint.op == "<=" else b - x
    return excess / abs(b) if b != 0 else excess


def cheap(constraint: Any) -> bool:
    """Known in the pre-pass (no Exudyn run needed)."""
    return constraint.quantity.column in CHEAP


def broken(constraints: Iterable[Any], values: dict, reference: dict, params: dict) -> list[str]:
    """Texts of the constraints ``values`` break, e.g. ``kin_max_error_pct 4.21 > 3.8``."""
    out = []
    for c in constraints:
        if violation(c, values, reference, params) > 0:
            x = value_of(c.quantity, values, reference)
            out.append(f"{c.quantity.name} {x:.4g} {'>' if c.op == '<=' else '<'} {bound_of(c, params):.4g}")
    return out


def violations(constraints: Sequence[Any], values: dict, reference: dict, params: dict,
               feasible: bool = True) -> list[float]:
    if not feasible:
        return [INFEASIBLE] * len(constraints)
    return [violation(c, values, reference, params) for c in constraints]


def as_data(constraints: Iterable[Any], params: dict, reference: dict) -> list[dict]:
    """Constraints as plain data for a worker (:func:`.prepass.task`): bounds resolved, Δ's reference value."""
    return [{"column": c.quantity.column, "delta": c.quantity.delta, "op": c.op, "bound": bound_of(c, params),
             "reference": float(reference.get(c.quantity.column, math.nan))} for c in constraints]
