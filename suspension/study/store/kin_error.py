"""``kin_max_error_pct``: how far each row's wheel-load curve is from the reference.

The paper judges the eccentric by its wheel-load curve against the reference
suspension's (the fit's objective, ``kinetostatics.compare.wheel_load_error``).
This makes that a response of every row, so that a study can ask which
dimensions move the eccentric away from the curve it was fitted to.

The reference is the study's first reference-kind suspension *template*, with
the study's ``set`` overrides but without any factor level, or the shipped
``reference`` template when the study has none. A fixed baseline, on purpose:
against the varied reference the error would mix the two suspensions' factors.
Reference-kind rows get NaN (their error against themselves, or a sibling, is
not the question), and so do rows without curves (infeasible geometry).

Both curves are compared on a common WT grid: the :data:`curves.STEP_MM` grid
up to the shorter of the two travels (the two curves are interpolated onto it,
which is exact where the grids coincide, i.e. always for equal travels).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import math

import numpy as np

from suspension.study.store import curve_records as run_curves

if TYPE_CHECKING:
    from suspension.config.study.parse import Study
    from suspension.config.templates import Template

COLUMN = "kin_max_error_pct"  # one of config.responses.RESULT_COLUMNS
REFERENCE_KIND = "reference"


def reference_template(study: Study) -> Template:
    """The template the errors are measured against (see module doc)."""
    for member in study.members.values():
        if member.template.kind == REFERENCE_KIND:
            return member.template
    from suspension.config.templates import load_suspension

    return load_suspension(REFERENCE_KIND)


def reference_curve(study: Study) -> dict | None:
    """The reference's stored-form curve (lists), or None if it cannot be solved."""
    return run_curves.solve_curves(reference_template(study).params)


def _on(grid: np.ndarray, curve: dict) -> dict:
    wt = np.asarray(curve["wt_mm"], dtype=float)
    return {"wt_mm": grid, "wheel_load_N": np.interp(grid, wt, np.asarray(curve["wheel_load_N"], dtype=float))}


def max_error_pct(reference: dict | None, curve: dict | None) -> float:
    """Max |relative wheel-load difference| of ``curve`` against ``reference`` (%), NaN without both."""
    from suspension.kinetostatics.curve_error import wheel_load_error

    if reference is None or curve is None:
        return math.nan
    end = min(reference["wt_mm"][-1], curve["wt_mm"][-1])
    n = int(math.floor(end / run_curves.STEP_MM + 1e-9))
    grid = np.arange(n + 1) * run_curves.STEP_MM
    if grid[-1] < end - 1e-9:
        grid = np.append(grid, end)  # a travel that is not a multiple of the step keeps its end
    return 100.0 * wheel_load_error(_on(grid, reference), _on(grid, curve))["max_rel"]


def errors(rows_by_id: dict, reference: dict | None, read_curve: Callable[[str], dict | None]) -> dict[str, float]:
    """``{run_id: kin_max_error_pct}`` for planned rows; ``read_curve(run_id)`` gives a stored curve or None."""
    out = {}
    for run_id, row in rows_by_id.items():
        if run_curves.params_of(row).get("kind") == REFERENCE_KIND:
            out[run_id] = math.nan
        else:
            out[run_id] = max_error_pct(reference, read_curve(run_id))
    return out
