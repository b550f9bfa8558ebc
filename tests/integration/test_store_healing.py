"""Issue 11 item 3: unreadable records are reported, moved aside and run again; retries and timeouts."""
from __future__ import annotations

import io
import sqlite3

import test_runner_support as fake

from suspension import load_results
from suspension.cli import main
from suspension.api import store_maintenance as maintenance
from suspension.study.run import runner
from suspension.study.store.store import Store

STUDY = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [30, 40, 50]
outputs: {timeseries: true}
"""
FAULTS = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.gas_force_N: [84.5, 1.0, 2.0]
execution: {timeout_s: TIMEOUT}
"""


def setup(tmp_path, text=STUDY):
    path = tmp_path / "h.yaml"
    path.write_text(text)
    return path


def run(path, results, **kw):
    kw.setdefault("executor", "process")
    kw.setdefault("workers", 1)
    stream = io.StringIO()
    summary = runner.run(str(path), results_dir=results, _simulate=fake.TARGET, stream=stream, **kw)
    return summary, stream.getvalue()


def test_a_truncated_time_series_part_is_listed_moved_aside_and_its_run_repeated(tmp_path, capsys):
    path = setup(tmp_path)
    run(path, tmp_path / "res")
    store = Store(tmp_path / "res" / "h")
    victim = sorted(store.ts_dir.iterdir())[0]
    victim.write_bytes(victim.read_bytes()[:40])
    assert main(["gc", str(path), "--results", str(tmp_path / "res"), "--check"]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(str(victim)) and "unreadable time series" in out[0] and "1 unreadable" in out[1]
    summary, err = run(path, tmp_path / "res")
    assert summary["runs_executed"] == 1 and summary["quarantined"] == [l for l in err.splitlines() if "quarantine" in l]
    assert len(summary["quarantined"]) == 1 and victim.name in summary["quarantined"][0]
    assert len(list((tmp_path / "res" / "h" / "quarantine").iterdir())) == 1
    ts = load_results("h", tmp_path / "res", timeseries=True)
    assert ts["run_id"].nunique() == 3
    assert main(["gc", str(path), "--results", str(tmp_path / "res"), "--check"]) == 0


def test_a_damaged_record_and_a_damaged_curve_are_healed(tmp_path):
    path = setup(tmp_path)
    run(path, tmp_path / "res")
    before = load_results("h", tmp_path / "res")
    db = sqlite3.connect(tmp_path / "res" / "h" / "index.sqlite")
    with db:
        db.execute("UPDATE runs SET metrics = '{\"sag_mm\": 9' WHERE run_id = ?", (before.loc[1, "run_id"],))
        db.execute("UPDATE curve_texts SET curve = '{\"wt_mm\": [0, 2'")
    db.close()
    assert len(maintenance.check(str(path), results_dir=tmp_path / "res")) == 2
    summary, _ = run(path, tmp_path / "res")
    assert summary["runs_executed"] == 1, "the damaged record runs again, the others stay cached"
    after = load_results("h", tmp_path / "res")
    cols = ["run_id", "sag_mm", "kin_max_error_pct", "status"]
    assert after[cols].equals(before[cols]), "the curve is computed again, the record re-made"


def test_an_unreadable_index_is_moved_aside_and_the_study_runs_again(tmp_path):
    path = setup(tmp_path)
    run(path, tmp_path / "res")
    index = tmp_path / "res" / "h" / "index.sqlite"
    data = index.read_bytes()
    index.write_bytes(data[:100] + b"\xff" * 4000 + data[4100:])
    lines = maintenance.check(str(path), results_dir=tmp_path / "res")
    assert len(lines) == 1 and "unreadable run index" in lines[0]
    summary, err = run(path, tmp_path / "res")
    assert summary["runs_executed"] == 3 and "index.sqlite: unreadable run index" in err
    assert len(load_results("h", tmp_path / "res")) == 3


def test_retry_and_timeout_rows_follow_their_limit(tmp_path):
    path = setup(tmp_path, FAULTS.replace("TIMEOUT", "1"))
    summary, _ = run(path, tmp_path / "res")
    table = load_results("h", tmp_path / "res")
    assert list(table["status"]) == ["ok", "failed", "timeout"]
    assert run(path, tmp_path / "res")[0]["runs_executed"] == 0, "failed and timed-out rows stay cached"
    assert run(path, tmp_path / "res", retry="failed")[0]["runs_executed"] == 1
    assert Store(tmp_path / "res" / "h").read(table.loc[2, "run_id"])["timeout_s"] == 1
    path.write_text(FAULTS.replace("TIMEOUT", "1.5"))  # raised: the timeout row runs again by itself
    summary, _ = run(path, tmp_path / "res")
    assert summary["runs_executed"] == 1
    assert load_results("h", tmp_path / "res").loc[2, "error"] == "exceeded timeout_s = 1.5 s"
    assert run(path, tmp_path / "res", retry="failed,timeout")[0]["runs_executed"] == 2
    assert main(["run", str(path), "--retry", "ok"]) == 2


def test_the_plan_is_reused_only_while_its_inputs_hold(tmp_path, monkeypatch):
    (tmp_path / "mine.yaml").write_text("extends: eccentric\nspring: {rate_N_per_mm: 90.4}\n")
    path = setup(tmp_path, STUDY.replace("[eccentric]", "{mine: {template: " + str(tmp_path / "mine.yaml") + "}}"))
    run(path, tmp_path / "res", executor="serial")
    calls = []
    real = runner.plans.iter_plan
    monkeypatch.setattr(runner.plans, "iter_plan", lambda *a, **k: calls.append(1) or real(*a, **k))
    summary, _ = run(path, tmp_path / "res", executor="serial")
    assert summary["runs_executed"] == 0 and not calls, "a cached re-run reads the stored plan"
    assert len(load_results("h", tmp_path / "res")) == 3
    (tmp_path / "mine.yaml").write_text("extends: eccentric\nspring: {rate_N_per_mm: 95.0}\n")
    summary, _ = run(path, tmp_path / "res", executor="serial")
    assert calls and summary["runs_executed"] == 3, "an edited template file is planned afresh"
