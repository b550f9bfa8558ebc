"""Pareto front of hand-made sets."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from suspension.core import names
from suspension.analysis.pareto import non_dominated, pareto, senses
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
    assert front.attrs == {"excluded": {}, "n_used": 5, "objectives": OBJ, "limits": []}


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
    assert senses(["tire_load_min_N", "wheel_acc_max_ms2"]) == {"tire_load_min_N": "max",
                                                                "wheel_acc_max_ms2": "min"}


def test_directions_come_from_names_for_every_result_column():
    """The one direction table: every RESULTS entry with a 'better' maps to min/max, none elsewhere."""
    for column, q in names.RESULTS.items():
        assert names.sense(column) == {"lower": "min", "higher": "max", None: None}[q.better]
    assert names.sense("tire_load_min_ratio") == "max" and names.sense("kin_max_error_pct") == "min"


def test_a_list_of_responses_gives_the_exact_front_on_a_random_table():
    rng = np.random.default_rng(4)
    n = 300
    df = pd.DataFrame({"run_id": [f"r{i}" for i in range(n)], "suspension": "eccentric", "status": "ok",
                       "wheel_acc_max_ms2": rng.normal(100, 10, n), "tire_load_min_ratio": rng.uniform(0, 1, n)})
    front = pareto(df, ["wheel_acc_max_ms2", "tire_load_min_ratio"])
    acc, ratio = df["wheel_acc_max_ms2"].to_numpy(), df["tire_load_min_ratio"].to_numpy()
    # brute force: a row is on the front when no row has lower-or-equal acc and higher-or-equal ratio,
    # one of them strictly
    brute = {df.run_id[i] for i in range(n)
             if not any(acc[j] <= acc[i] and ratio[j] >= ratio[i] and (acc[j] < acc[i] or ratio[j] > ratio[i])
                        for j in range(n))}
    assert set(front.run_id) == brute and len(brute) >= 3
    assert front.attrs["objectives"] == {"wheel_acc_max_ms2": "min", "tire_load_min_ratio": "max"}
    assert list(front["wheel_acc_max_ms2"]) == sorted(front["wheel_acc_max_ms2"])


def test_a_response_without_a_direction_is_refused():
    df = runs([(1, 1)]).assign(sag_mm=30.0)
    with pytest.raises(AnalysisError, match=r"'sag_mm' has no better direction in suspension/core/names.py; "
                                            r"give it explicitly, e.g. \{'sag_mm': 'min'\}"):
        pareto(df, ["wheel_acc_rms_ms2", "sag_mm"])
    with pytest.raises(AnalysisError, match="not one name"):
        pareto(df, "sag_mm")
    assert len(pareto(df, {"wheel_acc_rms_ms2": "min", "sag_mm": "max"})) == 1


def test_limits_keep_breaking_rows_off_the_front_and_are_counted():
    df = runs([(1.0, 500.0), (2.0, 900.0), (3.0, 1200.0), (4.0, 1300.0)]).assign(
        kin_max_error_pct=[5.0, 1.0, 12.1, np.nan])
    front = pareto(df, OBJ, limits={"kin_max_error_pct": "<= 3.8"})
    assert list(front.run_id) == ["r1"]
    assert front.attrs["excluded"] == {"breaks kin_max_error_pct <= 3.8": 2,
                                       "missing kin_max_error_pct (limit)": 1}
    assert front.attrs["n_used"] == 1 and front.attrs["limits"] == ["kin_max_error_pct <= 3.8"]
    between = pareto(df, OBJ, limits={"wheel_acc_rms_ms2": "1.5 .. 3.5"})
    assert list(between.run_id) == ["r1", "r2"]
    assert between.attrs["excluded"] == {"breaks wheel_acc_rms_ms2 >= 1.5": 1, "breaks wheel_acc_rms_ms2 <= 3.5": 1}


@pytest.mark.parametrize("limits, message", [
    ({"kin_max_error_pct": "below 3.8"}, r'must be "<= X", ">= X" or "LOW .. HIGH" \(X a number\)'),
    ({"kin_max_error_pct": "<= damper.stroke_mm"}, "the bound must be a number"),
    ({"kin_max_error_pct": "4 .. 3"}, "needs LOW < HIGH"),
    ({"nope": "<= 1"}, "no column 'nope'"),
])
def test_bad_limits_are_clear_errors(limits, message):
    df = runs([(1.0, 500.0), (2.0, 900.0)]).assign(kin_max_error_pct=1.0)
    with pytest.raises(AnalysisError, match=message):
        pareto(df, OBJ, limits=limits)
