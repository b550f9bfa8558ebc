"""Optimisation studies through the real runner, with ZDT1 as the simulation (no Exudyn).

The candidate is a copy of the reference template (its pre-pass costs tens of
ms, the eccentric's hundreds); the variables are its two inertias, which the
kinetostatics never reads, so the simulated numbers are ZDT1's alone (see
test_optimize_support). The known front is f2 = 1 - sqrt(f1), cut at f1 = 0.3
by the tire-load constraint.
"""
from __future__ import annotations

import io
import json
import math
import re

import numpy as np
import pandas as pd
import pytest
import test_optimize_support as zdt

from suspension import load_results
from suspension.cli import main
from suspension.config.templates import load_suspension
from suspension.config.runspec import resolve
from suspension.study.store import code_version
from suspension.study.design import check as design_check
from suspension.study.store import identity
from suspension.api import store_maintenance as maintenance
from suspension.api.studies import execute
from suspension.study.run import worker
from suspension.study.optimize import loop
from suspension.study.store.store import Store

STUDY = """\
suspensions: {{base: {{template: reference}}, cand: {{template: reference}}}}
scenario: leyni
optimize:
  variables:
    cand.masses.wheel_inertia_kg_m2: {{low: 0.5, high: 1.5}}
    cand.masses.swingarm_inertia_kg_m2: {{low: 0.1, high: 1.1}}
  objectives: {{wheel_acc_max_ms2: min, wheel_rise_max_mm: min}}
  constraints: {{tire_load_min_N: ">= 270", safety_factor_worst: ">= 3"}}
  trials: {trials}
  seed: 3
  sampler: {sampler}
{extra}"""


def write(tmp_path, name="z", trials=40, sampler="nsga2", extra="  population: 10\n") -> str:
    path = tmp_path / f"{name}.yaml"
    path.write_text(STUDY.format(trials=trials, sampler=sampler, extra=extra))
    return str(path)


def run(path, results, **kw):
    kw.setdefault("executor", "serial")
    return execute(path, results_dir=results, _simulate=zdt.TARGET, stream=io.StringIO(), **kw)


def rows(name, results) -> pd.DataFrame:
    return load_results(name, results).drop(columns="wall_s")


def test_zdt1_front_is_found_and_every_member_is_feasible(tmp_path):
    path = write(tmp_path, trials=160, sampler="tpe", extra="  batch: 8\n")
    summary = run(path, tmp_path / "res")
    assert summary["trials"] == 160 and summary["interrupted"] is False
    frame = load_results("z", tmp_path / "res")
    history = json.loads((tmp_path / "res" / "z" / loop.HISTORY).read_text())
    trials = frame[frame["trial"] >= 0].set_index("trial")
    assert sorted(trials.index) == list(range(160)) and (frame["trial"] == -1).sum() == 1, "one reference row"
    front = trials.loc[history["front"]]
    found = front[["wheel_acc_max_ms2", "wheel_rise_max_mm"]].to_numpy()
    true = np.array([(f1, 1 - f1 ** 0.5) for f1 in np.linspace(0.0, 0.3, 31)])
    igd = np.mean([np.min(np.hypot(*(found - p).T)) for p in true])
    # Inverted generational distance to the feasible ZDT1 front: 0.1 is 10 % of its f2 span (measured 0.06);
    # a sampler told the wrong values, or the constraints ignored, lands at 0.2-0.5.
    assert igd < 0.1
    assert (front["tire_load_min_N"] >= 270).all() and (front["safety_factor_worst"] >= 3).all()
    infeasible = trials[trials["tire_load_min_N"] < 270]
    assert len(infeasible) > 0 and not set(infeasible.index) & set(history["front"])
    ts = pd.read_parquet(tmp_path / "res" / "z" / "timeseries.parquet")
    assert set(ts["run_id"]) == {frame.loc[frame["trial"] == -1, "run_id"].iloc[0],
                                 *trials.loc[history["best"], "run_id"]}, "signals of the reference and the best"


def test_a_finished_optimisation_reruns_nothing_and_gc_keeps_every_trial(tmp_path):
    path = write(tmp_path, trials=20)
    first = run(path, tmp_path / "res")
    again = run(path, tmp_path / "res")
    assert first["runs_executed"] > 0 and again["runs_executed"] == 0
    pd.testing.assert_frame_equal(rows("z", tmp_path / "res"), rows("z", tmp_path / "res"))
    store = Store(tmp_path / "res" / "z")
    stray = {"run_id": "0" * 20, "status": "ok", "error": "", "wall_s": 0.0, "metrics": {}}
    store.write(stray, None)
    out = maintenance.gc(path, results_dir=tmp_path / "res", _simulate=zdt.TARGET)
    assert out["deleted"] == 1 and "0" * 20 not in store.stored_ids()
    assert out["kept"] == len(set(load_results("z", tmp_path / "res")["run_id"]))


