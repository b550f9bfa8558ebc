"""A study's ``responses:``: the result columns its analysis is about.

``suspension report`` shows these unless ``--response`` is given, so a study
made for one question (e.g. Sobol indices of two responses) reports on that
question. Names are checked against what a run's table can hold: the metrics
and the responses the driver derives (:data:`RESULT_COLUMNS`).
"""
from __future__ import annotations

from suspension.core.fields import suggest

from suspension.kinetostatics.chain_drive import COLUMNS as DRIVE_COLUMNS
from suspension.kinetostatics.wheel_referenced import COLUMNS as WHEEL_COLUMNS

from typing import Any
#: Responses the study driver computes beside the metrics (suspension.study.store.kin_error,
#: .wheel_columns, whose first is the kinetostatic sag ``sag_kin_mm``, then the chain drive's);
#: ``runs.parquet`` has them after the metric columns.
RESULT_COLUMNS = ("kin_max_error_pct", *WHEEL_COLUMNS, *DRIVE_COLUMNS)
#: Kinetostatic columns some runs add (an optimisation's pre-pass, a kinetostatic-only study's runs).
KINETOSTATIC_COLUMNS = ("safety_factor_worst", "sag_travel_pct")


def known_responses() -> list[str]:
    from suspension.signals.metrics import METRIC_NAMES

    return [*METRIC_NAMES, *RESULT_COLUMNS, *KINETOSTATIC_COLUMNS]


def check_responses(study: Any, value: object) -> list[str]:
    """The validated list (problems added to ``study``); [] when absent."""
    if value is None:
        return []
    if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
        study.problem("must be a non-empty list of result column names", "responses")
        return []
    known = known_responses()
    for name in value:
        if name not in known:
            study.problem(f"unknown response '{name}'{suggest(name, known)}", "responses")
    return list(value)
