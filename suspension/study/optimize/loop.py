"""Run an optimisation study: ask a batch, pre-check it, run it, store it, tell it.

Order of work, on every invocation (first, resumed or finished):

1. the study's other suspensions (the reference) run once, as ordinary rows;
2. batches of ``opt.batch`` trials are asked from a seeded Optuna study
   (:mod:`.sampler`). A batch is one NSGA-II generation, or a fixed count
   for TPE and random: never the worker count, so the same seed gives the
   same trials with any number of workers;
3. each trial is planned like a design point (its run spec and run_id). A
   trial already stored (same run_id) is not run again, its stored record is
   told; this is the resume: re-asking with the same seed and telling what
   is stored replays the sampler exactly, up to where the last run stopped;
4. the pre-pass (:mod:`.prepass`, on the workers) judges the geometry and the
   cheap constraints; a geometry that cannot move is ``infeasible``, one that
   breaks a cheap constraint ``rejected`` (with the broken constraints as its
   error), neither costs an Exudyn run;
5. the rest run through the study's executor; the records are committed to
   the run index as they arrive, then the batch is told in trial order.

The trial history (trial -> run_id, status, feasibility) is kept in
``optimization.json`` beside ``runs.parquet``; a trial whose asked run_id
differs from the stored one means the study changed (seed, variables,
templates, code): the history is replaced from there on, and the line says so.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, TextIO

import json
import math
import sys
import time
from dataclasses import replace
from pathlib import Path

from suspension.core.errors import UsageError
from suspension.study.store import kin_error
from suspension.study.run import plan, runner
from suspension.study.design import constraints as cons
from suspension.study.optimize import sampler
from suspension.study.design import optimize_schema as schema
from suspension.study.optimize.evaluator import Evaluator
from suspension.study.optimize.front import Front
from suspension.study.run.progress import TrialProgress

if TYPE_CHECKING:
    from suspension.config.study.parse import Study
    from suspension.study.store.store import Store

HISTORY = "optimization.json"
#: Front members whose time series are kept for the report (the extremes and the knee).
BEST = 3


def read_history(store: Store) -> dict:
    try:
        data = store.dir.read_bytes(HISTORY)
        return json.loads(data) if data is not None else {}
    except (OSError, ValueError, UsageError):
        return {}


def reference_rows(study: Study, opt: schema.Optimization, simulate: str | None) -> list[dict]:
    """Rows of the suspensions the variables do not address, run once (point and trial -1)."""
    others = {n: m for n, m in study.members.items() if n != opt.member}
    rows = plan.plan(replace(study, members=others), [{}], simulate)
    for row in rows:
        row.update(point=-1, trial=-1)
    return rows


def trial_row(design_study: Study, values: dict, number: int, simulate: str | None,
              memo: dict | None = None) -> dict:
    """The planned row of trial ``number`` with variable values ``values`` (study keys)."""
    row = next(plan.iter_plan(design_study, [values], simulate, memo))
    row.update(point=number, trial=number)
    return row


def row_values(record: dict) -> dict:
    """A record's column values: its wheel and chain-drive columns (.wheel_columns), metrics and pre-pass values.

    The wheel columns are responses an objective or a constraint may name
    (``config.responses.RESULT_COLUMNS``): without them such a constraint read NaN, which counts as met.
    """
    return {**(record.get("wheel") or {}), **record.get("metrics", {}), **record.get("prepass", {})}


def judge(opt: schema.Optimization, record: dict, reference: dict, params: dict) -> dict:
    """What the sampler is told about one trial: state, objective values, violations, feasibility."""
    status = record["status"]
    values = row_values(record)
    if status in ("failed", "timeout"):
        return {"state": "fail", "objectives": None, "violations": None, "feasible": False}
    geometry_ok = status != "infeasible"
    violations = cons.violations(opt.constraints, values, reference, params, geometry_ok)
    if status in ("rejected", "infeasible"):
        # No multibody numbers: the worst value there is, so that only the violations rank it.
        worst = [math.inf if d == "min" else -math.inf for _, d in opt.objectives]
        return {"state": "complete", "objectives": worst, "violations": violations, "feasible": False}
    objectives = [cons.value_of(q, values, reference) for q, _ in opt.objectives]
    if any(math.isnan(v) for v in objectives):
        return {"state": "fail", "objectives": None, "violations": None, "feasible": False}
    return {"state": "complete", "objectives": objectives, "violations": violations,
            "feasible": all(v <= 0 for v in violations)}


def run_study(study: Study, *, executor: str | None = None, workers: int | None = None,
              scheduler: str | None = None, results_dir: str | Path | None = None, force: bool = False,
              stream: TextIO | None = None, oversubscribe: bool = False, simulate: str | None = None) -> dict:
    """Run an ``optimize:`` study on the runner's session (store, lock, executor); return the summary.

    Heals the store, asks and tells the trials (:func:`run`), then writes the
    manifest and the summary line as a design study does (``runner``).
    """
    stream = stream if stream is not None else sys.stderr
    with runner.session(study, executor=executor, workers=workers, scheduler=scheduler, results_dir=results_dir,
                        oversubscribe=oversubscribe, stream=stream) as (store, pool, exec_name):
        return _run_locked(study, pool, store, force=force, simulate=simulate, stream=stream, exec_name=exec_name)


def _run_locked(study: Study, pool: Any, store: Store, *, force: bool, simulate: str | None, stream: TextIO,
                exec_name: str) -> dict:
    started = runner.now()
    for text in store.heal():
        print(text, file=stream)
    summary = run(study, pool, store, force=force, simulate=simulate, stream=stream)
    store.write_manifest(runner.manifest(study, summary, started, exec_name))
    summary["line"] = runner.summary_line(summary)
    if summary.get("note"):
        print(f"{study.name}: {summary['note']}", file=stream)
    if summary["interrupted"]:
        print(f"{study.name}: interrupted; {summary['trials']} trials told and stored, run again to continue",
              file=stream)
        raise KeyboardInterrupt
    return summary


def run(study: Study, pool: Any, store: Store, *, force: bool = False, simulate: str | None = None,
        stream: TextIO | None = None) -> dict:
    """Run (or resume) the optimisation of ``study``; returns the runner's summary dict."""
    opt = schema.require(study)
    t0 = time.monotonic()
    history = read_history(store) if not force else {}
    old = {t["trial"]: t["run_id"] for t in history.get("trials", [])}
    progress = TrialProgress(opt.trials, study.name, stream)
    ev = Evaluator(study, opt, pool, store, force, simulate, progress)
    ref_rows = reference_rows(study, opt, simulate)
    design_study = replace(study, members={opt.member: study.members[opt.member]})
    trials: list[dict] = []
    trial_rows: list[dict] = []
    interrupted, diverged = False, None
    optuna_study = sampler.create(opt)
    running_front = Front([d for _, d in opt.objectives])
    memo: dict = {}  # damper curve and tire files, read once for all trials
    encoded: list[str] = []  # the history's trials as JSON, see write_history
    try:
        reference = _reference_values(ref_rows, ev.evaluate(ref_rows, None), study, opt)
        done = 0
        while done < opt.trials:
            asked = [sampler.ask(optuna_study, opt) for _ in range(min(opt.batch, opt.trials - done))]
            rows = [trial_row(design_study, values, done + k, simulate, memo) for k, (_, values) in enumerate(asked)]
            for row in rows:
                if diverged is None and row["trial"] in old and old[row["trial"]] != row["run_id"]:
                    diverged = row["trial"]
            records = ev.evaluate(rows, reference)
            for (trial, _), row, record in zip(asked, rows, records):
                verdict = judge(opt, record, reference, row["params"])
                if verdict["state"] == "fail":
                    sampler.tell_failed(optuna_study, trial)
                else:
                    sampler.tell(optuna_study, trial, verdict["objectives"], verdict["violations"])
                    if verdict["feasible"]:
                        running_front.add(row["trial"], verdict["objectives"])
                trials.append({"trial": row["trial"], "run_id": row["run_id"], "status": record["status"],
                               "feasible": verdict["feasible"]})
                trial_rows.append(_slim(row))
            done += len(rows)
            write_history(store, opt, ref_rows, trials, running_front.numbers, [], encoded)
            progress.batch(done, sum(t["feasible"] for t in trials), len(running_front.numbers))
    except KeyboardInterrupt:
        interrupted = True
    finally:
        progress.close()
    try:
        front = running_front.numbers
        best = best_of(running_front)
        if best and not interrupted:
            _keep_signals(ev, ref_rows + [trial_rows[n] for n in best])
    finally:
        pool.close(graceful=not interrupted)
    write_history(store, opt, ref_rows, trials, front, best, encoded)
    table = _compact(study, opt, store, ref_rows + trial_rows)
    summary = _summary(study, ev, ref_rows, trials, table, interrupted, t0, front, store)
    if diverged is not None:
        summary["note"] = (f"trial {diverged} is not the stored one (the study, its templates or the code "
                           f"changed): the trial history was replaced from there on")
    return summary


