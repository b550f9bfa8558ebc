"""Where runs execute: ``serial``, ``process`` (default) or ``dask``.

Every executor has ``start(simulate)`` (get workers ready before the tasks are
known), ``run(tasks)``, a generator yielding one record per task in
completion order, and ``close()``. Tasks and records are plain data (see
:mod:`.worker`); each executor only decides where :func:`worker.execute` runs.
"""
from __future__ import annotations

import atexit
import logging
import os
import time
import uuid
from typing import Any, Generator, Iterable, Protocol

from suspension.core.errors import UsageError
from suspension.study.run import worker
from suspension.study.run.main_guard import without_user_main
from suspension.study.run.pool import ProcessPool
from suspension.study.run.worker import RunRecord, Task

EXECUTORS = ("serial", "process", "dask")


class Executor(Protocol):
    """Where runs execute. The runner calls ``start``, then ``run``, then always ``close``."""

    note: str  # why the workers differ from those asked for (capped at the CPUs), or ""

    def start(self, simulate: str | None = None) -> None:
        """Get workers ready (spawn, import Exudyn) while the driver still plans."""

    def run(self, tasks: Iterable[Task]) -> Generator[RunRecord, None, None]:
        """One record per task, in completion order; closing the generator stops the rest."""

    def close(self, graceful: bool = False) -> None:
        """Release the workers; ``graceful=False`` after Ctrl-C or a refusal kills what still runs."""


class Serial:
    """One run after another: for debugging and for benchmarks.

    Runs execute in this process, except under a ``timeout_s``: a thread
    cannot stop an Exudyn solve, and one left running beside the next run
    shares its process (and aborts the interpreter at exit). So a run with a
    timeout executes in one child process, one at a time, which is killed when
    it overruns. A hard crash of an in-process run ends the study, which is
    why ``process`` is the default.
    """

    def __init__(self):
        self._child: ProcessPool | None = None

    def start(self, simulate: str | None = None, pending: int | None = None) -> None:
        pass

    def run(self, tasks: Iterable[Task]) -> Generator[RunRecord, None, None]:
        for task in tasks:
            if task.get("timeout_s"):
                if self._child is None:
                    self._child = ProcessPool(1)
                yield from self._child.run_kept([task])
            else:
                yield worker.execute(task)

    def close(self, graceful: bool = False) -> None:
        if self._child is not None:
            self._child.close(graceful)
            self._child = None


#: The per-process pool that runs Dask tasks (one per Dask worker process).
_DASK_CHILD: dict = {}


def _dask_task(task: Task) -> RunRecord:
    """Body of a Dask task: the run, in a child process of this Dask worker.

    The child can be killed at the run's timeout and is recycled like the
    process pool's workers, so neither a timeout nor the leak ever touches the
    Dask worker (or the next run it is given). A daemonic worker (``dask
    worker`` with a nanny, unless ``distributed.worker.daemon`` is false) may
    not start processes: there a run executes in the worker itself, its
    timeout watched by a thread that is abandoned, never by restarting the
    worker.
    """
    import multiprocessing

    if multiprocessing.current_process().daemon:
        return worker.execute_guarded(task)
    child = _DASK_CHILD.get("pool")
    if child is None:
        child = _DASK_CHILD["pool"] = ProcessPool(1)
        child.start(task.get("simulate"))
    return next(iter(child.run_kept([task])))


def _dask_warm(simulate: str | None = None) -> bool:
    """Start this Dask worker's child process now (its fork server imports the model: seconds).

    Run on every worker when the executor starts, so that no run's time (or
    timeout) carries the start-up and all workers are ready at once.
    """
    import multiprocessing

    if multiprocessing.current_process().daemon or "pool" in _DASK_CHILD:
        return False
    _DASK_CHILD["pool"] = ProcessPool(1)
    _DASK_CHILD["pool"].start(simulate)
    return True


#: Tasks submitted ahead per Dask worker thread: enough that none waits for the next,
#: few enough that a study of 10^6 runs is never held whole by the client or the scheduler.
DASK_AHEAD = 4


