"""The cron line of docs/explanations/nightly.md works in cron's bare environment on a fresh checkout.

Cron runs a job with ``PATH=/usr/bin:/bin``, ``HOME`` and little else. On a
fresh clone the line failed before make even started (``results/nightly/``
did not exist for its log). Here the page's own line runs, less its ``git
pull``, in a copy of the checkout with no ``.venv``: make installs, the
nightly runs and compares the tagged studies with the committed baselines,
and the log holds the summary.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def cron_line() -> str:
    text = (REPO / "docs" / "explanations" / "nightly.md").read_text(encoding="utf-8")
    block = re.search(r"```cron\n(.*?)```", text, re.S)
    assert block, "docs/explanations/nightly.md has no ```cron block"
    lines = [ln for ln in block[1].splitlines() if ln.strip() and not ln.startswith("#")]
    assert len(lines) == 1, lines
    fields = lines[0].split(None, 5)
    assert len(fields) == 6, "five time fields and a command"
    return fields[5]


def test_the_cron_line_is_what_the_test_runs():
    command = cron_line()
    assert command.startswith("cd /srv/suspension && git pull -q && ")
    assert "make nightly" in command and ">> results/nightly/cron.log 2>&1" in command


@pytest.mark.slow  # a fresh install into a new .venv and a real nightly: minutes
def test_the_cron_line_runs_in_crons_bare_environment(tmp_path):
    if shutil.which("make", path="/usr/bin:/bin") is None or not Path("/usr/bin/python3").exists():
        pytest.skip("this machine has no make or python3 under /usr/bin:/bin, where cron looks")
    checkout = tmp_path / "suspension"
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=REPO, capture_output=True,
                           check=True).stdout.decode().split("\0")
    for name in filter(None, files):
        src = REPO / name
        if src.is_file() or src.is_symlink():
            (checkout / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, checkout / name, follow_symlinks=False)
    command = cron_line().replace("cd /srv/suspension && git pull -q && ", f"cd {checkout} && ")
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", str(tmp_path)), "SHELL": "/bin/sh"}
    done = subprocess.run(["/bin/sh", "-c", command], env=env, capture_output=True, text=True, timeout=1800)
    log = (checkout / "results" / "nightly" / "cron.log")
    text = log.read_text(encoding="utf-8", errors="replace") if log.exists() else done.stderr
    assert done.returncode == 0, text[-4000:]
    assert "summary: " in text and (checkout / "results" / "nightly" / "latest" / "summary.md").is_file()
