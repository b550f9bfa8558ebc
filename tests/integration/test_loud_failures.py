"""A study whose runs fail or time out says so: exit 1, one line per status, the retry command, a warning.

The contract (study/failures.py): ``suspension run`` exits 0 when every row is
ok, infeasible or rejected, 1 when any row failed or timed out (fresh or
cached), 2 on bad input; ``run_study`` warns with the same lines.
"""
from __future__ import annotations

import re
import warnings

import pytest

import suspension as s
from suspension.cli import main
from suspension.core.folders import shipped

RETRY = "--retry failed,timeout"


@pytest.fixture
def timing_out(tmp_path, monkeypatch):
    """The shipped leyni study with a 1 ms limit per run: both runs time out (in the process pool)."""
    text = shipped("studies", "leyni.yaml").read_text(encoding="utf-8").replace("timeout_s: 900", "timeout_s: 0.001")
    assert "timeout_s: 0.001" in text
    path = tmp_path / "too_short.yaml"
    path.write_text(text, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    return path


def test_timed_out_rows_exit_1_with_the_retry_command_fresh_and_cached(timing_out, capsys):
    assert main(["run", str(timing_out), "--results", "out"]) == 1
    err = capsys.readouterr().err
    assert "too_short: 2 runs timeout (first: " in err
    assert f"run them again: suspension run {timing_out} --results out {RETRY}" in err
    assert main(["run", str(timing_out), "--results", "out"]) == 1  # cached, still not an answer
    err = capsys.readouterr().err
    assert "nothing to execute" in err and RETRY in err
    with pytest.warns(s.RunsFailedWarning, match="2 runs timeout"):
        r = s.run_study(str(timing_out), results="out")
    assert r.summary["failures"][-1].endswith(RETRY)


def test_a_clean_study_exits_0_silently_of_failures_and_points_to_the_report(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", s.RunsFailedWarning)
        assert main(["run", "leyni", "--results", "out"]) == 0
    err = capsys.readouterr().err
    assert RETRY not in err
    # one design point with both suspensions: the paper's two quantities as Δ %, then where to look next
    assert re.search(r"^eccentric vs reference: peak wheel-centre acceleration [+-]\d+\.\d %, "
                     r"peak wheel-centre height above R0 [+-]\d+\.\d %$", err, re.M), err
    assert "next: suspension report leyni" in err
