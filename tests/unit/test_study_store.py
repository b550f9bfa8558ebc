"""The result store: atomic fragments, tables of the current design only, gc, lock."""
from __future__ import annotations

import math

import pytest

from suspension import load_results
from suspension.config.responses import RESULT_COLUMNS
from suspension.errors import UsageError
from suspension.metrics import METRIC_NAMES
from suspension.study.store import Store


def record(run_id, status="ok", **metrics):
    return {"run_id": run_id, "status": status, "error": "" if status == "ok" else "boom", "wall_s": 0.5,
            "metrics": metrics, "static": {}, "host": "h", "pid": 1}


def rows(*pairs):
    return [{"run_id": rid, "point": p, "suspension": s, "factors": {"scenario.speed_kmh": 30 + p}}
            for p, s, rid in pairs]


def test_compact_holds_exactly_the_given_rows(tmp_path):
    store = Store(tmp_path / "x")
    store.write(record("a", sag_mm=1.0), {"spec": 1})
    store.write(record("b", "failed"), None)
    store.write(record("old", sag_mm=9.0), None)
    frame = store.compact(rows((0, "reference", "a"), (0, "eccentric", "b"), (1, "reference", "a"),
                               (1, "eccentric", "missing")), ["scenario.speed_kmh"], timeseries=False)
    assert list(frame.columns) == ["run_id", "point", "suspension", "scenario.speed_kmh", *METRIC_NAMES,
                                   *RESULT_COLUMNS, "status", "error", "wall_s"]
    assert list(frame["run_id"]) == ["a", "b", "a"], "unfinished rows are left out, old runs too"
    assert frame.loc[0, "sag_mm"] == 1.0 and math.isnan(frame.loc[1, "sag_mm"])
    assert list(frame["status"]) == ["ok", "failed", "ok"]
    assert load_results(tmp_path / "x").equals(frame)


def test_records_round_trip_and_leave_no_temporary(tmp_path):
    store = Store(tmp_path / "x")
    store.write(record("a", sag_mm=1.0, wheel_acc_max_ms2=float("nan"), tire_load_max_N=float("inf")), {"k": [1, 2]})
    store.compact(rows((0, "eccentric", "a")), [], timeseries=False)
    assert store.stored_ids() == {"a"}
    assert not [p for p in store.root.rglob(".*.tmp")], "no temporary left behind"
    back = store.read("a")
    assert back["spec"] == {"k": [1, 2]} and back["metrics"]["sag_mm"] == 1.0
    assert math.isnan(back["metrics"]["wheel_acc_max_ms2"]) and back["metrics"]["tire_load_max_N"] == math.inf
    frame = load_results(tmp_path / "x")
    assert frame.loc[0, "tire_load_max_N"] == math.inf and math.isnan(frame.loc[0, "wheel_acc_max_ms2"])


def test_timeseries_long_form(tmp_path):
    import numpy as np

    store = Store(tmp_path / "x")
    rec = record("a", sag_mm=1.0)
    rec["signals"] = {"t_s": np.array([0.0, 0.1]), "wheel_y_mm": np.array([1.0, 2.0]), "tire_fz_N": np.array([3.0, 4.0])}
    store.write(rec, None)
    store.compact(rows((0, "eccentric", "a")), [], timeseries=True)
    ts = load_results(tmp_path / "x", timeseries=True)
    assert list(ts.columns) == ["run_id", "t_s", "signal", "value"]
    assert len(ts) == 4 and set(ts["signal"]) == {"wheel_y_mm", "tire_fz_N"}


def test_gc_deletes_what_is_not_kept(tmp_path):
    store = Store(tmp_path / "x")
    for rid in "abc":
        store.write(record(rid), None)
    assert store.gc({"a"})[0] == 2
    assert store.stored_ids() == {"a"}


def test_second_lock_is_refused(tmp_path):
    store = Store(tmp_path / "x")
    with store.lock():
        with pytest.raises(UsageError, match="another run of this study is in progress"):
            with Store(tmp_path / "x").lock():
                pass
    with store.lock():  # released
        pass


def test_find_by_prefix(tmp_path):
    store = Store(tmp_path / "x")
    store.write(record("abc123"), None)
    store.write(record("abd456"), None)
    assert store.find("abc") == "abc123"
    with pytest.raises(UsageError, match="2 stored runs"):
        store.find("ab")


def test_load_results_without_a_run_says_so(tmp_path):
    with pytest.raises(UsageError, match="run `suspension run nothing` first"):
        load_results("nothing", tmp_path)


def test_import_suspension_stays_light():
    import subprocess
    import sys

    code = "import sys, suspension; assert 'pandas' not in sys.modules and 'exudyn' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_wheel_numbers_come_from_the_record(tmp_path):
    store = Store(tmp_path / "x")
    store.write({**record("a", sag_mm=1.0), "wheel": {"body_freq_hz": 1.3, "damper_match_k": 1.08}}, None)
    store.write(record("b", "failed"), None)
    frame = store.compact(rows((0, "reference", "a"), (0, "eccentric", "b")), ["scenario.speed_kmh"],
                          timeseries=False, results={"kin_max_error_pct": {"a": 2.0}})
    assert frame.loc[0, "body_freq_hz"] == 1.3 and frame.loc[0, "damper_match_k"] == 1.08
    assert frame.loc[0, "kin_max_error_pct"] == 2.0
    assert math.isnan(frame.loc[1, "body_freq_hz"]) and math.isnan(frame.loc[0, "wheel_hop_freq_hz"])
