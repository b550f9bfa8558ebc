"""Writing files only inside a folder of our own: no symlink followed, no fixed temp name.

Every writer of the project (study store, nightly baselines, summaries,
reports) writes below a *base* folder it owns: ``results/NAME/``,
``baselines/NAME/``. The base itself may sit anywhere: the user's
``--results`` root and its parents may be symlinks (a results disk mounted
elsewhere). Below the base nothing is followed: every folder on the way is
opened with ``O_NOFOLLOW | O_DIRECTORY`` relative to its parent's descriptor,
so a planted symlink (``runs -> /elsewhere``) is refused instead of written
through, even if it appears between a check and the write. Files are written
to a temporary name created exclusively (``O_EXCL``, unique per process and
call) in the target's own folder and published with ``os.replace``, so a
reader sees the old file or the new one, never half of one, and a symlink
planted at a temporary name cannot redirect the write.

Only regular files are replaced: a symlink, device, FIFO, socket or folder at
the target is refused (as root, ``os.replace`` onto ``/dev/null`` would make it a
regular file). A temporary left by a process killed mid-write
(``.NAME.PID.HEX.tmp``, its PID dead) is removed by :meth:`SafeDir.clean_temps`,
which the store calls on every run and ``gc``.

Files the user names (``--out``) are written by :mod:`suspension.core.out_files`, through this module.

Only the standard library and :mod:`suspension.core.errors`: this module sits on the
lowest floor so that every layer can use it.
"""
from __future__ import annotations

from typing import BinaryIO, Iterator

import errno
import os
import re
import secrets
import stat
from contextlib import contextmanager
from pathlib import Path

from suspension.core.errors import UsageError

#: Names of studies (and so of their result and baseline folders).
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")
#: Longest name: well below every file system's 255-byte component limit, leaving room for suffixes.
MAX_NAME_CHARS = 120

#: Names folders of the project's own use: no study may be called so (results/nightly/ holds the summaries).
RESERVED_NAMES = frozenset({"nightly"})
#: The temporary names :meth:`SafeDir.open_write` makes: ``.NAME.PID.HEX.tmp``.
TEMP_PATTERN = re.compile(r"\..+\.(\d+)\.[0-9a-f]{12}\.tmp")

_DIR_FLAGS = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0)


def check_name(name: str, what: str = "study name") -> str:
    """``name`` if it can name a folder of its own; UsageError (exit 2) otherwise.

    Parameters
    ----------
    name : str
        A study name (a study file's stem).
    what : str
        How the message calls it.

    Returns
    -------
    str
        ``name`` unchanged.
    """
    if not isinstance(name, str) or not NAME_PATTERN.fullmatch(name) or len(name) > MAX_NAME_CHARS:
        shown = name if isinstance(name, str) and len(name) <= MAX_NAME_CHARS else f"{str(name)[:40]}..."
        raise UsageError(f"{what} {shown!r}: must match [A-Za-z0-9][A-Za-z0-9_.-]* "
                         f"(at most {MAX_NAME_CHARS} characters); rename the file")
    if name in RESERVED_NAMES:
        raise UsageError(f"{what} {name!r}: is the name of a folder suspension uses for itself "
                         f"(results/{name}/); rename the file")
    return name


