"""Run a study: plan, skip what is stored, pre-check geometry, execute, store.

The driver (this module) never builds a model. It sends each run's spec to an
executor as plain data, writes every record the moment it arrives (one
fragment per run, see :mod:`.store`) and rebuilds the tables at the end, also
after Ctrl-C, so an interrupted study keeps everything that finished.
"""
from __future__ import annotations

import datetime as dt
import os
import platform
import socket
import sys
import time
from pathlib import Path

from ..errors import UsageError
from ..folders import user_folder
from . import code_version, design_check, executors, plan, wheel_columns
from .progress import Progress
from .store import Store
from .worker import base_record



def factor_names(study, points: list[dict]) -> list[str]:
    """Factor columns, named as in the study, in file order."""
    return list(dict.fromkeys(k for p in points for k in p))


def run(study_ref, *, executor: str | None = None, workers: int | None = None, scheduler: str | None = None,
        results_dir: str | Path | None = None, force: bool = False, simulate: str | None = None,
        stream=None) -> dict:
    """Run a study (a name, a path, or a ``(Study, points)`` pair); return the summary.

    ``simulate`` is an importable ``"module:function"`` taking a run spec; it
    defaults to the multibody model and exists so that tests can inject
    failures, hangs and crashes. A non-default target changes every run_id,
    so its results can never be mistaken for the model's.
    """
    stream = stream if stream is not None else sys.stderr
    code_version.model_version.cache_clear()  # this invocation's code, even in a long-lived process
    study, points = design_check.load(study_ref) if isinstance(study_ref, (str, Path)) else study_ref
    exec_name = executor or ("dask" if scheduler else study.execution.get("executor", "process"))
    workers = workers or study.execution.get("workers")
    pool = executors.make(exec_name, workers, scheduler)
    store = Store(user_folder("results", results_dir) / study.name)
    with store.lock():
        return _run_locked(study, points, pool, store, force, simulate, stream, exec_name)


def _todo(rows_by_id: dict, store: Store, force: bool, timeseries: bool, spectra: bool = False) -> list[dict]:
    if force:
        return list(rows_by_id.values())
    stored = store.stored_ids()
    todo = [r for i, r in rows_by_id.items() if i not in stored]
    # Runs stored before timeseries or spectra were asked for must run again for them.
    wanted = [have() for on, have in ((timeseries, store.timeseries_ids), (spectra, store.spectra_ids)) if on]
    if wanted:
        todo += [r for i, r in rows_by_id.items()
                 if i in stored and any(i not in have for have in wanted) and store.read(i)["status"] == "ok"]
    return todo


def _run_locked(study, points, pool, store: Store, force, simulate, stream, exec_name) -> dict:
    started, t0 = _now(), time.monotonic()
    rows = plan.plan(study, points, simulate)
    by_id: dict[str, dict] = {}
    for row in rows:  # equal simulations share a run_id: run the first, fill every row with it
        by_id.setdefault(row["run_id"], row)
    timeseries, spectra = bool(study.outputs.get("timeseries")), bool(study.outputs.get("spectra"))
    todo = _todo(by_id, store, force, timeseries, spectra)
    progress = Progress(len(todo), study.name, stream)
    counts = {"ok": 0, "failed": 0, "infeasible": 0, "timeout": 0}

    wheel = wheel_columns.Cache()

    def keep(record, spec):
        if record["status"] != "infeasible":  # the numbers at sag, kept with the run (.wheel_columns)
            record = {**record, "wheel": wheel.of(spec)}
        store.write(record, spec)
        counts[record["status"]] = counts.get(record["status"], 0) + 1
        progress.update(record["status"])

    interrupted, refused = False, None
    expect = code_version.versions()
    try:
        if todo:
            # Workers start (spawn, import Exudyn: ~1 s) while the driver runs the pre-pass.
            pool.start(simulate)
        tasks, judged = [], {}
        for row in todo:
            stub = {"run_id": row["run_id"]}
            if row["status"]:
                keep(base_record(stub, row["status"], row["error"]), row["spec"])
                continue
            verdict = _feasibility(row["params"], row["run_id"], store, judged)
            if verdict is not None:
                keep(base_record(stub, "infeasible", verdict), row["spec"])
                continue
            tasks.append({"run_id": row["run_id"], "spec": row["spec"], "expect": expect, "simulate": simulate,
                          "timeseries": timeseries, "spectra": spectra,
                          "timeout_s": study.execution.get("timeout_s")})
        if tasks:
            results = pool.run(tasks)
            for record in results:
                if record["status"] == "refused":
                    refused = record["error"]
                    results.close()  # stops the executor; what finished is stored
                    break
                keep(record, by_id[record["run_id"]]["spec"])
    except KeyboardInterrupt:
        interrupted = True
    finally:
        pool.close(graceful=not interrupted)  # workers started for runs that all turned out infeasible or cached
        progress.close()
    # Also after Ctrl-C or a refusal: the table shows every run that finished.
    factors = factor_names(study, points)
    table = store.compact(rows, factors, timeseries, _derived(study, by_id, store), spectra)
    executed = sum(counts.values())
    summary = {
        "study": study.name, "rows": len(rows), "runs_total": len(by_id), "runs_executed": executed,
        "runs_cached": len(by_id) - len(todo), "runs_failed": counts["failed"] + counts["timeout"],
        "status_counts": {s: int((table["status"] == s).sum()) for s in counts},
        "interrupted": interrupted or bool(refused), "wall_s": time.monotonic() - t0,
        "table": str(store.table_path),
    }
    store.write_manifest(_manifest(study, summary, started, exec_name))
    summary["line"] = summary_line(summary)
    if refused:
        raise UsageError(refused)
    if interrupted:
        print(f"{study.name}: interrupted; {executed} of {len(todo)} runs finished and stored, "
              f"run again to finish the rest", file=stream)
        raise KeyboardInterrupt
    return summary


