"""Unit tests for suspension.study.design.points (pure, fast)."""
from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from suspension.study.design.points import expand, unit_sample
from suspension.study.design.factors import factor_levels
from suspension.study.design.replicates import replicate, road_seed  # noqa: E402
from suspension.api.studies import design_table  # noqa: E402


def sampled(method, factors, n=16, seed=1):
    """Expand a sampling design with the given factors."""
    return expand({"method": method, "seed": seed, "samples": n, "factors": factors})


# ---------------------------------------------------------------- levels
def test_factor_levels_forms():
    assert factor_levels([30, 45, 60]) == [30, 45, 60]
    assert all(type(v) is int for v in factor_levels([30, 45, 60]))
    assert factor_levels([1, 2.5]) == [1.0, 2.5]
    assert all(type(v) is float for v in factor_levels([1, 2.5]))
    assert factor_levels(["soft", "hard"]) == ["soft", "hard"]
    assert factor_levels({"start": 80, "stop": 100, "num": 3}) == [80.0, 90.0, 100.0]
    assert factor_levels({"start": 80, "stop": 100, "num": 1}) == [80.0]
    assert factor_levels(7) == [7]
    assert factor_levels(np.float64(2.0)) == [2.0]


def test_step_includes_stop_despite_roundoff():
    levels = factor_levels({"start": 0.0, "stop": 1.0, "step": 0.1})
    assert len(levels) == 11 and levels[-1] == 1.0
    assert factor_levels({"start": 30, "stop": 60, "step": 15}) == [30, 45, 60]
    assert factor_levels({"start": 30, "stop": 59, "step": 15}) == [30, 45]
    assert factor_levels({"start": 10.0, "stop": 0.0, "step": -5.0}) == [10.0, 5.0, 0.0]


@pytest.mark.parametrize("spec", [
    [], {"start": 0, "stop": 1, "num": 0}, {"start": 0, "stop": 1, "num": 2.5},
    {"start": 0, "stop": 1, "step": 0}, {"start": 0, "stop": 1, "step": -1},
    {"low": 0, "high": 1}, {"start": 0}, {"start": 0, "stop": math.nan, "num": 2},
])
def test_factor_levels_rejects(spec):
    with pytest.raises(ValueError, match="'k'"):
        factor_levels(spec, "k")


# ---------------------------------------------------------------- grid designs
def test_empty_designs_give_one_point():
    assert expand(None) == [{}]
    assert expand({"method": "full_factorial", "factors": {}}) == [{}]
    assert expand({"method": "sobol", "seed": 1, "samples": 8}) == [{}]


def test_full_factorial_count_and_last_factor_fastest():
    pts = expand({"factors": {"a": [1, 2], "b": {"start": 0, "stop": 1, "num": 3},
                              "c": "x"}})
    assert len(pts) == 2 * 3 * 1
    assert [(p["a"], p["b"]) for p in pts] == [
        (1, 0.0), (1, 0.5), (1, 1.0), (2, 0.0), (2, 0.5), (2, 1.0)]
    assert all(p["c"] == "x" for p in pts)
    assert list(pts[0]) == ["a", "b", "c"]


def test_zip_pairs_elementwise_and_broadcasts_constants():
    pts = expand({"method": "zip", "factors": {"a": [1, 2, 3], "k": 5.0,
                                               "b": {"start": 10, "stop": 30, "num": 3}}})
    assert pts == [{"a": 1, "k": 5.0, "b": 10.0}, {"a": 2, "k": 5.0, "b": 20.0},
                   {"a": 3, "k": 5.0, "b": 30.0}]


def test_zip_unequal_lengths_names_factor():
    with pytest.raises(ValueError, match="'b'"):
        expand({"method": "zip", "factors": {"a": [1, 2, 3], "b": [1, 2]}})


def test_list_rows_as_given():
    rows = [{"s": 30, "r": 80.0}, {"s": 60, "r": np.float64(90)}, {"s": 45, "r": 85}]
    pts = expand({"method": "list", "rows": rows})
    assert pts == [{"s": 30, "r": 80.0}, {"s": 60, "r": 90.0}, {"s": 45, "r": 85}]
    assert type(pts[1]["r"]) is float
    with pytest.raises(ValueError):
        expand({"method": "list", "rows": []})


@pytest.mark.parametrize("design, word", [
    ({"method": "taguchi", "factors": {"a": [1]}}, "taguchi"),
    ({"method": "random", "seed": 1, "samples": 0, "factors": {"a": {"low": 0, "high": 1}}},
     "samples"),
    ({"method": "random", "seed": 1, "samples": 4, "factors": {"a": {"low": 2, "high": 2}}},
     "'a'"),
    ({"method": "random", "samples": 4, "factors": {"a": {"low": 0, "high": 1}}}, "seed"),
])
def test_expand_errors(design, word):
    with pytest.raises(ValueError, match=word):
        expand(design)


# ---------------------------------------------------------------- sampling
CONT = {"x": {"low": 6, "high": 12}, "y": {"low": -1.0, "high": 1.0}}