def _slim(row: dict) -> dict:
    """What the tables and the best designs' re-run need of a planned row (not its params twice)."""
    return {k: row[k] for k in ("run_id", "point", "trial", "suspension", "factors", "spec")}


def _reference_values(ref_rows, ref_records, study, opt) -> dict:
    """The reference row's column values (the one kin_error measures against, else the first)."""
    ref_name = kin_error.reference_template(study).name
    pick = 0
    for i, row in enumerate(ref_rows):
        if row["spec"] is not None and row["spec"].get("suspension") == ref_name:
            pick = i
    record = ref_records[pick] if ref_records else None
    if record is None:
        return {}
    if opt.references and record["status"] != "ok":
        raise UsageError(f"{study.name}: the reference suspension's run is {record['status']} "
                         f"({record['error']}): delta_pct objectives and constraints need it")
    return row_values(record)


def best_of(front: Front, count: int = BEST) -> list[int]:
    """Up to ``count`` front members: best in each objective, then the knee (nearest the ideal point)."""
    numbers = front.numbers
    if not numbers:
        return []
    values = {n: front.minimised(n) for n in numbers}
    k = len(values[numbers[0]])
    picks: list[int] = []
    for j in range(k):
        n = min(numbers, key=lambda m: (values[m][j], m))
        if n not in picks:
            picks.append(n)
    lo = [min(v[j] for v in values.values()) for j in range(k)]
    hi = [max(v[j] for v in values.values()) for j in range(k)]
    span = [h - low or 1.0 for low, h in zip(lo, hi)]
    knee = min(numbers, key=lambda m: (sum(((values[m][j] - lo[j]) / span[j]) ** 2 for j in range(k)), m))
    if knee not in picks:
        picks.append(knee)
    return picks[:count]


