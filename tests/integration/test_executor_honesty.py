"""Executors keep statuses honest: a timeout costs only its run, nothing aborts at exit, workers recycle."""
from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.study.run import executors
from suspension.study.run import runner
from suspension.study.run import worker
from suspension.study.run.pool import ProcessPool

REPO = Path(__file__).resolve().parents[2]
#: Six fast healthy runs and one that hangs; the hang overruns timeout_s.
MIXED = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.gas_force_N: [84.5, 2.0, 80.0, 81.0, 82.0, 83.0, 85.0]
execution: {{timeout_s: {timeout}, workers: 2, executor: {executor}}}
"""
SCRIPT = """\
import io, sys
sys.path.insert(0, {support!r})
from suspension.study import runner
s = runner.run({study!r}, results_dir={results!r}, _simulate="test_runner_support:simulate", stream=io.StringIO())
print(s["status_counts"])
"""


def _run_in_a_process(tmp_path, executor: str) -> tuple[subprocess.CompletedProcess, dict]:
    study = tmp_path / "mixed.yaml"
    study.write_text(MIXED.format(timeout=2, executor=executor))
    script = SCRIPT.format(support=str(Path(fake.__file__).parent), study=str(study), results=str(tmp_path / "r"))
    env = {**os.environ, fake.DELAY_ENV: "0.3"}
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, env=env,
                          cwd=REPO)
    table = load_results("mixed", tmp_path / "r")
    return proc, dict(zip(table["eccentric.spring.gas_force_N"], zip(table["status"], table["error"])))


@pytest.mark.slow
@pytest.mark.parametrize("executor", ["serial", "dask"])
def test_a_timeout_touches_no_other_run_and_the_process_exits_cleanly(tmp_path, executor):
    proc, rows = _run_in_a_process(tmp_path, executor)
    # rc 134 was SIGABRT at exit: a watchdog thread still inside the abandoned run.
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-2000:])
    assert rows.pop(2.0) == ("timeout", "exceeded timeout_s = 2 s")
    assert rows and all(status == "ok" for status, _ in rows.values()), rows  # never "worker died"


def _task(i: int, gas: float = 84.5) -> dict:
    return {"run_id": f"r{i}", "spec": {"params": {"spring.gas_force_N": gas}, "scenario": {"speed_kmh": 30.0}},
            "expect": {}, "simulate": "test_runner_support:simulate", "timeseries": False, "timeout_s": None}


def test_workers_are_recycled_after_n_runs(tmp_path):
    pool = ProcessPool(2, recycle_runs=2, recycle_rss_mb=0)
    pool.start(fake.TARGET)
    records = list(pool.run([_task(i) for i in range(6)]))
    assert sorted(r["run_id"] for r in records) == sorted(f"r{i}" for i in range(6))
    assert all(r["status"] in ("ok", "failed") and "_rss_mb" not in r for r in records)
    assert max(runs for _, runs, _ in pool.memory) == 2
    assert len({pid for pid, _, _ in pool.memory}) >= 3  # 6 runs, at most 2 per worker
    assert all(rss > 10 for _, _, rss in pool.memory)  # a Python process with numpy is tens of MB


def test_workers_are_recycled_above_an_rss_limit():
    pool = ProcessPool(1, recycle_runs=0, recycle_rss_mb=1.0)  # every worker is above 1 MB
    records = list(pool.run([_task(i) for i in range(3)]))
    assert len(records) == 3
    assert len({pid for pid, _, _ in pool.memory}) == 3


def test_workers_never_exceed_cpus_or_pending_runs(capsys):
    n, note = executors.local_workers(100_000)
    assert n == executors.cpus() and "--oversubscribe" in note and "100000" in note
    assert executors.local_workers(100_000, oversubscribe=True) == (100_000, "")
    assert executors.local_workers(None) == (executors.cpus(), "")
    pool = executors.make("process", 100_000)
    assert pool.workers == executors.cpus() and pool.note
    pool.start(fake.TARGET, pending=1)
    try:
        assert len(pool._slots) == 1
    finally:
        pool.close()


def test_the_cap_is_said(tmp_path):
    study = tmp_path / "many.yaml"
    study.write_text("suspensions: [eccentric]\nscenario: leyni\nexecution: {workers: 1000}\n")
    stream = io.StringIO()
    runner.run(str(study), results_dir=tmp_path / "r", _simulate=fake.TARGET, stream=stream, executor="process")
    assert f"using {executors.cpus()} workers, not 1000" in stream.getvalue()


def test_rss_is_measured():
    assert 5 < worker.rss_mb() < 100_000
