"""Response surfaces: exact recovery of known laws, Q2, ranking, refusals."""
from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.surface import fit_surface
from suspension.analysis.table import AnalysisError

A, B, C = "eccentric.geometry.FG_mm", "eccentric.spring.rate_N_per_mm", "scenario.speed_kmh"


def table(values, y, status=None):
    df = pd.DataFrame(values)
    df.insert(0, "point", range(len(df)))
    df["suspension"] = "eccentric"
    df["wheel_acc_max_ms2"] = y
    df["status"] = "ok" if status is None else status
    return df


def grid3():
    """3 x 3 x 3 full factorial: a in [6, 12], b in [80, 100], c in [30, 60]."""
    pts = list(itertools.product([6.0, 9.0, 12.0], [80.0, 90.0, 100.0], [30.0, 45.0, 60.0]))
    return pd.DataFrame(pts, columns=[A, B, C])


def test_linear_law_recovered_in_coded_units():
    x = grid3()
    y = 7.0 + 2.0 * x[A] - 0.5 * x[B] + 0.1 * x[C]
    s = fit_surface(table(x, y), "wheel_acc_max_ms2", order=1)
    coef = s.coefficients["coef"]
    # coded coefficient = slope * half range; intercept = law at the centre (9, 90, 45)
    assert coef[A] == pytest.approx(2.0 * 3.0, abs=1e-10)
    assert coef[B] == pytest.approx(-0.5 * 10.0, abs=1e-10)
    assert coef[C] == pytest.approx(0.1 * 15.0, abs=1e-10)
    assert coef["intercept"] == pytest.approx(7.0 + 18.0 - 45.0 + 4.5, abs=1e-10)
    assert s.r2 == pytest.approx(1.0) and s.q2 == pytest.approx(1.0)
    assert list(s.ranking["term"]) == [A, B, C]  # |6| > |-5| > |1.5| with equal spreads
    assert s.attrs == {"excluded": {}, "n_used": 27}


def test_quadratic_law_recovered_exactly():
    x = grid3()
    ca, cb, cc = (x[A] - 9) / 3, (x[B] - 90) / 10, (x[C] - 45) / 15
    y = 1.0 + 2.0 * ca - 3.0 * cb + 0.5 * cc + 0.7 * ca ** 2 - 1.1 * cc ** 2 + 0.4 * ca * cb - 0.9 * cb * cc
    s = fit_surface(table(x, y), "wheel_acc_max_ms2", order=2)
    want = {"intercept": 1.0, A: 2.0, B: -3.0, C: 0.5, f"{A}^2": 0.7, f"{B}^2": 0.0,
            f"{C}^2": -1.1, f"{A}*{B}": 0.4, f"{A}*{C}": 0.0, f"{B}*{C}": -0.9}
    assert set(s.terms) == set(want)
    for term, value in want.items():
        assert s.coefficients.loc[term, "coef"] == pytest.approx(value, abs=1e-10), term
    assert s.ranking["term"].iloc[0] == B
    assert s.predict(x.iloc[:4]) == pytest.approx(y.iloc[:4].to_numpy(), abs=1e-10)


def test_noise_gives_q2_below_r2_and_counts_failed_rows():
    rng = np.random.default_rng(3)
    x = grid3()
    y = 2.0 * x[A] + rng.normal(scale=2.0, size=len(x))
    status = ["failed" if i in (0, 5) else "ok" for i in range(len(x))]
    s = fit_surface(table(x, y, status), "wheel_acc_max_ms2", order=2)
    assert s.attrs == {"excluded": {"status=failed": 2}, "n_used": 25}
    assert s.q2 < s.r2 < 1.0


def test_two_level_categorical_is_coded_plus_minus_one():
    x = grid3()[[C]]                     # a scenario factor acts on both suspensions
    df = pd.concat([table(x, 3.0 + x[C]), table(x, 1.0 + x[C]).assign(suspension="reference")])
    s = fit_surface(df, "wheel_acc_max_ms2", order=1)
    assert s.coefficients.loc["suspension", "coef"] == pytest.approx(-1.0)  # reference = +1 is 2 lower
    assert s.coefficients.loc[C, "coef"] == pytest.approx(15.0)


def test_factor_of_one_suspension_masked_on_the_others_rows():
    """A store that writes the design value (not NaN) on the other suspension's rows reads the same."""
    x = grid3()
    ref = table(x, 1.0).assign(suspension="reference")   # FG etc. filled in, but they are eccentric's
    s = fit_surface(pd.concat([table(x, x[A]), ref]), "wheel_acc_max_ms2", order=1)
    assert s.attrs["excluded"] == {f"missing {A}": 27} and "suspension" not in s.factors


def test_other_suspensions_factor_rows_are_reported():
    x = grid3()
    ref = table(x, 1.0).assign(suspension="reference", **{A: np.nan})
    s = fit_surface(pd.concat([table(x, x[A]), ref]), "wheel_acc_max_ms2", order=1)
    assert s.attrs["excluded"] == {f"missing {A}": 27}
    assert "suspension" not in s.factors


def test_too_few_rows_or_aliased_terms_refused():
    x = grid3().iloc[:4]
    with pytest.raises(AnalysisError, match="rows for"):
        fit_surface(table(x, x[A]), "wheel_acc_max_ms2", order=2)
    aliased = pd.DataFrame({A: [6.0, 9.0, 12.0] * 3})
    aliased[B] = 10.0 * aliased[A]          # B moves with A: their effects cannot be told apart
    with pytest.raises(AnalysisError, match="rank"):
        fit_surface(table(aliased, aliased[A]), "wheel_acc_max_ms2", order=1)
    with pytest.raises(AnalysisError, match="one level"):
        fit_surface(table(grid3(), 1.0), "wheel_acc_max_ms2", factors=[A, "suspension"])
