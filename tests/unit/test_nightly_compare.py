"""Nightly gate: tolerances and the comparison of tables and rankings."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from suspension.nightly.regression import compare_rankings, compare_tables
from suspension.config.tolerances import Tolerance, gate, parse


@pytest.mark.parametrize("text, rel, abs_", [("1%", 0.01, None), ("0.5mm", None, 0.5), (0.02, 0.02, None),
                                             ("2.5e-1%", 0.0025, None)])
def test_parse_tolerances(text, rel, abs_):
    t = parse(text, "sag_mm")
    assert t.relative == (pytest.approx(rel) if rel is not None else None) and t.absolute == abs_


@pytest.mark.parametrize("text, message", [("0.5N", "unit 'N' does not match the metric's unit 'mm'"),
                                           ("abc", "must look like '1%' or '0.5mm'"), (-1, "must be >= 0")])
def test_bad_tolerances(text, message):
    with pytest.raises(ValueError, match=message):
        parse(text, "sag_mm")


def test_gate_defaults_and_unknown_metric():
    tols, problems = gate({"tolerances": {"sag_mm": "0.5mm", "sag_m": "1%"}, "default": "1%"},
                          ["sag_mm", "wheel_acc_max_ms2"])
    assert tols["sag_mm"] == Tolerance(absolute=0.5) and tols["wheel_acc_max_ms2"] == Tolerance(relative=0.01)
    assert problems == [("nightly.tolerances.sag_m", "unknown metric; did you mean 'sag_mm'?")]
    tols, problems = gate(None, ["sag_mm"])
    assert tols["sag_mm"] == Tolerance(relative=0.005) and not problems


def test_nan_rules():
    t = Tolerance(relative=0.01)
    assert t.allows(math.nan, math.nan)
    assert not t.allows(1.0, math.nan) and not t.allows(math.nan, 1.0)
    assert t.allows(100.0, 100.99) and not t.allows(100.0, 101.01)


def _table(values, statuses=None, run_ids=None):
    n = len(values)
    return pd.DataFrame({
        "run_id": run_ids or [f"r{i}" for i in range(n)],
        "suspension": ["eccentric"] * n,
        "scenario.speed_kmh": [30.0, 45.0, 60.0][:n],
        "sag_mm": values,
        "status": statuses or ["ok"] * n,
    })


def test_points_matched_by_factor_values_not_run_id():
    old = _table([10.0, 11.0, 12.0])
    new = _table([10.0, 11.0, 12.0], run_ids=["x", "y", "z"]).iloc[::-1]
    assert compare_tables(old, new, ["scenario.speed_kmh"], {"sag_mm": Tolerance(absolute=0.5)}) == []


def test_metric_past_tolerance_is_a_regression_within_is_not():
    old = _table([10.0, 11.0, 12.0])
    new = _table([10.4, 11.6, 12.0])
    found = compare_tables(old, new, ["scenario.speed_kmh"], {"sag_mm": Tolerance(absolute=0.5)})
    assert len(found) == 1 and found[0].regression
    assert found[0].what == "sag_mm" and found[0].old == "11" and found[0].new == "11.6"
    assert "scenario.speed_kmh=45" in found[0].where


def test_status_change_and_nan_change():
    old = _table([10.0, 11.0, 12.0])
    new = _table([10.0, math.nan, 12.0], statuses=["failed", "ok", "ok"])
    found = compare_tables(old, new, ["scenario.speed_kmh"], {"sag_mm": Tolerance(relative=0.01)})
    kinds = sorted((f.kind, f.regression) for f in found)
    assert kinds == [("metric", True), ("status", True)]


def test_ranking_swap_counts_only_beyond_tolerance():
    tol = {"wheel_acc_max_ms2": Tolerance(relative=0.01)}
    old = {"wheel_acc_max_ms2": {"a": 10.0, "b": 5.0}}
    assert compare_rankings(old, {"wheel_acc_max_ms2": {"a": 5.0, "b": 10.0}}, tol)[0].regression
    # a swap between near-equal effects is noise
    assert compare_rankings(old, {"wheel_acc_max_ms2": {"a": 7.0, "b": 7.03}}, tol) == []


def test_summary_digest_names_each_metric_once_with_its_largest_move():
    from suspension.nightly.regression import Finding
    from suspension.nightly.summary import digest

    found = [Finding("metric", "p1", "sag_mm", "10", "11", True, "0.5"),
             Finding("metric", "p2", "sag_mm", "10", "14", True, "0.5"),
             Finding("metric", "p2", "liftoff_s", "0.08", "0.09", True, "0.5%"),
             Finding("point", "p3", "design point", "absent", "present", False)]
    lines = digest(found)
    assert lines == ["- sag_mm: 2 points beyond tolerance; largest 10 -> 14 at p2",
                     "- liftoff_s: 1 point beyond tolerance; largest 0.08 -> 0.09 at p2"]


def test_a_swap_of_effects_tied_within_accuracy_is_no_regression():
    """0.002000 against 0.002001: a difference the solver cannot resolve, even with a zero tolerance."""
    strict = {"liftoff_s": Tolerance(relative=0.0)}
    old = {"liftoff_s": {"a": 0.002001, "b": 0.002000}}
    new = {"liftoff_s": {"a": 0.002000, "b": 0.002001}}
    assert compare_rankings(old, new, strict)[0].regression          # without accuracies: flagged
    assert compare_rankings(old, new, strict, {"liftoff_s": 0.001}) == []
    # beyond the accuracy a swap still counts
    far = {"liftoff_s": {"a": 0.002, "b": 0.0045}}
    assert compare_rankings({"liftoff_s": {"a": 0.0045, "b": 0.002}}, far, strict,
                            {"liftoff_s": 0.001})[0].regression


def test_effect_accuracies_come_from_names_at_the_typical_value():
    from suspension.nightly.baseline import effect_accuracies

    table = pd.DataFrame({"suspension": "eccentric", "status": ["ok", "ok", "failed"],
                          "tire_load_min_N": [1000.0, 1200.0, math.nan], "liftoff_s": [0.0, 0.01, math.nan],
                          "sag_mm": [30.0, 31.0, math.nan]})
    acc = effect_accuracies(table)
    assert acc["tire_load_min_N"] == pytest.approx(0.002 * 1100.0)   # relative: 0.2 % of the median
    assert acc["liftoff_s"] == 0.001 and acc["sag_mm"] == 0.1        # absolute: one sample, 0.1 mm
