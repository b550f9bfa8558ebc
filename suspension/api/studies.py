"""Studies from Python: run, validate, list, rerun, gc, report and compare (the nightly gate: :mod:`.nightly_gate`).

Each function is what one CLI command does, returning data instead of printing.
"""
from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, TextIO

from suspension.api.runs import Run
from suspension.study.store.results import Results, open_results

if TYPE_CHECKING:
    import pandas as pd


def run_study(study: str | Path, workers: int | None = None, executor: str | None = None,
              scheduler: str | None = None, results: str | Path | None = None, force: bool = False,
              retry: Iterable[str] | str = (), *, progress: TextIO | None = None,
              oversubscribe: bool = False) -> Results:
    """Run a study, skipping every run already stored; return its results.

    Parameters
    ----------
    study : str or Path
        A name (``./studies/NAME.yaml``, else a shipped study) or a study file.
    workers : int, optional
        Worker processes; default the study's ``execution.workers``, else the CPUs.
    executor : {"serial", "process", "dask"}, optional
        Default the study's ``execution.executor``, else ``process``.
    scheduler : str, optional
        An existing Dask scheduler, ``tcp://HOST:PORT`` (implies dask).
    results : str or Path, optional
        Root of the results; default ``$SUSPENSION_RESULTS``, else ``./results``.
    force : bool
        Run every run again, stored or not.
    retry : iterable of str, or str
        Stored statuses to run again, ``["failed", "timeout"]`` or ``"failed,timeout"``;
        a timeout row also runs again by itself when ``timeout_s`` was raised.
    progress : file, optional
        Where the progress bar goes; default stderr.
    oversubscribe : bool
        Start as many local workers as asked for, even more than the CPUs.

    Returns
    -------
    Results
        The study's tables (see :func:`open_results`), with ``summary`` (rows,
        runs executed and cached, statuses, wall time, ``line``).

    >>> import suspension as s
    >>> r = s.run_study("leyni", executor="serial", progress=io.StringIO())
    >>> r.runs.groupby("suspension").wheel_rise_max_mm.mean().index.tolist()
    ['eccentric', 'reference']
    """
    import warnings

    from suspension.core.errors import RunsFailedWarning
    from suspension.study.run.failures import failure_lines
    summary = execute(str(study), executor=executor, workers=workers, scheduler=scheduler, results_dir=results,
                      force=force, retry=retry, stream=progress, oversubscribe=oversubscribe)
    out = open_results(Path(summary["table"]).parent)
    summary["failures"] = failure_lines(out.runs, str(study), results)
    out.summary = summary
    if summary["failures"]:
        warnings.warn("\n".join(summary["failures"]), RunsFailedWarning, stacklevel=2)
    return out


def execute(study_ref, *, retry: Iterable[str] | str = (), _simulate: str | None = None, **options: Any) -> dict:
    """Run a study of either kind and return the runner's summary: the one place that tells them apart.

    A design study goes to :func:`suspension.study.run.runner.run`; an ``optimize:``
    study to :func:`suspension.study.optimize.loop.run_study`, which asks its trials
    in batches on the same store and executors (``retry`` does not apply: a
    trial is asked again only by a new optimisation). ``options`` are the runner's
    (``executor``, ``workers``, ``scheduler``, ``results_dir``, ``force``,
    ``stream``, ``oversubscribe``); ``_simulate`` is its test hook.
    """
    from suspension.study.run import runner

    study, points, inputs = runner.load(study_ref)
    if study.optimize is not None:
        from suspension.study.optimize import loop

        return loop.run_study(study, simulate=_simulate, **options)
    return runner.run((study, points, inputs), retry=retry, _simulate=_simulate, **options)


@dataclass
class Validation:
    """A study file checked and planned, nothing run (what ``suspension validate`` prints)."""

    file: str
    method: str
    replicates: int | None
    suspensions: list[str]
    points: "pd.DataFrame"      # one row per design point, a column per factor
    rows: int
    runs: int
    known: int                  # rows whose outcome is known without simulating
    stored: int                 # distinct runs already in the results
    design: list[dict[str, Any]]  # the points as planned, by value
    #: An optimisation's trial budget and problem, one line each (first: the summary); [] for a design.
    budget: list[str] = field(default_factory=list)
    #: A tolerance study's draws per point (its ``uncertainty.samples``), else None.
    draws: int | None = None

    @property
    def line(self) -> str:
        if self.budget:
            return self.budget[0]
        reps = f"{self.replicates} replicates (road seeds) x " if self.replicates else ""
        if self.draws:
            reps = f"({self.draws} draws + the nominal) x "
        known = f", {self.known} known infeasible or unresolvable" if self.known else ""
        return (f"{self.file}: valid; {self.method}, {len(self.points)} points x {reps}{len(self.suspensions)} "
                f"suspensions ({', '.join(self.suspensions)}) = {self.rows} rows, {self.runs} distinct runs"
                f"{known}; {self.stored} already stored")

    @property
    def details(self) -> list[str]:
        """The lines below :attr:`line`: an optimisation's problem, else the design table (:func:`design_table`)."""
        return self.budget[1:] or design_table(self.design)


