"""Where files are: the shipped data inside the package, the user's folders beside the user.

One rule, applied when a folder is used (never at import, so the working folder
and the environment are those of the call):

- shipped templates (``suspensions``, ``scenarios``, ``tires``, ``curves``) and
  studies are the checkout's top-level ``templates/`` and ``studies/``. A
  non-editable install (``pip install .``) carries a copy of the files git
  tracks there as package data, ``suspension/data/`` (``setup.py`` copies
  them at build), so it works from any folder; a checkout or an editable
  install reads the folders themselves. Nobody's own ``./studies`` becomes
  package data: only the tracked files of this repository are copied;
- studies: ``./studies`` first, then the shipped ones;
- results: ``--results``, else ``$SUSPENSION_RESULTS``, else ``./results``;
- baselines: ``--baselines``, else ``./baselines``.

Standard library (and the error family) only: every floor may ask where things are.
"""
from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

from suspension.core.errors import ConfigError, UsageError
from suspension.core.fields import suggest

#: The user's folders and the environment variable that may name each.
USER_FOLDERS = {"studies": None, "results": "SUSPENSION_RESULTS", "baselines": None}


#: The folders of shipped data, at the top of a checkout and under ``suspension/data/`` when installed.
SHIPPED = ("studies", "templates")


def shipped(*parts: str) -> Path:
    """Folder (or file) of the shipped data, e.g. ``shipped("templates", "tires")``.

    Parameters
    ----------
    *parts : str
        Path below the data's root: ``"studies"``, ``"templates", "suspensions"``.

    Returns
    -------
    pathlib.Path
        In an installed copy below ``suspension/data/``, in a checkout (or an
        editable install) below the repository's top level. A real path: pip
        installs packages as files, never zipped, and the error messages name
        files with their lines.
    """
    return data_root().joinpath(*parts)


def data_root() -> Path:
    """The folder holding ``studies/`` and ``templates/``: the package's data, else the checkout's top."""
    installed = resources.files("suspension").joinpath("data")
    if not isinstance(installed, Path):
        raise RuntimeError(f"suspension's data is not on the file system ({installed!r}); install it unzipped")
    if installed.is_dir():
        return installed
    checkout = Path(__file__).resolve().parents[2]
    if all((checkout / kind).is_dir() for kind in SHIPPED) and (checkout / "setup.cfg").is_file():
        return checkout
    raise RuntimeError(f"suspension's shipped studies and templates are missing (neither {installed} nor a "
                       f"checkout's {checkout}/studies): reinstall the package")


def user_folder(kind: str, given: str | Path | None = None) -> Path:
    """The user's folder of a kind: the given one, else its environment variable, else ``./<kind>``.

    Parameters
    ----------
    kind : {"studies", "results", "baselines"}
        Which folder.
    given : str or Path, optional
        The command line's choice (``--results DIR``, ``--baselines DIR``); it wins.

    Returns
    -------
    pathlib.Path
        ``~`` expanded; relative paths stay relative to the working folder of the call.

    Raises
    ------
    UsageError
        The folder's path exists and is not a folder (``--results FILE``).
    """
    if kind not in USER_FOLDERS:
        raise ValueError(f"unknown folder kind {kind!r}; expected one of {', '.join(USER_FOLDERS)}")
    variable = USER_FOLDERS[kind]
    if given:
        folder = Path(given)
    elif variable and os.environ.get(variable):
        folder = Path(os.environ[variable])
    else:
        folder = Path(kind)
    # "~" once, here, for readers and writers alike (the shell leaves a quoted '~/res' alone).
    folder = Path(os.path.expanduser(str(folder)))
    try:
        bad = folder.exists() and not folder.is_dir()
    except OSError as err:  # a name too long for the file system
        raise UsageError(f"--{kind}: {str(folder)[:80]}: {err.strerror}") from None
    if bad:
        raise UsageError(f"--{kind}: {folder} exists and is not a folder")
    return folder


def study_folders() -> list[Path]:
    """Where a study name is looked up, in order: ``./studies``, then the shipped studies."""
    return [user_folder("studies"), shipped("studies")]


def shipped_names(category: str) -> list[str]:
    """Names of the shipped templates of a category (e.g. 'suspensions')."""
    folder = shipped("templates", category)
    return sorted(p.stem for p in folder.glob("*.yaml")) + sorted(p.stem for p in folder.glob("*.csv"))


def is_file(path: Path) -> bool:
    """``Path.is_file`` that is False, not an OSError, for names too long or otherwise unusable."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False


def find_template(name_or_path: str, category: str, *, near: str | Path | None = None, suffix: str = ".yaml") -> Path:
    """Path of a template given by name or path; ConfigError naming the choices."""
    given = Path(name_or_path)
    if given.suffix and is_file(given):
        return given
    candidates = [shipped("templates", category, f"{name_or_path}{suffix}")]
    if near is not None:
        candidates.append(Path(near).parent / f"{name_or_path}{suffix}")
    for path in candidates:
        if is_file(path):
            return path
    if given.suffix:
        raise ConfigError(f"{name_or_path}: no such file")
    names = shipped_names(category)
    hint = suggest(name_or_path, names)
    raise ConfigError(f"unknown {category[:-1]} template '{name_or_path}'{hint} (shipped: {', '.join(names)})")
