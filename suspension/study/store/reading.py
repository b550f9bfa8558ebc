"""Reading a study's results: the one reader of ``runs.parquet`` and what lies beside it.

``load_results("leyni")`` is ``runs.parquet`` as a DataFrame. Columns:
``run_id, point, suspension``, ``replicate, road_seed`` (replicated designs
only), one per factor (named as in the study), the metrics (units in their
names), ``kin_max_error_pct`` (wheel-load error against the reference, see
``study.kin_error``), the wheel-referenced numbers at sag and the resolved
``damper_match_k`` (``study.wheel_columns``), ``status`` (ok | failed |
infeasible | timeout), ``error`` and ``wall_s``. Rows of equal simulations
share a run_id. Beside it are ``manifest.json``, ``curves.parquet``
(kinetostatic curves of every feasible run) and, when asked for,
``timeseries.parquet``.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pandas as pd

from suspension.core.errors import UsageError
from suspension.core.folders import user_folder


def results_folder(name_or_path: str | Path, results_dir: str | Path | None = None) -> Path:
    """The results folder of a study given by name, study file, results folder or ``runs.parquet``.

    Parameters
    ----------
    name_or_path : str or Path
        ``"leyni"``, ``"studies/leyni.yaml"`` (its name is the file's stem),
        ``"results/leyni"`` or ``"results/leyni/runs.parquet"``.
    results_dir : str or Path, optional
        Root of the results by name (``--results``); default :func:`suspension.core.folders.user_folder`.

    Returns
    -------
    pathlib.Path
        The folder, whether or not it exists yet.
    """
    given = Path(name_or_path)
    if given.suffix == ".parquet" and given.is_file():
        return given.parent
    if (given / "runs.parquet").is_file():
        return given
    name = given.stem if given.suffix in (".yaml", ".yml") else str(name_or_path)
    return user_folder("results", results_dir) / name


def _missing(name_or_path, path: Path, what: str = "results", hint: str = "") -> UsageError:
    return UsageError(f"no {what} for '{name_or_path}' at {path}: run `suspension run {name_or_path}` first{hint}")


def load_results(name_or_path: str | Path, results_dir: str | Path | None = None, *,
                 timeseries: bool = False) -> "pd.DataFrame":
    """The result table of a study (or, with ``timeseries=True``, its long-form signals).

    Parameters
    ----------
    name_or_path : str or Path
        A study name, study file, results folder or table (see :func:`results_folder`).
    results_dir : str or Path, optional
        Root of the results by name; default ``$SUSPENSION_RESULTS``, else ``./results``.
    timeseries : bool
        Return ``timeseries.parquet`` (``run_id, t_s, signal, value``) instead.

    Returns
    -------
    pandas.DataFrame

    >>> from suspension import load_results
    >>> df = load_results("leyni")                     # results/leyni/runs.parquet
    >>> df.equals(load_results("studies/leyni.yaml")) and df.equals(load_results("results/leyni"))
    True
    >>> sorted(df.suspension)
    ['eccentric', 'reference']
    """
    folder = results_folder(name_or_path, results_dir)
    path = folder / ("timeseries.parquet" if timeseries else "runs.parquet")
    if not path.is_file():
        raise _missing(name_or_path, path, "time series" if timeseries else "results",
                       " with outputs: {timeseries: true}" if timeseries else "")
    return _table(path)


def _table(path: Path) -> "pd.DataFrame":
    """A derived table, never read through a symlink; a damaged one is a UsageError saying what rebuilds it."""
    import pandas as pd

    if path.is_symlink():
        raise UsageError(f"{path}: is a symlink; not read through it (`suspension run` removes it and rebuilds "
                         "the table from the index)")
    try:
        return pd.read_parquet(path)
    except (OSError, ValueError) as err:  # pyarrow's ArrowInvalid is a ValueError
        raise UsageError(f"{path}: unreadable table ({type(err).__name__}); `suspension run` rebuilds it "
                         "from the index") from None


def read_results(name_or_path: str | Path, results_dir: str | Path | None = None
                 ) -> "tuple[pd.DataFrame, dict[str, Any], pd.DataFrame | None, pd.DataFrame | None]":
    """Everything stored for a study: ``(runs, manifest, curves or None, timeseries or None)``.

    Parameters are those of :func:`load_results`. The manifest is ``{}`` when
    there is none (a folder written by hand); a missing ``runs.parquet`` is a
    UsageError naming the path.
    """
    folder = results_folder(name_or_path, results_dir)
    runs_path = folder / "runs.parquet"
    if not runs_path.is_file():
        raise _missing(name_or_path, runs_path)
    try:
        manifest = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        manifest = {}
    optional = [_table(folder / n) if (folder / n).is_file() else None
                for n in ("curves.parquet", "timeseries.parquet")]
    return _table(runs_path), manifest, optional[0], optional[1]


def resolved_study(manifest: dict | None) -> dict:
    """The study a manifest was made from: ``resolved_study`` (the store's), else ``study`` when a mapping, else {}."""
    manifest = manifest or {}
    study = manifest.get("resolved_study", manifest.get("study"))
    return study if isinstance(study, dict) else {}
