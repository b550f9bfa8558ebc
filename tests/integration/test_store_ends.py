"""Issue 27 item 14: clean ends and honest states (an index deleted mid-run, a damaged manifest, odd names)."""
from __future__ import annotations

import io
import os
import sqlite3

import pytest
import test_runner_support as fake

from suspension.cli import main
from suspension.core.errors import UsageError
from suspension.study.store import index
from suspension.study.run import runner

STUDY = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [30, 35, 40, 45]
"""
#: The index :func:`simulate_deleting` removes on its second call (serial executor: the driver's process).
VICTIM: dict = {}


def simulate_deleting(spec: dict) -> dict:
    VICTIM["calls"] = VICTIM.get("calls", 0) + 1
    if VICTIM["calls"] == 2 and VICTIM.get("path") and os.path.exists(VICTIM["path"]):
        os.unlink(VICTIM["path"])
    return fake.simulate(spec)


def test_an_index_deleted_during_the_run_ends_with_exit_2_saying_so(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text(STUDY)
    VICTIM.clear()
    VICTIM["path"] = str(tmp_path / "res" / "e" / "index.sqlite")
    with pytest.raises(UsageError, match="the run index was deleted or replaced during the run"):
        runner.run(str(path), results_dir=tmp_path / "res", _simulate="test_store_ends:simulate_deleting",
                   executor="serial", stream=io.StringIO())


def test_list_names_a_damaged_manifest_instead_of_no_results(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "studies").mkdir()
    (tmp_path / "studies" / "e.yaml").write_text(STUDY)
    runner.run("e", results_dir=tmp_path / "results", _simulate=fake.TARGET, executor="serial",
               stream=io.StringIO())
    (tmp_path / "results" / "e" / "manifest.json").write_text("{not json")
    assert main(["list"]) == 0
    line = [ln for ln in capsys.readouterr().out.splitlines() if ln.split()[:1] == ["e"]][0]
    assert "manifest.json unreadable" in line and "no results" not in line


def test_a_study_named_like_the_nightly_folder_is_refused(tmp_path, capsys):
    path = tmp_path / "nightly.yaml"
    path.write_text(STUDY)
    assert main(["validate", str(path), "--results", str(tmp_path / "res")]) == 2
    assert "is the name of a folder suspension uses for itself" in capsys.readouterr().err
    with pytest.raises(UsageError, match="'nightly': is the name of a folder suspension uses for itself"):
        runner.run(str(path), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
                   stream=io.StringIO())
    assert not (tmp_path / "res" / "nightly").exists()


def test_a_read_only_index_is_named_as_such_never_as_damage(tmp_path, monkeypatch):
    path = tmp_path / "e.yaml"
    path.write_text(STUDY)
    runner.run(str(path), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
               stream=io.StringIO())
    class ReadOnly:  # as root chmod is ignored: what SQLite says on a read-only disk, injected
        def execute(self, *args):
            raise sqlite3.OperationalError("attempt to write a readonly database")

        def close(self):
            pass

    def read_only(*args, **kwargs):
        return ReadOnly()

    monkeypatch.setattr(index.sqlite3, "connect", read_only)
    from suspension.api.studies import validate

    with pytest.raises(UsageError, match="cannot open the run index .*read-only"):
        validate(str(path), tmp_path / "res")
    assert not (tmp_path / "res" / "e" / "quarantine").exists()


def test_an_overflow_in_one_geometry_is_that_runs_failed_row_not_the_end_of_the_study(tmp_path, monkeypatch):
    from suspension import load_results
    from suspension.study.store import curve_records

    path = tmp_path / "o.yaml"
    path.write_text(STUDY.replace("scenario.speed_kmh: [30, 35, 40, 45]",
                                  "eccentric.spring.preload_mm: [5, 6]\n    scenario.speed_kmh: [30, 40]"))
    real = curve_records.judged_curve

    def overflowing(params):
        if params["spring.preload_mm"] == 6:
            raise OverflowError("math range error")
        return real(params)

    monkeypatch.setattr(curve_records, "judged_curve", overflowing)
    summary = runner.run(str(path), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
                         stream=io.StringIO())
    rows = load_results("o", tmp_path / "res")
    bad = rows[rows["eccentric.spring.preload_mm"] == 6]
    assert summary["status_counts"]["ok"] == 2 and (bad["status"] == "failed").all() and len(bad) == 2
    assert bad["error"].str.startswith("pre-pass: OverflowError: math range error").all()


@pytest.mark.parametrize("fails", ["recv", "send"])
def test_a_worker_whose_driver_is_gone_ends_quietly(fails, monkeypatch):
    from suspension.study.run import pool
    from suspension.study.run import worker

    class Gone:  # the pipe to a driver killed by SIGTERM
        sent = 0

        def send(self, obj):
            self.sent += 1
            if fails == "send" and self.sent > 1:
                raise BrokenPipeError(32, "Broken pipe")

        def recv(self):
            if fails == "recv":
                raise ConnectionResetError(104, "Connection reset by peer")
            return {"run_id": "x"}

    monkeypatch.setattr(worker, "execute", lambda task: {"run_id": task["run_id"], "status": "ok"})
    pool._serve(Gone(), fake.TARGET)  # returns, raises nothing
