"""Run a study: plan, skip what is stored, pre-check geometry, execute, store.

The driver (this module) never builds a model. It streams the plan once,
keeping the table's columns and spooling the rows to run to an anonymous
temporary file, which the pool then pulls from as its workers need tasks, so
no spec per row is held in memory; it commits records to
the run index in small batches before counting them (see :class:`_Batch` and
:mod:`.index`) and rebuilds the tables at the end, also after Ctrl-C, so an
interrupted or killed study keeps everything that was counted.
"""
from __future__ import annotations

import contextlib
import datetime as dt
import os
import platform
import socket
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Generator, Iterable, Iterator, TextIO

from suspension.core.errors import UsageError
from suspension.core.safe_io import check_name
from suspension.core.folders import user_folder
from suspension.study.store import code_version
from suspension.study.design import check as design_check
from suspension.study.run import executors
from suspension.study.run import kinetostatic_run
from suspension.study.run import plan as plans
from suspension.study.store import plan_cache
from suspension.study.run import curve_backfill as prepass
from suspension.study.store import codec as spec_codec
from suspension.study.store import table_build
from suspension.study.design import uncertainty_plan
from suspension.study.store import wheel_columns
from suspension.study.run import worker_prepass
from suspension.study.run.progress import Progress
from suspension.study.run.spool import Spool
from suspension.study.store.store import Store
from suspension.study.store.tables import PlanColumns
from suspension.study.run.worker import RunRecord, Task, base_record

if TYPE_CHECKING:
    from suspension.config.study.parse import Study

#: Statuses ``--retry`` can ask for.
RETRYABLE = frozenset({"failed", "timeout"})
#: Commit the records in hand when the last commit is this old (s) or this many wait.
BATCH_S, BATCH_RUNS = 0.2, 256
#: While planning, a line this often (s): the first output of a large study comes within it.
PLANNING_LINE_S = 1.0


def factor_names(study: Study, points: list[dict]) -> list[str]:
    """Factor columns, named as in the study, in file order (then a tolerance study's inputs)."""
    return list(dict.fromkeys([*(k for p in points for k in p), *uncertainty_plan.input_columns(study)]))


def run(study_ref: str | Path | tuple, *, executor: str | None = None, workers: int | None = None,
        scheduler: str | None = None,
        results_dir: str | Path | None = None, force: bool = False, retry: Iterable[str] | str = (),
        stream: TextIO | None = None, oversubscribe: bool = False, _simulate: str | None = None) -> dict:
    """Run a design study (a name, a path, or what :func:`load` gives); return the summary.

    ``retry`` names stored statuses to run again (``failed``, ``timeout``);
    a ``timeout`` row also runs again by itself when the study's ``timeout_s``
    is now larger than the one it timed out under. ``_simulate`` is a private
    test hook: an importable ``"module:function"`` taking a run spec, defaulting
    to the multibody model, so that tests and benchmarks can inject failures,
    hangs and crashes. A non-default target changes every run_id, so its
    results can never be mistaken for the model's.
    """
    stream = stream if stream is not None else sys.stderr
    code_version.model_version.cache_clear()  # this invocation's code, even in a long-lived process
    study, points, inputs = load(study_ref)
    if study.optimize is not None:
        raise ValueError(f"{study.name} is an optimisation: suspension.api.studies.execute runs it")
    retry = _retry_set(retry)
    with session(study, executor=executor, workers=workers, scheduler=scheduler, results_dir=results_dir,
                 oversubscribe=oversubscribe, stream=stream) as (store, pool, exec_name):
        # outputs.multibody: false runs the kinetostatics (study.run.kinetostatic_run), else the model
        return _run_locked(study, points, pool, store, force, retry, _simulate or kinetostatic_run.target(study),
                           stream, exec_name, inputs)


def load(study_ref: str | Path | tuple) -> tuple[Study, list[dict], set | None]:
    """(study, points, input files) of a name, a path, a ``(Study, points)`` pair or this triple.

    The input files (what the plan cache checks) are known only when the
    study is read here; a Study given ready-made has None (no plan cache then).
    """
    if isinstance(study_ref, (str, Path)):
        with plan_cache.Recorder() as inputs:
            study, points = design_check.load(str(study_ref))
        return study, points, inputs
    if len(study_ref) == 3:
        study, points, inputs = study_ref
        return study, points, inputs
    study, points = study_ref
    return study, points, None


