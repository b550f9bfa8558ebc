"""A process pool that survives its workers: one task per worker at a time.

``concurrent.futures.ProcessPoolExecutor`` cannot kill one task (a timeout)
and treats one dead worker as a broken pool (every pending run lost). Here
each worker has its own pipe; the driver waits on the pipes and the process
sentinels together, so a worker that exits, segfaults or overruns its
``timeout_s`` costs exactly the run it held, and a fresh worker takes its
place. Workers are started with ``spawn``: nothing of the driver (threads,
open files, a half-built model) leaks into them, and the model is built in
the worker from the plain spec it receives.
"""
from __future__ import annotations

import multiprocessing as mp
import signal
import time
from collections import deque
from typing import Generator, Iterable
from multiprocessing.connection import wait

from . import worker
from .worker import RunRecord, Task

#: Longest the driver sleeps between checks; bounds how late a timeout is seen.
_POLL_S = 0.5
#: A worker is replaced after this many runs (0: never) ...
RECYCLE_RUNS = 100
#: ... or as soon as its resident memory exceeds this (MB; 0: never).
RECYCLE_RSS_MB = 1500.0


_READY = "ready"


def _serve(conn, preload: str | None) -> None:
    """Worker loop: receive a task, send its record, until told to stop."""
    # The driver owns Ctrl-C: it stops the workers itself and keeps what finished.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # Import the model before the first run's clock starts: a run's timeout and
    # wall_s measure the run, not the start-up of a fresh worker.
    try:
        worker.load_callable(preload or worker.DEFAULT_SIMULATE)
    except Exception:
        pass  # the run itself reports the import error as its failure
    worker.code_version.versions()  # hashing the model's code is start-up too, not the first run's time
    conn.send(_READY)
    while True:
        try:
            task = conn.recv()
        except EOFError:
            return
        if task is None:
            return
        record = worker.execute(task)
        record["_rss_mb"] = worker.rss_mb()
        conn.send(record)