def gc(study_ref, *, results_dir: str | Path | None = None, simulate: str | None = None) -> dict:
    """Delete the stored runs of a study that its current design does not have."""
    study, points = design_check.load(study_ref) if isinstance(study_ref, (str, Path)) else study_ref
    store = Store(user_folder("results", results_dir) / study.name)
    keep = {r["run_id"] for r in plan.plan(study, points, simulate)}
    with store.lock():
        deleted, freed = store.gc(keep)
    return {"study": study.name, "deleted": deleted, "bytes": freed, "kept": len(keep & store.stored_ids())}


def _derived(study, by_id: dict, store: Store) -> dict:
    """Curves of every stored run (computed here, ~8 ms each, once) and the responses made from them."""
    from . import curve_records, kin_error

    curve_records.fill_missing(store, by_id)
    return {kin_error.COLUMN: kin_error.errors(by_id, kin_error.reference_curve(study), store.read_curves)}


def _feasibility(params: dict, run_id: str, store: Store, judged: dict) -> str | None:
    """The kinetostatic pre-pass: why the geometry cannot move over its travel, or None.

    Judged on the curves' grid, so that a feasible run's curves are stored from
    the same solve instead of a second one after the runs; ``judged`` keeps
    each suspension's verdict for this invocation, because a sweep over speed
    or road asks the same question of one geometry many times.
    """
    from .. import kinetostatics
    from . import curve_records

    key = curve_records.geometry_key(params)
    if key not in judged:
        verdict, sol = kinetostatics.check_with_curves(params, step_mm=curve_records.STEP_MM)
        curve = curve_records.curve_of(sol) if verdict.feasible else None
        reason = None if verdict.feasible else \
            verdict.reason + (f" at WT {verdict.wt_mm:.1f} mm" if verdict.wt_mm is not None else "")
        judged[key] = (reason, curve)
    reason, curve = judged[key]
    if reason is None and curve is not None:
        store.write_curves(run_id, curve)
    return reason


def summary_line(s: dict) -> str:
    c = s["status_counts"]
    status = ", ".join(f"{c[k]} {k}" for k in ("ok", "failed", "infeasible", "timeout") if c.get(k))
    if s["runs_executed"] == 0 and not s["interrupted"]:
        work = f"nothing to execute, all {s['runs_total']} runs cached"
    else:
        work = f"{s['runs_executed']} executed, {s['runs_cached']} cached"
    return (f"{s['study']}: {s['rows']} rows ({status or 'none stored'}) from {s['runs_total']} runs ({work}); "
            f"{s['wall_s']:.1f} s -> {s['table']}")


def _now() -> str:
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")


def _manifest(study, summary: dict, started: str, exec_name: str) -> dict:
    import numpy
    import scipy

    raw = dict(study.raw)
    return {
        "study": study.name, "study_file": os.path.abspath(study.file), "study_sha256": study.sha256,
        "resolved_study": {**raw, "suspensions": {n: {"template": m.template.file, "set": m.overrides}
                                                  for n, m in study.members.items()},
                           "scenario": {"template": getattr(study.scenario, "name", study.scenario_name),
                                        "set": study.scenario_overrides},
                           "solver": study.solver, "outputs": study.outputs, "execution": study.execution},
        "versions": {**code_version.versions(), "python": platform.python_version(),
                     "numpy": numpy.__version__, "scipy": scipy.__version__},
        "git_commit": code_version.git_commit(), "host": socket.gethostname(), "executor": exec_name,
        "start": started, "end": _now(),
        **{k: summary[k] for k in ("rows", "runs_total", "runs_executed", "runs_cached", "runs_failed",
                                   "status_counts", "interrupted")},
    }