class SafeDir:
    """A folder that writes and deletes only below itself, following no symlink.

    Parameters
    ----------
    base : path
        The folder owned by the caller (created if missing; its parents may be
        symlinks, it may not be one itself).
    """

    def __init__(self, base: str | Path):
        # "." and "x/.." have no usable name to open from their parent; the
        # lexical absolute form does, and follows no symlink to get it.
        self.base = Path(os.path.abspath(base))

    # --- descriptors ---------------------------------------------------------
    def _base_fd(self, create: bool) -> int:
        parent = self.base.parent
        if create:
            try:
                parent.mkdir(parents=True, exist_ok=True)
            except FileExistsError:
                raise UsageError(f"{parent}: is not a folder") from None
            except OSError as err:
                raise UsageError(f"{parent}: cannot create the results folder ({err.strerror})") from None
        try:
            pfd = os.open(parent, os.O_RDONLY | os.O_DIRECTORY)
        except NotADirectoryError:
            raise UsageError(f"{parent}: is not a folder") from None
        except FileNotFoundError:
            if not create:
                raise
            raise UsageError(f"{parent}: cannot open (it vanished)") from None
        except OSError as err:
            raise UsageError(f"{parent}: cannot open ({err.strerror})") from None
        try:
            return _open_child_dir(pfd, self.base.name, create, self.base)
        finally:
            os.close(pfd)

    @contextmanager
    def dir_fd(self, rel: str = "", create: bool = True) -> Iterator[int]:
        """Descriptor of folder ``rel`` below the base (``a/b``), every component unfollowed."""
        fd = self._base_fd(create)
        try:
            for part in _parts(rel):
                child = _open_child_dir(fd, part, create, self.base / rel)
                os.close(fd)
                fd = child
            yield fd
        finally:
            os.close(fd)

    def path(self, rel: str) -> Path:
        """``base/rel`` after checking it names something below the base (no ``..``, not absolute)."""
        _parts(rel)
        return self.base / rel

    # --- writing -------------------------------------------------------------
    @contextmanager
    def open_write(self, rel: str) -> Iterator[BinaryIO]:
        """A binary file object whose contents replace ``rel`` when the block ends without error."""
        folder, _, name = rel.rpartition("/")
        _parts(rel)
        with self.dir_fd(folder) as dfd:
            _refuse_special(dfd, name, self.base / rel)
            tmp = f".{name[:80]}.{os.getpid()}.{secrets.token_hex(6)}.tmp"
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0),
                         0o644, dir_fd=dfd)
            try:
                with os.fdopen(fd, "wb") as fh:
                    yield fh
                _refuse_special(dfd, name, self.base / rel)  # again: it may have appeared while we wrote
                os.replace(tmp, name, src_dir_fd=dfd, dst_dir_fd=dfd)
            except BaseException:
                try:
                    os.unlink(tmp, dir_fd=dfd)
                except OSError:
                    pass
                raise

    def write_bytes(self, rel: str, data: bytes) -> None:
        """Replace ``rel`` with ``data`` (see :meth:`open_write`)."""
        with self.open_write(rel) as fh:
            fh.write(data)

    def write_text(self, rel: str, text: str) -> None:
        self.write_bytes(rel, text.encode("utf-8"))

    # --- reading, listing, deleting -------------------------------------------
    def read_bytes(self, rel: str) -> bytes | None:
        """Contents of ``rel``, None when it is missing; a symlink is refused, never read through."""
        folder, _, name = rel.rpartition("/")
        _parts(rel)
        try:
            with self.dir_fd(folder, create=False) as dfd:
                fd = os.open(name, os.O_RDONLY | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0), dir_fd=dfd)
        except FileNotFoundError:
            return None
        except OSError as err:
            if err.errno == errno.ELOOP:
                raise UsageError(f"{self.base / rel}: is a symlink; refusing to read through it") from None
            raise
        with os.fdopen(fd, "rb") as fh:
            return fh.read()

    def listdir(self, rel: str) -> list[str]:
        """Names in folder ``rel`` (empty when it does not exist)."""
        try:
            with self.dir_fd(rel, create=False) as dfd:
                return os.listdir(dfd)
        except FileNotFoundError:
            return []

    def unlink(self, rel: str) -> int:
        """Delete file ``rel`` (a symlink itself, never its target); bytes freed, 0 if missing."""
        folder, _, name = rel.rpartition("/")
        _parts(rel)
        try:
            with self.dir_fd(folder, create=False) as dfd:
                try:
                    st = os.stat(name, dir_fd=dfd, follow_symlinks=False)
                except FileNotFoundError:
                    return 0
                if stat.S_ISDIR(st.st_mode):
                    raise UsageError(f"{self.base / rel}: is a folder; not deleting it")
                os.unlink(name, dir_fd=dfd)
                return st.st_size if stat.S_ISREG(st.st_mode) else 0
        except FileNotFoundError:
            return 0

    def move_aside(self, rel: str, into: str = "quarantine") -> str:
        """Move file ``rel`` into folder ``into`` under a unique name; the new relative path."""
        folder, _, name = rel.rpartition("/")
        _parts(rel)
        target = f"{(folder + '_') if folder else ''}{name}.{secrets.token_hex(4)}".replace("/", "_")
        with self.dir_fd(folder, create=False) as src, self.dir_fd(into) as dst:
            _refuse_symlink(src, name, self.base / rel, missing_ok=False, dir_ok=False)
            os.rename(name, target, src_dir_fd=src, dst_dir_fd=dst)
        return f"{into}/{target}"

    def stale_temps(self, rel: str = "") -> list[tuple[str, int]]:
        """Temporaries in folder ``rel`` left by a process that died mid-write: (name, bytes) each.

        A temporary is named with its writer's PID (:data:`TEMP_PATTERN`); one
        whose PID is no live process on this host is stale. A live PID keeps its
        file (it may be writing it, or be a reused PID: then it waits for a later clean).
        """
        out = []
        try:
            with self.dir_fd(rel, create=False) as dfd:
                for name in os.listdir(dfd):
                    match = TEMP_PATTERN.fullmatch(name)
                    if match is None or _alive(int(match.group(1))):
                        continue
                    try:
                        st = os.stat(name, dir_fd=dfd, follow_symlinks=False)
                    except FileNotFoundError:
                        continue
                    if not stat.S_ISDIR(st.st_mode):
                        out.append((name, st.st_size if stat.S_ISREG(st.st_mode) else 0))
        except FileNotFoundError:
            pass
        return out

    def clean_temps(self, rel: str = "") -> tuple[int, int]:
        """Remove :meth:`stale_temps` of folder ``rel``: (files, bytes)."""
        stale = self.stale_temps(rel)
        for name, _ in stale:
            self.unlink(f"{rel}/{name}" if rel else name)
        return len(stale), sum(size for _, size in stale)

    def check_plain(self, rel: str) -> None:
        """UsageError if ``rel`` exists as a symlink or folder (for files opened by other libraries)."""
        folder, _, name = rel.rpartition("/")
        with self.dir_fd(folder) as dfd:
            _refuse_symlink(dfd, name, self.base / rel, missing_ok=True, dir_ok=False)

    def open_lock(self, rel: str) -> int:
        """A descriptor of lock file ``rel``, created if missing, never through a symlink."""
        folder, _, name = rel.rpartition("/")
        with self.dir_fd(folder) as dfd:
            try:
                return os.open(name, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0),
                               0o644, dir_fd=dfd)
            except OSError as err:
                if err.errno == errno.ELOOP:
                    raise UsageError(f"{self.base / rel}: is a symlink; refusing to use it as the lock") from None
                raise


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True


