"""Where study files are found: by path, or by name in ``./studies`` and then the shipped studies."""
from __future__ import annotations

from pathlib import Path

from suspension.core import folders
from suspension.core.errors import UsageError
from suspension.core.fields import suggest
from suspension.config.templates import is_file


def study_files() -> dict[str, Path]:
    """``{name: file}`` of every study, sorted; ``./studies`` shadows a shipped study of the same name."""
    files: dict[str, Path] = {}
    for folder in reversed(folders.study_folders()):  # the first folder is applied last and wins
        if folder.is_dir():
            files.update({p.stem: p for p in sorted(folder.glob("*.yaml"))})
    return dict(sorted(files.items()))


def find_study(name_or_path: str) -> Path:
    """A study file by path, or by name: ``./studies`` first, then the shipped studies."""
    given = Path(name_or_path)
    if is_file(given):
        return given
    search = folders.study_folders()
    for folder in search:
        path = folder / f"{name_or_path}.yaml"
        if is_file(path):
            return path
    if len(name_or_path) > 200:
        raise UsageError(f"{name_or_path[:40]}...: no such study file or study name (name of "
                         f"{len(name_or_path)} characters)")
    names = sorted({p.stem for d in search if d.is_dir() for p in d.glob("*.yaml")})
    hint = suggest(name_or_path, names)
    raise UsageError(f"{name_or_path}: no such study file or study name{hint} (studies: {', '.join(names)})")
