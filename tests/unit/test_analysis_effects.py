"""Main effects, interactions, failure rates, curve effects and curve records."""
from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest

from suspension.study.store.curve_records import QUANTITIES, curves_records
from suspension.analysis.effects import curve_effects, failure_rates, interactions, main_effects
from suspension.analysis.columns import factor_columns, response_columns
from suspension.analysis.table import AnalysisError

RATE, SPEED, FG = "eccentric.spring.rate_N_per_mm", "scenario.speed_kmh", "eccentric.geometry.FG_mm"


def law(rate, speed):
    """Known additive law plus an interaction term."""
    return 5.0 + 0.5 * rate - 0.2 * speed + 0.01 * rate * speed


def grid_table(fail=()):
    """Full factorial rate x speed, eccentric rows; ``fail``: point indices that failed."""
    rows = []
    for p, (r, v) in enumerate(itertools.product([80.0, 90.0, 100.0], [30, 45, 60])):
        ok = p not in fail
        rows.append({"run_id": f"e{p}", "point": p, "suspension": "eccentric", RATE: r, SPEED: v,
                     "wheel_acc_max_ms2": law(r, v) if ok else np.nan,
                     "status": "ok" if ok else "failed", "error": None if ok else "boom", "wall_s": 1.0})
    return pd.DataFrame(rows)


def test_recognises_factors_and_responses():
    df = grid_table().assign(kin_max_error_pct=1.0)
    assert factor_columns(df) == ["suspension", RATE, SPEED]
    assert response_columns(df) == ["wheel_acc_max_ms2", "kin_max_error_pct"]


def test_main_effects_exact_on_known_law():
    me = main_effects(grid_table(), "wheel_acc_max_ms2")
    assert me.attrs["excluded"] == {} and me.attrs["n_used"] == 9
    rate = me[me.factor == RATE].set_index("level")
    for r in (80.0, 90.0, 100.0):  # mean over speeds 30, 45, 60 (mean 45)
        assert rate.loc[r, "mean"] == pytest.approx(law(r, 45.0), abs=1e-12)
        assert rate.loc[r, "count"] == 3
    speed = me[me.factor == SPEED].set_index("level")
    assert speed.loc[60, "mean"] == pytest.approx(law(90.0, 60), abs=1e-12)
    assert "suspension" not in set(me.factor)  # constant: not a varying factor


def test_failed_rows_counted_never_silently_dropped():
    df = grid_table(fail=(8,))
    me = main_effects(df, "wheel_acc_max_ms2")
    assert me.attrs["excluded"] == {"status=failed": 1} and me.attrs["n_used"] == 8
    assert me[(me.factor == RATE) & (me.level == 100.0)]["count"].item() == 2
    ok_nan = df.copy()
    ok_nan.loc[0, ["status", "wheel_acc_max_ms2"]] = ["ok", np.nan]
    assert main_effects(ok_nan, "wheel_acc_max_ms2").attrs["excluded"] == {
        "status=failed": 1, "missing wheel_acc_max_ms2": 1}


def test_factor_of_other_suspension_is_not_applicable():
    ecc = grid_table()
    ref = ecc.assign(suspension="reference", **{RATE: np.nan}, run_id=ecc.run_id + "r",
                     wheel_acc_max_ms2=1.0)
    me = main_effects(pd.concat([ecc, ref]), "wheel_acc_max_ms2", by="suspension")
    assert me.attrs["not_applicable"][RATE] == 9
    assert set(me[me.factor == RATE].suspension) == {"eccentric"}
    assert set(me[me.factor == SPEED].suspension) == {"eccentric", "reference"}


def test_interactions_cell_means_and_counts():
    it = interactions(grid_table(fail=(0,)), "wheel_acc_max_ms2")
    assert it.attrs["excluded"] == {"status=failed": 1}
    cell = it.set_index(["level_a", "level_b"])
    assert cell.loc[(100.0, 60), "mean"] == pytest.approx(law(100.0, 60))
    assert (80.0, 30) not in cell.index and len(cell) == 8


def test_sampled_factor_is_binned_and_flagged():
    rng = np.random.default_rng(0)
    df = pd.DataFrame({"point": range(50), "suspension": "eccentric", FG: rng.uniform(5, 12, 50),
                       "wheel_acc_max_ms2": rng.normal(size=50), "status": "ok"})
    me = main_effects(df, "wheel_acc_max_ms2", bins=5)
    assert me.attrs["binned"] == [FG] and len(me) == 5 and me["count"].sum() == 50


def test_failure_rates_per_level():
    df = grid_table(fail=(6, 7))            # rate 100 at speeds 30 and 45
    df.loc[8, "status"] = "infeasible"
    fr = failure_rates(df).set_index(["factor", "level"])
    row = fr.loc[(RATE, 100.0)]
    assert (row.n, row.n_failed, row.n_infeasible) == (3, 2, 1)
    assert row.frac_not_ok == pytest.approx(1.0)
    assert fr.loc[(RATE, 80.0)].frac_not_ok == 0.0
    assert fr.loc[(SPEED, 30)].frac_failed == pytest.approx(1 / 3)