def _refuse_special(dfd: int, name: str, shown: Path) -> None:
    """UsageError unless ``name`` is missing or a regular file (never replace a link, device, FIFO, folder)."""
    try:
        st = os.stat(name, dir_fd=dfd, follow_symlinks=False)
    except FileNotFoundError:
        return
    mode = st.st_mode
    if stat.S_ISREG(mode):
        return
    kind = ("a symlink" if stat.S_ISLNK(mode) else "a folder" if stat.S_ISDIR(mode)
            else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a FIFO" if stat.S_ISFIFO(mode)
            else "a socket" if stat.S_ISSOCK(mode) else "not a regular file")
    raise UsageError(f"{shown}: is {kind}; only a regular file is ever replaced (remove it, or write elsewhere)")


def _parts(rel: str) -> list[str]:
    parts = [p for p in rel.split("/") if p] if rel else []
    if rel.startswith("/") or any(p in (".", "..") for p in parts):
        raise ValueError(f"not a path below the folder: {rel!r}")
    return parts


def _open_child_dir(parent_fd: int, name: str, create: bool, shown: Path) -> int:
    if create:
        try:
            os.mkdir(name, 0o755, dir_fd=parent_fd)
        except FileExistsError:
            pass
        except OSError as err:
            raise UsageError(f"{shown}: cannot create folder ({err.strerror})") from None
    try:
        return os.open(name, _DIR_FLAGS, dir_fd=parent_fd)
    except OSError as err:
        if err.errno in (errno.ELOOP, errno.ENOTDIR):
            kind = "a symlink" if _is_link(parent_fd, name) else "not a folder"
            raise UsageError(f"{shown}: {name} is {kind}; the store writes only into real folders "
                             "of its own (remove it, or point --results elsewhere)") from None
        if err.errno == errno.ENOENT and not create:
            raise FileNotFoundError(err.errno, err.strerror, str(shown)) from None
        raise UsageError(f"{shown}: cannot open folder ({err.strerror})") from None


def _is_link(parent_fd: int, name: str) -> bool:
    try:
        return stat.S_ISLNK(os.stat(name, dir_fd=parent_fd, follow_symlinks=False).st_mode)
    except OSError:
        return False


def _refuse_symlink(dfd: int, name: str, shown: Path, missing_ok: bool, dir_ok: bool) -> None:
    try:
        st = os.stat(name, dir_fd=dfd, follow_symlinks=False)
    except FileNotFoundError:
        if missing_ok:
            return
        raise
    if stat.S_ISLNK(st.st_mode):
        raise UsageError(f"{shown}: is a symlink; the store never writes through one (remove it)")
    if stat.S_ISDIR(st.st_mode) and not dir_ok:
        raise UsageError(f"{shown}: is a folder where a file belongs (remove it)")
