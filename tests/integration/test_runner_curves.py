"""The runner writes curves.parquet, kin_max_error_pct and the replicate columns (test double, no Exudyn)."""
from __future__ import annotations

import io
import math

import pandas as pd
import test_runner_support as fake

from suspension import load_results
from suspension.config.responses import RESULT_COLUMNS
from suspension.study.run import runner
from suspension.study.store.curve_records import QUANTITIES
from suspension.study.store.store import Store

GEOMETRY = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.DE_mm: [258.4, 240.0]
    scenario.speed_kmh: [30, 45]
"""


def run(path, results, **kw):
    return runner.run(path, results_dir=results, _simulate=fake.TARGET, executor="serial",
                      stream=io.StringIO(), **kw)


def test_curves_and_kin_error_of_every_feasible_run(tmp_path):
    path = tmp_path / "g.yaml"
    path.write_text(GEOMETRY)
    run(str(path), tmp_path / "res")
    table = load_results("g", tmp_path / "res")
    curves = pd.read_parquet(tmp_path / "res" / "g" / "curves.parquet")
    cols = list(table.columns)
    assert cols[cols.index("kin_max_error_pct"):cols.index("status")] == list(RESULT_COLUMNS), \
        "the result columns beside the metrics"
    infeasible = table[table["status"] == "infeasible"]
    assert len(infeasible) == 2 and not set(infeasible["run_id"]) & set(curves["run_id"])
    feasible = table[table["status"] != "infeasible"]
    assert set(zip(curves["point"], curves["suspension"])) == set(zip(feasible["point"], feasible["suspension"]))
    assert set(curves["quantity"]) == set(QUANTITIES)
    assert curves["wt_mm"].max() == 170.0 and curves["wt_mm"].nunique() == 86, "2 mm grid over the travel"
    err = table.set_index(["point", "suspension"])["kin_max_error_pct"]
    assert table.loc[table["suspension"] == "reference", "kin_max_error_pct"].isna().all()
    assert math.isnan(err[(2, "eccentric")]), "infeasible: no curve, no error"
    assert 1.0 < err[(0, "eccentric")] == err[(1, "eccentric")] < 10.0, "speed changes no curve"


def test_curves_of_stored_runs_are_filled_without_simulating(tmp_path):
    path = tmp_path / "g.yaml"
    path.write_text(GEOMETRY)
    run(str(path), tmp_path / "res")
    before = pd.read_parquet(tmp_path / "res" / "g" / "curves.parquet")
    store = Store(tmp_path / "res" / "g")
    store.index.delete_curves(list(set(store.index.curve_digests().values())))  # a store from before curves
    store.close()
    summary = run(str(path), tmp_path / "res")
    assert summary["runs_executed"] == 0
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "res" / "g" / "curves.parquet"), before)


def test_replicate_columns(tmp_path):
    road = tmp_path / "random_road.yaml"
    road.write_text("kind: leyni\ndescription: random road\nspeed_kmh: 30.0\n"
                    "road: {kind: iso8608, class: B, seed: 3, length_m: 30.0, run_in_m: 5.0}\n")
    path = tmp_path / "r.yaml"
    path.write_text(f"suspensions: [eccentric]\nscenario: {road}\ndesign:\n  replicates: 2\n  factors:\n"
                    "    eccentric.spring.rate_N_per_mm: [80.0, 100.0]\n")
    run(str(path), tmp_path / "res")
    table = load_results("r", tmp_path / "res")
    assert list(table.columns[:5]) == ["run_id", "point", "suspension", "replicate", "road_seed"]
    assert list(table["replicate"]) == [0, 1, 0, 1] and table["run_id"].nunique() == 4
    assert table.groupby("replicate")["road_seed"].nunique().eq(1).all()
    assert table["road_seed"].nunique() == 2


def test_kinetostatic_sag_beside_the_multibody_one(tmp_path):
    from suspension import kinetostatics
    from suspension.config.templates import load_suspension

    path = tmp_path / "g.yaml"
    path.write_text(GEOMETRY)
    run(str(path), tmp_path / "res")
    table = load_results("g", tmp_path / "res").set_index(["point", "suspension"])
    # The shipped reference at every point (its geometry is not a factor): what `curves` prints.
    ref_sag = kinetostatics.sag_mm(load_suspension("reference").params)
    assert (table.xs("reference", level="suspension")["sag_kin_mm"] == ref_sag).all()
    assert 90.0 < ref_sag < 100.0
    # The eccentric with DE = 240 mm cannot move over its travel: no sag to report.
    assert math.isnan(table.loc[(2, "eccentric"), "sag_kin_mm"])
