"""The result store: atomic fragments, tables of the current design only, gc, lock."""
from __future__ import annotations

import math

import pytest

from suspension import load_results
from suspension.config.responses import RESULT_COLUMNS
from suspension.core.errors import UsageError
from suspension.signals.metrics import METRIC_NAMES
from suspension.study.store.store import Store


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


def _spec(height_mm: float, tire_rate: float = 2.0e5) -> dict:
    params = {f"p{i:02d}.x_mm": 0.5 * i for i in range(40)}
    params.update({"flag": True, "count": 3, "zero": 0.0, "name": "ü"})
    return {"suspension": "eccentric", "kind": "eccentric", "params": params,
            "damper_curve": {"velocity_m_per_s": [0.0, 0.5, 1.0], "force_N": [0.0, 400.0, 900.0]},
            "tire": {"vertical.stiffness_N_per_m": tire_rate, "model": "point", **{f"t{i}.x_m": 0.1 * i for i in range(12)}},
            "scenario": {"speed_kmh": 30, "road.height_mm": height_mm, "nan": float("nan")}}


def test_spec_parts_are_stored_once_and_read_back_equal(tmp_path):
    """A sweep's shared entries (params, tire, ...) are stored once; every spec reads back as planned."""
    import json
    import zlib

    from suspension.study.store import codec as spec_codec

    store = Store(tmp_path / "x")
    specs = {f"r{i}": _spec(10.0 + i) for i in range(5)}
    specs["neg"] = {**_spec(10.0), "params": {**_spec(10.0)["params"], "zero": -0.0}}  # another text than 0.0
    specs["int"] = _spec(10.0, tire_rate=200000)  # 200000 and 2e5 are other texts, other parts
    for rid, spec in specs.items():
        store.write(record(rid), spec)
    for rid, spec in specs.items():
        back = store.read(rid)["spec"]
        assert json.dumps(back, sort_keys=True) == json.dumps(spec, sort_keys=True)
        blob = spec_codec.split(spec)[0]
        assert json.dumps(spec_codec.decode(spec_codec.wire(blob, store.part_text)), sort_keys=True) \
            == json.dumps(spec, sort_keys=True), "what a worker is sent decodes to the planned spec"
    n_parts = store.index.db.execute("SELECT count(*) FROM spec_parts").fetchone()[0]
    # params and tire shared (the damper curve is short: kept in each record); one more params (-0.0), one more
    # tire (the int rate).
    assert n_parts == 2 + 1 + 1
    # A record written before parts existed (zlib-compressed JSON) still reads.
    old = zlib.compress(json.dumps(_spec(1.0)).encode(), 1)
    store.index.db.execute("UPDATE runs SET spec = ? WHERE run_id = 'r0'", (old,))
    assert store.read("r0")["spec"] == json.loads(json.dumps(_spec(1.0)))
    assert store.check() == []
    # A lost part makes its records unreadable, and check says which.
    digest = spec_codec.part_digests(spec_codec.split(specs["neg"])[0])["params"]
    store.index.db.execute("DELETE FROM spec_parts WHERE digest = ?", (digest,))
    store.close()
    assert [line.split(": ")[1] for line in Store(tmp_path / "x").check()] == ["run neg"]
    with pytest.raises(UsageError, match="run neg: its stored spec is unreadable"):
        Store(tmp_path / "x").read("neg")


def test_gc_deletes_the_parts_no_run_refers_to(tmp_path):
    store = Store(tmp_path / "x")
    store.write(record("a"), _spec(10.0))
    store.write(record("b"), _spec(10.0, tire_rate=1.0e5))
    assert store.index.db.execute("SELECT count(*) FROM spec_parts").fetchone()[0] == 3  # params, 2 tires
    store.gc({"a"})
    assert store.index.db.execute("SELECT count(*) FROM spec_parts").fetchone()[0] == 2
    assert store.read("a")["spec"]["tire"]["vertical.stiffness_N_per_m"] == 2.0e5
