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

Standard library only: every floor may ask where things are.
"""
from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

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
        Relative paths stay relative to the working folder of the call.
    """
    if kind not in USER_FOLDERS:
        raise ValueError(f"unknown folder kind {kind!r}; expected one of {', '.join(USER_FOLDERS)}")
    if given:
        return Path(given)
    variable = USER_FOLDERS[kind]
    if variable and os.environ.get(variable):
        return Path(os.environ[variable])
    return Path(kind)


def study_folders() -> list[Path]:
    """Where a study name is looked up, in order: ``./studies``, then the shipped studies."""
    return [user_folder("studies"), shipped("studies")]
