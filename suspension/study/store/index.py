"""The run index of one study: ``results/NAME/index.sqlite`` (SQLite, WAL mode).

One row per finished run (its record and its spec); kinetostatic curves once
per distinct curve, referenced by each run that has it (a speed sweep of one
geometry stores one curve, not one per run). Why SQLite rather than a JSON fragment per run
(the earlier store; ``bench/scale.py`` measures both at 20 000 records): writing a
fragment (mkstemp, write, rename) costs more per run than an SQLite insert (and a
batched insert far less), re-reading every fragment several times more than reading
the index back, and the index is one file instead of 10^6 in one folder. Size: ~2.2 kB per record of the
``scale`` bench (its wheel columns ~0.5 kB, its scenario ~0.5 kB, the rest of
its spec ~0.3 kB, metrics; pages are not full), down from ~4.2 kB when every
record held its whole spec compressed (~1.5 kB), which made a record
slightly more than half a 4 kB page.

Durability: WAL with ``synchronous=NORMAL`` makes a committed transaction
survive the death of the process (kill -9), though not a power loss. The
runner commits a batch before it counts the batch's runs in its progress, so
every counted run is in the store after a kill.

The spec of each run is kept for ``rerun`` (.spec_codec: the entries a sweep
shares, such as the suspension's params, once in ``spec_parts``); tables are
never built from it.
"""
from __future__ import annotations

import functools
import json
import math
import os
import sqlite3
import zlib
from typing import TYPE_CHECKING, Iterable, Sequence

from suspension.core.errors import UsageError
from suspension.study.store import codec as spec_codec
from suspension.study.store.index_lock import IndexLocked, is_lock_error, locked_message  # noqa: F401 -- a lock is not damage

if TYPE_CHECKING:
    import pandas as pd