def _cell(value: Any) -> str:
    """Compact text of one table cell (``%g`` keeps floats short)."""
    return format(value, "g") if isinstance(value, float) else str(value)


def design_table(points: list[dict[str, Any]]) -> list[str]:
    """Tab-separated header + one line per point, for logs and dry runs.

    Columns are ``point`` then every factor in first-seen order; a factor a
    point lacks (ragged ``list`` rows) shows as empty.

    >>> design_table([{"a": 1, "b": 0.5}, {"a": 2}])
    ['point\\ta\\tb', '0\\t1\\t0.5', '1\\t2\\t']
    """
    names = list(dict.fromkeys(k for p in points for k in p))
    lines = ["\t".join(["point", *names])]
    for i, p in enumerate(points):
        lines.append("\t".join([str(i), *(_cell(p[n]) if n in p else "" for n in names)]))
    return lines


def validate(study: str | Path, results: str | Path | None = None) -> Validation:
    """Check a study file and plan its runs; runs nothing, writes nothing.

    >>> import suspension as s
    >>> v = s.validate("spring_rate_speed")
    >>> v.rows, v.runs, list(v.points.columns)
    (54, 18, ['reference.spring.rate1_N_per_mm', 'eccentric.spring.rate_N_per_mm', 'scenario.speed_kmh'])
    """
    import pandas as pd

    from suspension.core.folders import user_folder
    from suspension.study.design import check as design_check
    from suspension.study.run import plan
    from suspension.study.store.store import Store

    spec, points = design_check.load(str(study))
    store = Store(user_folder("results", results) / spec.name)
    if spec.optimize is not None:  # trials are asked as it runs, not planned: its budget instead
        from suspension.study.optimize.budget import budget_lines

        return Validation(file=str(spec.file), method="optimize", replicates=None, suspensions=list(spec.members),
                          points=pd.DataFrame(), rows=0, runs=0, known=0, stored=0, design=[],
                          budget=budget_lines(spec, store))
    rows = plan.plan(spec, points)
    ids = {r["run_id"] for r in rows}
    design = spec.design or {}
    return Validation(
        file=str(spec.file), method=design.get("method", "full_factorial") if design else "single point",
        replicates=design.get("replicates"), suspensions=list(spec.members),
        draws=(spec.uncertainty or {}).get("samples") if isinstance(spec.uncertainty, dict) else None,
        points=pd.DataFrame(points, columns=list(dict.fromkeys(k for p in points for k in p))),
        rows=len(rows), runs=len(ids), known=len({r["run_id"] for r in rows if r["status"]}),
        stored=len(ids & store.stored_ids()), design=points)


def _state(root: Path, file: Path) -> str:
    import hashlib

    from suspension.core.errors import UsageError
    from suspension.study.store.store import Store

    try:
        store = Store(root)
    except UsageError as err:  # a file whose name cannot name a results folder
        return f"cannot run: {err}"
    manifest = store.manifest()
    if manifest is None:
        if store.manifest_path.exists() or store.index_path.exists():
            return "results stored, manifest.json unreadable (the next run of the study writes it again)"
        return "no results"
    counts = manifest.get("status_counts", {})
    text = ", ".join(f"{n} {s}" for s, n in counts.items() if n)
    state = "interrupted" if manifest.get("interrupted") else "done"
    if manifest.get("study_sha256") != hashlib.sha256(file.read_bytes()).hexdigest():
        state += ", study edited since (run again to update)"
    return f"{state}: {manifest.get('rows', '?')} rows ({text or 'none'}), last run {manifest.get('end', '?')}"


def list_studies(results: str | Path | None = None) -> "pd.DataFrame":
    """The studies there are (``./studies`` shadowing the shipped ones) and the state of their results.

    >>> import suspension as s
    >>> "leyni" in set(s.list_studies().study)
    True
    """
    import pandas as pd

    from suspension.config.study.parse import study_files
    from suspension.core.folders import user_folder

    root = user_folder("results", results)
    return pd.DataFrame([{"study": name, "file": str(file), "state": _state(root / name, file)}
                         for name, file in sorted(study_files().items())], columns=["study", "file", "state"])


def gc(study: str | Path, results: str | Path | None = None) -> dict[str, Any]:
    """Delete the stored runs a study's current design no longer has; ``{study, deleted, bytes, kept}``.

    >>> import suspension as s
    >>> s.gc("leyni")["deleted"]
    0
    """
    from suspension.core.folders import user_folder
    from suspension.api.store_maintenance import gc as collect

    return collect(str(study), results_dir=user_folder("results", results))


