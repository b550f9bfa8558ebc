"""The dask executor gives the process pool's numbers: LocalCluster and a real scheduler."""
from __future__ import annotations

import io
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.study.run import runner

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[2]
STUDY = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.rate_N_per_mm: [80.0, 100.0]
    scenario.speed_kmh: [30, 60]
"""
FAULTS = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.gas_force_N: [84.5, 1.0, 2.0, 3.0]
execution: {timeout_s: 3}
"""
COLUMNS = ["run_id", "point", "suspension", "sag_mm", "wheel_rise_max_mm", "wheel_acc_max_ms2", "status"]


def run(tmp_path, text, results, **kw):
    path = tmp_path / "d.yaml"
    path.write_text(text)
    runner.run(str(path), results_dir=tmp_path / results, _simulate=fake.TARGET, stream=io.StringIO(), **kw)
    return load_results("d", tmp_path / results)


def test_local_cluster_matches_process_pool(tmp_path):
    process = run(tmp_path, STUDY, "p", executor="process", workers=2)
    dask = run(tmp_path, STUDY, "d", executor="dask", workers=2)
    pd.testing.assert_frame_equal(process[COLUMNS], dask[COLUMNS])


def test_local_cluster_faults(tmp_path):
    frame = run(tmp_path, FAULTS, "f", executor="dask", workers=2)
    assert dict(zip(frame["eccentric.spring.gas_force_N"], frame["status"])) == {
        84.5: "ok", 1.0: "failed", 2.0: "timeout", 3.0: "failed"}
    # The run dies in its Dask worker's child process, which the child pool reports with its exit code.
    assert frame.loc[3, "error"] in ("worker died", "worker died (exit code 3)")


def _spawn(args, env, log):
    return subprocess.Popen([sys.executable, "-m", *args], env=env, stdout=log, stderr=subprocess.STDOUT)


def test_scheduler_and_two_worker_processes_match(tmp_path):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path(fake.__file__).parent), str(REPO)])}
    file = tmp_path / "scheduler.json"
    log = open(tmp_path / "dask.log", "w")
    procs = [_spawn(["distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                     "--no-dashboard", "--scheduler-file", str(file)], env, log)]
    try:
        end = time.monotonic() + 60
        while not file.is_file() and time.monotonic() < end:
            time.sleep(0.1)
        address = json.loads(file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for _ in range(2):
            procs.append(_spawn(["distributed.cli.dask_worker", address, "--nworkers", "1", "--nthreads", "1",
                                 "--host", "127.0.0.1", "--no-dashboard"], env, log))
        from distributed import Client

        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=60)
        remote = run(tmp_path, STUDY, "r", scheduler=address)
        process = run(tmp_path, STUDY, "p", executor="process", workers=2)
        pd.testing.assert_frame_equal(process[COLUMNS], remote[COLUMNS])
    finally:
        for proc in reversed(procs):
            proc.terminate()
        for proc in procs:
            try:
                proc.wait(20)
            except subprocess.TimeoutExpired:
                proc.kill()
        log.close()