class Dask:
    """``dask.distributed``: a LocalCluster of ``workers`` processes, or ``scheduler``.

    Each run executes in a child process of its Dask worker (see
    :func:`_dask_task`): a timeout kills that child only. A worker that dies is
    restarted by its nanny; on the LocalCluster we set ``allowed-failures`` to
    0 so that the run it held is reported at once as ``failed: worker died``
    instead of being retried on the next worker (an external scheduler keeps
    its own setting, Dask's default retries 3 times).
    """

    #: LocalClusters by worker count, kept for the life of the process: starting one
    #: (processes, nannies, Exudyn imports) costs seconds, and a nightly sweep runs
    #: several studies in one process.
    _local: dict = {}

    def __init__(self, workers: int, scheduler: str | None = None):
        self.workers = max(1, int(workers))
        self.scheduler = scheduler
        self._client: Any = None
        self._cluster: Any = None

    def _connect(self):
        import dask
        from distributed import Client, LocalCluster

        if self.scheduler:
            try:
                self._client = Client(self.scheduler, timeout="10s")
            except (OSError, TimeoutError, ValueError) as err:
                raise UsageError(f"--scheduler {self.scheduler}: cannot connect ({err})") from None
            return
        cluster = Dask._local.get(self.workers)
        if cluster is None or cluster.status.name != "running":
            # Non-daemonic workers, so that each may start the child process its runs execute in.
            # Its worker processes are spawned without the user's main module (see main_guard).
            with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                                  "distributed.worker.daemon": False}), without_user_main():
                # The scheduler's HTTP server starts whatever the dashboard setting (None meant
                # :8787, taken by any other cluster on the machine): a free loopback port instead.
                cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                       host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                       silence_logs=logging.ERROR)
            Dask._local[self.workers] = cluster
            atexit.register(cluster.close)
        self._cluster = cluster
        self._client = cluster.get_client()

    def start(self, simulate: str | None = None, pending: int | None = None) -> None:
        if self._client is None:
            if pending is not None and not self.scheduler:
                self.workers = max(1, min(self.workers, pending))
            self._connect()
            client: Any = self._client
            try:
                client.run(_dask_warm, simulate)
            except Exception:  # noqa: BLE001 -- a worker that cannot warm up reports it with its first run
                pass

    def run(self, tasks: Iterable[Task]) -> Generator[RunRecord, None, None]:
        from distributed import as_completed

        self.start()
        finished = False
        try:
            # Unique keys: a long-lived scheduler may still remember a run_id from another study.
            tag = uuid.uuid4().hex[:8]
            pending = iter(tasks)
            futures: dict = {}
            done = as_completed()

            def submit() -> None:
                task = next(pending, None)
                if task is not None:
                    future = self._client.submit(_dask_task, task, key=f"suspension-{task['run_id']}-{tag}",
                                                 pure=False)
                    futures[future] = task
                    done.add(future)

            threads = sum(self._client.nthreads().values()) or self.workers
            for _ in range(DASK_AHEAD * threads):  # a window, refilled as runs finish
                submit()
            for future in done:
                task = futures.pop(future)
                submit()
                yield self._record(future, task)
            finished = True
        finally:
            self.close(graceful=finished)

    def _record(self, future: Any, task: Task) -> RunRecord:
        from distributed import KilledWorker

        try:
            record = future.result()
        except KilledWorker:
            return worker.base_record(task, "failed", "worker died")
        except Exception as err:  # e.g. the task could not be unpickled on the worker
            return worker.base_record(task, "failed", worker._error_text(err))
        return record

    def close(self, graceful: bool = False) -> None:
        if self._client is not None:
            if not graceful:
                try:
                    self._client.cancel(list(self._client.futures), force=True)
                except Exception:
                    pass
            self._client.close()
            self._client = None
        if self._cluster is not None and not graceful:
            # After an interrupted or failed study the cluster may hold stray tasks: start afresh next time.
            Dask._local.pop(self.workers, None)
            self._cluster.close()
        self._cluster = None


