"""A study killed with -9, or stopped with Ctrl-C, keeps what finished; a re-run completes it."""
from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.study.run import runner
from suspension.study.store.store import Store

REPO = Path(__file__).resolve().parents[2]
STUDY = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [20, 25, 30, 35, 40, 45, 50, 55]
execution: {workers: 2}
"""
DRIVER = """\
import signal, sys
# A terminal's Ctrl-C, whatever started the tests: a shell's background job (`make test &`,
# nohup) starts its children with SIGINT ignored, and Python then keeps it ignored.
signal.signal(signal.SIGINT, signal.default_int_handler)
from suspension.study.run.runner import run
try:
    run(sys.argv[1], results_dir=sys.argv[2], _simulate="test_runner_support:simulate")
except KeyboardInterrupt:
    sys.exit(130)
"""


def start(tmp_path, delay_s: float):
    path = tmp_path / "k.yaml"
    path.write_text(STUDY)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path(fake.__file__).parent), str(REPO)]),
           fake.DELAY_ENV: str(delay_s)}
    proc = subprocess.Popen([sys.executable, "-c", DRIVER, str(path), str(tmp_path / "res")], env=env,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    return path, proc


def wait_for_runs(store: Store, count: int, proc, timeout_s: float = 60.0) -> None:
    end = time.monotonic() + timeout_s
    while len(store.stored_ids()) < count:
        assert proc.poll() is None, f"driver ended early: {proc.stderr.read()}"
        assert time.monotonic() < end, "runs did not finish in time"
        time.sleep(0.05)


def test_kill_9_then_rerun_gives_the_complete_table(tmp_path):
    # 1 s a run: after the third is stored, the other 13 need ~6 s on 2 workers, far more than
    # the poll's 50 ms before the kill, however loaded the machine (at 0.5 s it could be missed).
    path, proc = start(tmp_path, delay_s=1.0)
    store = Store(tmp_path / "res" / "k")
    wait_for_runs(store, 3, proc)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(10)
    proc.stderr.close()
    kept = {i: store.read(i) for i in store.stored_ids()}  # pid and wall_s change if a run ran again
    assert 3 <= len(kept) < 16
    os.environ[fake.DELAY_ENV] = "0.01"
    try:
        summary = runner.run(str(path), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
                             stream=io.StringIO())
    finally:
        del os.environ[fake.DELAY_ENV]
    assert summary["runs_cached"] == len(kept) and summary["runs_executed"] == 16 - len(kept)
    frame = load_results("k", tmp_path / "res")
    assert len(frame) == 16 and not frame.duplicated(["point", "suspension"]).any()
    assert (frame["status"] == "ok").all()
    assert {i: store.read(i) for i in kept} == kept, "finished runs kept"


@pytest.mark.slow  # its runs sleep 3 s each so that "promptly" can be told apart: 10-20 s
def test_ctrl_c_stops_promptly_and_keeps_finished_runs(tmp_path):
    delay_s, runs, workers = 3.0, 16, 2
    _, proc = start(tmp_path, delay_s=delay_s)
    store = Store(tmp_path / "res" / "k")
    wait_for_runs(store, 2, proc)
    counted = len(store.stored_ids())
    os.killpg(proc.pid, signal.SIGINT)  # as a terminal does: the driver and its workers
    sent = time.monotonic()
    code = proc.wait(120)
    elapsed = time.monotonic() - sent
    err = proc.stderr.read()
    proc.stderr.close()
    assert code == 130, err
    assert "interrupted;" in err and "run again to finish the rest" in err
    frame = load_results("k", tmp_path / "res")
    # Promptly means the driver stops its workers instead of finishing the study: no run is
    # started after the signal, so at most the one each worker held can still have been stored,
    assert counted <= len(frame) <= counted + workers and set(frame["run_id"]) <= store.stored_ids()
    # and it exits well before the rest of the study could have run (its runs sleep, so this
    # bound holds on a loaded machine too; the driver's own exit, a table rebuild, takes ~1-5 s).
    rest_s = (runs - counted - workers) / workers * delay_s
    assert elapsed < rest_s, f"{elapsed:.1f} s after Ctrl-C; the remaining runs take {rest_s:.0f} s"
