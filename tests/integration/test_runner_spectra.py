"""outputs: {spectra: true} stores each ok run's PSDs in spectra.parquet (test double, no Exudyn).

The parts live beside the time-series parts and get the same care from the
store: safe writes, check/heal, gc.
"""
from __future__ import annotations

import io
import os
import shutil

import numpy as np
import pandas as pd
import pytest

from suspension.core.errors import UsageError
from suspension.signals.spectra import WHEEL_HOP_BAND_HZ, peak_hz
from suspension.api import store_maintenance as maintenance
from suspension.study.run import runner

TARGET = "test_runner_spectra:simulate"
STUDY = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [30, 45]
outputs: {spectra: true}
"""


def simulate(spec: dict) -> dict:
    """A wheel ringing at speed / 3 Hz, a frame at 1.3 Hz: 10 s at 1 kHz."""
    t = np.arange(0.0, 10.0, 1e-3)
    f_hop = float(spec["scenario"]["speed_kmh"]) / 3.0
    return {"metrics": {"sag_mm": 1.0}, "static": {},
            "signals": {"t_s": t, "wheel_ay_ms2": np.sin(2 * np.pi * f_hop * t),
                        "frame_ay_ms2": np.sin(2 * np.pi * 1.3 * t), "wheel_y_mm": t}}


def run(path, results):
    return runner.run(str(path), results_dir=results, _simulate=TARGET, executor="serial", stream=io.StringIO())


def test_spectra_stored_in_long_form_and_rerun_when_missing(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(STUDY)
    run(path, tmp_path / "res")
    root = tmp_path / "res" / "s"
    runs = pd.read_parquet(root / "runs.parquet")
    spectra = pd.read_parquet(root / "spectra.parquet")
    assert list(spectra.columns) == ["run_id", "f_hz", "signal", "psd"]
    assert set(spectra["run_id"]) == set(runs["run_id"]) and set(spectra["signal"]) == {"frame_ay_ms2", "wheel_ay_ms2"}
    assert not (root / "timeseries.parquet").exists(), "spectra without the time series"
    for _, row in runs.iterrows():
        w = spectra[(spectra.run_id == row["run_id"]) & (spectra.signal == "wheel_ay_ms2")]
        assert abs(peak_hz(w.f_hz, w.psd, WHEEL_HOP_BAND_HZ) - row["scenario.speed_kmh"] / 3.0) < 0.05
    assert run(path, tmp_path / "res")["runs_executed"] == 0, "stored with spectra: nothing to run"
    shutil.rmtree(root / "spectra")  # a store written before spectra were asked for
    assert run(path, tmp_path / "res")["runs_executed"] == 4
    pd.testing.assert_frame_equal(pd.read_parquet(root / "spectra.parquet"), spectra)


def _store_with_spectra(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(STUDY)
    run(path, tmp_path / "res")
    return path, tmp_path / "res" / "s"


def test_a_truncated_spectra_part_is_listed_moved_aside_and_its_run_repeated(tmp_path):
    path, root = _store_with_spectra(tmp_path)
    before = pd.read_parquet(root / "spectra.parquet")
    victim = sorted((root / "spectra").iterdir())[0]
    victim.write_bytes(victim.read_bytes()[:40])
    [line] = maintenance.check(str(path), results_dir=tmp_path / "res")
    assert line.startswith(str(victim)) and "unreadable spectra" in line
    summary = run(path, tmp_path / "res")
    assert summary["runs_executed"] == 1, "only the run of the bad part runs again"
    assert len(summary["quarantined"]) == 1 and victim.name in summary["quarantined"][0]
    [moved] = (root / "quarantine").iterdir()
    assert moved.name.startswith(f"spectra_{victim.name}") and moved.stat().st_size == 40
    pd.testing.assert_frame_equal(pd.read_parquet(root / "spectra.parquet"), before)
    assert maintenance.check(str(path), results_dir=tmp_path / "res") == []


def test_gc_deletes_the_spectra_parts_of_runs_the_design_dropped(tmp_path):
    path, root = _store_with_spectra(tmp_path)
    path.write_text(STUDY.replace("[30, 45]", "[30]"))
    kept = set(pd.read_parquet(root / "runs.parquet").query("`scenario.speed_kmh` == 30")["run_id"])
    result = maintenance.gc(str(path), results_dir=tmp_path / "res", _simulate=TARGET)
    assert result["deleted"] == 2 and result["kept"] == 2
    assert {p.stem for p in (root / "spectra").iterdir()} == kept


def test_spectra_are_written_only_inside_their_folder(tmp_path):
    path, root = _store_with_spectra(tmp_path)
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    first = sorted((root / "spectra").iterdir())[0]
    first.unlink()
    os.symlink(victim, first)  # a planted part: the link itself removed, never read, moved nor written through
    os.symlink(victim, root / ".spectra.parquet.tmp")  # the fixed temp name of the old store
    summary = run(path, tmp_path / "res")  # issue 27: damage heals or is named, a symlinked part too
    assert summary["runs_executed"] == 1
    assert summary["quarantined"] == [f"{first}: spectra part is a symlink -> removed (never followed), will run again"]
    assert first.is_file() and not first.is_symlink()
    assert victim.read_text() == "precious" and (root / ".spectra.parquet.tmp").is_symlink()
    assert pd.read_parquet(root / "spectra.parquet")["run_id"].nunique() == 4
    elsewhere = tmp_path / "elsewhere"
    shutil.move(root / "spectra", elsewhere)
    os.symlink(elsewhere, root / "spectra")
    with pytest.raises(UsageError, match="spectra is a symlink"):
        maintenance.gc(str(path), results_dir=tmp_path / "res", _simulate=TARGET)
    with pytest.raises(UsageError, match="spectra is a symlink"):
        run(path, tmp_path / "res")
    assert len(list(elsewhere.iterdir())) == 4, "nothing deleted through the link"
