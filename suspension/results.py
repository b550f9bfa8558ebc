"""Reading a study's results: ``load_results("leyni")`` is ``runs.parquet`` as a DataFrame.

Columns: ``run_id, point, suspension``, ``replicate, road_seed`` (replicated
designs only), one per factor (named as in the study), the metrics (units in
their names), ``kin_max_error_pct`` (wheel-load error against the reference,
see ``study.kin_error``), ``status`` (ok | failed | infeasible | timeout),
``error`` and ``wall_s``. Rows of equal simulations share a run_id. The
kinetostatic curves of every feasible run are beside it in ``curves.parquet``.
"""
from __future__ import annotations

import os
from pathlib import Path

from .errors import UsageError


def results_root(results_dir: str | Path | None = None) -> Path:
    """Where study results live: the argument, $SUSPENSION_RESULTS, or ./results."""
    return Path(results_dir or os.environ.get("SUSPENSION_RESULTS", "results"))


def table_path(name_or_path: str | Path, results_dir: str | Path | None = None) -> Path:
    """``runs.parquet`` of a study given by name, results folder or table file."""
    given = Path(name_or_path)
    if given.is_file():
        return given
    if (given / "runs.parquet").is_file():
        return given / "runs.parquet"
    name = given.stem if given.suffix == ".yaml" else str(name_or_path)
    return results_root(results_dir) / name / "runs.parquet"


def load_results(name_or_path: str | Path, results_dir: str | Path | None = None, *, timeseries: bool = False):
    """The result table of a study (or, with ``timeseries=True``, its long-form signals).

    >>> from suspension import load_results
    >>> df = load_results("leyni")                     # results/leyni/runs.parquet
    >>> df.pivot_table(index="suspension", values="wheel_rise_max_mm")
    """
    import pandas as pd

    path = table_path(name_or_path, results_dir)
    if timeseries:
        path = path.with_name("timeseries.parquet")
    if not path.is_file():
        what = "time series" if timeseries else "results"
        raise UsageError(f"no {what} for '{name_or_path}' at {path}: run `suspension run {name_or_path}` first"
                         + (" with outputs: {timeseries: true}" if timeseries else ""))
    return pd.read_parquet(path)