@pytest.mark.parametrize("sampler, extra", [("nsga2", "  population: 8\n"), ("tpe", "  batch: 4\n"),
                                            ("random", "")])
def test_same_seed_same_rows_with_any_workers_and_executor(tmp_path, sampler, extra):
    path = write(tmp_path, trials=24, sampler=sampler, extra=extra)
    run(path, tmp_path / "a", executor="serial", workers=1)
    run(path, tmp_path / "b", executor="process", workers=2)
    pd.testing.assert_frame_equal(rows("z", tmp_path / "a"), rows("z", tmp_path / "b"))


@pytest.mark.slow  # a LocalCluster of 2 processes: 15-25 s; make test-slow and CI run it
def test_dask_gives_the_process_pool_rows(tmp_path):
    pytest.importorskip("distributed")
    path = write(tmp_path, trials=20)
    run(path, tmp_path / "a", executor="process", workers=2)
    run(path, tmp_path / "b", executor="dask", workers=2)
    pd.testing.assert_frame_equal(rows("z", tmp_path / "a"), rows("z", tmp_path / "b"))


def test_an_interrupted_history_resumes_to_the_uninterrupted_rows(tmp_path):
    """Resume from any cut: fragments of a half batch, a history that stops early."""
    path = write(tmp_path, trials=30)
    run(path, tmp_path / "full")
    store = Store(tmp_path / "cut" / "z")
    run(path, tmp_path / "cut")
    history_file = store.root / loop.HISTORY
    history = json.loads(history_file.read_text())
    keep = history["trials"][:13]  # mid-generation, as a kill -9 leaves it
    store.index.delete({t["run_id"] for t in history["trials"][13:]} - {t["run_id"] for t in keep})
    store.close()
    history["trials"] = keep
    history_file.write_text(json.dumps(history))
    resumed = run(path, tmp_path / "cut")
    assert resumed["runs_cached"] >= 13 and resumed["runs_executed"] > 0
    pd.testing.assert_frame_equal(rows("z", tmp_path / "full"), rows("z", tmp_path / "cut"))


def test_cheap_constraints_reject_before_any_run(tmp_path):
    text = STUDY.format(trials=16, sampler="random", extra="").replace(
        "cand.masses.swingarm_inertia_kg_m2: {low: 0.1, high: 1.1}", "cand.spring.preload_mm: {low: 5, high: 25}"
    ).replace('safety_factor_worst: ">= 3"', 'sag_travel_pct: "<= 60"')
    path = tmp_path / "r.yaml"
    path.write_text(text)
    summary = run(str(path), tmp_path / "res")
    frame = load_results("r", tmp_path / "res")
    rejected = frame[frame["status"] == "rejected"]
    assert 0 < len(rejected) < 16 and summary["status_counts"]["rejected"] == len(rejected)
    assert rejected["error"].str.match(r"^sag_travel_pct \d+(\.\d+)? > 60$").all()
    assert (rejected["sag_travel_pct"] > 60).all() and rejected["wheel_acc_max_ms2"].isna().all()
    assert (rejected["wall_s"] == 0).all(), "no simulation ran for them"
    ok = frame[(frame["status"] == "ok") & (frame["trial"] >= 0)]
    assert (ok["sag_travel_pct"] <= 60).all() and len(ok) == 16 - len(rejected)
    assert summary["runs_executed"] == 1 + 16, "every trial is stored, rejected ones without a run"


def test_export_reproduces_the_trial_run_id(tmp_path, capsys):
    path = write(tmp_path, trials=10)
    run(path, tmp_path / "res")
    frame = load_results("z", tmp_path / "res")
    row = frame[frame["trial"] == 7].iloc[0]
    out = tmp_path / "t7.yaml"
    assert main(["export", path, "--trial", "7", "--out", str(out), "--results", str(tmp_path / "res")]) == 0
    text = out.read_text()
    assert text.count("extends: ") == 1 and "wheel_inertia_kg_m2: " in text
    study, _ = design_check.load(path)
    exported = resolve(load_suspension(str(out)), study.scenario, study.solver or None)
    assert identity.run_id(exported, zdt.TARGET) == row["run_id"]
    assert exported["params"]["masses.wheel_inertia_kg_m2"] == row["cand.masses.wheel_inertia_kg_m2"]
    again = worker.execute({"run_id": row["run_id"], "spec": exported, "expect": code_version.versions(),
                            "simulate": zdt.TARGET})  # simulating the export reproduces the trial's row
    assert again["status"] == "ok"
    for column in ("wheel_acc_max_ms2", "wheel_rise_max_mm", "tire_load_min_N", "shock_travel_max_mm"):
        assert again["metrics"][column] == row[column], column
    assert main(["export", path, "--trial", "99", "--out", str(out), "--results", str(tmp_path / "res")]) == 2
    assert capsys.readouterr().err.strip().endswith("--trial: z has no trial 99 (trials: 0..9)")