def cpus() -> int:
    """CPUs this process may use (its affinity, not the machine's count)."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def local_workers(requested: int | None, oversubscribe: bool = False) -> tuple[int, str]:
    """(workers, note): ``requested`` capped at the CPUs unless ``oversubscribe``; note says why.

    More processes than CPUs make every run slower and use more memory, never
    finish sooner: a study asking for 100 000 workers once started 440.
    """
    n_cpus = cpus()
    if not requested:
        return n_cpus, ""
    if requested > n_cpus and not oversubscribe:
        return n_cpus, (f"using {n_cpus} workers, not {requested}: this machine has {n_cpus} CPUs "
                        f"(--oversubscribe to start more)")
    return requested, ""


def make(name: str, workers: int | None, scheduler: str | None = None, oversubscribe: bool = False) -> Executor:
    """The executor called ``name``; local ``workers`` default to and are capped at the CPUs.

    The executor's ``note`` says when the request was capped. Workers are also
    never more than the pending runs (see each executor's ``start``).
    """
    if name not in EXECUTORS:
        raise UsageError(f"--executor: must be one of {', '.join(EXECUTORS)}, got {name!r}")
    if scheduler and name != "dask":
        raise UsageError("--scheduler: needs --executor dask")
    pool: Any
    if scheduler:
        check_scheduler(scheduler)
        probe_scheduler(scheduler)
        pool = Dask(workers or 1, scheduler)
        pool.note = ""
        return pool
    workers, note = local_workers(workers, oversubscribe)
    pool = Serial() if name == "serial" else ProcessPool(workers) if name == "process" else Dask(workers)
    pool.note = note
    return pool


def check_scheduler(address: str) -> None:
    """UsageError unless ``address`` looks like ``tcp://HOST:PORT`` (or another Dask protocol)."""
    proto, sep, rest = address.partition("://")
    host, colon, port = rest.rpartition(":")
    if not sep or proto not in ("tcp", "tls", "ws", "wss", "inproc", "ucx") or not colon or not host \
            or not port.isdigit() or not 0 < int(port) < 65536:
        raise UsageError(f"--scheduler: expected tcp://HOST:PORT, got {address!r}")


#: How long (s) ``--scheduler`` is given to connect and to greet, before anything is planned.
SCHEDULER_TIMEOUT_S = 10.0
#: Longest greeting read from it: a Dask handshake is ~60 bytes.
_GREETING_MAX = 64 * 1024


def probe_scheduler(address: str, timeout_s: float | None = None) -> None:
    """UsageError unless a ``tcp://`` address answers as a Dask scheduler within ``timeout_s``.

    A Dask comm greets first: right after the connection it sends its
    handshake, one message framed as (total length, frame count, frame
    lengths: little-endian uint64) holding msgpack with ``compression`` and
    ``pickle-protocol``. Anything else is refused here, before Dask's client
    would wait without end on a silent server (an HTTP port) or take a
    stranger's first bytes for a frame length (``Unable to allocate 3.07 EiB``).
    Other protocols (tls, ws, ucx) are left to Dask's own 10 s connect timeout.
    """
    import socket
    import struct

    timeout_s = SCHEDULER_TIMEOUT_S if timeout_s is None else timeout_s
    proto, _, rest = address.partition("://")
    if proto != "tcp":
        return
    host, _, port = rest.rpartition(":")
    host = host.strip("[]")
    deadline = time.monotonic() + timeout_s
    try:
        with socket.create_connection((host, int(port)), timeout=timeout_s) as conn:
            data = b""
            need = 8
            while len(data) < need:
                conn.settimeout(max(0.01, deadline - time.monotonic()))
                chunk = conn.recv(min(4096, _GREETING_MAX))
                if not chunk:
                    break
                data += chunk
                if len(data) >= 8 and need == 8:
                    need = 8 + struct.unpack("<Q", data[:8])[0]
                    if need > _GREETING_MAX:
                        break
    except socket.timeout:
        raise UsageError(f"--scheduler {address}: no Dask greeting within {timeout_s:g} s "
                         "(something listens there, but not a Dask scheduler)") from None
    except OSError as err:
        raise UsageError(f"--scheduler {address}: cannot connect ({err.strerror or err})") from None
    if len(data) < need or need > _GREETING_MAX or not _is_dask_greeting(data[8:need]):
        raise UsageError(f"--scheduler {address}: what answers there is not a Dask scheduler")


def _is_dask_greeting(body: bytes) -> bool:
    import struct

    if len(body) < 16:
        return False
    frames = struct.unpack("<Q", body[:8])[0]
    if not 1 <= frames <= 16 or len(body) < 8 + 8 * frames:
        return False
    return b"pickle-protocol" in body or b"compression" in body
