"""Adjusted (least-squares) main effects, interactions and the type II ANOVA."""
from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest

from suspension.analysis import anova, interactions, main_effects
from suspension.analysis.linear_model import SHARED

RATE, SPEED, FG = "eccentric.spring.rate_N_per_mm", "scenario.speed_kmh", "eccentric.geometry.FG_mm"
Y = "wheel_acc_max_ms2"


def table(cells: dict, law, noise=0.0, seed=0) -> pd.DataFrame:
    """``cells``: {(rate, speed): runs}; one ok eccentric row per run."""
    rng = np.random.default_rng(seed)
    rows = []
    for (r, v), n in cells.items():
        for _ in range(n):
            rows.append({"run_id": f"r{len(rows)}", "point": len(rows), "suspension": "eccentric",
                         RATE: r, SPEED: v, Y: law(r, v) + noise * rng.normal(), "status": "ok"})
    return pd.DataFrame(rows)


# The table: the nominal spring alone holds the 60 km/h runs, so raw means invert the spring.
UNBALANCED = {(86.0, 30.0): 1, (86.0, 60.0): 5, (94.0, 30.0): 5, (94.0, 60.0): 1}


def additive(r, v):
    return 100.0 + 2.0 * (r == 94.0) + 40.0 * (v == 60.0)


def test_adjusted_main_effect_recovers_the_spring_where_raw_means_invert_it():
    me = main_effects(table(UNBALANCED, additive), Y).set_index(["factor", "level"])
    spring = me.loc[(RATE, 94.0), "mean"] - me.loc[(RATE, 86.0), "mean"]
    raw = me.loc[(RATE, 94.0), "raw_mean"] - me.loc[(RATE, 86.0), "raw_mean"]
    assert spring == pytest.approx(2.0, abs=1e-9)
    assert raw == pytest.approx((5 * 102 + 142) / 6 - (100 + 5 * 140) / 6)   # -24.67
    assert me.loc[(SPEED, 60.0), "mean"] - me.loc[(SPEED, 30.0), "mean"] == pytest.approx(40.0, abs=1e-9)
    assert me.loc[(RATE, 86.0), "count"] == 6


def test_anova_puts_speed_first_and_sums_to_the_total():
    df = table(UNBALANCED, additive, noise=0.5)
    a = anova(df, Y)
    assert list(a["term"])[:2] == [SPEED, RATE]
    assert a.attrs["interactions"] == {"all": True}        # both pairs crossed, 8 residual df left
    ss_total = float(((df[Y] - df[Y].mean()) ** 2).sum())
    assert a["sum_sq"].sum() == pytest.approx(ss_total, rel=1e-9)   # terms + residual + shared
    assert a["contribution_pct"].sum() == pytest.approx(100.0, rel=1e-9)
    assert SHARED in set(a["term"])                          # correlated factors in this design


def test_balanced_design_adjusted_equals_raw():
    cells = {c: 2 for c in itertools.product([80.0, 90.0, 100.0], [30.0, 45.0, 60.0])}
    df = table(cells, lambda r, v: 0.5 * r - 0.2 * v + 0.01 * r * v, noise=1.0)
    me = main_effects(df, Y)
    np.testing.assert_allclose(me["mean"], me["raw_mean"], rtol=0, atol=1e-9)
    it = interactions(df, Y)      # the model has the a:b term: cell means are the cells' own
    np.testing.assert_allclose(it["mean"], it["raw_mean"], rtol=0, atol=1e-9)
    assert 0.0 < me.attrs["r2"]["all"] < 1.0


def test_adjusted_means_match_an_independent_least_squares_fit():
    """Dummy-coded lstsq by hand, averaged over the other factor's levels with equal weight."""
    cells = {(80.0, 30.0): 1, (80.0, 45.0): 3, (80.0, 60.0): 2, (100.0, 30.0): 4, (100.0, 45.0): 1,
             (100.0, 60.0): 1}
    df = table(cells, lambda r, v: 0.3 * r + 0.1 * v + 0.002 * r * v, noise=0.3, seed=3)
    x = np.column_stack([np.ones(len(df)), df[RATE] == 100.0, df[SPEED] == 45.0, df[SPEED] == 60.0])
    b = np.linalg.lstsq(x.astype(float), df[Y].to_numpy(), rcond=None)[0]
    speed_avg = (0.0 + b[2] + b[3]) / 3.0
    expect = {80.0: b[0] + speed_avg, 100.0: b[0] + b[1] + speed_avg}
    me = main_effects(df, Y).set_index(["factor", "level"])
    for rate, value in expect.items():
        assert me.loc[(RATE, rate), "mean"] == pytest.approx(value, abs=1e-9)
    fitted = x.astype(float) @ b
    r2 = 1 - ((df[Y] - fitted) ** 2).sum() / ((df[Y] - df[Y].mean()) ** 2).sum()
    assert me.attrs["r2"]["all"] == pytest.approx(r2, rel=1e-9)