def rerun(study: str | Path, run_id: str, out: str | Path | None = None,
          results: str | Path | None = None) -> Run:
    """Repeat one stored run exactly, from its stored spec, in this process.

    Writes ``spec.json``, ``metrics.csv`` and ``timeseries.parquet`` into
    ``out`` (default ``results/NAME/rerun/RUN_ID/``). A failure raises with
    its whole traceback: that is the point of a rerun. A row of a
    kinetostatic-only study (``outputs: {multibody: false}``, as its manifest
    says) is repeated with the kinetostatics, as it ran.

    >>> import suspension as s
    >>> r = s.open_results("leyni")
    >>> row = r.runs.set_index("suspension").loc["eccentric"]
    >>> again = s.rerun("leyni", row.run_id[:8])
    >>> bool(abs(again.metrics["wheel_acc_max_ms2"] - row.wheel_acc_max_ms2) < 1e-9)
    True
    """
    import pandas as pd

    from suspension.core.errors import UsageError
    from suspension.core.folders import user_folder
    from suspension.core.out_files import check_target, write_file
    from suspension.study.store.store import Store, long_form
    from suspension.study.run.worker import DEFAULT_SIMULATE, load_callable

    store = Store(user_folder("results", results) / Path(str(study)).stem)
    if not store.stored_ids():
        raise UsageError(f"{store.root}: no stored runs; run the study first")
    full_id = store.find(run_id)
    record = store.read(full_id)
    spec = record.get("spec")
    if spec is None:
        raise UsageError(f"run {full_id} has no run spec to repeat ({record['status']}: {record['error']})")
    folder = Path(out).expanduser() if out else store.root / "rerun" / full_id
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"--out {out}: exists and is not a folder; rerun writes a folder of files")
    for name in ("spec.json", "metrics.csv", "timeseries.parquet", "signals.png"):
        check_target(folder / name)  # before the run: no symlink, device or store file on the way
    write_file(folder / "spec.json", json.dumps(spec, indent=2).encode())
    # A kinetostatic-only study's rows (outputs.multibody: false) are repeated as they ran: no Exudyn run.
    outputs = ((store.manifest() or {}).get("resolved_study") or {}).get("outputs") or {}
    if outputs.get("multibody", True) is False:
        from suspension.study.run.kinetostatic_run import simulate as kinetostatic_simulate

        result = kinetostatic_simulate(spec)
    else:
        result = load_callable(DEFAULT_SIMULATE)(spec)
    again = Run(spec["suspension"], spec, result)
    again.result["stored"] = record
    again.result["folder"] = str(folder)
    metrics = pd.DataFrame([{"run_id": full_id, **(result.get("metrics") or {})}]).to_csv(index=False)
    write_file(folder / "metrics.csv", metrics.encode())
    if result.get("signals"):
        write_file(folder / "timeseries.parquet", long_form(full_id, result["signals"]))
    return again


def existing_results(study: str | Path, results: str | Path | None = None) -> Path:
    """The results folder of a study (:func:`suspension.study.store.reading.results_folder`); UsageError without a table."""
    from suspension.core.errors import UsageError
    from suspension.study.store.reading import results_folder

    folder = results_folder(study, results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"no results at {folder / 'runs.parquet'}; run `suspension run {study}` first")
    return folder


def series_source(folder: Path):
    """``run_ids -> (signals, specs)``: stored series, else the runs repeated (``rerun``'s cache)."""
    import pandas as pd

    from suspension.study.run.series import run_signals, store_of

    ts_path = folder / "timeseries.parquet"
    stored = pd.read_parquet(ts_path) if ts_path.exists() else None
    store = store_of(folder)
    return lambda run_ids: run_signals(store, run_ids, stored)


def report(study: str | Path, responses: list[str] | None = None, results: str | Path | None = None, *,
           points: list[int] | None = None, reference: str | None = None,
           progress: TextIO | None = None) -> Path:
    """Write the study's report, one HTML file (comparison, main effects, surfaces, sensitivity, Pareto, curves).

    Parameters
    ----------
    study : str or Path
        A study name, study file or results folder.
    responses : list of str, optional
        Response columns to analyse; default the study's ``responses:``, else the main ride/road metrics.
    results : str or Path, optional
        Root of the results by name.
    points : list of int, optional
        Design points shown in detail in the comparison (at most 4).
    reference : str, optional
        The suspension the others are compared with (default ``reference``).

    progress : file, optional
        Where a line per section goes as it is drawn; default stderr.

    Returns
    -------
    Path
        ``results/NAME/report/index.html``.

    >>> import suspension as s
    >>> s.report("leyni").name
    'index.html'
    """
    from suspension.analysis.report import write_report

    folder = existing_results(study, results)
    import sys

    return Path(write_report(folder, responses, series=series_source(folder), points=points, reference=reference,
                             progress=sys.stderr if progress is None else progress))


def compare(study: str | Path, reference: str | None = None, results: str | Path | None = None) -> "pd.DataFrame":
    """Every metric of each suspension per design point, absolute and Δ % against the reference (long form).

    Δ % = 100 (x - x_ref) / x_ref against the reference's row at the same point.

    >>> import suspension as s
    >>> c = s.compare("leyni")
    >>> sorted(set(c.columns) & {"point", "metric"})
    ['metric', 'point']
    """
    import pandas as pd

    from suspension.analysis.side_by_side import compare as compare_runs
    from suspension.core.errors import UsageError

    folder = existing_results(study, results)
    cmp = compare_runs(pd.read_parquet(folder / "runs.parquet"), reference=reference)
    if cmp.empty:
        raise UsageError(f"compare {study}: no design point has an ok run of the reference and another suspension")
    return cmp
