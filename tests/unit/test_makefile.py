"""The Makefile's study target lets the CLI resolve the name and decide the outcome; installs use the lock."""
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
MAKEFILE = (REPO / "Makefile").read_text(encoding="utf-8")


def _recipe(target: str) -> str:
    m = re.search(rf"^{re.escape(target)}:.*\n((?:\t.*\n)+)", MAKEFILE, re.M)
    assert m, f"no target {target}"
    return m[1]


def test_every_install_is_constrained_by_the_lock():
    installs = [ln for ln in MAKEFILE.splitlines() if "pip install" in ln or "$(PIP)" in ln]
    assert installs
    pip = re.search(r"^PIP\s*:=(.*)$", MAKEFILE, re.M)
    assert pip and "-c $(LOCK)" in pip[1]
    # only the deliberate try of the newest releases goes around it
    loose = [ln for ln in installs if "$(PIP)" not in ln and "PIP " not in ln]
    assert all(".venv-latest" in ln or ".venv-lock" in ln for ln in loose), loose


def test_a_study_installs_only_the_runtime_and_the_tests_the_dev_extras():
    assert re.search(r"^study: \$\(STAMP\)$", MAKEFILE, re.M)
    assert re.search(r"^test: \$\(DEV\)$", MAKEFILE, re.M)
    assert "-e .\n" in _recipe("$(STAMP)") and "'.[dev]'" in _recipe("$(DEV)")


@pytest.mark.skipif(shutil.which("make") is None, reason="no make on this machine")
def test_make_study_keeps_the_did_you_mean(tmp_path):
    if not (REPO / ".venv" / ".installed").exists():
        pytest.skip("the checkout has no installed .venv (make install)")
    out = subprocess.run(["make", "-s", "-C", str(REPO), "study", "NAME=leyi"], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode != 0
    assert "did you mean 'leyni'" in out.stderr, out.stderr
