"""mypy on suspension/: no error beyond tests/mypy_baseline.txt, and the baseline only shrinks.

An error is keyed by file, error code and message, not by line, so that an
edit above it does not move it out of the baseline. A fixed error must leave
the baseline in the same change (the test says which line to delete), and
the baseline holds at most 20 entries.
"""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BASELINE = ROOT / "tests" / "mypy_baseline.txt"
MAX_BASELINE = 20
LINE = re.compile(r"^(?P<file>[^:]+):\d+(?::\d+)?: error: (?P<msg>.*?)\s+\[(?P<code>[\w-]+)\]$")


def mypy_errors() -> list[str]:
    out = subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary", "--no-pretty",
                          "--show-error-codes", "suspension"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode in (0, 1), out.stdout + out.stderr  # 2: mypy itself failed
    found = []
    for line in out.stdout.splitlines():
        m = LINE.match(line.strip())
        if m:
            msg = re.sub(r"\bline \d+", "line N", m["msg"])  # "already defined on line 236" moves too
            found.append(f"{m['file']}: [{m['code']}] {msg}")
    assert found or out.returncode == 0, out.stdout
    return found


def baseline() -> list[str]:
    return [ln for ln in BASELINE.read_text(encoding="utf-8").splitlines() if ln and not ln.startswith("#")]


def test_baseline_is_small():
    assert len(baseline()) <= MAX_BASELINE


def test_mypy_finds_nothing_new_and_the_baseline_only_shrinks():
    errors, known = mypy_errors(), baseline()
    new = sorted(set(errors) - set(known))
    fixed = sorted(set(known) - set(errors))
    assert new == [], "new mypy errors (fix them; the baseline only shrinks):\n" + "\n".join(new)
    assert fixed == [], "fixed, so delete from tests/mypy_baseline.txt:\n" + "\n".join(fixed)


def test_the_key_ignores_line_numbers():
    m = LINE.match("suspension/x.py:12:5: error: Incompatible types  [assignment]")
    assert m and (m["file"], m["code"], m["msg"]) == ("suspension/x.py", "assignment", "Incompatible types")