def _death_text(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            return f"worker died (signal {signal.Signals(-exitcode).name})"
        except ValueError:
            return f"worker died (signal {-exitcode})"
    return f"worker died (exit code {exitcode})"


class _Slot:
    """One worker process, its pipe and the task it holds (None when idle)."""

    def __init__(self, ctx, preload: str | None):
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_serve, args=(child, preload), daemon=True)
        self.proc.start()
        child.close()  # so that the driver sees EOF when the worker dies
        self.ready = False
        self.task: dict | None = None
        self.started = 0.0
        self.runs = 0
        self.rss_mb = 0.0

    def give(self, task: dict) -> None:
        """Send a task; a worker still starting holds it in its pipe until ready."""
        self.task, self.started = task, time.monotonic()
        self.conn.send(task)

    def overdue(self) -> bool:
        limit = self.task.get("timeout_s") if self.task else None
        return bool(limit) and self.ready and time.monotonic() - self.started > float(limit or 0.0)

    def kill(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(5)
        self.conn.close()


class _Lazy:
    """The few deque operations the pool needs, over an iterator pulled on demand."""

    def __init__(self, tasks):
        self._it = iter(tasks)
        self._head: deque = deque()

    def __bool__(self) -> bool:
        if not self._head:
            nxt = next(self._it, None)
            if nxt is not None:
                self._head.append(nxt)
        return bool(self._head)

    def __getitem__(self, i: int):
        assert i == 0 and self
        return self._head[0]

    def popleft(self):
        if not self:
            raise IndexError("no task left")
        return self._head.popleft()


class ProcessPool:
    """Executor: ``run(tasks)`` yields one record per task as each finishes."""

    def __init__(self, workers: int, start_method: str = "forkserver", *, recycle_runs: int = RECYCLE_RUNS,
                 recycle_rss_mb: float = RECYCLE_RSS_MB):
        self.workers = max(1, int(workers))
        self.recycle_runs, self.recycle_rss_mb = recycle_runs, recycle_rss_mb
        #: (pid, runs, rss_mb) after every run, for the memory benchmark and its test.
        self.memory: list[tuple[int, int, float]] = []
        self._ctx = mp.get_context(start_method)
        if start_method == "forkserver":
            # The server imports the model once; each worker is then a fork of a
            # clean, single-threaded process (not of the driver), in milliseconds.
            self._ctx.set_forkserver_preload([worker.DEFAULT_SIMULATE.partition(":")[0]])
        self._slots: list[_Slot] = []

    def start(self, simulate: str | None = None, pending: int | None = None) -> None:
        """Start the workers now, so that their start-up overlaps the driver's own work.

        Never more than ``pending`` (the runs that may need them).
        """
        if pending is not None:
            self.workers = max(1, min(self.workers, pending))
        while len(self._slots) < self.workers:
            self._slots.append(_Slot(self._ctx, simulate))

    def run(self, tasks: Iterable[Task]) -> Generator[RunRecord, None, None]:
        """Yield one record per task as each finishes; stop every worker at the end.

        ``tasks`` is any iterable, pulled one task per free worker (a plan is never held whole).
        """
        finished = False
        try:
            yield from self.run_kept(tasks)
            finished = True
        finally:
            self.close(graceful=finished)

    def run_kept(self, tasks):
        """:meth:`run`, keeping the workers for the next call (serial and Dask reuse one pool)."""
        pending = _Lazy(tasks)
        while pending or any(s.task for s in self._slots):
            self._assign(pending)
            yield from self._collect()

    def _assign(self, pending: "_Lazy") -> None:
        for slot in self._slots:
            if pending and slot.task is None:
                slot.give(pending.popleft())
        while pending and len(self._slots) < self.workers:
            slot = _Slot(self._ctx, pending[0].get("simulate"))
            self._slots.append(slot)
            slot.give(pending.popleft())

    def _collect(self):
        busy = [s for s in self._slots if s.task is not None]
        now = time.monotonic()
        deadlines = [s.started + s.task["timeout_s"] for s in busy if s.task.get("timeout_s") and s.ready]
        wait_s = min([_POLL_S] + [max(0.0, d - now) for d in deadlines])
        ready = set(wait([s.conn for s in busy] + [s.proc.sentinel for s in busy], timeout=wait_s))
        for slot in busy:
            record = None
            if slot.conn in ready or slot.proc.sentinel in ready:
                try:
                    if slot.conn.poll():
                        record = slot.conn.recv()
                except (EOFError, OSError):
                    record = None
                if record == _READY:
                    slot.ready, slot.started, record = True, time.monotonic(), None
                    continue
                if record is None and not slot.proc.is_alive():
                    slot.proc.join()
                    record = worker.base_record(slot.task, "failed", _death_text(slot.proc.exitcode),
                                                time.monotonic() - slot.started)
                    self._replace(slot)
            elif slot.overdue():
                record = worker.timeout_record(slot.task)
                self._replace(slot)
            if record is not None:
                slot.task = None
                if "_rss_mb" in record:
                    slot.runs, slot.rss_mb = slot.runs + 1, record.pop("_rss_mb")
                    self.memory.append((slot.proc.pid, slot.runs, slot.rss_mb))
                    if self._worn(slot):
                        self._retire(slot)
                yield record

    def _worn(self, slot: _Slot) -> bool:
        return bool((self.recycle_runs and slot.runs >= self.recycle_runs)
                    or (self.recycle_rss_mb and slot.rss_mb > self.recycle_rss_mb))

    def _retire(self, slot: _Slot) -> None:
        """Stop an idle worker politely (it holds no task); _assign starts its successor."""
        try:
            slot.conn.send(None)
        except OSError:
            pass
        slot.proc.join(2)
        slot.kill()
        self._slots.remove(slot)

    def _replace(self, slot: _Slot) -> None:
        """Drop a dead or overrunning worker; _assign starts a new one when needed."""
        slot.kill()
        self._slots.remove(slot)

    def close(self, graceful: bool = False) -> None:
        """Stop every worker: politely after a complete run, at once otherwise."""
        for slot in self._slots:
            if graceful and slot.proc.is_alive():
                try:
                    slot.conn.send(None)
                except OSError:
                    pass
                slot.proc.join(2)
            slot.kill()
        self._slots = []
