"""The model version covers exactly the code the worker runs (static import graph)."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from suspension.study.store import code_version


@pytest.fixture(scope="module")
def package_copy(tmp_path_factory) -> Path:
    dest = tmp_path_factory.mktemp("pkg") / code_version.PACKAGE
    shutil.copytree(code_version.PACKAGE_DIR, dest, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return dest


def _edited(path: Path, pkg: Path) -> str:
    original = path.read_bytes()
    try:
        path.write_bytes(original + b"\n# an edit\n")
        return code_version.digest(pkg)
    finally:
        path.write_bytes(original)


def test_copy_has_the_installed_version(package_copy):
    assert code_version.digest(package_copy) == code_version.model_version()


#: make test edits every 4th module (and the ones named below); make test-slow edits all of them,
#: each edit costing a digest of the whole package (~0.1 s).
SAMPLE = [pytest.param(4, id="every-4th"), pytest.param(1, id="all", marks=pytest.mark.slow)]


def _sample(paths, every: int, keep: tuple[str, ...], pkg: Path) -> list[Path]:
    paths = sorted(paths)
    return [p for i, p in enumerate(paths) if i % every == 0 or p.relative_to(pkg).as_posix() in keep]


@pytest.mark.parametrize("every", SAMPLE)
def test_every_reachable_module_changes_the_version(package_copy, every):
    before = code_version.digest(package_copy)
    reached = code_version.reachable(package_copy)
    rel = {p.relative_to(package_copy).as_posix() for p in reached}
    # The stale-cache defect: the shock's hinge law came from a module outside the old folder list
    # (config/curves.py then; kinetostatics/shock_force.py and road.py now, found by the graph alone).
    assert "multibody/simulate.py" in rel and "study/worker.py" in rel and "metrics.py" in rel
    assert "kinetostatics/shock_force.py" in rel and "road.py" in rel
    named = ("multibody/simulate.py", "study/worker.py", "metrics.py", "kinetostatics/shock_force.py", "road.py")
    for path in _sample(reached, every, named, package_copy):
        assert _edited(path, package_copy) != before, path
    assert code_version.digest(package_copy) == before


@pytest.mark.parametrize("every", SAMPLE)
def test_commands_and_analysis_do_not_change_the_version(package_copy, every):
    before = code_version.digest(package_copy)
    rel = {p.relative_to(package_copy).as_posix() for p in code_version.files(package_copy)}
    assert not any(r.startswith(("commands/", "analysis/", "nightly/")) or r == "cli.py" for r in rel)
    others = [*package_copy.joinpath("commands").glob("*.py"), *package_copy.joinpath("analysis").glob("*.py"),
              package_copy / "cli.py"]
    assert len(others) > 5
    for path in _sample(others, every, ("cli.py",), package_copy):
        assert _edited(path, package_copy) == before, path


def test_function_local_imports_and_data_files_count(tmp_path):
    pkg = tmp_path / code_version.PACKAGE
    for folder in ("study", "multibody", "extra"):
        (pkg / folder).mkdir(parents=True)
        (pkg / folder / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text("def __getattr__(n):\n    from .unused import x\n")
    (pkg / "unused.py").write_text("x = 1\n")
    (pkg / "study" / "worker.py").write_text("def run():\n    from ..extra import law\n    return law\n")
    (pkg / "multibody" / "simulate.py").write_text("import math\n")
    (pkg / "extra" / "law.py").write_text("K = 1\n")
    rel = {p.relative_to(pkg).as_posix() for p in code_version.reachable(pkg)}
    assert "extra/law.py" in rel and "extra/__init__.py" in rel
    assert "unused.py" not in rel  # the facade's lazy import serves the API, not the worker
    before = code_version.digest(pkg)
    (pkg / "extra" / "table.csv").write_text("1,2\n")
    assert code_version.digest(pkg) != before
