"""What is wrong in a study's store, and the one fix for each: ``gc --check`` lists, ``run`` heals.

Each problem is a line naming the file and what is wrong, and a fix whose
outcome the line states:

- an index SQLite cannot open, or opens but fails ``PRAGMA quick_check``, has
  or has a ``runs`` table of another schema: the index (and its WAL side files) is moved to ``quarantine/``, every run
  runs again (its records cannot be trusted one by one);
- a record or a curve that does not parse: exported to ``quarantine/`` and
  deleted, its run runs again (or its curve is computed again);
- a meta value the store cannot parse: forgotten with the fingerprints, so the
  plan and the tables are made again (no run repeats);
- a run that refers to a curve no longer stored: the reference is dropped, the
  curve is computed again by the next run's first pass;
- a time-series or spectra part that does not read as Parquet: moved aside;
- a derived table (``runs.parquet``, ``curves.parquet``, ``timeseries.parquet``,
  ``spectra.parquet``) that is truncated, not a regular file, or a symlink: removed
  (the link itself, never its target) and rebuilt from the index;
- a temporary a writer killed mid-write left behind (its PID dead): removed;
- finished runs a driver kept in ``pending/`` while the index was locked: committed.

A lock held by another process is not damage: :class:`.index.IndexLocked`
propagates (exit 2), nothing is moved.
"""
from __future__ import annotations

import functools
import json
import os
import sqlite3
import stat
from typing import Any, Callable

from suspension.study.store import index as run_index

QUARANTINE = "quarantine"
#: Tables the store rebuilds from the index and its parts (never the only copy of anything).
DERIVED = ("runs.parquet", "curves.parquet", "timeseries.parquet", "spectra.parquet")
MOVED = "moved to quarantine/, will run again"
REBUILT = "removed, rebuilt from the index"
REFETCHED = "dropped, the curve is computed again"


def problems(store: Any, specs: bool, parts: tuple) -> list[tuple[str, Callable[[], object], str]]:
    """(line, fix, outcome) per problem in ``store``; ``specs``: also decode every stored spec (slow)."""
    out: list[tuple[str, Callable[[], object], str]] = []
    if store.index_path.is_file() and store._index is None:
        why = _index_damage(store)
        if why is not None:
            why = " ".join(why.split())  # SQLite's reports span lines: one line per problem
            out.append((f"{store.index_path}: unreadable run index ({why[:100]})",
                        functools.partial(_move_index, store), MOVED))
            return out + _derived(store) + _temps(store) + _pending(store)
    if store.index_path.is_file():
        idx = store.index
        for run_id in idx.unparsable(specs):
            out.append((f"{store.index_path}: run {run_id}: unreadable record",
                        functools.partial(store._quarantine_row, run_id), MOVED))
        for digest in idx.bad_curves():
            out.append((f"{store.index_path}: curves {digest[:12]}: unreadable",
                        functools.partial(idx.delete_curves, [digest]), MOVED))
        junk = bad_meta(idx)
        if junk:
            out.append((f"{store.index_path}: meta {', '.join(junk)}: unreadable value",
                        functools.partial(idx.reset_meta, junk), "reset, the plan and tables are rebuilt"))
        lost = lost_curves(idx)
        if lost:
            out.append((f"{store.index_path}: {len(lost)} stored curve(s) referred to by runs are missing",
                        functools.partial(idx.forget_curve_refs, lost), REFETCHED))
    out += _parts(store, parts)
    return out + _derived(store) + _temps(store) + _pending(store)


def _temps(store) -> list:
    stale = [(folder, name, size) for folder in _temp_folders() for name, size in store.dir.stale_temps(folder)]
    if not stale:
        return []
    kb = sum(size for *_, size in stale) / 1024
    return [(f"{store.root}: {len(stale)} temporary file(s) ({kb:.0f} kB) left by a process that died",
             functools.partial(clean_temps, store), "removed")]


def _temp_folders() -> tuple[str, ...]:
    """Folders of a store where writers publish through temporaries (:meth:`.safe_io.SafeDir.open_write`)."""
    from suspension.study.store import pending
    from suspension.study.store.files import SPECTRA_DIR, TS_DIR

    return ("", TS_DIR, SPECTRA_DIR, QUARANTINE, pending.FOLDER, "report")


def clean_temps(store: Any) -> list[str]:
    """Remove the temporaries a writer killed mid-write left in ``store`` (their PID dead); one line if any."""
    files = freed = 0
    for folder in _temp_folders():
        n, size = store.dir.clean_temps(folder)
        files, freed = files + n, freed + size
    return [f"{store.root}: {files} temporary file(s) ({freed / 1024:.0f} kB) left by a process that died "
            "-> removed"] if files else []