def test_unknown_column_is_a_clear_error():
    with pytest.raises(AnalysisError, match="no column 'nope'"):
        main_effects(grid_table(), "nope")


def sol(rate, n=5):
    wt = np.linspace(0.0, 100.0, n)
    return {"wt_mm": wt, "lever_ratio": 2.0 + 0 * wt, "wheel_load_N": 1000 + rate * wt,
            "wheel_rate_N_per_mm": rate + 0 * wt, "points": {}}


def test_curves_records_long_rows():
    rows = curves_records("abc", 3, "eccentric", sol(90.0))
    assert len(rows) == 5 * len(QUANTITIES)
    assert rows[0] == {"run_id": "abc", "point": 3, "suspension": "eccentric", "wt_mm": 0.0,
                       "quantity": "lever_ratio", "value": 2.0}
    assert all(type(r["value"]) is float and type(r["point"]) is int for r in rows)
    bad = sol(90.0)
    bad["wheel_load_N"] = bad["wheel_load_N"][:3]
    with pytest.raises(ValueError, match="wheel_load_N"):
        curves_records("abc", 3, "eccentric", bad)


def test_curve_effects_mean_curve_per_level_and_lost_runs():
    runs = grid_table(fail=(8,))
    runs.loc[7, "status"] = "infeasible"    # infeasible: no curves stored
    curves = pd.DataFrame([r for _, row in runs.iterrows() if row.status != "infeasible"
                           for r in curves_records(row.run_id, row.point, row.suspension,
                                                   sol(row[RATE]))])
    ce = curve_effects(curves, RATE, "wheel_load_N", runs=runs)
    assert ce.attrs["excluded"] == {"no curves: status=infeasible": 1}
    at = ce.set_index(["level", "wt_mm"])
    assert at.loc[(100.0, 100.0), "mean"] == pytest.approx(1000 + 100.0 * 100.0)
    assert at.loc[(100.0, 100.0), "count"] == 2   # the failed run's curves are valid kinetostatics
    assert at.loc[(80.0, 50.0), "count"] == 3
    with pytest.raises(AnalysisError, match="runs="):
        curve_effects(curves, RATE, "wheel_load_N")


def test_shared_runs_counted_once():
    """spring_rate_speed shape: each suspension's factor leaves the other's run unchanged."""
    ref_rate = "reference.spring.rate1_N_per_mm"
    rows = []
    for p, (rr, er, v) in enumerate(itertools.product([75.0, 95.0], [80.0, 100.0], [30, 60])):
        rows.append({"run_id": f"ref-{rr}-{v}", "point": p, "suspension": "reference", ref_rate: rr,
                     RATE: np.nan, SPEED: v, "wheel_acc_max_ms2": 0.1 * rr + v, "status": "ok"})
        rows.append({"run_id": f"ecc-{er}-{v}", "point": p, "suspension": "eccentric", ref_rate: np.nan,
                     RATE: er, SPEED: v, "wheel_acc_max_ms2": 0.1 * er + v, "status": "ok"})
    df = pd.DataFrame(rows)
    me = main_effects(df, "wheel_acc_max_ms2", by="suspension")
    assert me.attrs["excluded"] == {"shared run (same run_id at another point, counted once)": 8}
    assert me.attrs["n_used"] == 8                      # 4 distinct runs per suspension
    ecc = me[(me.factor == RATE)].set_index("level")
    assert ecc.loc[100.0, "count"] == 2 and ecc.loc[100.0, "mean"] == pytest.approx(10.0 + 45.0)
    assert failure_rates(df).set_index(["factor", "level"]).loc[(RATE, 80.0), "n"] == 2


def test_curve_effects_cut_a_sampled_factor_into_equal_count_ranges():
    """40 runs, 40 distinct values: 4 ranges of 10 runs, each level its runs' mean value and mean curve."""
    rng = np.random.default_rng(2)
    values = rng.uniform(0.0, 1.0, 40)
    wt = np.array([0.0, 1.0, 2.0])
    rows = [{"run_id": f"r{i}", "point": i, "suspension": "eccentric", "wt_mm": w, "quantity": "wheel_load_N",
             "value": 100.0 * v + w} for i, v in enumerate(values) for w in wt]
    runs = pd.DataFrame({"run_id": [f"r{i}" for i in range(40)], "status": "ok", "x": values,
                         "suspension": "eccentric"})
    ce = curve_effects(pd.DataFrame(rows), "x", "wheel_load_N", runs=runs, max_levels=4)
    assert ce.attrs["binned"] == 4 and ce["level"].nunique() == 4 and set(ce["count"]) == {10}
    order = np.sort(values)
    for k, level in enumerate(sorted(ce["level"].unique())):
        members = order[10 * k:10 * (k + 1)]
        assert level == pytest.approx(members.mean(), rel=1e-12)
        at = ce[ce["level"] == level].sort_values("wt_mm")["mean"].to_numpy()
        assert at == pytest.approx(100.0 * members.mean() + wt, rel=1e-12)
    assert curve_effects(pd.DataFrame(rows), "x", "wheel_load_N", runs=runs).attrs["binned"] == 0
