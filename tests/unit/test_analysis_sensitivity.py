"""Saltelli/Morris designs and the SALib wrapper: Ishigami, lost runs, wrong designs."""
from __future__ import annotations

import math
import warnings

import numpy as np
import pandas as pd
import pytest
from SALib.analyze import morris as salib_morris
from SALib.analyze import sobol as salib_sobol

from suspension.analysis.sensitivity import sensitivity
from suspension.analysis.table import AnalysisError
from suspension.study.design.points import METHODS, expand

X = ["ishigami.x1", "ishigami.x2", "ishigami.x3"]
BOUNDS = {n: {"low": -math.pi, "high": math.pi} for n in X}
# Analytic Ishigami indices (a = 7, b = 0.1), as in SALib's own tests.
S1 = [0.3139, 0.4424, 0.0]
ST = [0.5576, 0.4424, 0.2437]


def ishigami(p):
    x1, x2, x3 = (p[n] for n in X)
    return math.sin(x1) + 7.0 * math.sin(x2) ** 2 + 0.1 * x3 ** 4 * math.sin(x1)


def tidy(points, f, suspension="eccentric"):
    """The tidy table a study with these points would store."""
    df = pd.DataFrame(points)
    df.insert(0, "suspension", suspension)
    df.insert(0, "point", range(len(df)))
    df.insert(0, "run_id", [f"r{i}" for i in range(len(df))])
    df["wheel_acc_max_ms2"] = [f(p) for p in points]
    df["status"] = "ok"
    return df


def saltelli(n=1024, second=True, seed=11):
    return {"method": "saltelli", "samples": n, "seed": seed, "calc_second_order": second,
            "factors": {**BOUNDS, "scenario.speed_kmh": 40}}


def test_saltelli_and_morris_are_design_methods():
    assert "saltelli" in METHODS and "morris" in METHODS
    d = saltelli(n=8, second=False)
    pts = expand(d)
    assert len(pts) == 8 * (3 + 2) and pts == expand(d)
    assert list(pts[0]) == [*X, "scenario.speed_kmh"] and pts[0]["scenario.speed_kmh"] == 40
    assert all(-math.pi <= p[n] <= math.pi for p in pts for n in X)
    assert len(expand(saltelli(n=8))) == 8 * (2 * 3 + 2)
    assert expand({**d, "seed": 12}) != pts
    m = {"method": "morris", "trajectories": 5, "levels": 4, "seed": 1, "factors": BOUNDS}
    assert len(expand(m)) == 5 * 4 and expand(m) == expand(m)


@pytest.mark.parametrize("design, word", [
    ({"method": "saltelli", "samples": 100, "seed": 1, "factors": BOUNDS}, "power of two"),
    ({"method": "saltelli", "samples": 8, "factors": BOUNDS}, "seed"),
    ({"method": "saltelli", "samples": 8, "seed": 1, "factors": {"a": [1, 2]}}, "'a'"),
    ({"method": "morris", "seed": 1, "factors": BOUNDS}, "trajectories"),
    ({"method": "morris", "trajectories": 4, "levels": 3, "seed": 1, "factors": BOUNDS}, "even"),
])
def test_salib_design_errors(design, word):
    with pytest.raises(ValueError, match=word):
        expand(design)


def test_ishigami_sobol_through_wrapper():
    design = saltelli()
    df = tidy(expand(design), ishigami)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = sensitivity(df, "wheel_acc_max_ms2", "sobol", design=design, seed=5).set_index("factor")
        direct = salib_sobol.analyze({"num_vars": 3, "names": X, "bounds": [[-math.pi, math.pi]] * 3},
                                     df["wheel_acc_max_ms2"].to_numpy(), num_resamples=1000, seed=5)
    # SALib's own tolerance for Ishigami (tests/test_regression.py)
    np.testing.assert_allclose(res.loc[X, "S1"], S1, atol=5e-2, rtol=1e-1)
    np.testing.assert_allclose(res.loc[X, "ST"], ST, atol=5e-2, rtol=1e-1)
    np.testing.assert_allclose(res.loc[X, "S1"], direct["S1"], rtol=1e-12)
    assert res.attrs["complete"] and res.attrs["excluded"] == {}
    assert res.attrs["S2"]["eccentric"].shape == (3, 3)


def test_factor_order_read_from_structure_not_columns():
    design = saltelli(n=256, second=False)
    df = tidy(expand(design), ishigami)
    shuffled = df[["run_id", "point", "suspension", X[2], X[0], X[1], "wheel_acc_max_ms2", "status"]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        a = sensitivity(df, "wheel_acc_max_ms2").set_index("factor")
        b = sensitivity(shuffled, "wheel_acc_max_ms2").set_index("factor")  # no design: inferred
    np.testing.assert_allclose(a.loc[X, "ST"], b.loc[X, "ST"], rtol=1e-12)
    assert b.loc[X[1], "S1"] > 0.3 and abs(b.loc[X[2], "S1"]) < 0.1


def test_lost_runs_refuse_then_drop_blocks():
    design = saltelli(n=64, second=False)
    df = tidy(expand(design), ishigami)
    df.loc[[3, 7], "status"] = "failed"          # both in base sample 0 and 1 (5 rows per block)
    df.loc[[3, 7], "wheel_acc_max_ms2"] = np.nan
    with pytest.raises(AnalysisError, match=r"2 of 320 runs lost \(status=failed 2\).*2 of 64 base"):
        sensitivity(df, "wheel_acc_max_ms2", design=design)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = sensitivity(df, "wheel_acc_max_ms2", design=design, missing="drop")
    assert not res.attrs["complete"]
    assert res.attrs["groups"]["eccentric"]["blocks_used"] == 62
    assert res.attrs["excluded"] == {"status=failed": 2, "ok run in a dropped block": 8}
    assert res.attrs["n_used"] == 62 * 5


def test_wrong_design_refused():
    lhs = {"method": "latin_hypercube", "samples": 50, "seed": 1, "factors": BOUNDS}
    df = tidy(expand(lhs), ishigami)
    with pytest.raises(AnalysisError, match="need a 'saltelli' design"):
        sensitivity(df, "wheel_acc_max_ms2", design=lhs)
    with pytest.raises(AnalysisError, match="not a Saltelli sample"):
        sensitivity(df, "wheel_acc_max_ms2")


def test_morris_matches_salib_and_ranks_linear_law():
    design = {"method": "morris", "trajectories": 20, "levels": 4, "seed": 3, "factors": BOUNDS}
    pts = expand(design)
    df = tidy(pts, lambda p: 10.0 * p[X[0]] + 1.0 * p[X[1]])
    ref = df.assign(suspension="reference", **{n: np.nan for n in X}, wheel_acc_max_ms2=1.0)
    res = sensitivity(pd.concat([df, ref]), "wheel_acc_max_ms2", "morris", design=design, seed=2)
    assert res.attrs["skipped"] == ["reference"]
    res = res.set_index("factor")
    x = df[X].to_numpy()
    direct = salib_morris.analyze({"num_vars": 3, "names": X, "bounds": [[-math.pi, math.pi]] * 3},
                                  x, df["wheel_acc_max_ms2"].to_numpy(), num_levels=4, seed=2)
    np.testing.assert_allclose(res.loc[X, "mu_star"], direct["mu_star"], rtol=1e-12)
    assert res.loc[X[0], "mu_star"] > res.loc[X[1], "mu_star"] > res.loc[X[2], "mu_star"] == 0.0
    assert res.loc[X[0], "sigma"] == pytest.approx(0.0, abs=1e-9)  # linear: every effect equal
