"""Kinetostatic curves of every run (curves.parquet) and kin_max_error_pct."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from suspension import kinetostatics
from suspension.config.templates import load_suspension
from suspension.kinetostatics.curve_error import wheel_load_error
from suspension.study.store import curve_records as curves
from suspension.study.store import kin_error
from suspension.study.store.store import Store

ECC = load_suspension("eccentric").params
REF = load_suspension("reference").params
INFEASIBLE = {**ECC, "geometry.DE_mm": 240.0}  # the loop does not close (see test_runner)


def test_solve_curves_on_the_coarse_grid():
    c = curves.solve_curves(ECC)
    assert set(c) == {"wt_mm", *curves.QUANTITIES}
    assert c["wt_mm"][0] == 0.0 and c["wt_mm"][-1] == ECC["travel.wheel_travel_mm"]
    assert np.allclose(np.diff(c["wt_mm"]), curves.STEP_MM)
    sol = kinetostatics.solve(ECC, c["wt_mm"])
    assert np.allclose(c["wheel_load_N"], sol["wheel_load_N"])
    assert all(isinstance(v, float) for v in c["lever_ratio"]), "plain lists: JSON fragments"


def test_infeasible_geometry_has_no_curves():
    assert not kinetostatics.check(INFEASIBLE).feasible
    assert curves.solve_curves(INFEASIBLE) is None


def test_max_error_is_the_fit_error_in_percent():
    ref, ecc = curves.solve_curves(REF), curves.solve_curves(ECC)
    expected = 100 * wheel_load_error(kinetostatics.solve(REF, ref["wt_mm"]),
                                      kinetostatics.solve(ECC, ecc["wt_mm"]))["max_rel"]
    got = kin_error.max_error_pct(ref, ecc)
    assert got == pytest.approx(expected, rel=1e-12)
    assert 1.0 < got < 10.0, "the paper's eccentric is within a few % of the reference"
    assert kin_error.max_error_pct(ref, ref) == 0.0
    assert math.isnan(kin_error.max_error_pct(ref, None)) and math.isnan(kin_error.max_error_pct(None, ecc))


def test_max_error_on_the_common_grid_of_unequal_travels():
    short = {**ECC, "travel.wheel_travel_mm": 151.0}
    got = kin_error.max_error_pct(curves.solve_curves(REF), curves.solve_curves(short))
    grid = np.append(np.arange(0.0, 151.0, 2.0), 151.0)
    expected = 100 * wheel_load_error(kinetostatics.solve(REF, grid), kinetostatics.solve(short, grid))["max_rel"]
    assert got == pytest.approx(expected, rel=1e-3)  # interpolated at 151 mm only


def test_errors_are_nan_for_reference_rows_and_rows_without_curves():
    ref = curves.solve_curves(REF)
    rows = {"r": {"params": REF, "spec": None}, "e": {"params": ECC, "spec": None},
            "x": {"params": INFEASIBLE, "spec": None}}
    stored = {"r": ref, "e": curves.solve_curves(ECC)}
    out = kin_error.errors(rows, ref, stored.get)
    assert math.isnan(out["r"]) and math.isnan(out["x"]) and out["e"] > 0


class _Study:
    def __init__(self, members):
        self.members = members


class _Member:
    def __init__(self, template):
        self.template = template


def test_reference_is_the_studys_reference_template_else_the_shipped_one():
    soft = load_suspension("reference", {"spring.rate1_N_per_mm": 60.0})
    assert kin_error.reference_template(_Study({"r": _Member(soft)})).params["spring.rate1_N_per_mm"] == 60.0
    shipped = kin_error.reference_template(_Study({"e": _Member(load_suspension("eccentric"))}))
    assert shipped.kind == "reference" and shipped.params == REF


def _record(run_id, status="ok"):
    return {"run_id": run_id, "status": status, "error": "", "wall_s": 0.1, "metrics": {}, "static": {},
            "host": "h", "pid": 1}


def test_store_compacts_curves_per_row_and_never_for_infeasible_runs(tmp_path):
    store = Store(tmp_path / "x")
    ecc = curves.solve_curves(ECC)
    for rid, status in (("a", "ok"), ("b", "failed"), ("c", "infeasible")):
        store.write_curves(rid, ecc)  # even a stale fragment of an infeasible run must not show
        store.write(_record(rid, status), None)
    rows = [{"run_id": rid, "point": p, "suspension": "eccentric", "factors": {}}
            for p, rid in ((0, "a"), (1, "a"), (2, "b"), (3, "c"))]
    frame = store.compact(rows, [], timeseries=False, results={"kin_max_error_pct": {"a": 3.0}})
    assert list(frame["kin_max_error_pct"].fillna(-1)) == [3.0, 3.0, -1, -1]
    c = pd.read_parquet(store.curves_path)
    assert list(c.columns) == list(curves.COLUMNS)
    n = len(ecc["wt_mm"]) * len(curves.QUANTITIES)
    # The shared run appears under each of its points; a failed dynamic run keeps its curve.
    assert c.groupby("point").size().to_dict() == {0: n, 1: n, 2: n}
    assert set(c["quantity"]) == set(curves.QUANTITIES)
    assert store.gc({"a"})[0] == 2 and store.curves_ids() == {"a"}


def test_curve_columns_match_curves_records():
    import pandas as pd

    from suspension.study.store.curve_records import COLUMNS, curve_columns, curves_records

    curve = {"wt_mm": [0.0, 2.0, 4.0], "lever_ratio": [2.0, 2.1, 2.2], "wheel_load_N": [700.0, 760.0, 830.0],
             "wheel_rate_N_per_mm": [30.0, 31.0, 33.0]}
    rows = pd.DataFrame(curves_records("r1", 3, "eccentric", curve), columns=list(COLUMNS))
    cols = pd.DataFrame(curve_columns("r1", 3, "eccentric", curve), columns=list(COLUMNS))
    pd.testing.assert_frame_equal(rows, cols, check_dtype=False)


def test_a_workers_curve_text_is_the_one_the_store_makes(tmp_path):
    """The pre-pass sends the curve as stored text and digest (study.worker_prepass): the store's own."""
    curve = curves.judged_curve(load_suspension("eccentric").params)[1]
    store = Store(tmp_path / "s")
    store.write_curves("a", curve)
    store.write_curve_text("b", *curves.stored_text(curve))
    store.flush()
    digests = store.index.curve_digests()
    assert digests["a"] == digests["b"] and store.read_curves("b") == curve