@contextlib.contextmanager
def session(study, *, executor: str | None, workers: int | None, scheduler: str | None,
            results_dir: str | Path | None, oversubscribe: bool, stream: TextIO
            ) -> Iterator[tuple[Store, executors.Executor, str]]:
    """The study's store (locked), its executor and the executor's name, for a run of any kind.

    A design study (:func:`run`) and an optimisation (``study.optimize.loop.run``)
    run their rows on the same store, under the same lock, with the same
    executors: this is the part they share.
    """
    store = Store(user_folder("results", results_dir) / check_name(study.name))
    exec_name = executor or ("dask" if scheduler else study.execution.get("executor", "process"))
    workers = workers or study.execution.get("workers")
    pool = executors.make(exec_name, workers, scheduler, oversubscribe)
    if pool.note:
        print(f"{study.name}: {pool.note}", file=stream)
    with store.lock():
        yield store, pool, exec_name


def _no_records() -> Generator[RunRecord, None, None]:
    """An empty record stream that, like the executors' streams, can be closed."""
    yield from ()


def _retry_set(retry) -> frozenset:
    wanted = frozenset(s.strip() for s in (retry.split(",") if isinstance(retry, str) else retry) if s.strip())
    bad = sorted(wanted - RETRYABLE)
    if bad:
        raise UsageError(f"--retry: {', '.join(bad)} cannot be retried; choose from {', '.join(sorted(RETRYABLE))}")
    return wanted


def _needs_run(stored, force, retry, limit) -> bool:
    """Whether a planned run executes: not stored, forced, retried, or timed out under a smaller limit."""
    if force or stored is None:
        return True
    old, old_limit = stored
    if old in retry:
        return True
    return old == "timeout" and (limit is None or (old_limit is not None and limit > old_limit))


def _run_locked(study, points, pool, store: Store, force, retry, simulate, stream, exec_name, inputs) -> dict:
    started, t0 = now(), time.monotonic()
    for line in store.heal():
        print(line, file=stream)
    timeseries, spectra = bool(study.outputs.get("timeseries")), bool(study.outputs.get("spectra"))
    limit = study.execution.get("timeout_s")
    factors = factor_names(study, points)
    stored = store.statuses()
    # Runs stored before timeseries or spectra were asked for must run again for them.
    have_ts = store.timeseries_ids() if timeseries else set()
    have_spectra = store.spectra_ids() if spectra else set()
    have_curves = store.curves_ids()

    def needs(rid) -> bool:
        old = stored.get(rid)
        if _needs_run(old, force, retry, limit):
            return True
        return old is not None and old[0] == "ok" and ((timeseries and rid not in have_ts)
                                                       or (spectra and rid not in have_spectra))

    plan, plan_fp, todo = None, None, 0  # todo: how many runs execute
    spool = Spool()
    if inputs is not None and not force and not retry:
        plan, plan_fp = plan_cache.load(store, study, simulate)
        if plan is not None and any(needs(r) or (r not in have_curves and stored[r][0] != "infeasible")
                                    for r in set(plan.cols["run_id"])):
            plan = None  # something to run or fill: plan afresh (pass 2 needs the specs anyway)
    if plan is None:
        plan, seen = PlanColumns(factors), set()
        solved: dict = {}
        wheel = wheel_columns.Cache()
        kits: dict = {}  # each kit's stored texts (_spooled)
        # Pass 1: the table's columns, what to run, and curves of stored runs that lack them.
        said = time.monotonic()
        with plan_cache.Recorder() as files:
            for i, row in enumerate(plans.iter_plan(study, points, simulate)):
                if time.monotonic() - said >= PLANNING_LINE_S:  # a large plan takes seconds: say so
                    said = time.monotonic()
                    print(f"{study.name}: planning, {i} rows planned, {todo} to run, "
                          f"{said - t0:.0f} s elapsed", file=stream, flush=True)
                plan.add(row)
                rid = row["run_id"]
                if rid in seen:
                    continue  # equal simulations share a run_id: run the first, fill every row with it
                seen.add(rid)
                if needs(rid):
                    todo += 1
                    spool.put(_spooled(row, store, wheel, kits))
                elif rid not in have_curves and stored[rid][0] != "infeasible":
                    prepass.fill_curve(store, rid, row, solved)
        del seen, solved, wheel, kits
        if inputs is not None:
            plan_fp = plan_cache.save(store, study, simulate, plan, inputs | files)
    del stored
    progress = Progress(todo, study.name, stream)
    counts = {"ok": 0, "failed": 0, "infeasible": 0, "timeout": 0}
    batch = _Batch(store, progress, counts, limit)
    interrupted, refused = False, None
    try:
        if todo:
            # Workers start (spawn, import Exudyn: slow) while the driver runs the pre-pass.
            pool.start(simulate, todo)
        inflight: dict = {}  # the stored spec of each run handed out and not yet back: a few per worker
        tasks = _tasks(spool, simulate, store, batch, (timeseries, spectra), limit, inflight)
        results: Generator[RunRecord, None, None] = pool.run(tasks) if todo else _no_records()
        for record in results:
            if record["status"] == "refused":
                refused = record["error"]
                results.close()  # stops the executor; what finished is stored
                break
            blob = inflight.pop(record["run_id"], None)
            batch.add(record, blob, _prepass_outputs(record, blob, store))
    except KeyboardInterrupt:
        interrupted = True
    finally:
        batch.flush(settle=True)
        spool.close()
        pool.close(graceful=not interrupted)  # workers started for runs that all turned out infeasible or cached
        progress.close()
    store.refuse_lost()  # runs kept in pending/ by a lock, or an index deleted under the run: exit 2
    # Also after Ctrl-C or a refusal: the table shows every run that finished.
    table_status = table_build.rebuild(study, store, plan, factors, (timeseries, spectra), plan_fp)
    executed = sum(counts.values())
    summary = {
        "study": study.name, "rows": len(plan), "runs_total": len(set(plan.cols["run_id"])),
        "runs_executed": executed, "runs_cached": 0, "runs_failed": counts["failed"] + counts["timeout"],
        "status_counts": {s: int((table_status == s).sum()) for s in counts},
        "interrupted": interrupted or bool(refused), "wall_s": time.monotonic() - t0,
        "table": str(store.table_path), "quarantined": list(store.notes),
    }
    summary["runs_cached"] = summary["runs_total"] - todo
    store.write_manifest(manifest(study, summary, started, exec_name))
    summary["line"] = summary_line(summary)
    if refused:
        raise UsageError(refused)
    if interrupted:
        print(f"{study.name}: interrupted; {executed} of {todo} runs finished and stored, "
              f"run again to finish the rest", file=stream)
        raise KeyboardInterrupt
    return summary


