"""A process pool that survives its workers: each worker runs its own queue of tasks, in order.

``concurrent.futures.ProcessPoolExecutor`` cannot kill one task (a timeout)
and treats one dead worker as a broken pool (every pending run lost). Here
each worker has its own pipe; the driver waits on the pipes and the process
sentinels together, so a worker that exits, segfaults or overruns its
``timeout_s`` costs exactly the run it was running, a fresh worker takes its
place, and the tasks queued behind it go to the others. Runs of
:data:`AHEAD_S` or more are sent one at a time; shorter ones a few ahead, so
that a worker never idles waiting for a busy driver. Workers are forked from
a fork server (a clean process that imported the model once), never from the
driver: nothing of it (threads, open files, a half-built model) leaks into
them, and the model is built in the worker from the plain spec it receives.
"""
from __future__ import annotations

import multiprocessing as mp
import signal
import time
from collections import deque
from typing import Generator, Iterable
from multiprocessing.connection import wait
from multiprocessing.reduction import ForkingPickler

from suspension.study.run import worker
from suspension.study.run.main_guard import without_user_main
from suspension.study.run.worker import RunRecord, Task

#: Longest the driver sleeps between checks; bounds how late a timeout is seen.
_POLL_S = 0.5
#: A worker is replaced after this many runs (0: never) ...
RECYCLE_RUNS = 100
#: ... or as soon as its resident memory exceeds this (MB; 0: never).
RECYCLE_RSS_MB = 1500.0
#: Work sent ahead to each worker (s of its runs, measured), so that it never waits for a
#: busy driver between short runs; runs this long or longer go one at a time, as before.
AHEAD_S = 0.05
#: At most this many tasks, and this many pickled bytes, wait in one worker's pipe.
MAX_DEPTH, PIPE_BYTES = 32, 64 * 1024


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
    # A driver that is gone (SIGTERM, kill) shows as EOF, a reset or a broken pipe: the worker ends
    # quietly, without a traceback per worker on the terminal.
    try:
        conn.send(_READY)
        while True:
            task = conn.recv()
            if task is None:
                return
            record = worker.execute(task)
            record["_rss_mb"] = worker.rss_mb()
            conn.send(record)
    except (EOFError, OSError):
        return


def _death_text(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            return f"worker died (signal {signal.Signals(-exitcode).name})"
        except ValueError:
            return f"worker died (signal {-exitcode})"
    return f"worker died (exit code {exitcode})"


class _Slot:
    """One worker process, its pipe and the tasks sent to it, in order (the first one runs)."""

    def __init__(self, ctx, preload: str | None):
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_serve, args=(child, preload), daemon=True)
        with without_user_main():  # a user's script without a main guard is not run again in the worker
            self.proc.start()
        child.close()  # so that the driver sees EOF when the worker dies
        self.ready = False
        self.queue: deque = deque()  # (task, pickled size): sent, not yet reported
        self.queued_bytes = 0
        self.started = 0.0  # when the first task of the queue started (or was sent, before ready)
        self.runs = 0
        self.rss_mb = 0.0

    @property
    def task(self) -> dict | None:
        """The task the worker is running (or will run first), None when idle."""
        return self.queue[0][0] if self.queue else None

    def give(self, task: dict) -> None:
        """Send a task; the worker holds it in its pipe until it is ready and done with the ones before."""
        data = ForkingPickler.dumps(task)
        if not self.queue:
            self.started = time.monotonic()
        self.queue.append((task, len(data)))
        self.queued_bytes += len(data)
        self.conn.send_bytes(data)

    def done(self) -> dict:
        """The first task reported back: the next one starts now."""
        task, size = self.queue.popleft()
        self.queued_bytes -= size
        self.started = time.monotonic()
        return task

    def room(self, depth: int, budget: int) -> bool:
        """Whether one more task may be sent: under ``depth`` tasks, :data:`PIPE_BYTES`, and the runs left.

        The first task is always sent, however large. Bounding the bytes keeps
        the pipe from filling: a driver blocked sending a task while the worker
        is blocked sending a large record would wait on each other for ever.
        """
        n = len(self.queue)
        if budget and self.runs + n >= budget:
            return False
        return n == 0 or (n < depth and self.queued_bytes < PIPE_BYTES)

    def overdue(self) -> bool:
        limit = self.task.get("timeout_s") if self.task else None
        return bool(limit) and self.ready and time.monotonic() - self.started > float(limit or 0.0)

    def kill(self) -> list[dict]:
        """Kill the worker; the tasks still in its queue, to be given to another."""
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(5)
        self.conn.close()
        rest = [t for t, _ in self.queue]
        self.queue.clear()
        self.queued_bytes = 0
        return rest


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

    def give_back(self, tasks: list) -> None:
        """Put tasks a killed worker never ran in front of the rest, in their order."""
        self._head.extendleft(reversed(tasks))


