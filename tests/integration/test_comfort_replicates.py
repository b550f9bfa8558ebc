"""Common random numbers on the real model: paired Δ % intervals are narrower than unpaired ones."""
from __future__ import annotations

import io

import numpy as np
import pytest

from suspension import load_results
from suspension.analysis import replicate_summary
from suspension.study.run import runner

STUDY = """\
suspensions: [reference, eccentric]
scenario: {{template: random_road_c, set: {{road.length_m: 40.0, road.run_in_m: 5.0}}}}
solver: {{bump_step_s: 0.002}}
design:
  replicates: 5
  factors:
    scenario.speed_kmh: [60]
execution: {{workers: 1}}
"""


@pytest.mark.slow
def test_paired_interval_narrower_on_simulated_roads(tmp_path):
    path = tmp_path / "crn.yaml"
    path.write_text(STUDY.format())
    runner.run(str(path), results_dir=tmp_path / "res", executor="serial", stream=io.StringIO())
    runs = load_results("crn", tmp_path / "res")
    assert (runs["status"] == "ok").all() and len(runs) == 10
    for response in ("frame_acc_wk_rms_ms2", "frame_vdv_ms175", "tire_load_dlc"):
        s = replicate_summary(runs, response)
        ecc = s[s.suspension == "eccentric"].iloc[0]
        paired_half = (ecc["delta_ci_high_pct"] - ecc["delta_ci_low_pct"]) / 2
        assert ecc["n_pairs"] == 5
        # The roads differ far more than the suspensions do: pairing removes that spread.
        assert paired_half < ecc["delta_unpaired_half_pct"] / 2, (response, paired_half, ecc["delta_unpaired_half_pct"])
        assert np.isfinite(ecc["delta_pct"])
