"""The runner end to end with a test double for simulate (no Exudyn)."""
from __future__ import annotations

import io
import json

import pandas as pd
import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.cli import main
from suspension.core.errors import UsageError
from suspension.study.store import code_version
from suspension.api import store_maintenance as maintenance
from suspension.study.run import runner
from suspension.study.store.store import Store

FAULTS = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.gas_force_N: [84.5, 1.0, 2.0, 3.0, 4.0]
execution: {timeout_s: 2, workers: 2}
"""

SPEEDS = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: SPEEDS
"""


def study(tmp_path, text, name="s"):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    return str(path)


def run(path, results, **kw):
    kw.setdefault("executor", "serial")
    return runner.run(path, results_dir=results, _simulate=fake.TARGET, stream=io.StringIO(), **kw)


def by_gas(frame):
    ecc = frame[frame["suspension"] == "eccentric"]
    return {g: (s, e) for g, s, e in zip(ecc["eccentric.spring.gas_force_N"], ecc["status"], ecc["error"])}


def test_exception_hang_and_hard_crash_in_the_process_pool(tmp_path):
    summary = run(study(tmp_path, FAULTS), tmp_path / "res", executor="process")
    frame = load_results("s", tmp_path / "res")
    assert by_gas(frame) == {84.5: ("ok", ""), 1.0: ("failed", "RuntimeError: injected failure"),
                             2.0: ("timeout", "exceeded timeout_s = 2 s"),
                             3.0: ("failed", "worker died (exit code 3)"),
                             4.0: ("failed", "worker died (signal SIGSEGV)")}
    ref = frame[frame["suspension"] == "reference"]
    assert (ref["status"] == "ok").all() and ref["run_id"].nunique() == 1, "the reference ran once, fine"
    assert summary["runs_total"] == 6 and summary["runs_executed"] == 6
    assert summary["status_counts"] == {"ok": 6, "failed": 3, "infeasible": 0, "timeout": 1}
    ok = frame[frame["status"] == "ok"]
    assert ok["sag_mm"].notna().all() and frame[frame["status"] != "ok"]["sag_mm"].isna().all()
    # The pre-pass runs on the workers; a run whose record never came back (timeout, dead
    # worker) still gets its curves and wheel columns, from the driver.
    curves = pd.read_parquet(tmp_path / "res" / "s" / "curves.parquet")
    assert set(curves["run_id"]) == set(frame["run_id"])
    assert frame["lever_ratio_sag"].notna().all() and frame["wheel_rate_sag_N_per_mm"].notna().all()


def test_exception_and_hang_in_serial(tmp_path):
    text = FAULTS.replace("[84.5, 1.0, 2.0, 3.0, 4.0]", "[84.5, 1.0, 2.0]").replace("timeout_s: 2", "timeout_s: 1")
    run(study(tmp_path, text), tmp_path / "res")
    assert by_gas(load_results("s", tmp_path / "res")) == {
        84.5: ("ok", ""), 1.0: ("failed", "RuntimeError: injected failure"),
        2.0: ("timeout", "exceeded timeout_s = 1 s")}


def test_rerun_edit_force_and_gc(tmp_path):
    res = tmp_path / "res"
    path = study(tmp_path, SPEEDS.replace("SPEEDS", "[30, 45]"))
    first = run(path, res)
    assert (first["runs_executed"], first["runs_cached"]) == (4, 0)
    again = run(path, res)
    assert (again["runs_executed"], again["runs_cached"]) == (0, 4)
    assert "nothing to execute, all 4 runs cached" in again["line"]
    study(tmp_path, SPEEDS.replace("SPEEDS", "[30, 45, 60]"))
    grown = run(path, res)
    assert (grown["runs_executed"], grown["runs_cached"]) == (2, 4), "only the new level runs"
    frame = load_results("s", res)
    assert len(frame) == 6 and not frame.duplicated(["point", "suspension"]).any()
    study(tmp_path, SPEEDS.replace("SPEEDS", "[45, 60]"))
    shrunk = run(path, res)
    assert shrunk["runs_executed"] == 0
    frame = load_results("s", res)
    assert sorted(set(frame["scenario.speed_kmh"])) == [45, 60] and len(frame) == 4
    assert len(Store(res / "s").stored_ids()) == 6, "removed points stay cached on disk"
    assert maintenance.gc(path, results_dir=res, _simulate=fake.TARGET)["deleted"] == 2
    assert run(path, res, force=True)["runs_executed"] == 4


def test_equal_results_from_serial_and_process(tmp_path):
    path = study(tmp_path, SPEEDS.replace("SPEEDS", "[30, 60]"))
    run(path, tmp_path / "a")
    run(path, tmp_path / "b", executor="process", workers=2)
    a, b = load_results("s", tmp_path / "a"), load_results("s", tmp_path / "b")
    cols = ["run_id", "point", "suspension", "sag_mm", "wheel_rise_max_mm", "status"]
    pd.testing.assert_frame_equal(a[cols], b[cols])


def test_infeasible_geometry_is_a_row_without_a_simulation(tmp_path):
    text = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.DE_mm: [258.4, 240.0]
    eccentric.spring.gas_force_N: [1.0]
