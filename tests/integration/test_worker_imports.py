"""A study worker's run loads no scipy.stats (~1 s of every fresh worker's start, issue 24)."""
from __future__ import annotations

import subprocess
import sys

import pytest

pytest.importorskip("exudyn")

CODE = """
import sys
from suspension.config.runspec import resolve
from suspension.config.scenarios import load_scenario
from suspension.config.templates import load_suspension
from suspension.study.store import code_version
from suspension.study.run import worker
spec = resolve(load_suspension("eccentric"), load_scenario("leyni"))
spec = {**spec, "params": {**spec["params"], "geometry.FG_mm": 8.71}}
record = worker.execute({"run_id": "x", "spec": spec, "expect": code_version.versions(), "prepass": True})
assert record["status"] == "ok" and record["curve"] and record["wheel"], record
print(" ".join(sorted(m for m in sys.modules if m.startswith("scipy."))))
"""


def test_a_leyni_run_with_its_prepass_imports_no_scipy_stats():
    out = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, check=True).stdout.split()
    assert "scipy.stats" not in out and "scipy.signal" not in out and "scipy.optimize" not in out