class _Batch:
    """Records on their way to the store: committed together, then counted.

    A commit per record would cost a disk sync each; the batch is committed when the
    last commit is :data:`BATCH_S` old (slow runs: each at once) or holds
    :data:`BATCH_RUNS`. Progress counts a run only after its commit, so every
    run shown as finished survives a kill -9 of the driver.
    """

    def __init__(self, store, progress, counts, limit):
        self.store, self.progress, self.counts, self.limit = store, progress, counts, limit
        self.items: list = []
        self.last = time.monotonic()

    def add(self, record: RunRecord, blob: bytes | None, wheel: dict) -> None:
        """Queue a record with its spec as stored (.spec_codec) and its wheel columns (.wheel_columns)."""
        record.setdefault("timeout_s", self.limit)
        if record["status"] != "infeasible":  # the numbers at sag, kept with the run
            record["wheel"] = wheel
        self.items.append((record, None, blob))
        if len(self.items) >= BATCH_RUNS or time.monotonic() - self.last >= BATCH_S:
            self.flush()

    def flush(self, settle: bool = False) -> None:
        """Commit the records in hand (``settle``: and all kept by a lock, see .store); count what committed."""
        items, self.items = self.items, []
        done = self.store.write_many(items)
        self.last = time.monotonic()
        if settle:
            try:
                done = done + self.store.settle(quiet=True)
            finally:
                self._count(done)
            return
        self._count(done)

    def _count(self, records) -> None:
        for record in records:
            self.counts[record["status"]] = self.counts.get(record["status"], 0) + 1
            self.progress.update(record["status"])