FILE = "index.sqlite"
#: ``rejected``: an optimisation trial that breaks a cheap constraint (see .optimize.loop).
STATUSES = ("ok", "failed", "infeasible", "timeout", "rejected")
#: SQLite's own side files in WAL mode; checked like the index itself (no symlinks).
SIDE_FILES = (FILE + "-wal", FILE + "-shm", FILE + "-journal")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    run_id TEXT PRIMARY KEY, status TEXT NOT NULL, error TEXT NOT NULL, wall_s REAL,
    timeout_s REAL, metrics TEXT NOT NULL, static TEXT NOT NULL, host TEXT, pid INTEGER, spec BLOB,
    wheel TEXT NOT NULL DEFAULT '{}'
);
CREATE TABLE IF NOT EXISTS curve_texts (digest TEXT PRIMARY KEY, curve TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS run_curves (run_id TEXT PRIMARY KEY, digest TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS metric_names (name TEXT PRIMARY KEY);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS spec_parts (digest TEXT PRIMARY KEY, text TEXT NOT NULL);
"""


#: How long (s) opening the index, and the run's last commit, wait for another process's lock.
LOCK_WAIT_S = 30.0
#: How long a commit in the middle of a run waits before keeping its records for the next try.
COMMIT_WAIT_S = 1.0
#: The ``runs`` table's columns, in order: any other schema is damage (see .damage).
RUN_COLUMNS = ("run_id", "status", "error", "wall_s", "timeout_s", "metrics", "static", "host", "pid", "spec",
               "wheel")
#: meta keys the store parses: a whole number, JSON texts (the others are fingerprints, compared as text).
INTEGER_META = ("generation",)
JSON_META = ("plan_inputs", "plan_factors")


class CorruptIndex(Exception):
    """The index file cannot be read as an SQLite database."""


_dumps = spec_codec.dumps


def _finite(metrics: dict) -> dict:
    """Metrics as JSON that SQLite parses: non-finite floats as their text ("nan", "inf")."""
    out = {}
    for k, v in metrics.items():
        try:
            x = float(v)
        except (TypeError, ValueError):
            x = math.nan
        out[str(k)] = x if math.isfinite(x) else str(x)
    return out


_json_default = spec_codec.json_default


def _writes(method):
    """A write that found the index locked past its wait raises :class:`IndexLocked` (exit 2), never a traceback."""
    @functools.wraps(method)
    def locked_is_refused(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        except sqlite3.OperationalError as err:
            if not is_lock_error(err):
                raise
            raise IndexLocked(locked_message(self.path, self.waits_s)) from err
    return locked_is_refused


class RunIndex:
    """Open (creating) the index at ``path``; the caller has checked it is a plain file."""

    def __init__(self, path, wait_s: float | None = None):
        wait_s = LOCK_WAIT_S if wait_s is None else wait_s
        self.path = path
        self._part_texts: dict[str, str] = {}  # parts are content-addressed: a remembered text never goes stale
        self.waits_s = wait_s
        db: sqlite3.Connection | None = None
        try:
            db = sqlite3.connect(str(path), isolation_level=None, timeout=wait_s)
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=NORMAL")
            db.executescript(_SCHEMA)
            db.execute("SELECT count(*) FROM runs").fetchone()
            self.inode = os.stat(str(path)).st_ino  # to tell when the file is deleted under the open index
            self.db: sqlite3.Connection = db
        except sqlite3.DatabaseError as err:
            try:
                if db is not None:
                    db.close()
            except Exception:  # noqa: BLE001 -- closing a broken handle
                pass
            if is_lock_error(err):
                raise IndexLocked(locked_message(path, wait_s)) from None
            if getattr(err, "sqlite_errorcode", 0) & 0xFF in (8, 14) or "readonly" in str(err):  # READONLY, CANTOPEN
                raise UsageError(f"{path}: cannot open the run index ({err}); is the results folder "
                                 "read-only? Nothing was changed") from None
            raise CorruptIndex(str(err)) from None

    def vanished(self) -> bool:
        """Whether the index file was deleted or replaced since it was opened (commits then go nowhere)."""
        try:
            return os.stat(str(self.path)).st_ino != self.inode
        except FileNotFoundError:
            return True

    def wait(self, seconds: float) -> None:
        """How long the next statements wait for another process's lock."""
        self.db.execute(f"PRAGMA busy_timeout = {int(seconds * 1000)}")
        self.waits_s = seconds

    def close(self) -> None:
        self.db.close()

    # --- runs --------------------------------------------------------------
    @_writes
    def put_many(self, items: list, curves: Sequence[tuple[str, str, str]] = (), parts: dict | None = None) -> None:
        """Store ``(record, spec[, blob])``, ``(run_id, digest, text)`` curves and spec parts in one transaction.

        ``blob``: the spec's stored form (``spec_codec.split``), when the caller has it
        already; its parts are then in ``parts`` ({digest: text}) or stored before.
        """
        rows: list = []
        names: set[str] = set()
        parts = dict(parts or {})
        for record, spec, *given in items:
            metrics = record.get("metrics") or {}
            names.update(metrics)
            blob = given[0] if given and given[0] is not None else None
            if blob is None and spec is not None:
                blob, own = spec_codec.split(spec)
                parts.update(own)
            rows.append((record["run_id"], record["status"], record.get("error") or "",
                         float(record.get("wall_s") or 0.0), record.get("timeout_s"), _dumps(_finite(metrics)),
                         _dumps(record.get("static") or {}), record.get("host"), record.get("pid"), blob,
                         _dumps(_finite(record.get("wheel") or {}))))
        with self.db:
            self.db.execute("BEGIN")
            self.db.executemany("INSERT OR REPLACE INTO runs VALUES (?,?,?,?,?,?,?,?,?,?,?)", rows)
            self.db.executemany("INSERT OR IGNORE INTO metric_names VALUES (?)", [(n,) for n in names])
            self.db.executemany("INSERT OR IGNORE INTO curve_texts VALUES (?, ?)", {(d, t) for _, d, t in curves})
            self.db.executemany("INSERT OR REPLACE INTO run_curves VALUES (?, ?)", [(r, d) for r, d, _ in curves])
            self.db.executemany("INSERT OR IGNORE INTO spec_parts VALUES (?, ?)", parts.items())
            self._bump()

    def part_text(self, digest: str) -> str:
        """The text of one stored spec part (KeyError if it is not stored)."""
        text = self._part_texts.get(digest)
        if text is None:
            row = self.db.execute("SELECT text FROM spec_parts WHERE digest = ?", (digest,)).fetchone()
            if row is None:
                raise KeyError(digest)
            if len(self._part_texts) > 256:  # bounded: an optimisation has new params in every run
                self._part_texts.clear()
            text = self._part_texts[digest] = row[0]
        return text

    def spec_of(self, blob: bytes) -> dict:
        """A stored spec as the planned dict (KeyError if a part is lost, ValueError if unreadable)."""
        return spec_codec.decode(spec_codec.wire(blob, self.part_text))

    @_writes
    def delete_orphan_parts(self) -> None:
        """Forget spec parts no stored run refers to (after :meth:`delete`)."""
        used: set[str] = set()
        for (blob,) in self.db.execute("SELECT spec FROM runs WHERE spec IS NOT NULL"):
            try:
                used.update(spec_codec.part_digests(blob).values())
            except ValueError:
                pass  # an unreadable record keeps nothing; check and heal report it
        stored = {d for (d,) in self.db.execute("SELECT digest FROM spec_parts")}
        with self.db:
            self.db.execute("BEGIN")
            self.db.executemany("DELETE FROM spec_parts WHERE digest = ?", [(d,) for d in stored - used])

    def ids(self) -> set[str]:
        return {r for (r,) in self.db.execute("SELECT run_id FROM runs")}

    def statuses(self) -> dict[str, tuple[str, float | None]]:
        """``{run_id: (status, timeout_s)}`` of every stored run."""
        return {r: (s, t) for r, s, t in self.db.execute("SELECT run_id, status, timeout_s FROM runs")}

    def get(self, run_id: str) -> dict | None:
        row = self.raw_row(run_id)
        if row is None:
            return None
        rec = dict(row)
        rec["metrics"] = {k: float(v) for k, v in json.loads(rec["metrics"]).items()}
        rec["static"] = json.loads(rec["static"])
        rec["wheel"] = {k: float(v) for k, v in json.loads(rec["wheel"]).items()}
        rec["spec"] = self.spec_of(rec["spec"]) if rec["spec"] is not None else None
        return rec

    def raw_row(self, run_id: str) -> dict | None:
        """The stored columns of one run, as they are (spec still compressed)."""
        cur = self.db.execute("SELECT * FROM runs WHERE run_id = ?", (run_id,))
        row = cur.fetchone()
        return dict(zip([d[0] for d in cur.description], row)) if row is not None else None

    @_writes
    def delete(self, run_ids: Iterable[str]) -> None:
        """Forget runs (and which curves they had); a curve no run refers to any more goes too."""
        ids = [(i,) for i in run_ids]
        with self.db:
            self.db.execute("BEGIN")
            self.db.executemany("DELETE FROM runs WHERE run_id = ?", ids)
            self.db.executemany("DELETE FROM run_curves WHERE run_id = ?", ids)
            self.db.execute("DELETE FROM curve_texts WHERE digest NOT IN (SELECT digest FROM run_curves)")
            self._bump()

    def metric_names(self) -> list[str]:
        return sorted(n for (n,) in self.db.execute("SELECT name FROM metric_names"))

    def records_frame(self, metrics: list[str], wheel: Sequence[str] = ()) -> pd.DataFrame:
        """Every stored run as a DataFrame: run_id, status, error, wall_s, ``metrics`` and ``wheel``.

        ``wheel`` columns come from the record's ``wheel`` entry (.wheel_columns).

        The metric values are taken out of the JSON by SQLite itself
        (``json_extract``, in C), so a million records load in seconds.
        Non-finite values are stored as the strings ``"nan"``, ``"inf"``,
        ``"-inf"`` (JSON has no such numbers) and read back as floats.
        """
        import pandas as pd

        cols = ", ".join([f"json_extract(CASE WHEN json_valid(metrics) THEN metrics END, ?)" for _ in metrics]
                         + [f"json_extract(CASE WHEN json_valid(wheel) THEN wheel END, ?)" for _ in wheel])
        sql = f"SELECT run_id, status, error, wall_s{', ' + cols if cols else ''} FROM runs"
        paths = [f'$."{m}"' for m in (*metrics, *wheel)]
        cur = self.db.execute(sql, paths)
        frame = pd.DataFrame.from_records(cur, columns=["run_id", "status", "error", "wall_s", *metrics, *wheel])
        for m in (*metrics, *wheel):
            frame[m] = pd.to_numeric(frame[m], errors="coerce").astype(float)
        return frame

    def unparsable(self, specs: bool = True) -> list[str]:
        """run_ids whose stored record is not whole (metrics, static or wheel not a JSON object, bad status).

        SQLite screens every row in C (``json_valid``, cheap enough that every
        ``run`` can afford it) and Python decides on the few it
        flags (SQLite's JSON has no NaN, which ``static`` may hold).
        ``specs`` also decompresses and parses every stored spec in Python
        (Python's cost per row), which only ``rerun`` reads: ``gc --check`` does, ``run`` not.
        """
        objects = " AND ".join(f"CASE WHEN json_valid({c}) THEN json_type({c}) END IS 'object'"
                               for c in ("metrics", "static", "wheel"))
        marks = ",".join("?" * len(STATUSES))
        sql = "SELECT run_id, status, metrics, static, spec, wheel FROM runs"
        rows = self.db.execute(sql if specs else f"{sql} WHERE NOT (status IN ({marks}) AND {objects})",
                               () if specs else STATUSES)
        bad = []
        for run_id, status, metrics, static, spec, wheel in rows:
            try:
                ok = status in STATUSES and all(isinstance(json.loads(t), dict) for t in (metrics, static, wheel))
                if ok and specs and spec is not None:
                    self.spec_of(spec)
            except (ValueError, TypeError, KeyError, zlib.error):
                ok = False
            if not ok:
                bad.append(run_id)
        return bad

    # --- curves -------------------------------------------------------------
    def run_curve(self, run_id: str) -> dict | None:
        row = self.db.execute("SELECT c.curve FROM run_curves r JOIN curve_texts c ON c.digest = r.digest "
                              "WHERE r.run_id = ?", (run_id,)).fetchone()
        return json.loads(row[0]) if row else None

    def curve_run_ids(self) -> set[str]:
        return {r for (r,) in self.db.execute("SELECT run_id FROM run_curves")}

    def curve_digests(self) -> dict[str, str]:
        """``{run_id: digest}`` of every run with curves."""
        return dict(self.db.execute("SELECT run_id, digest FROM run_curves"))

    def curve_text(self, digest: str) -> dict | None:
        row = self.db.execute("SELECT curve FROM curve_texts WHERE digest = ?", (digest,)).fetchone()
        return json.loads(row[0]) if row else None

    def bad_curves(self) -> list[str]:
        """Digests of stored curves that are not whole (lists of finite numbers with ``wt_mm``)."""
        bad = []
        for digest, text in self.db.execute("SELECT digest, curve FROM curve_texts"):
            try:
                curve = json.loads(text)
                ok = isinstance(curve, dict) and "wt_mm" in curve and all(
                    isinstance(v, list) and all(isinstance(x, (int, float)) and math.isfinite(x) for x in v)
                    for v in curve.values())
            except ValueError:
                ok = False
            if not ok:
                bad.append(digest)
        return bad

    @_writes
    def forget_curve_refs(self, digests: Iterable[str]) -> None:
        """Drop the runs' references to curves that are not stored: the runner computes them again."""
        with self.db:
            self.db.execute("BEGIN")
            self.db.executemany("DELETE FROM run_curves WHERE digest = ?", [(d,) for d in digests])
            self._bump()

    @_writes
    def delete_curves(self, digests: Iterable[str]) -> None:
        """Forget curves; the runs that had them get them computed again (the runner's first pass)."""
        ds = [(d,) for d in digests]
        with self.db:
            self.db.execute("BEGIN")
            self.db.executemany("DELETE FROM curve_texts WHERE digest = ?", ds)
            self.db.executemany("DELETE FROM run_curves WHERE digest = ?", ds)
            self._bump()

    # --- bookkeeping ---------------------------------------------------------
    def _bump(self) -> None:
        """Count a change (inside the caller's transaction): the tables are stale from now on."""
        self.db.execute("INSERT INTO meta VALUES ('generation', '1') ON CONFLICT(key) DO UPDATE "
                        "SET value = CAST(value AS INTEGER) + 1")

    def generation(self) -> int:
        row = self.db.execute("SELECT value FROM meta WHERE key = 'generation'").fetchone()
        try:
            return int(row[0]) if row else 0
        except (TypeError, ValueError):
            return -1  # junk (heal names it): no fingerprint ever matches, so the tables are rebuilt

    def get_meta(self, key: str) -> str | None:
        row = self.db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        return row[0] if row else None

    @_writes
    def reset_meta(self, keys: Iterable[str]) -> None:
        """Forget junk meta values and every fingerprint with them: the plan cache and tables are rebuilt."""
        with self.db:
            self.db.execute("BEGIN")
            forget = set(keys) | {"compacted", "plan_fingerprint", "plan_inputs", "plan_factors"}
            self.db.executemany("DELETE FROM meta WHERE key = ?", [(k,) for k in forget])
            self._bump()

    def set_meta(self, key: str, value: str) -> bool:
        return self.set_metas({key: value})

    def set_metas(self, values: dict[str, str]) -> bool:
        """Store meta values in one transaction; False (nothing stored) while another process holds the lock.

        Every meta value but ``generation`` is a cache's fingerprint: one not
        stored only costs a rebuild, so a lock is not worth a wait here.
        """
        before = self.waits_s
        self.wait(COMMIT_WAIT_S)
        try:
            with self.db:
                self.db.execute("BEGIN")
                self.db.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)", list(values.items()))
        except sqlite3.OperationalError as err:
            if not is_lock_error(err):
                raise
            return False
        finally:
            self.wait(before)
        return True