def _pending(store) -> list:
    from suspension.study.store import pending

    files = [n for n in store.dir.listdir(pending.FOLDER) if n.endswith(".json") and not n.startswith(".")]
    if not files:
        return []
    return [(f"{store.root / pending.FOLDER}: {len(files)} file(s) of finished runs kept while the index was locked",
             store.take_pending, "stored")]


def _index_damage(store) -> str | None:
    for name in (run_index.FILE, *run_index.SIDE_FILES):
        store.dir.check_plain(name)  # sqlite would follow a planted symlink
    try:
        idx = run_index.RunIndex(store.index_path)
    except run_index.CorruptIndex as err:
        return str(err)
    try:
        return index_damage(idx)
    finally:
        idx.close()


def index_damage(idx: run_index.RunIndex) -> str | None:
    """What is wrong with an index SQLite opens, in a few words; None when it is whole.

    ``PRAGMA quick_check`` (pages and indexes, ~O(size), no table scans of the
    rows' JSON) and the ``runs`` table's columns. Raises :class:`.index.IndexLocked`
    while another process holds it.
    """
    try:
        verdict = [r[0] for r in idx.db.execute("PRAGMA quick_check(5)")]
        if verdict != ["ok"]:
            return "; ".join(verdict)[:120]
        columns = tuple(r[1] for r in idx.db.execute("PRAGMA table_info(runs)"))
        if columns != run_index.RUN_COLUMNS:
            return f"the runs table has other columns ({', '.join(columns)[:80]})"
        idx.db.execute("SELECT count(*), max(length(spec)) FROM runs").fetchone()
    except sqlite3.DatabaseError as err:
        if run_index.is_lock_error(err):
            raise run_index.IndexLocked(run_index.locked_message(idx.path, run_index.LOCK_WAIT_S)) from None
        return str(err)[:120]
    return None


def _move_index(store) -> None:
    store.close()
    for name in (run_index.FILE, *run_index.SIDE_FILES):
        if (store.root / name).is_file():
            store.dir.move_aside(name, QUARANTINE)


def _parts(store, parts: tuple) -> list:
    import pyarrow.parquet as pq

    out = []
    for folder, what in parts:
        for run_id in sorted(store.part_ids(folder)):
            rel = f"{folder}/{run_id}.parquet"
            if os.path.islink(store.dir.path(rel)):  # never read through: the link itself goes
                out.append((f"{store.root / rel}: {what} part is a symlink",
                            functools.partial(store.dir.unlink, rel), "removed (never followed), will run again"))
                continue
            try:
                if not stat.S_ISREG(os.lstat(store.dir.path(rel)).st_mode):
                    raise OSError("not a regular file")
                pq.read_metadata(store.dir.path(rel))
            except Exception as err:  # noqa: BLE001 -- any reason a part cannot be read
                out.append((f"{store.root / rel}: unreadable {what} ({type(err).__name__})",
                            functools.partial(store.dir.move_aside, rel, QUARANTINE), MOVED))
    return out


def _derived(store) -> list:
    import pyarrow.parquet as pq

    out = []
    for name in DERIVED:
        path = store.root / name
        try:
            st = os.lstat(path)
        except FileNotFoundError:
            continue
        if stat.S_ISLNK(st.st_mode) or not stat.S_ISREG(st.st_mode):
            kind = "a symlink" if stat.S_ISLNK(st.st_mode) else "not a regular file"
            if stat.S_ISDIR(st.st_mode):
                continue  # a folder is refused by the writer with its own line; never deleted here
            out.append((f"{path}: is {kind}", functools.partial(store.dir.unlink, name), REBUILT))
            continue
        try:
            pq.read_metadata(path)
        except Exception as err:  # noqa: BLE001 -- any reason the table cannot be read
            out.append((f"{path}: unreadable table ({type(err).__name__})",
                        functools.partial(store.dir.unlink, name), REBUILT))
    return out


def bad_meta(idx: run_index.RunIndex) -> list[str]:
    """meta keys whose value the store cannot parse (junk written by hand or by a bad disk)."""
    bad = []
    for key, value in idx.db.execute("SELECT key, value FROM meta"):
        try:
            if key in run_index.INTEGER_META:
                int(value)
            elif key in run_index.JSON_META:
                json.loads(value)
        except (TypeError, ValueError):
            bad.append(key)
    return sorted(bad)


def lost_curves(idx: run_index.RunIndex) -> list[str]:
    """Digests runs refer to whose curve text is not stored (a deleted ``curve_texts`` row)."""
    return sorted({d for (d,) in idx.db.execute(
        "SELECT r.digest FROM run_curves r LEFT JOIN curve_texts c ON c.digest = r.digest WHERE c.digest IS NULL")})