def _tasks(spool: Spool, simulate, store, batch: _Batch, outputs: tuple[bool, bool], limit, inflight: dict):
    """The second pass, over the spooled rows: tasks for the pool, decided rows stored on the way.

    ``outputs`` is ``(timeseries, spectra)``: what each worker sends back besides the metrics.
    Each task judges its geometry on its worker before simulating it (``prepass``,
    :mod:`.worker_prepass`): the pre-pass runs in parallel, and the progress counts it.
    """
    timeseries, spectra = outputs
    expect = code_version.versions()
    wired: dict = {}  # the joined parts' text by the stored header (spec_codec.wire)
    for row in spool:
        stub: Task = {"run_id": row["run_id"]}
        blob = row["spec_blob"]
        if row["status"]:
            batch.add(base_record(stub, row["status"], row["error"]), blob, row["wheel"])
            continue
        inflight[row["run_id"]] = blob
        # The spec's JSON text, from its stored form: the worker decodes it (in parallel, not the driver per run).
        yield {"run_id": row["run_id"], "spec_blob": spec_codec.wire(blob, store.part_text, wired), "expect": expect,
               "simulate": simulate, "prepass": True,
               "timeseries": timeseries, "spectra": spectra, "timeout_s": limit}


def _prepass_outputs(record: RunRecord, blob, store: Store) -> dict:
    """Store a returned run's curves; its wheel columns (for :meth:`_Batch.add`).

    A worker sends both with every record it makes (:func:`.worker.execute`); a
    record made without it (a timeout, a dead worker) gets them here, from its
    spec, as the driver computed them before the pre-pass moved to the workers:
    then an infeasible geometry makes the row infeasible, as it always did.
    """
    if "curve" not in record and record["status"] != "infeasible" and blob is not None:
        try:
            pre = worker_prepass.run(spec_codec.decode(spec_codec.wire(blob, store.part_text)))
        except Exception as err:  # noqa: BLE001 -- one geometry's numbers: its run's row, never the study's end
            if record["status"] == "ok":
                record["status"], record["error"] = "failed", f"pre-pass: {type(err).__name__}: {err}"[:300]
            return {}
        if pre["reason"] is not None:
            record["status"], record["error"], record["wall_s"] = "infeasible", pre["reason"], 0.0
        record["curve"], record["wheel"] = pre["curve"], pre["wheel"]
    curve = record.pop("curve", None)
    if curve is not None:
        store.write_curve_text(record["run_id"], *curve)
    return record.pop("wheel", {})


def _spooled(row: dict, store: Store, wheel: wheel_columns.Cache, kits: dict) -> dict:
    """What pass 2 needs of a planned row: the spec in the form the index stores, and a decided row's wheel columns.

    The spec is split once, here (.spec_codec): its parts go to the store
    (committed before any record that refers to them), the index stores the
    rest as it is, and the worker is sent the JSON text both make, so pass 2
    never decodes a spec. A row to run gets its geometry judged and its wheel
    columns on its worker (:mod:`.worker_prepass`); a row decided here (a
    ``status`` from the plan) gets its wheel columns here. ``kits``: the
    stored texts of the plan's suspension kits (the row's ``kit``), by the kit
    object (kept alive in the entry, so its id is not reused while remembered).
    """
    spec, kit = row["spec"], row.get("kit")
    blob = None
    if kit is not None and spec is not None:
        hit = kits.get(id(kit))
        if hit is None or hit[0] is not kit:
            if len(kits) > plans.PLAN_CACHE:
                kits.clear()
            hit = kits[id(kit)] = (kit, spec_codec.entry_texts(kit))
        blob, parts = spec_codec.split(spec, hit[1])
        store.write_parts(parts)
    elif spec is not None:
        blob, parts = spec_codec.split(spec)
        store.write_parts(parts)
    return {"run_id": row["run_id"], "status": row["status"], "error": row["error"], "spec_blob": blob,
            "wheel": wheel.of(spec) if row["status"] else {}}


def summary_line(s: dict) -> str:
    c = s["status_counts"]
    status = ", ".join(f"{c[k]} {k}" for k in ("ok", "failed", "infeasible", "timeout", "rejected") if c.get(k))
    if s["runs_executed"] == 0 and not s["interrupted"]:
        work = f"nothing to execute, all {s['runs_total']} runs cached"
    else:
        work = f"{s['runs_executed']} executed, {s['runs_cached']} cached"
    return (f"{s['study']}: {s['rows']} rows ({status or 'none stored'}) from {s['runs_total']} runs ({work}); "
            f"{s['wall_s']:.1f} s -> {s['table']}")


def now() -> str:
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")


def manifest(study, summary: dict, started: str, exec_name: str) -> dict:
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
        "start": started, "end": now(),
        **{k: summary[k] for k in ("rows", "runs_total", "runs_executed", "runs_cached", "runs_failed",
                                   "status_counts", "interrupted")},
    }
