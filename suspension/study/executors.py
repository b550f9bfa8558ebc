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
import uuid

from ..errors import UsageError
from . import worker
from .pool import ProcessPool

EXECUTORS = ("serial", "process", "dask")


class Serial:
    """In this process, one run after another: for debugging and for benchmarks.

    Timeouts are watched by a thread (the run cannot be killed); a hard crash
    of a run here ends the study, which is why ``process`` is the default.
    """

    def start(self, simulate: str | None = None) -> None:
        pass

    def run(self, tasks):
        for task in tasks:
            yield worker.execute_guarded(task)

    def close(self, graceful: bool = False) -> None:
        pass


def _dask_task(task: dict) -> dict:
    """Body of a Dask task: the run, plus which worker to restart after a timeout."""
    record = worker.execute_guarded(task)
    if record["status"] == "timeout":
        from distributed import get_worker

        record["restart_worker"] = get_worker().address
    return record


class Dask:
    """``dask.distributed``: a LocalCluster of ``workers`` processes, or ``scheduler``.

    A worker that dies is restarted by its nanny; on the LocalCluster we set
    ``allowed-failures`` to 0 so that the run it held is reported at once as
    ``failed: worker died`` instead of being retried on the next worker (an
    external scheduler keeps its own setting, Dask's default retries 3 times).
    A timed-out run's worker is restarted, because its thread cannot be stopped.
    """

    #: LocalClusters by worker count, kept for the life of the process: starting one
    #: (processes, nannies, Exudyn imports) costs seconds, and a nightly sweep runs
    #: several studies in one process.
    _local: dict = {}

    def __init__(self, workers: int, scheduler: str | None = None):
        self.workers = max(1, int(workers))
        self.scheduler = scheduler
        self._client = None
        self._cluster = None

    def _connect(self):
        import dask
        from distributed import Client, LocalCluster

        if self.scheduler:
            try:
                self._client = Client(self.scheduler, timeout="10s")
            except (OSError, TimeoutError) as err:
                raise UsageError(f"--scheduler {self.scheduler}: cannot connect ({err})") from None
            return
        cluster = Dask._local.get(self.workers)
        if cluster is None or cluster.status.name != "running":
            with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
                cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=logging.ERROR)
            Dask._local[self.workers] = cluster
            atexit.register(cluster.close)
        self._cluster = cluster
        self._client = cluster.get_client()

    def start(self, simulate: str | None = None) -> None:
        if self._client is None:
            self._connect()

    def run(self, tasks):
        from distributed import as_completed

        self.start()
        finished = False
        try:
            # Unique keys: a long-lived scheduler may still remember a run_id from another study.
            tag = uuid.uuid4().hex[:8]
            futures = {self._client.submit(_dask_task, t, key=f"suspension-{t['run_id']}-{tag}", pure=False): t
                       for t in tasks}
            for future in as_completed(futures):
                task = futures.pop(future)
                yield self._record(future, task)
            finished = True
        finally:
            self.close(graceful=finished)

    def _record(self, future, task: dict) -> dict:
        from distributed import KilledWorker

        try:
            record = future.result()
        except KilledWorker:
            return worker.base_record(task, "failed", "worker died")
        except Exception as err:  # e.g. the task could not be unpickled on the worker
            return worker.base_record(task, "failed", worker._error_text(err))
        address = record.pop("restart_worker", None)
        if address:
            try:
                self._client.restart_workers([address], raise_for_error=False)
            except Exception:  # a worker without a nanny cannot be restarted; the thread stays
                logging.getLogger(__name__).warning("could not restart worker %s after a timeout", address)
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


def make(name: str, workers: int | None, scheduler: str | None = None):
    """The executor called ``name``; ``workers`` defaults to the number of CPUs."""
    if name not in EXECUTORS:
        raise UsageError(f"--executor: must be one of {', '.join(EXECUTORS)}, got {name!r}")
    if scheduler and name != "dask":
        raise UsageError("--scheduler: needs --executor dask")
    workers = workers or os.cpu_count() or 1
    if name == "serial":
        return Serial()
    if name == "process":
        return ProcessPool(workers)
    return Dask(workers, scheduler)
