"""Issue 11 item 2: the store writes only inside its own study folder (each attack from the issue)."""
from __future__ import annotations

import io
import os

import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.cli import main
from suspension.core.errors import UsageError
from suspension.nightly import baseline, night
from suspension.api import store_maintenance as maintenance
from suspension.study.run import runner

STUDY = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [30, 40]
outputs: {timeseries: true}
"""


def run(path, results, **kw):
    return runner.run(str(path), results_dir=results, _simulate=fake.TARGET, executor="serial",
                      stream=io.StringIO(), **kw)


@pytest.fixture
def victim(tmp_path):
    path = tmp_path / "victim.txt"
    path.write_text("precious")
    return path


def test_symlinked_temp_names_in_the_results_folder_are_never_written(tmp_path, victim):
    study = tmp_path / "s.yaml"
    study.write_text(STUDY)
    folder = tmp_path / "res" / "s"
    folder.mkdir(parents=True)
    for name in (".runs.parquet.tmp", ".curves.parquet.tmp", ".timeseries.parquet.tmp", ".manifest.json.tmp"):
        os.symlink(victim, folder / name)  # the fixed temp names of the old store
    run(study, tmp_path / "res")
    assert victim.read_text() == "precious"
    assert len(load_results("s", tmp_path / "res")) == 2


def test_symlinked_subfolders_are_refused_and_gc_deletes_nothing_through_them(tmp_path, victim):
    study = tmp_path / "s.yaml"
    study.write_text(STUDY)
    run(study, tmp_path / "res")
    folder = tmp_path / "res" / "s"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    bystanders = {n: elsewhere / f"{n}.parquet" for n in ("0123456789abcdef0123", "unrelated")}
    for path in bystanders.values():
        path.write_text("someone else's")
    for part in (folder / "timeseries").iterdir():
        part.unlink()
    (folder / "timeseries").rmdir()
    os.symlink(elsewhere, folder / "timeseries")
    os.symlink(elsewhere, folder / "runs")  # where the old store kept its fragments
    with pytest.raises(UsageError, match="timeseries is a symlink"):
        maintenance.gc(str(study), results_dir=tmp_path / "res", _simulate=fake.TARGET)
    with pytest.raises(UsageError, match="timeseries is a symlink"):
        run(study, tmp_path / "res", force=True)
    assert all(p.read_text() == "someone else's" for p in bystanders.values())
    assert sorted(p.name for p in elsewhere.iterdir()) == sorted(p.name for p in bystanders.values())


def test_a_study_named_dots_is_refused_with_exit_2_and_writes_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "res").mkdir()
    path = tmp_path / "...yaml"  # stem '..': the old runner wrote one folder above --results
    path.write_text(STUDY)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["run", str(path), "--results", "res"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "study name '..'" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == before and not list((tmp_path / "res").iterdir())


def test_a_symlinked_lock_or_index_is_refused(tmp_path, victim):
    study = tmp_path / "s.yaml"
    study.write_text(STUDY)
    folder = tmp_path / "res" / "s"
    folder.mkdir(parents=True)
    os.symlink(victim, folder / ".lock")
    with pytest.raises(UsageError, match="symlink"):
        run(study, tmp_path / "res")
    os.unlink(folder / ".lock")
    os.symlink(victim, folder / "index.sqlite")
    with pytest.raises(UsageError, match="symlink"):
        run(study, tmp_path / "res")
    assert victim.read_text() == "precious"


def test_results_root_behind_symlinks_works(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(STUDY)
    (tmp_path / "disk").mkdir()
    os.symlink(tmp_path / "disk", tmp_path / "res")
    run(study, tmp_path / "res")
    assert (tmp_path / "disk" / "s" / "runs.parquet").is_file()


def test_accept_takes_only_tagged_studies_by_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "studies").mkdir()
    (tmp_path / "studies" / "untagged.yaml").write_text(STUDY)
    outside = tmp_path / "outside.yaml"
    outside.write_text(STUDY + "tags: [nightly]\n")
    with pytest.raises(UsageError, match="not tagged 'nightly'"):
        night.tagged_studies("nightly", ["untagged"])
    for name in (str(outside), "../outside", "outside.yaml"):
        with pytest.raises(UsageError, match="not a path"):
            night.tagged_studies("nightly", [name])
    with pytest.raises(UsageError, match="study name '..'"):
        night.tagged_studies("nightly", [".."])


def test_baseline_writes_stay_in_their_folder(tmp_path, victim):
    import pandas as pd

    table = pd.DataFrame({"run_id": ["a"], "point": [0], "suspension": ["eccentric"], "status": ["ok"],
                          "sag_mm": [1.0]})
    folder = tmp_path / "baselines" / "s"
    folder.mkdir(parents=True)
    for name in ("runs.csv.tmp", "effects.json.tmp", "manifest.json.tmp"):
        os.symlink(victim, folder / name)
    baseline.accept("s", table, {"git_commit": "x"}, tmp_path / "baselines")
    assert victim.read_text() == "precious"
    assert (folder / "runs.csv").read_text().startswith("suspension,status,sag_mm")
    with pytest.raises(UsageError, match="study name '..'"):
        baseline.accept("..", table, {}, tmp_path / "baselines")
    assert not (tmp_path / "runs.csv").exists()
