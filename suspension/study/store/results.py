"""``open_results``: everything stored for a study, as DataFrames and a dict."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pandas as pd
    import xarray


@dataclass
class Results:
    """A study's results folder, read once.

    Two views of the one stored table, so that counting is explicit: points
    that differ only in another suspension's factor share one simulation
    (``spring_rate_speed``: the reference runs once per speed, not once per
    eccentric spring rate), so its rows repeat one run_id.

    Attributes
    ----------
    folder : Path
        ``results/NAME`` (or wherever the results were given).
    table : pandas.DataFrame
        ``runs.parquet`` as stored: one row per (point, suspension); see
        :func:`suspension.load_results`.
    manifest : dict
        ``manifest.json`` (study hash, resolved study, versions, commit, host, start, end).
    curves : pandas.DataFrame
        ``curves.parquet``: kinetostatic curves of every feasible run (empty when none).
    timeseries : pandas.DataFrame
        ``timeseries.parquet``, ``run_id, t_s, signal, value`` (empty unless the
        study asked for ``outputs: {timeseries: true}``).
    summary : dict
        What the run that returned these results did (empty from :func:`open_results`).

    >>> import pandas as pd
    >>> r = Results(Path("."), pd.DataFrame({"run_id": ["a", "b", "a"], "point": [0, 0, 1],
    ...             "suspension": ["reference", "eccentric", "reference"], "status": "ok"}), {},
    ...             pd.DataFrame(), pd.DataFrame())
    >>> r.points.shared_run.tolist()                    # one row per design point and suspension
    [True, False, True]
    >>> r.points.groupby("suspension").size().tolist()  # rows per suspension: the reference's run twice
    [1, 2]
    >>> r.runs.groupby("suspension").size().tolist()    # simulations per suspension
    [1, 1]
    """

    folder: Path
    table: "pd.DataFrame"
    manifest: dict[str, Any]
    curves: "pd.DataFrame"
    timeseries: "pd.DataFrame"
    summary: dict[str, Any] = field(default_factory=dict)

    @property
    def points(self) -> "pd.DataFrame":
        """One row per (design point, suspension), with ``shared_run``: True where the row's
        run_id is on another row too (the same simulation, counted there as well)."""
        t = self.table
        shared = t["run_id"].duplicated(keep=False) if "run_id" in t.columns else False
        return t.assign(shared_run=shared)

    @property
    def runs(self) -> "pd.DataFrame":
        """One row per simulation (distinct run_id, at its first point), with ``n_points``: the
        design points it stands for. Means and counts per suspension or factor level go here."""
        t = self.table
        if "run_id" not in t.columns:
            return t.assign(n_points=1)
        counts = t["run_id"].map(t["run_id"].value_counts())
        return t.assign(n_points=counts.to_numpy()).drop_duplicates("run_id").reset_index(drop=True)

    @property
    def factors(self) -> list[str]:
        """The study's factor columns, in file order (empty for a single point)."""
        design = (self.manifest.get("resolved_study") or {}).get("design") or {}
        return [f for f in (design.get("factors") or {}) if f in self.table.columns]

    def to_xarray(self, status: str = "ok") -> "xarray.Dataset":
        """The runs of a grid design (``full_factorial``) as an xarray Dataset.

        Dimensions are ``suspension`` and the factors; variables the numeric
        columns. Rows of another status are left out (their metrics are NaN
        anyway); pass ``status=None`` to keep every row. Needs xarray
        (``pip install xarray``), which the package does not require.

        >>> import suspension as s
        >>> r = s.open_results("leyni")
        >>> try:
        ...     ds = r.to_xarray()
        ... except s.UsageError as err:      # xarray not installed, or not a grid
        ...     ds = str(err)
        """
        from suspension.core.errors import UsageError

        design = (self.manifest.get("resolved_study") or {}).get("design") or {}
        method = design.get("method", "full_factorial") if design else "single point"
        if method not in ("full_factorial", "single point"):
            raise UsageError(f"to_xarray: needs a grid design (full_factorial), this study's is {method}")
        try:
            import xarray  # noqa: F401 -- pandas' to_xarray needs it
        except ImportError:
            raise UsageError("to_xarray: needs xarray, which is not installed: pip install xarray") from None
        rows = self.table if status is None else self.table[self.table["status"] == status]
        dims = ["suspension", *self.factors]
        numeric = [c for c in rows.select_dtypes("number").columns if c not in dims and c != "point"]
        return rows.set_index(dims)[numeric].to_xarray()


def open_results(study_or_path: str | Path, results: str | Path | None = None) -> Results:
    """Everything stored for a study: runs, curves and time series tables, manifest.

    Parameters
    ----------
    study_or_path : str or Path
        A study name (``"leyni"``), a study file (``"studies/leyni.yaml"``) or a
        results folder (``"results/leyni"``).
    results : str or Path, optional
        Root of the results by name; default ``$SUSPENSION_RESULTS``, else ``./results``.

    Returns
    -------
    Results

    >>> import suspension as s
    >>> r = s.open_results("leyni")          # after s.run_study("leyni")
    >>> sorted(r.runs.suspension)
    ['eccentric', 'reference']
    >>> r.manifest["study"]
    'leyni'
    """
    import pandas as pd

    from suspension.study.store.reading import read_results, results_folder

    runs, manifest, curves, timeseries = read_results(study_or_path, results)
    return Results(folder=results_folder(study_or_path, results), table=runs, manifest=manifest,
                   curves=curves if curves is not None else pd.DataFrame(),
                   timeseries=timeseries if timeseries is not None else
                   pd.DataFrame({"run_id": [], "t_s": [], "signal": [], "value": []}))
