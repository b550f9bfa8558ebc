"""replicate_summary: per-point mean ± CI, paired Δ % on common random roads, counted failures."""
import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from suspension.analysis import AnalysisError, replicate_summary
from suspension.analysis.replicate_stats import t_interval
from suspension.core.delta import delta_pct

R = "frame_acc_wk_rms_ms2"


def table(n_rep=10, seed=0, effect=-0.05, road_spread=0.3, noise=0.005):
    """Two points (speeds), both suspensions, replicate k on road k at both points.

    The road scales both suspensions' response by the same random factor (what a
    rougher or smoother draw of the same class does); the eccentric is ``effect``
    better, with a little independent noise per run.
    """
    rng = np.random.default_rng(seed)
    road = np.exp(road_spread * rng.standard_normal(n_rep))
    rows = []
    for point, speed in enumerate((30.0, 60.0)):
        for k in range(n_rep):
            base = road[k] * speed / 30.0
            for susp, factor in (("reference", 1.0), ("eccentric", 1.0 + effect)):
                rows.append({"run_id": f"{point}-{k}-{susp}", "point": point, "suspension": susp,
                             "replicate": k, "road_seed": 100 + k, "scenario.speed_kmh": speed,
                             R: base * factor * (1.0 + noise * rng.standard_normal()),
                             "status": "ok", "error": "", "wall_s": 1.0})
    return pd.DataFrame(rows)


def test_t_interval_by_hand():
    mean, std, lo, hi, n = t_interval([1.0, 2.0, 3.0, 4.0])
    half = stats.t.ppf(0.975, 3) * math.sqrt(5.0 / 3.0) / 2.0   # s = sqrt(5/3), sqrt(n) = 2
    assert (mean, n) == (2.5, 4) and std == pytest.approx(math.sqrt(5.0 / 3.0))
    assert (lo, hi) == pytest.approx((2.5 - half, 2.5 + half)) and half == pytest.approx(2.054, abs=1e-3)
    assert math.isnan(t_interval([3.0])[2]) and t_interval([])[4] == 0


def test_t_interval_covers_95_percent():
    # 4000 samples of n = 5: a z quantile (1.96 for 2.78) or a 90 % level would cover ~88 %;
    # binomial sd of the coverage is 0.34 %, so 94-96 % protects the level and dof.
    rng = np.random.default_rng(3)
    hits = 0
    for x in rng.normal(10.0, 2.0, size=(4000, 5)):
        _, _, lo, hi, _ = t_interval(x)
        hits += lo <= 10.0 <= hi
    assert 0.94 < hits / 4000 < 0.96


def test_summary_per_point_and_suspension():
    df = table()
    s = replicate_summary(df, R)
    assert len(s) == 4 and set(s["n"]) == {10} and set(s["n_failed"]) == {0}
    one = df[(df.point == 1) & (df.suspension == "eccentric")][R]
    row = s[(s.point == 1) & (s.suspension == "eccentric")].iloc[0]
    assert row["mean"] == pytest.approx(one.mean()) and row["std"] == pytest.approx(one.std())
    assert row["scenario.speed_kmh"] == 60.0
    ref = s[s.suspension == "reference"]
    assert ref["delta_pct"].isna().all() and (ref["n_pairs"] == 0).all()
    assert s.attrs["excluded"] == {} and s.attrs["n_used"] == 40


def test_paired_delta_is_the_mean_of_per_road_deltas():
    df = table()
    s = replicate_summary(df, R)
    a = df[(df.point == 0) & (df.suspension == "eccentric")].sort_values("replicate")[R].to_numpy()
    b = df[(df.point == 0) & (df.suspension == "reference")].sort_values("replicate")[R].to_numpy()
    row = s[(s.point == 0) & (s.suspension == "eccentric")].iloc[0]
    assert row["delta_pct"] == pytest.approx(np.mean(100 * (a - b) / b))
    wide = replicate_summary(df, R, confidence=0.999)   # a 95 % interval misses 1 draw in 20
    wide = wide[(wide.point == 0) & (wide.suspension == "eccentric")].iloc[0]
    assert wide["delta_ci_low_pct"] < -5.0 < wide["delta_ci_high_pct"], "the true -5 % is inside"
    assert wide["delta_ci_low_pct"] < row["delta_ci_low_pct"] < row["delta_ci_high_pct"] < wide["delta_ci_high_pct"]
    assert row["delta_unpaired_pct"] == pytest.approx(100 * (a.mean() - b.mean()) / b.mean())


def test_paired_intervals_narrower_than_unpaired():
    # The point of common random numbers: the road's spread (30 %) cancels in a pair.
    s = replicate_summary(table(), R)
    ecc = s[s.suspension == "eccentric"]
    paired_half = (ecc["delta_ci_high_pct"] - ecc["delta_ci_low_pct"]) / 2
    assert (paired_half < ecc["delta_unpaired_half_pct"] / 5).all(), (paired_half, ecc["delta_unpaired_half_pct"])
    # and the unpaired interval cannot even tell the sign of the -5 % effect
    assert (ecc["delta_unpaired_half_pct"] > 5.0).all()


def test_failed_replicates_are_counted_and_pairs_lost():
    df = table()
    bad = (df.point == 0) & (df.replicate == 3) & (df.suspension == "eccentric")
    df.loc[bad, ["status", R]] = ["failed", np.nan]
    df.loc[(df.point == 0) & (df.replicate == 5) & (df.suspension == "reference"), R] = np.nan
    s = replicate_summary(df, R)
    ecc = s[(s.point == 0) & (s.suspension == "eccentric")].iloc[0]
    ref = s[(s.point == 0) & (s.suspension == "reference")].iloc[0]
    assert (ecc["n"], ecc["n_failed"], ecc["n_pairs"], ecc["pairs_lost"]) == (9, 1, 8, 2)
    assert (ref["n"], ref["n_failed"]) == (9, 1)
    assert s.attrs["excluded"] == {"status=failed": 1, f"missing {R}": 1}
    assert s.attrs["n_used"] == 38


def test_delta_pct_and_bad_input():
    np.testing.assert_allclose(delta_pct([95.0, 110.0], [100.0, 100.0]), [-5.0, 10.0])
    with pytest.raises(AnalysisError, match="no rows of the reference suspension 'ref'"):
        replicate_summary(table(), R, reference="ref")
    with pytest.raises(AnalysisError, match="no column 'replicate'"):
        replicate_summary(table().drop(columns="replicate"), R)


def test_paired_narrower_on_the_shipped_study_rows():
    # tests/data/comfort_random_road_rows.csv: the four responses of
    # `make study NAME=comfort_random_road` (180 runs, as measured for docs/explanations/ride-comfort.md).
    from pathlib import Path
    rows = pd.read_csv(Path(__file__).parents[1] / "data" / "comfort_random_road_rows.csv")
    for response in ("frame_acc_wk_rms_ms2", "frame_vdv_ms175", "tire_load_dlc", "shock_travel_max_mm"):
        ecc = replicate_summary(rows, response).query("suspension == 'eccentric'")
        assert len(ecc) == 9 and (ecc["n_pairs"] == 10).all()
        paired_half = (ecc["delta_ci_high_pct"] - ecc["delta_ci_low_pct"]) / 2
        assert (paired_half < ecc["delta_unpaired_half_pct"]).all(), response
