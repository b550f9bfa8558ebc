"""What a result depends on besides its inputs: the code that runs, and Exudyn.

A run_id must change when the code that turns a run spec into metrics changes,
and must not change for edits elsewhere (the CLI, the analysis, a README). Git
cannot tell us that (a working tree may be dirty, an installed package has no
.git), and a hand-kept folder list goes stale the day a model module imports
one outside it. So we hash the *source files the worker actually executes*:
every project module reachable by a static import graph from the worker
(:mod:`.worker`) and the simulate entry point, imports written inside
functions included (they run just the same), plus every data file (anything
not ``.py``) in the folder of a reachable module.

One exception: the top package's ``__init__`` is the lazy facade. It is hashed
(it runs when any submodule is imported), but the imports inside its
functions are not followed: they serve the Python API, never a worker.

Inputs that are read from templates (curves, tires, roads) travel inside the
run spec by value and are therefore already part of the spec's hash.
"""
from __future__ import annotations

import ast
import functools
import hashlib
import subprocess
from importlib import metadata
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parents[2]
PACKAGE = PACKAGE_DIR.name

#: Where the worker's code starts: this module's worker and the production simulate.
ROOTS = (f"{PACKAGE}.study.run.worker", f"{PACKAGE}.multibody.simulate")

#: Not hashed: compiled artefacts, built from the hashed sources beside them (a machine's
#: build differs byte for byte from another's, the results do not: test_compiled_tire).
_SKIP_SUFFIXES = (".pyc", ".pyo", ".so", ".pyd")


def _module_file(package_dir: Path, dotted: str) -> Path | None:
    """The file of module ``dotted`` (``suspension.a.b``) under ``package_dir``, or None."""
    parts = dotted.split(".")
    if parts[0] != package_dir.name:
        return None
    base = package_dir.joinpath(*parts[1:])
    for candidate in (base / "__init__.py", base.with_suffix(".py")):
        if candidate.is_file():
            return candidate
    return None


def _module_name(package_dir: Path, file: Path) -> str:
    rel = file.relative_to(package_dir).with_suffix("")
    parts = [package_dir.name, *rel.parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(package_dir: Path, file: Path, tree: ast.Module) -> set[str]:
    """Dotted names of every project module ``file`` may import (and their packages)."""
    name = _module_name(package_dir, file)
    package = name if file.name == "__init__.py" else name.rpartition(".")[0]
    facade = file == package_dir / "__init__.py"
    nodes = tree.body if facade else ast.walk(tree)  # the facade's lazy imports serve the API only
    found: set[str] = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.add(target)
            found.update(f"{target}.{alias.name}" for alias in node.names)  # a submodule, if it is one
    out: set[str] = set()
    for dotted in found:
        parts = dotted.split(".")
        # Importing a.b.c runs a/__init__, a/b/__init__ and a/b/c.
        out.update(".".join(parts[:i]) for i in range(1, len(parts) + 1))
    return {d for d in out if d.split(".")[0] == package_dir.name}


def reachable(package_dir: Path = PACKAGE_DIR, roots: tuple = ROOTS) -> list[Path]:
    """Source files of every project module reachable from ``roots``, sorted.

    Parameters
    ----------
    package_dir : Path
        Folder of the package (its name is the top module's name).
    roots : tuple of str
        Dotted module names where execution starts.

    Returns
    -------
    list of Path
    """
    package_dir = Path(package_dir)
    roots = tuple(r.replace(PACKAGE, package_dir.name, 1) for r in roots)
    seen: set[Path] = set()
    todo = [f for r in roots for f in [_module_file(package_dir, p) for p in _parents(r)] if f]
    while todo:
        file = todo.pop()
        if file in seen:
            continue
        seen.add(file)
        tree = ast.parse(file.read_bytes(), filename=str(file))
        for dotted in _imported(package_dir, file, tree):
            target = _module_file(package_dir, dotted)
            if target is not None and target not in seen:
                todo.append(target)
    return sorted(seen)


def _parents(dotted: str) -> list[str]:
    parts = dotted.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


def files(package_dir: Path = PACKAGE_DIR) -> list[Path]:
    """Reachable modules plus the data files in their folders (not in sub-folders)."""
    modules = reachable(package_dir)
    data = {p for folder in {m.parent for m in modules} for p in folder.iterdir()
            if p.is_file() and p.suffix != ".py" and p.suffix not in _SKIP_SUFFIXES}
    return sorted(set(modules) | data)


def digest(package_dir: Path = PACKAGE_DIR) -> str:
    """Hex digest over the reachable source and data files (path relative to the package, and bytes)."""
    package_dir = Path(package_dir)
    h = hashlib.sha256()
    for path in files(package_dir):
        h.update(path.relative_to(package_dir).as_posix().encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return h.hexdigest()[:16]


@functools.lru_cache(maxsize=1)
def model_version() -> str:
    """Digest of the code the worker runs, for this installed package (see :func:`digest`)."""
    return digest(PACKAGE_DIR)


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
    from suspension import __version__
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
