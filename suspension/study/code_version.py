"""What a result depends on besides its inputs: the model code and Exudyn.

A run_id must change when the code that turns a run spec into metrics changes,
and must not change for edits elsewhere (the CLI, the analysis, a README). Git
cannot tell us that (a working tree may be dirty, an installed package has no
.git), so we hash the *source files* of the modules that produce results, and
any data file that lives beside them.

Inputs that are read from templates (curves, tires, roads) travel inside the
run spec by value and are therefore already part of the spec's hash.
"""
from __future__ import annotations

import functools
import hashlib
import subprocess
from importlib import metadata
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parents[1]

#: Files and folders (relative to the package) whose content defines a result.
#: config/runspec.py and config/solver.py fill defaults into specs; kinetostatics gives the initial
#: positions and the feasibility verdict; multibody and metrics make the
#: numbers; study/worker.py turns simulate's output into the stored record, with
#: the spectra of spectra.py.
MODEL_SOURCES = ("kinetostatics", "multibody", "road.py", "metrics.py", "spectra.py", "config/runspec.py",
                 "config/solver.py", "errors.py", "study/worker.py")

_SKIP_SUFFIXES = (".pyc", ".pyo")


def _files() -> list[Path]:
    out = []
    for rel in MODEL_SOURCES:
        path = PACKAGE_DIR / rel
        if path.is_dir():
            out += [p for p in path.rglob("*") if p.is_file() and "__pycache__" not in p.parts
                    and p.suffix not in _SKIP_SUFFIXES]
        elif path.is_file():
            out.append(path)
    return sorted(out)


@functools.lru_cache(maxsize=1)
def model_version() -> str:
    """Hex digest over the model's source and data files (path and bytes)."""
    digest = hashlib.sha256()
    for path in _files():
        digest.update(path.relative_to(PACKAGE_DIR).as_posix().encode())
        digest.update(b"\0")
        digest.update(path.read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()[:16]


@functools.lru_cache(maxsize=1)
def exudyn_version() -> str:
    """Exudyn's version from the package metadata: reading it must not import exudyn."""
    try:
        return metadata.version("exudyn")
    except metadata.PackageNotFoundError:
        return "not installed"


@functools.lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The commit of the checkout the package runs from, or None (an installed copy, no git).

    Asked of git itself (``git rev-parse HEAD`` in the package's folder): it
    knows worktrees, packed refs and detached heads, which reading ``.git``
    by hand got wrong for a worktree, whose ``.git`` is a file.
    """
    try:
        out = subprocess.run(["git", "-C", str(PACKAGE_DIR), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return out.stdout.strip() if out.returncode == 0 and out.stdout.strip() else None


def package_version() -> str:
    from .. import __version__
    return __version__


def versions() -> dict:
    """Everything a worker must match to compute a run the driver would compute."""
    return {"suspension": package_version(), "model": model_version(), "exudyn": exudyn_version()}


def mismatch(expected: dict, actual: dict | None = None) -> str | None:
    """Why a worker with ``actual`` versions must refuse a task, or None."""
    actual = actual or versions()
    diffs = [f"{k} {actual.get(k)!s} (study expects {v!s})" for k, v in expected.items() if actual.get(k) != v]
    if not diffs:
        return None
    return ("worker refused the run: it has " + ", ".join(diffs)
            + "; install the same suspension package and Exudyn on every worker")
