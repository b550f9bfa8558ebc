"""Files the user names (``--out``, ``--readme``, ``--table``, figures): one write path for all of them.

Every such file goes through :func:`write_file`: ``~`` expanded, then the rules
of :class:`suspension.core.safe_io.SafeDir` (a unique temporary published with
``os.replace``; only a regular file is ever replaced, never a symlink, device,
FIFO, socket or folder; no symlinked folder below the base), and never into a
study's store (a folder holding ``index.sqlite``) except below the
folders its other writers own (``report/``, ``rerun/``). Inside a store the
store folder itself is the base, so a symlinked ``results/NAME`` is refused
as ``run`` and ``gc`` refuse it.

Standard library, :mod:`suspension.core.errors` and :mod:`suspension.core.safe_io` only (lowest floor).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Iterator

import io
import os
import stat
import tempfile
from contextlib import contextmanager
from pathlib import Path

from suspension.core.errors import UsageError
from suspension.core.safe_io import SafeDir

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Files that mark a folder as a study's store (see suspension.study.store.store); not ``.lock``,
#: which other tools (pytest's temporary folders) use too.
STORE_MARKS = ("index.sqlite",)
#: Folders of a store that writers other than the store own; nothing else in a store takes a user's file.
WRITER_FOLDERS = ("report", "rerun")


def user_target(path: str | Path, what: str = "--out") -> tuple[SafeDir, str]:
    """The folder and relative name a user-named file is written through (see :func:`write_file`)."""
    text = str(path)
    if not text.strip():
        raise UsageError(f"{what}: empty path; give a file name")
    if text.endswith(("/", os.sep)):
        raise UsageError(f"{what} {text}: names a folder; give a file name")
    full = Path(os.path.abspath(os.path.expanduser(text)))
    store = _store_of(full)
    if store is None:
        return SafeDir(full.parent), full.name
    rel = full.relative_to(store).as_posix()
    if rel.split("/")[0] not in WRITER_FOLDERS or "/" not in rel:
        raise UsageError(f"{what} {text}: is inside the study store {store} (its files are the store's own); "
                         "write it elsewhere")
    return SafeDir(store), rel


def write_file(path: str | Path, data: bytes, what: str = "--out") -> Path:
    """Replace the user-named file ``path`` with ``data``, by the rules of :class:`SafeDir`.

    Parameters
    ----------
    path : str or Path
        The file (``~`` is expanded); its missing folders are created.
    data : bytes
        The whole new contents.
    what : str
        How messages name the path (``--out``, ``--table``).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    UsageError
        The path is empty, inside a study's store, a symlink or not a regular
        file (a device, FIFO, socket, folder), or below a symlinked folder.
    """
    folder, rel = user_target(path, what)
    try:
        folder.write_bytes(rel, data)
    except UsageError as err:
        raise UsageError(f"{what}: {err}") from None
    except OSError as err:
        raise UsageError(f"{what} {path}: cannot write ({err.strerror})") from None
    return folder.path(rel)


def write_figure(fig: Figure, path: str | Path, dpi: int, what: str = "figure") -> str:
    """Save a Matplotlib figure through :func:`write_file` (PNG unless the name says otherwise)."""
    buf = io.BytesIO()
    buf.name = str(path)  # what the figure is for, to whoever looks (tests record it); never opened
    fmt = Path(str(path)).suffix.lstrip(".").lower() or "png"
    fig.savefig(buf, format=fmt, dpi=dpi)
    return str(write_file(path, buf.getvalue(), what))


def _store_of(path: Path) -> Path | None:
    """The nearest folder above ``path`` that is a study's store (holds a :data:`STORE_MARKS` file)."""
    for folder in list(path.parents)[:64]:
        if any(os.path.lexists(folder / mark) for mark in STORE_MARKS):
            return folder
    return None


def check_target(path: str | Path, what: str = "--out") -> Path:
    """Refuse a user-named file before any work is done (the same rules as :func:`write_file`); its path."""
    folder, rel = user_target(path, what)
    target = folder.path(rel)
    try:
        with folder.dir_fd(rel.rpartition("/")[0], create=False):
            pass  # every folder on the way that exists is a real one (a symlink raises UsageError)
    except FileNotFoundError:
        return target
    try:
        st = os.lstat(target)
    except FileNotFoundError:
        return target
    except OSError as err:
        raise UsageError(f"{what} {path}: {err.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        kind = "a symlink" if stat.S_ISLNK(st.st_mode) else "a folder" if stat.S_ISDIR(st.st_mode) \
            else "not a regular file (a device, FIFO or socket)"
        raise UsageError(f"{what} {path}: is {kind}; only a regular file is ever replaced")
    return target


@contextmanager
def written(path: str | Path, what: str = "--out") -> Iterator[Path]:
    """A path in a fresh private folder, for a library that writes only to a path (Matplotlib's animations).

    When the block ends without error, the file's bytes go through :func:`write_file` to ``path``.
    """
    check_target(path, what)
    with tempfile.TemporaryDirectory(prefix="suspension-out-") as tmp:
        inner = Path(tmp) / Path(str(path)).name
        yield inner
        write_file(path, inner.read_bytes(), what)
