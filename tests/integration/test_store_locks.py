"""Issue 27 items 1-2: a locked index is not damage, and runs that finish under a lock are not lost."""
from __future__ import annotations

import hashlib
import io
import subprocess
import sys

import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.cli import main
from suspension.core.errors import UsageError
from suspension.study.store import index
from suspension.study.run import runner
from suspension.study.store import store as stores

STUDY = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: LEVELS
"""
HOLDER_SCRIPT = """
import sqlite3, sys
db = sqlite3.connect(sys.argv[1], isolation_level=None)
if sys.argv[2] == "EXCLUSIVE":
    db.execute("PRAGMA locking_mode=EXCLUSIVE")  # readers are shut out too, as the attack's holder did
db.execute("BEGIN " + sys.argv[2])
db.execute("INSERT OR REPLACE INTO meta VALUES ('held', '1')")
print("locked", flush=True)
sys.stdin.readline()
db.execute("ROLLBACK")
"""
#: The lock holder :func:`simulate_releasing` lets go (serial executor: it runs in the driver's process).
HOLDER: dict = {}
RELEASE_AT = 3


def simulate_releasing(spec: dict) -> dict:
    """The fake model, which releases the lock when it is called for the RELEASE_AT-th time."""
    HOLDER["calls"] = HOLDER.get("calls", 0) + 1
    if HOLDER["calls"] == RELEASE_AT:
        release(HOLDER["proc"])
    return fake.simulate(spec)


def hold(path, mode: str) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-c", HOLDER_SCRIPT, str(path), mode], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "locked"
    return proc


def release(proc) -> None:
    if proc is not None and proc.poll() is None:
        proc.stdin.write("go\n")
        proc.stdin.flush()
        proc.wait(10)


def setup(tmp_path, levels):
    path = tmp_path / "k.yaml"
    path.write_text(STUDY.replace("LEVELS", str(levels)))
    return path


def run(path, results, target=fake.TARGET):
    return runner.run(str(path), results_dir=results, _simulate=target, executor="serial", stream=io.StringIO())


@pytest.fixture
def short_waits(monkeypatch):
    monkeypatch.setattr(index, "LOCK_WAIT_S", 1.0, raising=False)
    monkeypatch.setattr(index, "COMMIT_WAIT_S", 0.05, raising=False)
    monkeypatch.setattr(stores, "RETRY_S", 0.0, raising=False)


def test_an_exclusively_locked_index_is_refused_with_exit_2_naming_the_holder_and_left_untouched(
        tmp_path, capsys, short_waits):
    path = setup(tmp_path, [30, 40])
    run(path, tmp_path / "res")
    db = tmp_path / "res" / "k" / "index.sqlite"
    before = hashlib.sha256(db.read_bytes()).hexdigest()
    holder = hold(db, "EXCLUSIVE")
    try:
        with pytest.raises(UsageError) as err:
            runner.run(str(path), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
                       stream=io.StringIO(), force=True)
        line = str(err.value)
        assert "locked" in line and f"pid {holder.pid}" in line and "waited 1 s" in line and "\n" not in line
        assert main(["gc", str(path), "--results", str(tmp_path / "res"), "--check"]) == 2
        err_line = capsys.readouterr().err.strip()
        assert "locked" in err_line and f"pid {holder.pid}" in err_line and "\n" not in err_line
    finally:
        release(holder)
    assert not (tmp_path / "res" / "k" / "quarantine").exists(), "a lock is never quarantined"
    assert hashlib.sha256(db.read_bytes()).hexdigest() == before
    assert run(path, tmp_path / "res")["runs_executed"] == 0, "every stored run is still there"


def test_runs_that_finish_while_the_index_is_write_locked_are_stored_when_it_clears(tmp_path, short_waits):
    path = setup(tmp_path, [30])
    target = "test_store_locks:simulate_releasing"
    HOLDER.clear()
    HOLDER["proc"] = None
    run(path, tmp_path / "res", target=target)
    path.write_text(STUDY.replace("LEVELS", str([30, 35, 40, 45, 50, 55, 60, 65])))
    HOLDER.clear()
    HOLDER["proc"] = hold(tmp_path / "res" / "k" / "index.sqlite", "IMMEDIATE")
    try:
        summary = run(path, tmp_path / "res", target=target)
    finally:
        release(HOLDER["proc"])
    assert HOLDER["calls"] == 7
    assert summary["runs_executed"] == 7 and summary["status_counts"]["ok"] == 8
    assert len(load_results("k", tmp_path / "res")) == 8


def test_runs_finished_under_a_lock_that_outlasts_the_run_are_kept_and_stored_by_the_next(tmp_path, short_waits):
    path = setup(tmp_path, [30])
    run(path, tmp_path / "res")
    path.write_text(STUDY.replace("LEVELS", str([30, 35, 40, 45, 50, 55, 60, 65])))
    holder = hold(tmp_path / "res" / "k" / "index.sqlite", "IMMEDIATE")
    try:
        with pytest.raises(UsageError) as err:
            run(path, tmp_path / "res")
    finally:
        release(holder)
    line = str(err.value)
    assert "7 finished run(s) kept in" in line and "pending" in line and f"pid {holder.pid}" in line
    kept = list((tmp_path / "res" / "k" / "pending").iterdir())
    assert len(kept) == 1 and str(tmp_path / "res" / "k" / "pending") in line
    again = run(path, tmp_path / "res")
    assert again["runs_executed"] == 0, "the kept runs were stored, none runs again"
    assert [n for n in again["quarantined"] if "kept" in n] == [
        f"{kept[0]}: 7 run(s) kept while the index was locked -> stored"]
    assert not list((tmp_path / "res" / "k" / "pending").iterdir())
    assert len(load_results("k", tmp_path / "res")) == 8


def test_the_waits_the_readme_states():
    from suspension.study.run import executors

    assert index.LOCK_WAIT_S == 30.0 and executors.SCHEDULER_TIMEOUT_S == 10.0


@pytest.mark.parametrize("released", [True, False])
def test_under_a_long_lock_kept_runs_spill_to_disk_and_none_is_lost(tmp_path, short_waits, monkeypatch, released):
    monkeypatch.setattr(stores, "MAX_KEPT", 2, raising=False)  # memory stays bounded: the rest goes to pending/
    monkeypatch.setattr(runner, "BATCH_S", 0.0)  # every record goes to the store as it comes
    path = setup(tmp_path, [30])
    target = "test_store_locks:simulate_releasing"
    HOLDER.clear()
    HOLDER["proc"] = None
    run(path, tmp_path / "res", target=target)
    path.write_text(STUDY.replace("LEVELS", str([30, 35, 40, 45, 50, 55, 60, 65])))
    HOLDER.clear()
    proc = hold(tmp_path / "res" / "k" / "index.sqlite", "IMMEDIATE")
    HOLDER["proc"] = proc if released else None  # released: let go at the third run; else held past the end
    try:
        if released:
            summary = run(path, tmp_path / "res", target=target)
            assert summary["runs_executed"] == 7 and summary["status_counts"]["ok"] == 8
        else:
            with pytest.raises(UsageError, match="7 finished run"):
                run(path, tmp_path / "res", target=target)
    finally:
        release(proc)
    again = run(path, tmp_path / "res", target=target)
    assert again["runs_executed"] == 0 and len(load_results("k", tmp_path / "res")) == 8
    assert not list((tmp_path / "res" / "k" / "pending").iterdir()), "spilled files (the folder exists: there were some) all stored, removed"