"""
    run(study(tmp_path, text), tmp_path / "res")
    frame = load_results("s", tmp_path / "res")
    assert list(frame["status"]) == ["failed", "infeasible"], "the feasible one reached simulate (and raised)"
    assert "at WT" in frame.loc[1, "error"] and frame.loc[1, "wall_s"] == 0.0


def test_timeseries_when_asked(tmp_path):
    text = SPEEDS.replace("SPEEDS", "[30]") + "outputs: {timeseries: true}\n"
    run(study(tmp_path, text), tmp_path / "res")
    ts = load_results("s", tmp_path / "res", timeseries=True)
    table = load_results("s", tmp_path / "res")
    assert set(ts["run_id"]) == set(table["run_id"])
    assert set(ts["signal"]) == {"wheel_y_mm", "tire_fz_N"}


def test_manifest(tmp_path):
    path = study(tmp_path, SPEEDS.replace("SPEEDS", "[30]"))
    run(path, tmp_path / "res")
    run(path, tmp_path / "res")
    m = json.loads((tmp_path / "res" / "s" / "manifest.json").read_text())
    assert m["study_file"].endswith("s.yaml") and len(m["study_sha256"]) == 64
    assert m["versions"]["model"] == code_version.model_version() and m["versions"]["exudyn"]
    assert (m["runs_total"], m["runs_executed"], m["runs_cached"], m["runs_failed"]) == (2, 0, 2, 0)
    assert m["resolved_study"]["suspensions"]["eccentric"]["template"].endswith("eccentric.yaml")
    assert m["start"] <= m["end"] and m["host"]


def test_a_worker_with_other_code_is_refused(tmp_path, monkeypatch):
    real = code_version.versions()
    monkeypatch.setattr(code_version, "versions", lambda: {**real, "model": "0000"})
    with pytest.raises(UsageError, match="worker refused the run: it has model .* \\(study expects 0000\\)"):
        run(study(tmp_path, SPEEDS.replace("SPEEDS", "[30]")), tmp_path / "res", executor="process", workers=1)
    assert not Store(tmp_path / "res" / "s").stored_ids(), "nothing stored from a refusal"


def test_second_concurrent_run_is_refused(tmp_path):
    path = study(tmp_path, SPEEDS.replace("SPEEDS", "[30]"))
    with Store(tmp_path / "res" / "s").lock():
        with pytest.raises(UsageError, match="in progress"):
            run(path, tmp_path / "res")


def test_cli_run_list_gc(tmp_path, monkeypatch, capsys):
    # Every row infeasible: the CLI runs end to end without a simulation.
    text = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.DE_mm: [230.0, 240.0]
"""
    path = study(tmp_path, text, "bad_geometry")
    monkeypatch.chdir(tmp_path)
    assert main(["run", path, "--results", "out", "--workers", "1"]) == 0
    err = capsys.readouterr().err
    assert "bad_geometry: 2 rows (2 infeasible) from 2 runs (2 executed, 0 cached)" in err
    assert list(load_results("bad_geometry", "out")["status"]) == ["infeasible", "infeasible"]
    assert main(["run", path, "--results", "out"]) == 0
    assert "nothing to execute" in capsys.readouterr().err
    assert main(["gc", path, "--results", "out"]) == 0
    assert "deleted 0 stored runs" in capsys.readouterr().out
    assert main(["rerun", "bad_geometry", "zzz", "--results", "out"]) == 2
    assert "no stored run with run_id 'zzz'" in capsys.readouterr().err
    assert main(["run", path, "--workers", "0"]) == 2


MATCH = """\
suspensions:
  reference: {template: reference}
  eccentric: {template: eccentric}
scenario: leyni
design:
  factors:
    eccentric.damper.match: [none, wheel]
    eccentric.damper.scale: [1.0, 1.5]
"""


def test_wheel_columns_and_the_resolved_k_are_in_the_table(tmp_path):
    run(study(tmp_path, MATCH), tmp_path / "res")
    frame = load_results("s", tmp_path / "res")
    ref = frame[frame["suspension"] == "reference"].iloc[0]
    ecc = frame[frame["suspension"] == "eccentric"].set_index(["eccentric.damper.match", "eccentric.damper.scale"])
    assert ref["damper_match_k"] == 1.0 and ref["lever_ratio_sag"] == pytest.approx(2.135, abs=5e-4)
    k = ecc.loc[("wheel", 1.0), "damper_match_k"]
    assert k == pytest.approx(ecc.loc[("none", 1.0), "lever_ratio_sag"] / ref["lever_ratio_sag"], rel=1e-12)
    for side in ("bump", "rebound"):
        col = f"damping_wheel_{side}_Ns_per_m"
        assert ecc.loc[("wheel", 1.0), col] == pytest.approx(ref[col], rel=1e-12), "same wheel damping"
        assert ecc.loc[("wheel", 1.5), col] == pytest.approx(1.5 * ref[col], rel=1e-12)
        assert ecc.loc[("none", 1.0), col] < ref[col]
    for col in ("wheel_rate_sag_N_per_mm", "body_freq_hz", "wheel_hop_freq_hz", "unsprung_mass_eff_kg"):
        assert frame[col].notna().all() and (frame[col] > 0).all()


def test_a_long_plan_says_so_and_the_first_run_gives_an_eta(tmp_path, monkeypatch):
    monkeypatch.setattr(runner, "PLANNING_LINE_S", 0.0)  # every row's planning "takes long"
    out = io.StringIO()
    runner.run(study(tmp_path, SPEEDS.replace("SPEEDS", "[30, 40]")), results_dir=tmp_path / "res",
               _simulate=fake.TARGET, stream=out, executor="serial")
    lines = out.getvalue().splitlines()
    assert lines[0].startswith("s: planning, 0 rows planned, 0 to run") and "s: planning, 1 rows planned" in lines[1]
    first_run = next(line for line in lines if " runs, " in line)
    assert first_run.startswith("s: 1/4 runs, 0 failed") and "ETA ?" not in first_run
