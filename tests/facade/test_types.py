"""mypy on suspension/: no error beyond tests/mypy_baseline.txt, and the baseline only shrinks.

An error is keyed by its location and error code: the file and the innermost
function or class around its line (``<module>`` at the top level), never the
line number or the message text. An edit above an error does not move it out
of the baseline, and a mypy release that rewords a message does not fail the
gate; a new error in a function, or a new kind of error, does. Which mypy runs
is the lock's (``requirements/lock.txt``): a fixed error must leave the
baseline in the same change (the test says which line to delete), and the
baseline holds at most 20 entries.
"""
from __future__ import annotations

import ast
import re
import subprocess
import sys
from collections import Counter
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BASELINE = ROOT / "tests" / "mypy_baseline.txt"
LOCK = ROOT / "requirements" / "lock.txt"
MAX_BASELINE = 20
LINE = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+)(?::\d+)?: error: (?P<msg>.*?)\s+\[(?P<code>[\w-]+)\]$")


@lru_cache(maxsize=None)
def _scopes(path: str) -> tuple[tuple[int, int, str], ...]:
    """(first line, last line, qualified name) of every function and class in a file."""
    tree = ast.parse((ROOT / path).read_text(encoding="utf-8"))
    found: list[tuple[int, int, str]] = []

    def walk(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = f"{prefix}{child.name}"
                first = min([child.lineno] + [d.lineno for d in child.decorator_list])
                found.append((first, child.end_lineno or child.lineno, name))
                walk(child, name + ".")
            else:
                walk(child, prefix)

    walk(tree, "")
    return tuple(found)


def scope_at(path: str, line: int) -> str:
    """The innermost function or class of ``path`` that holds ``line``; ``<module>`` if none."""
    inside = [(last - first, name) for first, last, name in _scopes(path) if first <= line <= last]
    return min(inside)[1] if inside else "<module>"


def key(path: str, line: int, code: str) -> str:
    return f"{path}: {scope_at(path, line)}: [{code}]"


def mypy_errors() -> Counter:
    out = subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary", "--no-pretty",
                          "--show-error-codes", "suspension"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode in (0, 1), out.stdout + out.stderr  # 2: mypy itself failed
    found: Counter = Counter()
    for line in out.stdout.splitlines():
        m = LINE.match(line.strip())
        if m:
            found[key(m["file"], int(m["line"]), m["code"])] += 1
    assert found or out.returncode == 0, out.stdout
    return found


def baseline() -> Counter:
    return Counter(ln for ln in BASELINE.read_text(encoding="utf-8").splitlines() if ln and not ln.startswith("#"))


def _locked_mypy() -> str | None:
    for line in LOCK.read_text(encoding="utf-8").splitlines():
        if line.lower().startswith("mypy=="):
            return line.split("==", 1)[1].strip()
    return None


def test_baseline_is_small():
    assert sum(baseline().values()) <= MAX_BASELINE


def test_the_lock_pins_mypy():
    assert _locked_mypy(), f"{LOCK.relative_to(ROOT)} must pin mypy: the gate's verdict depends on its version"


def test_mypy_finds_nothing_new_and_the_baseline_only_shrinks():
    import mypy.version

    errors, known = mypy_errors(), baseline()
    new = sorted((errors - known).elements())
    fixed = sorted((known - errors).elements())
    which = f"(mypy {mypy.version.__version__}; the lock pins {_locked_mypy()}: `make install` installs it)"
    assert new == [], f"new mypy errors {which}; fix them, the baseline only shrinks:\n" + "\n".join(new)
    assert fixed == [], f"fixed {which}, so delete from tests/mypy_baseline.txt:\n" + "\n".join(fixed)


def test_the_key_is_the_location_not_the_line_or_the_message(tmp_path, monkeypatch):
    m = LINE.match("suspension/x.py:12:5: error: Incompatible types  [assignment]")
    assert m and (m["file"], m["line"], m["code"]) == ("suspension/x.py", "12", "assignment")
    src = tmp_path / "suspension" / "x.py"
    src.parent.mkdir()
    src.write_text("A = 1\n\nclass C:\n    @staticmethod\n    def f():\n        return 1\n\n"
                   "def g():\n    def h():\n        pass\n    return h\n", encoding="utf-8")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    _scopes.cache_clear()
    try:
        assert scope_at("suspension/x.py", 1) == "<module>"
        assert scope_at("suspension/x.py", 4) == "C.f"  # the decorator's line belongs to f
        assert scope_at("suspension/x.py", 6) == "C.f"
        assert scope_at("suspension/x.py", 3) == "C"
        assert scope_at("suspension/x.py", 10) == "g.h"
        assert scope_at("suspension/x.py", 11) == "g"
    finally:
        _scopes.cache_clear()