class ProcessPool:
    """Executor: ``run(tasks)`` yields one record per task as each finishes."""

    def __init__(self, workers: int, start_method: str = "forkserver", *, recycle_runs: int = RECYCLE_RUNS,
                 recycle_rss_mb: float = RECYCLE_RSS_MB):
        self.workers = max(1, int(workers))
        self.recycle_runs, self.recycle_rss_mb = recycle_runs, recycle_rss_mb
        #: (pid, runs, rss_mb) after every run, for the memory benchmark and its test.
        self.memory: deque[tuple[int, int, float]] = deque(maxlen=1_000_000)
        self._run_s: float | None = None  # a run's wall time, moving average (see _depth)
        self._ctx = mp.get_context(start_method)
        if start_method == "forkserver":
            # The server imports the model and hashes its code once; each worker is
            # then a fork of a clean, single-threaded process (not of the driver)
            # that is ready at once. Hashing in each worker would cost CPU at every
            # worker start, which recycling repeats every RECYCLE_RUNS runs.
            warm = __name__.rpartition(".")[0] + ".warm"
            self._ctx.set_forkserver_preload([worker.DEFAULT_SIMULATE.partition(":")[0], warm])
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

    def run_kept(self, tasks: Iterable[Task]) -> Generator[RunRecord, None, None]:
        """:meth:`run`, keeping the workers for the next call (serial and Dask reuse one pool)."""
        pending = _Lazy(tasks)
        while pending or any(s.queue for s in self._slots):
            self._assign(pending)
            yield from self._collect(pending)

    def _depth(self) -> int:
        """Tasks per worker pipe: :data:`AHEAD_S` of runs as measured so far (1 until known)."""
        if self._run_s is None:
            return 1
        return max(1, min(MAX_DEPTH, int(AHEAD_S / max(self._run_s, 1e-5))))

    def _assign(self, pending: "_Lazy") -> None:
        depth = self._depth()
        for slot in self._slots:
            while pending and slot.room(depth, self.recycle_runs):
                slot.give(pending.popleft())
        while pending and len(self._slots) < self.workers:
            slot = _Slot(self._ctx, pending[0].get("simulate"))
            self._slots.append(slot)
            while pending and slot.room(depth, self.recycle_runs):
                slot.give(pending.popleft())

    def _collect(self, pending: "_Lazy"):
        busy = [s for s in self._slots if s.queue]
        now = time.monotonic()
        deadlines = [s.started + s.queue[0][0]["timeout_s"] for s in busy if s.queue[0][0].get("timeout_s") and s.ready]
        wait_s = min([_POLL_S] + [max(0.0, d - now) for d in deadlines])
        ready = set(wait([s.conn for s in busy] + [s.proc.sentinel for s in busy], timeout=wait_s))
        for slot in busy:
            records: list = []
            if slot.conn in ready or slot.proc.sentinel in ready:
                try:
                    while slot.queue and slot.conn.poll():  # everything it has sent, not one per wake-up
                        msg = slot.conn.recv()
                        if msg == _READY:
                            slot.ready, slot.started = True, time.monotonic()
                        else:
                            records.append(self._reported(slot, msg))
                except (EOFError, OSError):
                    pass
                if slot.queue and not slot.proc.is_alive():
                    slot.proc.join()
                    task = slot.queue[0][0]
                    records.append(worker.base_record(task, "failed", _death_text(slot.proc.exitcode),
                                                      time.monotonic() - slot.started))
                    self._drop(slot, pending, skip_first=True)
            elif slot.overdue():
                records.append(worker.timeout_record(slot.queue[0][0]))
                self._drop(slot, pending, skip_first=True)
            if slot in self._slots and self._worn(slot):
                self._retire(slot, pending)
            yield from records

    def _reported(self, slot: _Slot, record: dict) -> dict:
        task = slot.done()
        if record.get("run_id") != task["run_id"]:
            raise RuntimeError(f"worker {slot.proc.pid} answered {record.get('run_id')} for {task['run_id']}")
        if "_rss_mb" in record:
            slot.runs, slot.rss_mb = slot.runs + 1, record.pop("_rss_mb")
            self.memory.append((slot.proc.pid, slot.runs, slot.rss_mb))
            wall = float(record.get("wall_s") or 0.0)
            self._run_s = wall if self._run_s is None else 0.8 * self._run_s + 0.2 * wall
        return record

    def _worn(self, slot: _Slot) -> bool:
        return bool((self.recycle_runs and slot.runs >= self.recycle_runs)
                    or (self.recycle_rss_mb and slot.rss_mb > self.recycle_rss_mb))

    def _retire(self, slot: _Slot, pending: "_Lazy") -> None:
        """Replace a worn worker: politely when idle, else at once, its unrun tasks given to others."""
        if not slot.queue:
            try:
                slot.conn.send(None)
            except OSError:
                pass
            slot.proc.join(2)
        self._drop(slot, pending, skip_first=False)

    def _drop(self, slot: _Slot, pending: "_Lazy", skip_first: bool) -> None:
        """Kill a worker (dead, overrunning or worn); the tasks it had not run go back to ``pending``.

        ``skip_first``: its first task is being reported (failed or timeout) and is not given again.
        _assign starts a successor when one is needed.
        """
        if skip_first and slot.queue:
            slot.queue.popleft()
        pending.give_back(slot.kill())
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