def _keep_signals(ev: Evaluator, rows: list[dict]) -> None:
    """Run the reference and the best designs again for their time series, once (the report shows them)."""
    have = ev.store.timeseries_ids()
    todo = {r["run_id"]: r for r in rows if r["run_id"] not in have and r["spec"] is not None
            and ev.store.read(r["run_id"])["status"] == "ok"}
    if not todo:
        return
    tasks = [{"run_id": rid, "spec": r["spec"], "expect": ev.expect, "simulate": ev.simulate,
              "timeseries": True, "timeout_s": ev.limit} for rid, r in todo.items()]
    for record in ev.pool_run(tasks):
        if record["status"] != "ok":
            continue
        stored = ev.store.read(record["run_id"])
        spec = stored.pop("spec", None)
        # The stored record stays as it was (metrics, pre-pass, wheel columns); only its signals are added.
        ev.store.write({**stored, "signals": record.get("signals")}, spec)


def write_history(store: Store, opt: schema.Optimization, ref_rows: list[dict], trials: list[dict], front: list[int],
                  best: list[int], encoded: list | None = None) -> None:
    """Write ``optimization.json``: the study's settings, the front, the best designs and every trial.

    ``encoded`` (kept by the caller from batch to batch) holds the JSON of the
    trials already written: a told trial never changes, and encoding the whole
    history after every batch made the history quadratic in the trials. The text is what
    ``json.dumps(doc)`` writes, with the trials last.
    """
    encoded = [] if encoded is None else encoded
    encoded.extend(json.dumps(t) for t in trials[len(encoded):])
    doc = {
        "member": opt.member, "sampler": opt.sampler, "seed": opt.seed, "batch": opt.batch,
        "trials_planned": opt.trials,
        "variables": {k: list(v) for k, v in opt.variables.items()},
        "objectives": [{"name": q.name, "column": q.column, "delta": q.delta, "direction": d}
                       for q, d in opt.objectives],
        "constraints": [c.text for c in opt.constraints],
        "reference_run_ids": [r["run_id"] for r in ref_rows],
        "front": front, "best": best,
    }
    text = json.dumps(doc)[:-1] + ', "trials": [' + ", ".join(encoded) + "]}"
    store.dir.write_bytes(HISTORY, text.encode())


def _compact(study, opt, store, rows: list[dict]):
    by_id: dict = {}
    for row in rows:
        by_id.setdefault(row["run_id"], row)
    store.flush()
    reference = kin_error.reference_curve(study)
    digests = store.index.curve_digests()
    errors: dict = {}
    per_digest: dict = {}
    for rid, row in by_id.items():
        digest = digests.get(rid)
        if row["spec"] is None or row["spec"]["params"].get("kind") == kin_error.REFERENCE_KIND or digest is None:
            errors[rid] = math.nan
            continue
        if digest not in per_digest:
            per_digest[digest] = kin_error.max_error_pct(reference, store.index.curve_text(digest))
        errors[rid] = per_digest[digest]
    # timeseries.parquet always: the best designs' signals are kept for the report (_keep_signals).
    return store.compact(rows, list(opt.variables), True, {kin_error.COLUMN: errors})


def _summary(study, ev, ref_rows, trials, table, interrupted, t0, front, store) -> dict:
    executed = sum(ev.counts.values())
    statuses = ("ok", "failed", "infeasible", "timeout", "rejected")
    return {
        "study": study.name, "rows": len(table), "runs_total": len(ref_rows) + len(trials),
        "runs_executed": executed, "runs_cached": ev.cached,
        "runs_failed": ev.counts.get("failed", 0) + ev.counts.get("timeout", 0),
        "status_counts": {s: int((table["status"] == s).sum()) for s in statuses},
        "interrupted": interrupted, "wall_s": time.monotonic() - t0, "table": str(store.table_path),
        "trials": len(trials), "feasible": sum(t["feasible"] for t in trials), "front": len(front),
        "quarantined": list(store.notes),
    }


def kept_run_ids(study: Study, store: Store, simulate: str | None = None) -> set[str]:
    """What ``gc`` keeps of an optimisation: the reference rows and every trial in the stored history."""
    opt = schema.require(study)
    history = read_history(store)
    return {r["run_id"] for r in reference_rows(study, opt, simulate)} | \
        {t["run_id"] for t in history.get("trials", [])}