@pytest.mark.parametrize("method", ["latin_hypercube", "sobol", "random"])
def test_sampling_count_bounds_determinism(method):
    a, b = sampled(method, CONT, n=20), sampled(method, CONT, n=20)
    assert a == b and len(a) == 20
    assert all(6 <= p["x"] <= 12 and -1 <= p["y"] <= 1 for p in a)
    assert all(type(p["x"]) is float for p in a)
    assert sampled(method, CONT, n=20, seed=2) != a


def test_lhs_one_sample_per_stratum():
    n = 25
    pts = sampled("latin_hypercube", CONT, n=n, seed=7)
    for name, (lo, hi) in (("x", (6, 12)), ("y", (-1, 1))):
        strata = sorted(int((p[name] - lo) / (hi - lo) * n) for p in pts)
        assert strata == list(range(n))


def test_sobol_power_of_two_is_balanced_and_warning_free():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        u = unit_sample("sobol", 16, 2, seed=3)
        unit_sample("sobol", 10, 2, seed=3)  # non power of two: handled, no warning
        unit_sample("latin_hypercube", 4, 2, seed=3)
    # A scrambled base-2 net of 16 points puts exactly one point in every 1/16 bin.
    for j in range(2):
        assert sorted((u[:, j] * 16).astype(int)) == list(range(16))


def test_categorical_and_constant_factors():
    factors = {"s": [30, 45, 60], "c": 2.5, "x": {"low": 0, "high": 1},
               "m": {"start": 1, "stop": 2, "num": 2}}
    pts = sampled("latin_hypercube", factors, n=30, seed=4)
    assert list(pts[0]) == ["s", "c", "x", "m"]
    assert {p["s"] for p in pts} == {30, 45, 60}
    assert all(type(p["s"]) is int for p in pts)
    assert all(p["c"] == 2.5 for p in pts) and {p["m"] for p in pts} == {1.0, 2.0}
    # LHS strata on [0, 1) map 10 samples onto each of the 3 levels.
    assert sorted(p["s"] for p in pts) == [30] * 10 + [45] * 10 + [60] * 10


def test_categorical_pick_rule():
    u = unit_sample("random", 50, 1, seed=9)[:, 0]
    pts = sampled("random", {"s": ["a", "b", "c", "d"]}, n=50, seed=9)
    assert [p["s"] for p in pts] == ["abcd"[min(int(v * 4), 3)] for v in u]


def test_only_constants_in_sampling_design():
    assert sampled("sobol", {"c": 1}, n=3) == [{"c": 1}] * 3


# ---------------------------------------------------------------- properties
bound = st.tuples(st.floats(-1e3, 1e3), st.floats(1e-3, 1e3)).map(
    lambda t: {"low": t[0], "high": t[0] + t[1]})
levels = st.lists(st.integers(-5, 5), min_size=1, max_size=4)
spec = st.one_of(bound, levels, st.just(3.0))
factor_sets = st.dictionaries(st.sampled_from("abcdef"), spec, min_size=1, max_size=5)


@settings(max_examples=60, deadline=None)
@given(factors=factor_sets, n=st.integers(1, 40), seed=st.integers(0, 2**32 - 1),
       method=st.sampled_from(["latin_hypercube", "sobol", "random"]))
def test_property_sampling_count_and_bounds(factors, n, seed, method):
    pts = sampled(method, factors, n=n, seed=seed)
    assert len(pts) == n
    for p in pts:
        assert list(p) == list(factors)
        for name, s in factors.items():
            if isinstance(s, dict):
                assert s["low"] <= p[name] <= s["high"]
            elif isinstance(s, list):
                assert p[name] in s
            else:
                assert p[name] == s


@settings(max_examples=60, deadline=None)
@given(st.dictionaries(st.sampled_from("abcd"), levels, min_size=1, max_size=4))
def test_property_full_factorial_count(factors):
    pts = expand({"method": "full_factorial", "factors": factors})
    assert len(pts) == math.prod(len(v) for v in factors.values())
    # Last factor fastest: consecutive points differ first in the last factor.
    last = list(factors)[-1]
    k = len(factors[last])
    assert [p[last] for p in pts[:k]] == factors[last]


# ---------------------------------------------------------------- replicates
def test_replicate_common_random_numbers():
    pts = [{"a": 1}, {"a": 2}, {"a": 3}]
    runs = replicate(pts, 4, base_seed=11)
    assert len(runs) == 12
    assert [(r[0]["a"], r[1]) for r in runs[:5]] == [(1, 0), (1, 1), (1, 2), (1, 3), (2, 0)]
    by_k = {}
    for point, k, seed in runs:
        by_k.setdefault(k, set()).add(seed)
    assert all(len(s) == 1 for s in by_k.values())            # same across points
    assert len({next(iter(s)) for s in by_k.values()}) == 4   # distinct across k
    assert replicate(pts, 4, 11) == runs
    assert replicate(pts, 4, 12)[0][2] != runs[0][2]
    # Seed of replicate k depends on k only, not on how many replicates exist.
    assert replicate(pts, 2, 11)[1][2] == runs[1][2] == road_seed(11, 1)


def test_replicate_rejects_bad_count():
    with pytest.raises(ValueError):
        replicate([{}], 0, 1)


def test_design_table():
    lines = design_table([{"a": 1, "b": 0.5}, {"a": 2, "b": 1.25}])
    assert lines == ["point\ta\tb", "0\t1\t0.5", "1\t2\t1.25"]
