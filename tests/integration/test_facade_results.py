"""The facade's study functions on a grid study run with the test double (no Exudyn)."""
from __future__ import annotations

import io

import pytest
import test_runner_support as fake

import suspension as s
from suspension.study.run import runner

GRID = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  method: full_factorial
  factors:
    eccentric.spring.gas_force_N: [84.5, 1.0, 90.0]
    scenario.speed_kmh: [30, 45]
"""

LHS = """\
suspensions: [eccentric]
scenario: leyni
design:
  method: latin_hypercube
  samples: 3
  seed: 1
  factors:
    scenario.speed_kmh: {low: 30, high: 60}
"""


@pytest.fixture
def grid(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("SUSPENSION_RESULTS", raising=False)
    (tmp_path / "studies").mkdir()
    (tmp_path / "studies" / "grid.yaml").write_text(GRID)
    runner.run("grid", executor="serial", _simulate=fake.TARGET, stream=io.StringIO())
    return tmp_path


def test_load_results_takes_a_name_a_study_file_or_a_folder(grid):
    by_name = s.load_results("grid")
    assert len(by_name) == 12  # 3 x 2 points x 2 suspensions
    for other in ("studies/grid.yaml", grid / "studies" / "grid.yaml", "results/grid", "results/grid/runs.parquet"):
        assert s.load_results(other).equals(by_name), other


def test_open_results_holds_the_folder(grid):
    r = s.open_results("studies/grid.yaml")
    assert r.table.equals(s.load_results("grid"))
    assert r.manifest["study"] == "grid" and r.factors == ["eccentric.spring.gas_force_N", "scenario.speed_kmh"]
    assert set(r.curves.suspension) == {"reference", "eccentric"}  # the pre-pass stores every feasible run's curves


def test_points_and_runs_count_explicitly(grid):
    """12 rows, 8 simulations: the reference does not depend on the eccentric's gas force."""
    r = s.open_results("grid")
    points, runs = r.points, r.runs
    assert len(points) == 12 and points[["point", "suspension"]].drop_duplicates().shape[0] == 12
    assert len(runs) == 8 and runs.run_id.is_unique
    ref = points[points.suspension == "reference"]
    assert ref.shared_run.all() and not points[points.suspension == "eccentric"].shared_run.any()
    assert runs.groupby("suspension").size().to_dict() == {"eccentric": 6, "reference": 2}
    assert runs.groupby("suspension").n_points.sum().to_dict() == {"eccentric": 6, "reference": 6}


def test_to_xarray_puts_every_ok_row_at_its_grid_point(grid):
    pytest.importorskip("xarray")  # a dev extra; users without it get the error tested below
    r = s.open_results("grid")
    ds = r.to_xarray()
    assert dict(ds.sizes) == {"suspension": 2, "eccentric.spring.gas_force_N": 3, "scenario.speed_kmh": 2}
    ok = r.table[r.table.status == "ok"]
    for row in ok.itertuples(index=False):
        at = ds.sel({"suspension": row.suspension, "eccentric.spring.gas_force_N": row[ok.columns.get_loc(
            "eccentric.spring.gas_force_N")], "scenario.speed_kmh": row[ok.columns.get_loc("scenario.speed_kmh")]})
        assert float(at.wheel_acc_max_ms2) == pytest.approx(row.wheel_acc_max_ms2, rel=1e-12)
    # gas force 1.0 makes the double raise: those eccentric cells are missing, not invented
    failed = r.table[r.table.status == "failed"]
    assert len(failed) == 2
    assert ds.wheel_acc_max_ms2.sel({"suspension": "eccentric", "eccentric.spring.gas_force_N": 1.0}).isnull().all()


def test_to_xarray_refuses_a_design_that_is_not_a_grid(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "lhs.yaml").write_text(LHS)
    runner.run(str(tmp_path / "lhs.yaml"), results_dir=tmp_path / "res", executor="serial",
               _simulate=fake.TARGET, stream=io.StringIO())
    with pytest.raises(s.UsageError, match="to_xarray: needs a grid design .full_factorial., this study's is latin"):
        s.open_results("lhs", results=tmp_path / "res").to_xarray()


def test_to_xarray_without_xarray_says_how_to_get_it(grid, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "xarray", None)  # what an environment without it looks like
    with pytest.raises(s.UsageError, match="pip install xarray"):
        s.open_results("grid").to_xarray()


def test_run_study_retry_runs_only_rows_of_the_given_statuses(grid):
    plain = runner.run("grid", executor="serial", _simulate=fake.TARGET, stream=io.StringIO())
    assert plain["runs_executed"] == 0
    # 8 distinct runs (the reference's do not depend on the eccentric's gas force); 2 failed (gas force 1.0)
    again = runner.run("grid", executor="serial", _simulate=fake.TARGET, stream=io.StringIO(), retry=["failed"])
    assert (again["runs_total"], again["runs_executed"], again["runs_cached"]) == (8, 2, 6)


def test_open_results_of_a_study_never_run_names_the_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(s.UsageError, match=r"no results for 'nothing' at .*nothing.runs\.parquet"):
        s.open_results("nothing")
