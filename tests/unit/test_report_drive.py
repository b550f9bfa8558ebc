"""The report's anti-squat section and the optimiser's reading of the chain-drive columns."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.report_drive import drive_table, ride_responses
from suspension.study.optimize.loop import row_values


def _runs():
    x = np.array([40.0, 60.0, 80.0, 100.0])
    return pd.DataFrame({"suspension": ["eccentric"] * 4, "status": ["ok"] * 4, "anti_squat_sag_pct": x,
                         "wheel_acc_max_ms2": 2.0 * x + 1.0, "tire_load_min_N": 700.0 - 0.5 * x})


def test_slope_per_ten_points_and_r2_of_an_exact_line():
    table = drive_table(_runs(), ["wheel_acc_max_ms2", "tire_load_min_N"])
    assert table["change per 10 %-points"].tolist() == pytest.approx([20.0, -5.0], rel=1e-12)
    assert table["R²"].tolist() == pytest.approx([1.0, 1.0], abs=1e-12)
    assert table["anti-squat at sag [%]"].iloc[0] == "40.0 .. 100.0"
    # A response that does not follow a line has R² < 1: the fit can fail.
    noisy = _runs().assign(wheel_acc_max_ms2=[1.0, 5.0, 2.0, 4.0])
    assert drive_table(noisy, ["wheel_acc_max_ms2"])["R²"].iloc[0] < 0.5


def test_ride_responses_leave_out_the_chain_drive_own_columns():
    runs = _runs()
    assert ride_responses(runs, ["anti_squat_sag_pct", "wheel_acc_max_ms2"]) == ["wheel_acc_max_ms2"]
    assert ride_responses(runs, ["anti_squat_sag_pct"]) == ["wheel_acc_max_ms2", "tire_load_min_N"]


def test_an_optimiser_constraint_reads_the_chain_drive_columns():
    """They live in the record's wheel columns: a constraint on them read NaN (met) before."""
    from suspension.study.design import constraints as cons
    from suspension.study.design.optimize_schema import Constraint, Quantity

    record = {"status": "ok", "metrics": {"wheel_acc_max_ms2": 120.0}, "prepass": {"sag_travel_pct": 50.0},
              "wheel": {"anti_squat_sag_pct": 58.0, "lever_ratio_sag": 2.3}}
    values = row_values(record)
    assert values["anti_squat_sag_pct"] == 58.0 and values["wheel_acc_max_ms2"] == 120.0
    c = Constraint(Quantity("anti_squat_sag_pct", False), ">=", 90.0)
    assert cons.violation(c, values, {}, {}) == pytest.approx((90.0 - 58.0) / 90.0)
    assert cons.broken([c], values, {}, {})
    assert not math.isnan(values["lever_ratio_sag"])
