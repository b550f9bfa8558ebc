"""Tolerance analyses on tables whose answers are known: widths, probabilities, contributions, pairs."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from suspension.analysis import AnalysisError, paired_difference, tolerance_contributions, uncertainty_summary
from suspension.analysis.uncertainty import clopper_pearson


def _table(x: dict, y: dict, points=(0,), status=None) -> pd.DataFrame:
    """A tolerance table: per point a nominal row (sample -1) and the draws ``x``, responses ``y(point, x)``."""
    n = len(next(iter(x.values())))
    rows = []
    for p in points:
        rows.append({"point": p, "suspension": "eccentric", "sample": -1, **{k: 0.0 for k in x},
                     **{r: f(p, {k: 0.0 for k in x}) for r, f in y.items()}, "status": "ok"})
        for k in range(n):
            xs = {c: float(v[k]) for c, v in x.items()}
            rows.append({"point": p, "suspension": "eccentric", "sample": k, **xs,
                         **{r: f(p, xs) for r, f in y.items()}, "status": "ok" if status is None else status(k)})
    return pd.DataFrame(rows)


def test_clopper_pearson_limits():
    # no event in n: the upper bound solves (1 - p)^n = alpha/2
    assert clopper_pearson(0, 256) == (0.0, pytest.approx(1 - 0.025 ** (1 / 256), rel=1e-9))
    low, high = clopper_pearson(10, 100)
    assert stats.binom.sf(9, 100, low) == pytest.approx(0.025, rel=1e-6)
    assert stats.binom.cdf(10, 100, high) == pytest.approx(0.025, rel=1e-6)


def test_summary_recovers_a_known_normal_and_its_tail():
    rng = np.random.default_rng(5)
    x = rng.normal(0.0, 0.05, 4000)
    df = _table({"eccentric.geometry.FG_mm": x},
                {"kin_max_error_pct": lambda p, v: 3.0 + 10 * v["eccentric.geometry.FG_mm"]})
    s = uncertainty_summary(df, limits={"kin_max_error_pct": "<= 3.8"})
    row = s[s["response"] == "kin_max_error_pct"].iloc[0]
    assert row["n"] == 4000 and row["nominal"] == 3.0
    half = 1.96 * 0.5 / math.sqrt(4000) * 1.5
    assert abs(row["mean"] - 3.0) < half and row["std"] == pytest.approx(0.5, rel=0.05)
    assert row["p95"] == pytest.approx(3.0 + 0.5 * 1.6449, abs=0.05)
    # P(3 + 0.5 z > 3.8) = P(z > 1.6) = 5.5 %, inside the interval
    truth = stats.norm.sf(1.6)
    assert row["p_break_low"] < truth < row["p_break_high"]
    assert row["p_break"] == pytest.approx(truth, abs=0.012)


def test_infeasible_draws_break_every_limit_unless_excluded():
    x = np.linspace(-1, 1, 10)
    df = _table({"eccentric.geometry.FG_mm": x}, {"kin_max_error_pct": lambda p, v: 1.0,
                                                  "safety_factor_worst": lambda p, v: 5.0},
                status=lambda k: "infeasible" if k < 2 else ("failed" if k == 2 else "ok"))
    limits = {"kin_max_error_pct": "<= 3.8", "safety_factor_worst": ">= 3"}
    s = uncertainty_summary(df, limits=limits).set_index("response")
    assert (s.loc["kin_max_error_pct", "n_broken"], s.loc["kin_max_error_pct", "n_judged"]) == (2, 9)
    assert (s.loc["any limit", "n_broken"], s.loc["any limit", "n_judged"]) == (2, 9)
    assert s.loc["kin_max_error_pct", "n_failed"] == 1 and s.loc["kin_max_error_pct", "n_infeasible"] == 2
    e = uncertainty_summary(df, limits=limits, infeasible="excluded").set_index("response")
    assert (e.loc["any limit", "n_broken"], e.loc["any limit", "n_judged"]) == (0, 7)


def test_a_linear_response_recovers_its_contributions():
    """y = 3 x1 - 2 x2 + noise, sd(x1) = 1, sd(x2) = 2: SRC = 3/5.01 and -4/5.01, shares adding up to R²."""
    rng = np.random.default_rng(11)
    n = 2000
    x1, x2, noise = rng.normal(0, 1, n), rng.normal(0, 2, n), rng.normal(0, 0.5, n)
    df = _table({"eccentric.geometry.FG_mm": x1, "eccentric.geometry.CH_mm": x2},
                {"kin_max_error_pct": lambda p, v: 0.0})
    drawn = df["sample"] >= 0
    df.loc[drawn, "kin_max_error_pct"] = 3 * x1 - 2 * x2 + noise
    c = tolerance_contributions(df, "kin_max_error_pct").set_index("input")
    sd_y = math.sqrt(9 + 16 + 0.25)
    assert c.index.tolist() == ["eccentric.geometry.CH_mm", "eccentric.geometry.FG_mm"]  # ranked by |SRC|
    for name, truth in (("eccentric.geometry.FG_mm", 3 / sd_y), ("eccentric.geometry.CH_mm", -4 / sd_y)):
        assert c.loc[name, "src_low"] < truth < c.loc[name, "src_high"]
        assert c.loc[name, "src"] == pytest.approx(truth, abs=0.02)
    assert c["r2"].iloc[0] == pytest.approx(25 / 25.25, abs=0.005)
    assert c["share"].sum() == pytest.approx(c["r2"].iloc[0], abs=0.01)
    # the first-order indices, from binned draws, agree: 9/25.25 and 16/25.25 of the variance
    for name, truth in (("eccentric.geometry.FG_mm", 9 / 25.25), ("eccentric.geometry.CH_mm", 16 / 25.25)):
        assert c.loc[name, "s1"] == pytest.approx(truth, abs=0.03)
        assert c.loc[name, "s1_low"] < c.loc[name, "s1"] < c.loc[name, "s1_high"]


def test_a_v_shaped_response_is_found_by_its_first_order_index():
    """|x1| has no linear trend (SRC ~ 0) yet is all the variance: S1 sees it, and not x2.

    11 bins for 512 draws keep ~90 % of it: |x1| still varies inside a bin."""
    rng = np.random.default_rng(4)
    x1, x2 = rng.normal(0, 1, 512), rng.normal(0, 1, 512)
    df = _table({"eccentric.geometry.FG_mm": x1, "eccentric.geometry.CH_mm": x2},
                {"kin_max_error_pct": lambda p, v: abs(v["eccentric.geometry.FG_mm"])})
    c = tolerance_contributions(df, "kin_max_error_pct").set_index("input")
    assert abs(c.loc["eccentric.geometry.FG_mm", "src"]) < 0.15
    assert c.index[0] == "eccentric.geometry.FG_mm" and c.loc["eccentric.geometry.FG_mm", "s1"] > 0.85
    assert abs(c.loc["eccentric.geometry.CH_mm", "s1"]) < 0.05  # chance level removed
    assert c.loc["eccentric.geometry.CH_mm", "s1_low"] < 0 < c.loc["eccentric.geometry.CH_mm", "s1_high"]


def test_paired_difference_removes_the_common_scatter():
    rng = np.random.default_rng(2)
    x = rng.normal(0, 1, 200)
    df = _table({"eccentric.geometry.FG_mm": x},
                {"kin_max_error_pct": lambda p, v: 3.0 + 0.1 * p + v["eccentric.geometry.FG_mm"]}, points=(0, 1))
    d = paired_difference(df, "kin_max_error_pct", 1, 0)
    assert d["n_pairs"] == 200 and d["pairs_lost"] == 0
    assert d["mean_diff"] == pytest.approx(0.1, abs=1e-12) and d["ci_high"] - d["ci_low"] < 1e-9
    assert d["unpaired_half"] > 0.1  # unpaired, the 0.1 difference is lost in the scatter


def test_a_table_without_draws_is_refused():
    with pytest.raises(AnalysisError, match="no 'sample' column"):
        uncertainty_summary(pd.DataFrame({"point": [0], "suspension": ["e"], "status": ["ok"], "x": [1.0]}),
                            responses=["x"])
