"""outputs: {spectra: true} stores each ok run's PSDs in spectra.parquet (test double, no Exudyn)."""
from __future__ import annotations

import io
import shutil

import numpy as np
import pandas as pd

from suspension.spectra import WHEEL_HOP_BAND_HZ, peak_hz
from suspension.study import runner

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
    return runner.run(str(path), results_dir=results, simulate=TARGET, executor="serial", stream=io.StringIO())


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