def test_validate_reports_the_trial_budget(tmp_path, capsys):
    path = write(tmp_path, trials=45)
    assert main(["validate", path]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert "budget 45 trials in 5 generations of 10, at most 45 multibody runs + 1 reference run" in first
    assert math.isfinite(len(first))


DRIVER = """\
import sys
from suspension.api.studies import execute as run
try:
    run(sys.argv[1], results_dir=sys.argv[2], _simulate="test_optimize_support:zdt1", executor="process", workers=2)
except KeyboardInterrupt:
    sys.exit(130)
"""


@pytest.mark.slow  # a real driver process killed mid-generation; the fast suite cuts the history by hand
def test_kill_9_then_resume_gives_the_uninterrupted_rows(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    path = write(tmp_path, trials=30)
    run(path, tmp_path / "full")
    repo = Path(__file__).resolve().parents[2]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path(zdt.__file__).parent), str(repo)]),
           zdt.DELAY_ENV: "0.3"}
    proc = subprocess.Popen([sys.executable, "-c", DRIVER, path, str(tmp_path / "cut")], env=env,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    store = Store(tmp_path / "cut" / "z")
    end = time.monotonic() + 120
    while len(store.stored_ids()) < 14:  # past the first generation of 10, inside the second
        assert proc.poll() is None and time.monotonic() < end, "driver ended early or too slowly"
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(10)
    killed = len(loop.read_history(store).get("trials", []))
    assert killed < 30, "killed before the end"
    resumed = run(path, tmp_path / "cut")
    assert resumed["runs_cached"] >= 13
    pd.testing.assert_frame_equal(rows("z", tmp_path / "full"), rows("z", tmp_path / "cut"))


def test_report_has_the_optimisation_section(tmp_path):
    from suspension.analysis.report import write_report
    from suspension.analysis.report_optimisation import hypervolume_2d

    path = write(tmp_path, trials=20)
    run(path, tmp_path / "res")
    page = write_report(tmp_path / "res" / "z")
    text = open(page).read()
    assert "<h2>Optimisation</h2>" in text and "Main effects" not in text
    assert re.search(r"front of \d+ trials \(\d+ distinct designs?\)", text), "the front says how many designs"
    for png in ("optimisation_history.png", "optimisation_front.png", "optimisation_best.png"):
        assert (tmp_path / "res" / "z" / "report" / png).stat().st_size > 1000
    # two points and the box corner: 1x1 box minus the part neither dominates
    assert hypervolume_2d(np.array([[0.0, 0.5], [0.5, 0.0]]), np.array([1.0, 1.0])) == pytest.approx(0.75)


def test_an_anti_squat_constraint_rejects_before_any_run(tmp_path):
    """The chain drive's columns are known in the pre-pass: a trial below the bound never runs."""
    text = STUDY.format(trials=16, sampler="random", extra="").replace(
        "cand.masses.swingarm_inertia_kg_m2: {low: 0.1, high: 1.1}", "cand.chain.sprocket_y_mm: {low: -20, high: 40}"
    ).replace('safety_factor_worst: ">= 3"', 'anti_squat_sag_pct: ">= 60"')
    path = tmp_path / "a.yaml"
    path.write_text(text)
    summary = run(str(path), tmp_path / "res")
    frame = load_results("a", tmp_path / "res")
    rejected = frame[frame["status"] == "rejected"]
    assert 0 < len(rejected) < 16 and summary["status_counts"]["rejected"] == len(rejected)
    assert rejected["error"].str.match(r"^anti_squat_sag_pct \d+(\.\d+)? < 60$").all(), rejected["error"].tolist()
    assert (rejected["anti_squat_sag_pct"] < 60).all() and (rejected["wall_s"] == 0).all()
    ok = frame[(frame["status"] == "ok") & (frame["trial"] >= 0)]
    assert (ok["anti_squat_sag_pct"] >= 60).all() and len(ok) == 16 - len(rejected)
    # A lower countershaft sprocket gives more anti-squat (the chain line meets the arm nearer).
    trials = frame[frame["trial"] >= 0].sort_values("cand.chain.sprocket_y_mm")
    assert np.all(np.diff(trials["anti_squat_sag_pct"].to_numpy()) < 0)
    again = run(str(path), tmp_path / "res")
    assert again["runs_executed"] == 0, "a stored rejected trial stays rejected (its columns read back)"
