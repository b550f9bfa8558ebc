"""Where files are: the shipped data inside the package, the user's folders beside the user.

One rule, applied when a folder is used (never at import, so the working folder
and the environment are those of the call):

- shipped templates (``suspensions``, ``scenarios``, ``tires``, ``curves``) and
  studies are package data under ``suspension/data/``, read through
  :mod:`importlib.resources`, so an installed copy (``pip install .``, not
  editable) works from any folder;
- studies: ``./studies`` first, then the shipped ones;
- results: ``--results``, else ``$SUSPENSION_RESULTS``, else ``./results``;
- baselines: ``--baselines``, else ``./baselines``.

Standard library (and the error family) only: every floor may ask where things are.
"""
from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

from suspension.core.errors import UsageError

#: The user's folders and the environment variable that may name each.
USER_FOLDERS = {"studies": None, "results": "SUSPENSION_RESULTS", "baselines": None}


def shipped(*parts: str) -> Path:
    """Folder (or file) of the package data, e.g. ``shipped("templates", "tires")``.

    Parameters
    ----------
    *parts : str
        Path below ``suspension/data/``: ``"studies"``, ``"templates", "suspensions"``.

    Returns
    -------
    pathlib.Path
        A real path: pip installs packages as files, never zipped, and the
        error messages name files with their lines.
    """
    path = resources.files("suspension").joinpath("data", *parts)
    if not isinstance(path, Path):
        raise RuntimeError(f"suspension's data is not on the file system ({path!r}); install it unzipped")
    return path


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
