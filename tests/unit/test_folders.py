"""The one rule for folders: shipped data in the package, user folders resolved when used."""
from __future__ import annotations

from pathlib import Path

import pytest

from suspension import load_results
from suspension.core import folders
from suspension.config.study.parse import find_study, study_files
from suspension.config.templates import find
from suspension.study.store.reading import read_results, results_folder
from suspension.study.store.store import Store


def test_shipped_data_is_inside_the_package():
    package = folders.shipped().parent
    assert (package / "__init__.py").is_file()
    assert folders.shipped("studies", "leyni.yaml").is_file()
    for category, name in (("suspensions", "eccentric.yaml"), ("scenarios", "leyni.yaml"),
                           ("tires", "rear_190_55_17.yaml"), ("curves", "damper.csv")):
        assert find(name.rsplit(".", 1)[0], category, suffix="." + name.rsplit(".", 1)[1]) == \
            folders.shipped("templates", category, name)


def test_results_folder_precedence_is_read_at_each_call(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("SUSPENSION_RESULTS", raising=False)
    assert folders.user_folder("results") == Path("results")
    monkeypatch.setenv("SUSPENSION_RESULTS", str(tmp_path / "env"))
    assert folders.user_folder("results") == tmp_path / "env"  # set after import: still seen
    assert folders.user_folder("results", "given") == Path("given")
    assert folders.user_folder("baselines") == Path("baselines")
    assert folders.user_folder("baselines", tmp_path / "b") == tmp_path / "b"
    with pytest.raises(ValueError, match="unknown folder kind"):
        folders.user_folder("templates")


def test_a_local_study_shadows_the_shipped_one(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert find_study("leyni") == folders.shipped("studies", "leyni.yaml")
    (tmp_path / "studies").mkdir()
    mine = tmp_path / "studies" / "leyni.yaml"
    mine.write_text(folders.shipped("studies", "leyni.yaml").read_text())
    assert find_study("leyni").resolve() == mine.resolve()
    assert study_files()["leyni"].resolve() == mine.resolve()
    assert study_files()["speed_sweep"] == folders.shipped("studies", "speed_sweep.yaml")


def test_results_are_found_by_name_study_file_or_folder(tmp_path):
    store = Store(tmp_path / "res" / "x")
    store.write({"run_id": "a", "status": "ok", "error": "", "wall_s": 0.1, "metrics": {"sag_mm": 1.0},
                 "static": {}, "host": "h", "pid": 1}, None)
    store.compact([{"run_id": "a", "point": 0, "suspension": "reference", "factors": {}}], [], timeseries=False)
    store.write_manifest({"study": "x"})
    by_name = load_results("x", tmp_path / "res")
    assert load_results("studies/x.yaml", tmp_path / "res").equals(by_name)
    assert load_results(tmp_path / "res" / "x").equals(by_name)
    assert results_folder(tmp_path / "res" / "x" / "runs.parquet") == tmp_path / "res" / "x"
    runs, manifest, curves, ts = read_results("x", tmp_path / "res")
    assert runs.equals(by_name) and manifest == {"study": "x"} and ts is None
