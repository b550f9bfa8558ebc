"""One batch of trials evaluated: stored ones read back, the rest pre-checked on the workers and run.

See :mod:`.loop` for the order of work; this is its step 3-5 for one batch:
the pre-pass (:mod:`.prepass`) as executor tasks, the cheap constraints
(``rejected`` without an Exudyn run), the multibody runs, and the records
committed to the run index.
"""
from __future__ import annotations

import math
import time
from typing import Any, Iterator

from suspension.core.errors import UsageError
from suspension.kinetostatics.chain_drive import COLUMNS as DRIVE_COLUMNS
from suspension.study.store import code_version
from suspension.study.store import kin_error
from suspension.study.store import wheel_columns
from suspension.study.run.worker import Task, base_record
from suspension.study.design import constraints as cons
from suspension.study.optimize import screen as prepass

#: Longest a finished run waits for its commit to the run index (s).
COMMIT_S = 0.2


class Evaluator:
    """Pre-pass, cached records and the executor, for one invocation."""

    def __init__(self, study, opt, pool, store, force, simulate, progress):
        self.study, self.opt, self.pool, self.store = study, opt, pool, store
        self.force, self.simulate, self.progress = force, simulate, progress
        self.timeseries = bool(study.outputs.get("timeseries"))
        self.expect = code_version.versions()
        self.reference_curve = kin_error.reference_curve(study)
        self.limit = study.execution.get("timeout_s")
        # Read once: what this invocation writes is added as it goes (a forced run starts empty).
        self.stored: set[str] = set() if force else store.stored_ids()
        self.counts: dict[str, int] = {}
        self.cached = 0
        self.started = False
        self.wheel = wheel_columns.Cache()
        # The process pool's run() stops its workers at the end: keep them from batch to batch.
        self._run = getattr(pool, "run_kept", None) or pool.run

    def _keep(self, items: list[tuple[dict, dict]]) -> None:
        """Commit ``(record, row)`` pairs in one transaction, then count them."""
        if not items:
            return
        self.store.write_many([({**r, "timeout_s": self.limit}, row["spec"]) for r, row in items])
        for record, row in items:
            self.stored.add(record["run_id"])
            self.counts[record["status"]] = self.counts.get(record["status"], 0) + 1

    def _prepass(self, rows: list[dict], reference: dict | None) -> list[dict]:
        """Pre-pass of ``rows``: here for the reference (``reference`` None), on the workers for trials."""
        if reference is None or not rows:
            out = [prepass.evaluate(r["params"], self.reference_curve,
                                    r["spec"]["tire"] if r.get("spec") is not None else None) for r in rows]
            for pre, row in zip(out, rows):
                pre["wheel"] = self.wheel.of(row["spec"]) if pre["reason"] is None else {}
            return out
        cheap = [c for c in self.opt.constraints if cons.cheap(c)]
        tasks = [{"run_id": f"prepass-{i}-{r['run_id']}", "spec": {
                     "params": r["params"], "run_spec": r["spec"], "reference_curve": self.reference_curve,
                     "cheap": cons.as_data(cheap, r["params"], reference)},
                  "expect": self.expect, "simulate": prepass.TARGET, "timeseries": True,
                  "timeout_s": self.limit} for i, r in enumerate(rows)]
        by_task = {record["run_id"]: prepass.from_record(record) for record in self.pool_run(tasks)}
        return [by_task[t["run_id"]] for t in tasks]

    def pool_run(self, tasks: list[dict]) -> Iterator[dict]:
        if not self.started:
            self.pool.start(self.simulate)
            self.started = True
        for record in self._run(tasks):
            if record["status"] == "refused":
                raise UsageError(record["error"])
            yield record

    def _stored(self, row: dict) -> dict:
        """A stored record with its pre-pass values (kin error from its stored curve)."""
        record = self.store.read(row["run_id"])
        values = {c: record["metrics"].get(c, math.nan) for c in prepass.COLUMNS}
        values.update({c: float((record.get("wheel") or {}).get(c, math.nan)) for c in DRIVE_COLUMNS})
        values["kin_max_error_pct"] = math.nan if row["params"].get("kind") == kin_error.REFERENCE_KIND else \
            kin_error.max_error_pct(self.reference_curve, self.store.read_curves(row["run_id"]))
        record["prepass"] = values
        return record

    def evaluate(self, rows: list[dict], reference: dict | None) -> list[dict]:
        """Records of ``rows`` in order: stored ones read, the rest pre-checked and run."""
        out: dict[int, Any] = {}
        judge_these, decided, ready = [], [], []
        cheap = [c for c in self.opt.constraints if cons.cheap(c)]
        for i, row in enumerate(rows):
            if row["run_id"] in self.stored:
                record = self._stored(row)
                if record["status"] == "rejected" and not cons.broken(cheap, record["prepass"], reference or {},
                                                                      row["params"]):
                    ready.append((i, record["prepass"], record["wheel"]))  # constraints loosened since: run it
                    continue
                out[i] = record
                self.cached += 1
            elif row["status"]:
                out[i] = base_record({"run_id": row["run_id"]}, row["status"], row["error"])
                decided.append((out[i], row))
            else:
                judge_these.append(i)
        for i, pre in zip(judge_these, self._prepass([rows[i] for i in judge_these], reference)):
            row, values = rows[i], pre["values"]
            stub: Task = {"run_id": row["run_id"]}
            if pre["reason"] is not None:
                status = "infeasible" if pre.get("status", "infeasible") == "infeasible" else "failed"
                out[i] = {**base_record(stub, status, pre["reason"]), "prepass": values}
                decided.append((out[i], row))
                continue
            self.store.write_curves(row["run_id"], pre["curve"])  # committed with the next write_many
            broken = [] if reference is None else cons.broken(cheap, values, reference, row["params"])
            if broken:
                out[i] = {**base_record(stub, "rejected", "; ".join(broken)), "prepass": values,
                          "metrics": {c: values[c] for c in prepass.COLUMNS}, "wheel": pre["wheel"]}
                decided.append((out[i], row))
                continue
            ready.append((i, values, pre["wheel"]))
        self._keep(decided)
        pending: dict[str, list] = {}
        tasks = []
        for i, values, wheel in ready:
            row = rows[i]
            pending.setdefault(row["run_id"], []).append((i, values, wheel))
            if len(pending[row["run_id"]]) == 1:  # two trials asking the same design run it once
                tasks.append({"run_id": row["run_id"], "spec": row["spec"], "expect": self.expect,
                              "simulate": self.simulate, "timeseries": self.timeseries, "timeout_s": self.limit})
        arrived: list = []
        last = time.monotonic()
        for record in (self.pool_run(tasks) if tasks else ()):
            users = pending[record["run_id"]]
            first, values, wheel = users[0]
            record["metrics"] = {**record["metrics"], **{c: values[c] for c in prepass.COLUMNS}}
            record["wheel"] = wheel
            arrived.append((record, rows[first]))
            # Committed when the last commit is COMMIT_S old (a slow run: each at once), as the runner
            # does: a kill -9 loses only what arrived since, and fast runs share a transaction.
            if time.monotonic() - last >= COMMIT_S:
                self._keep(arrived)
                arrived, last = [], time.monotonic()
            record["prepass"] = values
            for i, _, _ in users:
                out[i] = record
            self.progress.ran()
        self._keep(arrived)
        return [out[i] for i in range(len(rows))]
