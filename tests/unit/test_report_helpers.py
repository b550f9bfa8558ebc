"""Small report decisions: which responses are not analysed, what the Sobol note says."""
from __future__ import annotations

import numpy as np
import pandas as pd

from suspension.analysis.report import constant_responses, sobol_note


def test_constant_and_all_nan_responses_are_listed_with_their_value():
    runs = pd.DataFrame({"status": ["ok", "ok", "failed"], "tire_load_min_N": [0.0, 0.0, 5.0],
                         "frame_vdv_ms175": [np.nan, np.nan, np.nan], "wheel_acc_max_ms2": [200.0, 210.0, np.nan]})
    # The failed run's 5.0 does not count: over the ok runs the minimum load is always 0.
    assert constant_responses(runs, ["tire_load_min_N", "frame_vdv_ms175", "wheel_acc_max_ms2"]) == {
        "tire_load_min_N": "0", "frame_vdv_ms175": "NaN"}


def _sobol(s1, s1c, st, stc):
    return pd.DataFrame({"suspension": "eccentric", "factor": ["eccentric.geometry.FG_mm"],
                         "S1": [s1], "S1_conf": [s1c], "ST": [st], "ST_conf": [stc]})


def test_sobol_note_tells_sampling_error_from_a_real_excess():
    assert "S1 ≤ ST for every factor" in sobol_note(_sobol(0.3, 0.05, 0.4, 0.05))
    within = sobol_note(_sobol(0.45, 0.1, 0.40, 0.05))
    assert "within their 95 % confidence intervals" in within and "FG (eccentricity)" in within
    beyond = sobol_note(_sobol(0.8, 0.05, 0.4, 0.05))
    assert "beyond the 95 % confidence intervals" in beyond and "design.samples" in beyond