def test_anova_of_a_balanced_replicated_grid_matches_the_textbook_sums():
    cells = {c: 3 for c in itertools.product([80.0, 100.0], [30.0, 45.0, 60.0])}
    df = table(cells, lambda r, v: 0.2 * r + 0.05 * v + 0.004 * r * v, noise=0.5, seed=7)
    y, grand = df[Y], df[Y].mean()
    ss_rate = 3 * 3 * ((df.groupby(RATE)[Y].mean() - grand) ** 2).sum()
    ss_speed = 2 * 3 * ((df.groupby(SPEED)[Y].mean() - grand) ** 2).sum()
    cell = df.groupby([RATE, SPEED])[Y].transform("mean")
    ss_err = ((y - cell) ** 2).sum()
    ss_int = ((y - grand) ** 2).sum() - ss_rate - ss_speed - ss_err
    a = anova(df, Y).set_index("term")
    assert a.loc[RATE, "sum_sq"] == pytest.approx(ss_rate, rel=1e-9)
    assert a.loc[SPEED, "sum_sq"] == pytest.approx(ss_speed, rel=1e-9)
    assert a.loc[f"{RATE} x {SPEED}", "sum_sq"] == pytest.approx(ss_int, rel=1e-9)
    assert a.loc["Residual", "df"] == 12
    assert a.loc[RATE, "F"] == pytest.approx(ss_rate / (ss_err / 12), rel=1e-9)
    assert SHARED not in a.index                              # orthogonal: nothing shared


def test_anova_per_group_and_without_residual():
    cells = {c: 1 for c in itertools.product([80.0, 100.0], [30.0, 60.0])}
    ecc = table(cells, lambda r, v: r + v, noise=0.1)
    ref = ecc.assign(suspension="reference", run_id=ecc.run_id + "ref", **{Y: ecc[Y] * 2})
    a = anova(pd.concat([ecc, ref]), Y, by="suspension")
    assert set(a["suspension"]) == {"eccentric", "reference"}
    assert a.attrs["interactions"] == {"eccentric": False, "reference": False}   # no room: 4 runs
    res = a[(a.suspension == "eccentric") & (a.term == "Residual")]
    assert res["df"].item() == 1 and not np.isnan(a[a.term == RATE]["F"]).any()
    exact = anova(table(cells, lambda r, v: r + v), Y, interactions=True)
    assert exact[exact.term == "Residual"]["df"].item() == 0 and exact["F"].isna().all()


def test_sampled_factor_is_binned_in_the_model():
    rng = np.random.default_rng(0)
    n = 60
    df = pd.DataFrame({"run_id": [f"s{i}" for i in range(n)], "point": range(n), "suspension": "eccentric",
                       FG: rng.uniform(5, 12, n), RATE: rng.uniform(80, 100, n), "status": "ok"})
    df[Y] = 3.0 * df[FG] + 0.01 * df[RATE] + rng.normal(0, 0.1, n)
    me = main_effects(df, Y)
    assert sorted(me.attrs["binned"]) == sorted([FG, RATE]) and len(me) == 10
    a = anova(df, Y)
    assert a["term"].iloc[0] == FG and a.attrs["interactions"] == {"all": False}


def test_nested_fit_sums_of_squares_agree_with_statsmodels_anova():
    """The no-residual path (nested fits) against anova_lm where both apply."""
    from suspension.analysis.linear_model import Model

    df = table({(80.0, 30.0): 2, (80.0, 60.0): 3, (100.0, 30.0): 1, (100.0, 60.0): 4},
               lambda r, v: 0.1 * r * (v / 30.0), noise=0.2, seed=5)
    model = Model(df[Y], {RATE: df[RATE], SPEED: df[SPEED]}, [(RATE, SPEED)])
    from statsmodels.stats.anova import anova_lm

    np.testing.assert_allclose(model._type2_by_comparison()["sum_sq"].to_numpy(),
                               anova_lm(model.fit, typ=2)["sum_sq"].to_numpy(), rtol=1e-9)


def test_factors_that_move_together_are_one_term():
    """The reference's two spring rates change together: one effect, not two halves of it."""
    r1, r2 = "reference.spring.rate1_N_per_mm", "reference.spring.rate2_N_per_mm"
    df = table({(80.0, 30.0): 1, (80.0, 60.0): 3, (100.0, 30.0): 2, (100.0, 60.0): 1},
               lambda r, v: 0.5 * r + 0.1 * v).assign(suspension="reference")
    df[r1], df[r2] = df[RATE], 2.5 * df[RATE]
    df = df.drop(columns=RATE)
    a = anova(df, Y).set_index("term")
    assert f"{r1} = {r2}" in a.index and r2 not in a.index
    me = main_effects(df, Y).set_index(["factor", "level"])
    assert me.loc[(r1, 100.0), "mean"] - me.loc[(r1, 80.0), "mean"] == pytest.approx(10.0, abs=1e-9)
    assert me.loc[(r2, 250.0), "mean"] - me.loc[(r2, 200.0), "mean"] == pytest.approx(10.0, abs=1e-9)
    it = interactions(df, Y)
    cell = it[(it.factor_a == SPEED) & (it.factor_b == r2)].set_index(["level_a", "level_b"])
    assert cell.loc[(60.0, 250.0), "mean"] == pytest.approx(0.5 * 100 + 6.0, abs=1e-9)
