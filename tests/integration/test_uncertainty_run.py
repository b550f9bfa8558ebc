"""A kinetostatic-only tolerance study end to end: no Exudyn, draws cached by run_id, rows per sample."""
from __future__ import annotations

import io

import pandas as pd
import pytest

from suspension.kinetostatics.structure import worst_safety_factor
from suspension.config.templates import load_suspension
from suspension.study.design import check as design_check
from suspension.study.run import kinetostatic_run
from suspension.study.store import plan_cache
from suspension.study.run import runner
from suspension.study.store.store import Store

FG = "eccentric.geometry.FG_mm"
BODY = """\
suspensions: [eccentric]
scenario: leyni
outputs: {multibody: false}
uncertainty:
  samples: SAMPLES
  seed: 1
  inputs:
    eccentric.geometry.FG_mm: {normal: 0.05}
    eccentric.geometry.omega_deg: {uniform: 120}
  limits: {kin_max_error_pct: "<= 3.8"}
"""


def _run(tmp_path, samples: int) -> dict:
    path = tmp_path / "tol.yaml"
    path.write_text(BODY.replace("SAMPLES", str(samples)))
    return runner.run(str(path), executor="serial", results_dir=tmp_path / "results", stream=io.StringIO())


@pytest.mark.slow
def test_draws_run_once_and_more_samples_run_only_the_new_ones(tmp_path):
    first = _run(tmp_path, 3)
    assert first["runs_executed"] == 4  # the nominal row and 3 draws
    again = _run(tmp_path, 3)
    assert again["runs_executed"] == 0
    study, _ = design_check.load(str(tmp_path / "tol.yaml"))  # the re-run's plan came from the plan cache
    store = Store(tmp_path / "results" / "tol")
    cached, _ = plan_cache.load(store, study, kinetostatic_run.target(study))
    store.close()
    assert cached is not None and cached.replicated["sample"] == [-1, 0, 1, 2]
    more = _run(tmp_path, 5)
    assert (more["runs_executed"], more["runs_cached"]) == (2, 4)
    runs = pd.read_parquet(tmp_path / "results" / "tol" / "runs.parquet")
    assert runs["sample"].tolist() == [-1, 0, 1, 2, 3, 4]
    ok = runs[runs["status"] == "ok"]
    assert len(ok) >= 2 and runs.loc[0, "status"] == "ok"
    # the kinetostatic responses are there, the multibody ones are not
    assert ok["kin_max_error_pct"].notna().all() and ok["safety_factor_worst"].notna().all()
    assert runs.loc[0, "sag_kin_mm"] > 0  # the nominal design's (a wild draw may have no sag in its travel)
    assert ok["wheel_acc_max_ms2"].isna().all()
    # the worker's safety factor is the structure's, for the drawn geometry
    params = dict(load_suspension("eccentric").params)
    row = ok.iloc[-1]
    params.update({FG: row[FG], "eccentric.geometry.omega_deg": row["eccentric.geometry.omega_deg"]})
    params = {k.partition(".")[2] if k.startswith("eccentric.") else k: v for k, v in params.items()}
    assert row["safety_factor_worst"] == pytest.approx(worst_safety_factor(params), rel=1e-12)
    # a rerun of the row repeats the kinetostatic run, not a multibody one
    import suspension as s

    again = s.rerun("tol", row["run_id"], results=tmp_path / "results")
    assert again.result["metrics"]["safety_factor_worst"] == pytest.approx(row["safety_factor_worst"], rel=1e-12)
    bad = runs[runs["eccentric.geometry.omega_deg"] >= 180]
    assert (bad["status"] == "infeasible").all() and bad["error"].str.contains("must be < 180").all()


def test_a_kinetostatic_run_is_named_by_its_code():
    """The target names this code's digest, resolves to simulate here, and refuses another digest."""
    class Study:
        outputs = {"multibody": False}
    target = kinetostatic_run.target(Study())
    module, _, name = target.partition(":")
    assert module == kinetostatic_run.MODULE and name == "simulate_v" + kinetostatic_run.code_digest()
    assert getattr(kinetostatic_run, name) is kinetostatic_run.simulate
    with pytest.raises(AttributeError, match="other code"):
        getattr(kinetostatic_run, "simulate_v0000000000000000")
    Study.outputs = {"multibody": True}
    assert kinetostatic_run.target(Study()) is None
