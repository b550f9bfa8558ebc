"""A lock on the run index is not damage: telling the two apart, and who holds it.

SQLite reports another process's lock as ``database is locked`` / ``busy``
(SQLITE_BUSY, SQLITE_LOCKED), a ``DatabaseError`` like real damage; the
store waits for it (:data:`.index.LOCK_WAIT_S`), then refuses with exit 2,
never quarantines.
"""
from __future__ import annotations

import os
import sqlite3

from suspension.core.errors import UsageError


class IndexLocked(UsageError):
    """Another process holds a lock on the index: not damage, never quarantined (exit 2)."""


def is_lock_error(err: BaseException) -> bool:
    """Whether an SQLite error is "database is locked" / "busy": another holder, not damage."""
    if not isinstance(err, sqlite3.OperationalError):
        return False
    code = getattr(err, "sqlite_errorcode", None)
    if code is not None:
        return code & 0xFF in (5, 6)  # SQLITE_BUSY, SQLITE_LOCKED (and their extended codes)
    text = str(err).lower()
    return "locked" in text or "busy" in text


def lock_holders(path: str | os.PathLike) -> list[str]:
    """Other processes with the index (or its WAL side files) open, as ``pid N (command)``; [] if unknown.

    Read from ``/proc/*/fd`` (Linux); a process of another user is not visible
    without privileges, so an empty list means "unknown", not "none".
    """
    target = os.path.realpath(str(path))
    names = {target, target + "-wal", target + "-shm", target + "-journal"}
    found = []
    try:
        pids = [p for p in os.listdir("/proc") if p.isdigit() and int(p) != os.getpid()]
    except OSError:
        return []
    for pid in pids:
        try:
            fds = os.listdir(f"/proc/{pid}/fd")
            if not any(os.readlink(f"/proc/{pid}/fd/{fd}") in names for fd in fds):
                continue
            with open(f"/proc/{pid}/cmdline", "rb") as fh:
                cmd = " ".join(fh.read(200).replace(b"\0", b" ").decode("utf-8", "replace").split())
        except OSError:
            continue
        found.append(f"pid {pid}" + (f" ({cmd[:80]})" if cmd else ""))
        if len(found) >= 3:
            break
    return found


def locked_message(path: str | os.PathLike, waited_s: float, what: str = "nothing was changed") -> str:
    """The one line a refused open or commit prints: which file, who holds it (if known), how long we waited."""
    holders = lock_holders(path)
    who = f"held by {', '.join(holders)}" if holders else "held by another process"
    return (f"{path}: the run index is locked ({who}); waited {waited_s:g} s, {what}. "
            "This is not damage: run again when that process is done")
