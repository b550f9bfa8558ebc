"""Pareto front of hand-made sets."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.pareto import default_sense, non_dominated, pareto
from suspension.analysis.table import AnalysisError


def runs(points, status=None):
    acc, load = zip(*points)
    return pd.DataFrame({"run_id": [f"r{i}" for i in range(len(points))], "suspension": "eccentric",
                         "wheel_acc_rms_ms2": acc, "tire_load_min_N": load,
                         "status": status or ["ok"] * len(points)})


OBJ = {"wheel_acc_rms_ms2": "min", "tire_load_min_N": "max"}


def test_hand_made_front():
    # r0, r1, r3 trade off; r2 is beaten by r1 (worse in both); r4 ties r1 exactly (kept).
    df = runs([(1.0, 500.0), (2.0, 900.0), (2.5, 800.0), (3.0, 1200.0), (2.0, 900.0)])
    front = pareto(df, OBJ)
    assert list(front.run_id) == ["r0", "r1", "r4", "r3"]   # sorted by the first objective
    assert front.attrs == {"excluded": {}, "n_used": 5, "objectives": OBJ}


def test_weakly_dominated_point_is_off_the_front():
    df = runs([(1.0, 500.0), (1.0, 400.0)])   # same acc, lower min load: dominated
    assert list(pareto(df, OBJ).run_id) == ["r0"]


def test_failed_rows_excluded_and_counted():
    df = runs([(0.5, 2000.0), (1.0, 500.0), (2.0, 900.0)], status=["failed", "ok", "ok"])
    df.loc[0, "wheel_acc_rms_ms2"] = np.nan
    front = pareto(df, OBJ)
    assert list(front.run_id) == ["r1", "r2"]
    assert front.attrs["excluded"] == {"status=failed": 1} and front.attrs["n_used"] == 2


def test_three_objectives_and_chunking_agree_with_brute_force():
    rng = np.random.default_rng(1)
    f = rng.random((700, 3))
    brute = [not any(np.all(f[j] <= f[i]) and np.any(f[j] < f[i]) for j in range(len(f)))
             for i in range(len(f))]
    assert non_dominated(f, chunk=64).tolist() == brute


def test_objective_errors_and_senses():
    with pytest.raises(AnalysisError, match="two"):
        pareto(runs([(1, 1)]), {"wheel_acc_rms_ms2": "min"})
    with pytest.raises(AnalysisError, match="'min' or 'max'"):
        pareto(runs([(1, 1)]), {"wheel_acc_rms_ms2": "min", "tire_load_min_N": "up"})
    assert default_sense("tire_load_min_N") == "max" and default_sense("wheel_acc_max_ms2") == "min"
