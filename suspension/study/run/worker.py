"""One run, inside whatever process executes it: spec in, plain record out.

This is the only code that executors ship to their workers. It takes a task
(plain data: the run spec by value, the versions the driver expects, the
simulate target) and returns a record (plain data: status, metrics, signals).
The model is built by ``simulate`` here, inside the worker, and never leaves it.

A worker whose package or Exudyn differs from the driver's refuses the task
(status ``refused``): its numbers would be stored under a run_id that does
not describe them.
"""
from __future__ import annotations

import importlib
import math
import os
import socket
import threading
import time
from typing import Any, Callable, TypedDict

import numpy as np

from suspension.config.runspec import RunSpec
from suspension.signals.spectra import acceleration_psd

from suspension.study.store import code_version
from suspension.study.store.identity import DEFAULT_SIMULATE
from suspension.study.store import codec as spec_codec


#: Error texts longer than this are cut: the table's ``error`` column is for reading.
MAX_ERROR_CHARS = 500

_loaded: dict = {}


class _TaskRequired(TypedDict):
    run_id: str


class Task(_TaskRequired, total=False):
    """What an executor ships to a worker: one run, by value."""

    spec: RunSpec                   # or, instead:
    spec_blob: bytes                # the spec as .spec_codec encodes it (decoded here, not by the driver)
    expect: dict[str, str]          # code_version.versions() of the driver
    simulate: str | None            # "module:function"; None = the model
    timeseries: bool
    timeout_s: float | None
    prepass: bool                   # judge the geometry first (.worker_prepass): a study's runs


class _RecordRequired(TypedDict):
    run_id: str
    status: str                     # ok | failed | infeasible | timeout | refused
    error: str
    wall_s: float
    metrics: dict[str, float]
    static: dict[str, float]
    host: str
    pid: int


class RunRecord(_RecordRequired, total=False):
    """What a worker returns for one run: plain data, stored by the driver as one fragment."""

    signals: dict[str, Any]         # name -> float array, with "t_s"; only when time series are asked for
    spectra: dict[str, Any]         # f_hz and Welch PSDs of frame and wheel acceleration, when asked for
    spec: RunSpec                   # added by the store
    timeout_s: float | None         # the limit the run ran under (a timeout re-runs when it is raised)
    wheel: dict[str, float]         # wheel-referenced columns at sag (study.wheel_columns), from the pre-pass
    curve: list[str] | None         # the kinetostatic curves' stored text and digest (.worker_prepass)
    _rss_mb: float                  # the worker's memory after the run (process pool), read by the pool


def load_callable(target: str) -> Callable[..., Any]:
    """``"package.module:function"`` -> the function (imported once per process)."""
    if target not in _loaded:
        module, _, name = target.partition(":")
        if not module or not name:
            raise ValueError(f"simulate target must be 'module:function', got {target!r}")
        _loaded[target] = getattr(importlib.import_module(module), name)
    return _loaded[target]


def _error_text(err: BaseException) -> str:
    text = f"{type(err).__name__}: {err}".replace("\n", " ")
    return text if len(text) <= MAX_ERROR_CHARS else text[:MAX_ERROR_CHARS - 3] + "..."


def _plain_float(value) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def base_record(task: Task, status: str, error: str = "", wall_s: float = 0.0) -> RunRecord:
    """A record with no results: for refusals, failures, timeouts and dead workers."""
    return {"run_id": task["run_id"], "status": status, "error": error, "wall_s": float(wall_s),
            "metrics": {}, "static": {}, "host": socket.gethostname(), "pid": os.getpid()}


def execute(task: Task) -> RunRecord:
    """Run ``task`` and return its record; never raises for a run's own failure.

    With ``task["prepass"]`` the geometry is judged first (:mod:`.worker_prepass`):
    an infeasible one is a record without a simulation (``wall_s`` 0), and every
    other record carries the pre-pass's ``curve`` and ``wheel`` columns.
    """
    why = code_version.mismatch(task["expect"])
    if why:
        return base_record(task, "refused", f"{socket.gethostname()}: {why}")
    from suspension.core.errors import InfeasibleError

    pre = None
    try:
        spec = task["spec"] if "spec" in task else spec_codec.decode(task["spec_blob"])
        if task.get("prepass"):
            from suspension.study.run import worker_prepass

            pre = worker_prepass.run(spec)
            if pre["reason"] is not None:
                return base_record(task, "infeasible", pre["reason"])
    except Exception as err:  # noqa: BLE001 -- as a run's failure below
        return base_record(task, "failed", f"pre-pass: {_error_text(err)}")
    start = time.perf_counter()
    try:
        simulate = load_callable(task.get("simulate") or DEFAULT_SIMULATE)
        out = simulate(spec)
    except InfeasibleError as err:
        return _with_prepass(base_record(task, "infeasible", err.reason, time.perf_counter() - start), pre)
    except Exception as err:  # a run's failure is data, not a crash of the study
        return _with_prepass(base_record(task, "failed", _error_text(err), time.perf_counter() - start), pre)
    record = _with_prepass(base_record(task, "ok", "", time.perf_counter() - start), pre)
    record["metrics"] = {str(k): _plain_float(v) for k, v in (out.get("metrics") or {}).items()}
    record["static"] = {str(k): _plain_float(v) for k, v in (out.get("static") or {}).items()
                        if isinstance(v, (int, float, np.floating, np.integer))}
    if task.get("timeseries"):
        record["signals"] = {str(k): np.asarray(v, dtype=float) for k, v in (out.get("signals") or {}).items()}
    if task.get("spectra") and "t_s" in (out.get("signals") or {}):
        # In the worker: only ~200 PSD rows per signal cross back, not the time series.
        record["spectra"] = acceleration_psd(out["signals"])
    return record


def _with_prepass(record: RunRecord, pre: dict | None) -> RunRecord:
    """``record`` with the pre-pass's curve and wheel columns, if it ran."""
    if pre is not None:
        record["curve"], record["wheel"] = pre["curve"], pre["wheel"]
    return record


def execute_guarded(task: Task) -> RunRecord:
    """:func:`execute` with ``task["timeout_s"]`` enforced by a watchdog thread.

    For executors that cannot kill the process running the task (serial, Dask).
    The abandoned thread keeps running until the simulation returns; it is a
    daemon, so it never keeps the process alive. Executors that own their
    processes (the process pool) kill them instead, which also frees the CPU.
    """
    timeout_s = task.get("timeout_s")
    if not timeout_s:
        return execute(task)
    box: dict = {}
    thread = threading.Thread(target=lambda: box.setdefault("record", execute(task)), daemon=True)
    thread.start()
    thread.join(timeout_s)
    if "record" in box:
        return box["record"]
    return timeout_record(task)


def rss_mb() -> float:
    """Resident memory of this process in MB (Linux /proc; else the peak from getrusage)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        import resource

        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def timeout_record(task: Task) -> RunRecord:
    limit = float(task.get("timeout_s") or 0.0)
    return base_record(task, "timeout", f"exceeded timeout_s = {limit:g} s", limit)
