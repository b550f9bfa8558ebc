"""The result store of one study: ``results/NAME/``.

Layout::

    runs.parquet        one row per (design point, [replicate,] suspension) of the current design
    curves.parquet      long form (run_id, point, suspension, wt_mm, quantity, value), see .curves
    timeseries.parquet  long form (run_id, t_s, signal, value), when outputs.timeseries
    spectra.parquet     long form (run_id, f_hz, signal, psd), when outputs.spectra (see suspension.signals.spectra)
    manifest.json       what was run, with which code, where and when
    index.sqlite        the run index: every finished run's record and spec, the curves (see .index)
    timeseries/RUN_ID.parquet   one run's signals
    spectra/RUN_ID.parquet      one run's acceleration PSDs
    quarantine/         unreadable records and parts, moved aside (see :meth:`Store.heal`)

Columns of ``runs.parquet``, in this order::

    run_id, point, suspension,
    replicate, road_seed          only when the design has ``replicates``
    trial                         only in an optimisation (-1: the reference rows)
    <factors>                     named as in the study, file order
    <metrics>                     metrics.METRIC_NAMES, then any others the model returned
    kin_max_error_pct, <wheel>    RESULT_COLUMNS: responses computed by the driver (.kin_error,
                                  .wheel_columns: rate, damping, modes, unsprung mass at sag, damper_match_k)
    status, error, wall_s

Every file is written through :class:`suspension.core.safe_io.SafeDir`: only below
the study folder, never through a symlink, from an exclusively created
temporary published with ``os.replace``. The tables are rebuilt from the
index for the current design only (see .tables), so results of removed points
or older code stay cached (a design edited back finds them again) but never
appear in the tables; :meth:`Store.gc` deletes them.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Iterable, Iterator

import fcntl
import hashlib
import json
import os
import time
from contextlib import contextmanager
from pathlib import Path

from suspension.core.errors import UsageError
from suspension.study.store import damage
from suspension.study.store import index as run_index
from suspension.study.store import pending
from suspension.study.store import codec as spec_codec
from suspension.study.store.files import StoreFiles

from suspension.study.store.index import STATUSES  # noqa: F401 -- the statuses a row can have, for users of the store
from suspension.study.store.part_files import long_form, spectra_form
from suspension.study.store.files import SPECTRA_DIR, TS_DIR
from suspension.study.store.tables import REPLICATE_COLUMNS  # noqa: F401
if TYPE_CHECKING:
    import pandas as pd
    from suspension.study.store.tables import PlanColumns

#: The per-run parts beside the index: (folder, what check/heal call an unreadable one).
PARTS = ((TS_DIR, "time series"), (SPECTRA_DIR, "spectra"))

TAIL_COLUMNS = ("status", "error", "wall_s")
QUARANTINE = damage.QUARANTINE
#: After a commit found the index locked, the next try waits this long (s): the run goes on meanwhile.
RETRY_S = 5.0
#: Records kept in memory while the index is locked (~2 kB each); more go to ``pending/``.
MAX_KEPT = 4096


class Store(StoreFiles):
    """Index, tables and manifest of one study, under ``root`` (its last component a valid name).

    What lies where (the folder, the index, the parts) is :class:`StoreFiles`,
    the floor the store's helpers (:mod:`.damage`, :mod:`.tables`) work on;
    this class writes runs, commits them, and calls those helpers.
    """

    def __init__(self, root: str | Path):
        super().__init__(root)
        self._curve_text: tuple[int, str, str] | None = None
        self._curves: list[tuple[str, str, str]] = []
        self._parts: dict[str, str] = {}  # spec parts staged by write_parts, committed with the next batch
        self._pending: list = []  # records waiting for a commit (the index was locked by another process)
        self._locked_at: float | None = None  # when a commit last found the index locked
        self._spilled = 0  # records this run spooled to pending/ under a long lock
        #: The line saying where finished runs were kept when the index stayed locked (see :meth:`settle`).
        self.spooled: str | None = None
        #: One line per record moved aside by :meth:`heal` (the runner prints them).
        self.notes: list[str] = []

    # --- locking -----------------------------------------------------------
    @contextmanager
    def lock(self) -> Iterator[None]:
        """Hold the study's lock; a second run of the same study is refused at once.

        ``flock``: the kernel drops it when its holder dies, so a study killed
        with -9 never leaves a stale lock behind. The lock file is opened
        without following a symlink.
        """
        fd = self.dir.open_lock(".lock")
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                raise UsageError(f"{self.root}: another run of this study is in progress; "
                                 "wait for it to finish (the lock is released when it ends)") from None
            try:
                yield
            except BaseException:
                try:
                    self.settle(quiet=True)  # what finished is kept, whatever ends the run
                except Exception:  # noqa: BLE001 -- the error that ends the run is the one to show
                    pass
                raise
            else:
                self.settle()
            finally:
                self.close()
                fcntl.flock(fd, fcntl.LOCK_UN)
        finally:
            os.close(fd)

    def stored_ids(self) -> set[str]:
        if not self.has_index():
            return set()
        return self.index.ids()

    def statuses(self) -> dict[str, tuple[str, float | None]]:
        """``{run_id: (status, timeout_s)}`` of every stored run."""
        if not self.has_index():
            return {}
        return self.index.statuses()

    def write_many(self, items: list) -> list[dict]:
        """Store finished runs in one transaction: each ``(record, spec)`` or ``(record, spec, blob)``.

        ``blob``: the spec's stored form (:func:`.spec_codec.split`, or None); its parts
        were given to :meth:`write_parts` (they are committed first, or in this transaction).

        Signals and spectra go first to their own parts, so a stored record implies them.
        Returns the records committed: while another process holds the index's
        lock they are kept and committed by a later call (see :meth:`settle`).
        """
        batch = []
        for record, spec, *blob in items:
            record = dict(record)
            signals = record.pop("signals", None)
            if signals and "t_s" in signals:
                self.dir.write_bytes(f"{TS_DIR}/{record['run_id']}.parquet", long_form(record["run_id"], signals))
            spectra = record.pop("spectra", None)
            if spectra is not None:
                self.dir.write_bytes(f"{SPECTRA_DIR}/{record['run_id']}.parquet",
                                     spectra_form(record["run_id"], spectra))
            batch.append((record, spec, blob[0] if blob else None))
        self._pending += batch
        done = self._commit(wait=False)
        if len(self._pending) >= MAX_KEPT:  # a long lock: the rest waits on disk, not in memory
            self._spill()
        return done

    def _commit(self, wait: bool) -> list[dict]:
        """Commit the kept records, curves and parts; the records committed ([] while the index is locked).

        ``wait``: wait up to :data:`.index.LOCK_WAIT_S` for another process's
        lock; else :data:`.index.COMMIT_WAIT_S`, and not at all within
        :data:`RETRY_S` of a commit that found the index locked (the run goes
        on; its records stay kept).
        """
        if not (self._pending or self._curves or self._parts):
            return []
        if not wait and self._locked_at is not None and time.monotonic() - self._locked_at < RETRY_S:
            return []
        idx = self.index
        idx.wait(run_index.LOCK_WAIT_S if wait else run_index.COMMIT_WAIT_S)
        try:
            idx.put_many(self._pending, self._curves, self._parts)
        except run_index.IndexLocked:
            self._locked_at = time.monotonic()
            return []
        finally:
            idx.wait(run_index.LOCK_WAIT_S)
        done = [record for record, *_ in self._pending]
        self._pending, self._curves, self._parts, self._locked_at = [], [], {}, None
        return done

    def settle(self, quiet: bool = False) -> list[dict]:
        """Commit everything kept, waiting for a lock; if it is still held, spool it to ``pending/``.

        Returns the records committed now (with those spilled to ``pending/``
        during the run). When the lock outlasts the wait the records go to a
        spool file (:mod:`.pending`) that the next run commits, and
        :class:`.index.IndexLocked` says how many and where (``quiet``: that
        line only in :attr:`spooled`, for the caller to raise).
        """
        if not (self._pending or self._curves or self._parts or self._spilled):
            return []
        done = self._commit(wait=True)
        if not (self._pending or self._curves or self._parts):
            if self._spilled:  # the lock cleared: what went to pending/ during the run goes in now
                self._spilled = 0
                self.take_pending(done)
            return done
        self._spill()
        count, self._spilled = self._spilled, 0
        line = run_index.locked_message(self.index_path, run_index.LOCK_WAIT_S,
                                        f"{count} finished run(s) kept in {self.root / pending.FOLDER}/, "
                                        "stored by the next run of this study")
        self.spooled = line
        if quiet:
            return done
        raise run_index.IndexLocked(line)

    def _spill(self) -> None:
        """Write the kept records, curves and parts to a spool file (memory stays bounded under a long lock)."""
        self.dir.write_bytes(pending.name(), pending.dump(self._pending, self._curves, self._parts))
        self._spilled += len(self._pending)
        self._pending, self._curves, self._parts = [], [], {}

    def refuse_lost(self) -> None:
        """UsageError when finished runs did not reach the index: kept in ``pending/``, or the index vanished."""
        if self.spooled:  # the index stayed locked: the runs wait in pending/
            raise UsageError(self.spooled)
        if self._index is not None and self._index.vanished():
            raise UsageError(f"{self.index_path}: the run index was deleted or replaced during the run; the runs "
                             "it recorded are lost with it. Run again to redo them")

    def take_pending(self, committed: list | None = None) -> list[str]:
        """Commit the runs a locked-out driver spooled (:func:`.pending.take`); one line per file."""
        return pending.take(self, committed)

    def write_parts(self, parts: dict[str, str]) -> None:
        """Stage spec parts ``{digest: text}``: committed with the next :meth:`write_many` (or :meth:`flush`).

        So a record never refers to a part a kill could lose. At most 256 wait in memory.
        """
        self._parts.update(parts)
        if len(self._parts) >= 256:
            self._commit(wait=False)  # kept in memory while the index is locked

    def part_text(self, digest: str) -> str:
        """A spec part's text, staged or stored (KeyError if neither)."""
        text = self._parts.get(digest)
        return text if text is not None else self.index.part_text(digest)

    def write(self, record: dict, spec: dict | None) -> None:
        """Store one finished run (see :meth:`write_many`)."""
        self.write_many([(record, spec)])

    def read(self, run_id: str) -> dict:
        try:
            rec = self.index.get(run_id) if self.has_index() else None
        except (KeyError, ValueError):  # a lost spec part or an unreadable spec (gc --check lists them)
            raise UsageError(f"{self.root}: run {run_id}: its stored spec is unreadable; "
                             f"`suspension gc --check` lists such records") from None
        if rec is None:
            raise UsageError(f"{self.root}: no stored run with run_id {run_id!r}")
        return rec

    def find(self, prefix: str) -> str:
        """The stored run_id starting with ``prefix`` (UsageError unless exactly one)."""
        hits = sorted(i for i in self.stored_ids() if i.startswith(prefix))
        if len(hits) != 1:
            what = "no stored run" if not hits else f"{len(hits)} stored runs"
            raise UsageError(f"{self.root}: {what} with run_id {prefix!r}")
        return hits[0]

    # --- curves (one text per distinct curve, shared by every run that has it) ----
    def write_curves(self, run_id: str, curve: dict) -> None:
        """Store one run's curves: ``wt_mm`` and each quantity as lists (see .curves).

        Kept until the next :meth:`write_many` (or :meth:`flush`) and committed with
        it: one transaction per batch, not two per run.
        """
        if self._curve_text is None or self._curve_text[0] != id(curve):
            text = json.dumps(curve)
            self._curve_text = (id(curve), text, hashlib.sha1(text.encode()).hexdigest())
        _, text, digest = self._curve_text
        self._curves.append((run_id, digest, text))

    def write_curve_text(self, run_id: str, text: str, digest: str) -> None:
        """:meth:`write_curves` of a curve already in stored form (``curve_records.stored_text``: a worker's)."""
        self._curves.append((run_id, digest, text))

    def flush(self) -> None:
        """Commit curves and spec parts written since the last :meth:`write_many` (and any kept records)."""
        if self._curves or self._parts or self._pending:
            self._commit(wait=True)
            if self._curves or self._parts or self._pending:
                raise run_index.IndexLocked(run_index.locked_message(self.index_path, run_index.LOCK_WAIT_S))

    def read_curves(self, run_id: str) -> dict | None:
        self.flush()
        if not self.has_index():
            return None
        return self.index.run_curve(run_id)

    def curves_ids(self) -> set[str]:
        self.flush()
        if not self.has_index():
            return set()
        return self.index.curve_run_ids()

    # --- tables ------------------------------------------------------------
    def compact(self, rows: PlanColumns | Iterable[dict], factors: list[str], timeseries: bool,
                results: dict | None = None, spectra: bool = False) -> pd.DataFrame:
        """Rewrite the tables from the index for ``rows`` (the current design); see .tables."""
        from suspension.study.store.tables import PlanColumns, compact

        plan = rows if isinstance(rows, PlanColumns) else PlanColumns.of(rows)
        self.flush()  # the curves and parts of the last batch are in the index before it is read
        return compact(self, plan, factors, timeseries, results or {}, spectra)

    # --- manifest and clean-up --------------------------------------------
    def write_manifest(self, manifest: dict) -> None:
        self.dir.write_bytes("manifest.json", json.dumps(manifest, indent=2, default=spec_codec.json_default).encode())

    def manifest(self) -> dict | None:
        try:
            data = self.dir.read_bytes("manifest.json")
            return json.loads(data) if data is not None else None
        except (OSError, ValueError, UsageError):
            return None

    def gc(self, keep: set[str]) -> tuple[int, int]:
        """Delete stored runs whose run_id is not in ``keep``: (runs deleted, bytes freed).

        Deletes index rows and ``timeseries/`` and ``spectra/`` parts only,
        through :class:`SafeDir`: a symlinked part folder is refused, and a
        symlink inside it is removed itself, never its target.
        """
        gone = self.stored_ids() - keep
        self.notes += damage.clean_temps(self)
        parts, freed = set(), 0
        for folder, _ in PARTS:
            mine = self.part_ids(folder) - keep
            freed += sum(self.dir.unlink(f"{folder}/{i}.parquet") for i in mine)
            parts |= mine
        if gone:
            before = os.path.getsize(self.index_path)
            self.index.delete(gone)
            self.index.delete_orphan_parts()
            try:
                self.index.db.execute("VACUUM")
            except Exception as err:  # noqa: BLE001 -- a reader holding the file: the space is reclaimed next time
                if not run_index.is_lock_error(err):
                    raise
            freed += max(0, before - os.path.getsize(self.index_path))
        return len(gone | parts), freed

    # --- corruption -----------------------------------------------------------
    def check(self) -> list[str]:
        """One line per damaged record, part, index or table, with what a run does about it (nothing is changed)."""
        return [f"{line} (a run: {outcome})" for line, _, outcome in damage.problems(self, True, PARTS)]

    def heal(self) -> list[str]:
        """Fix every problem :mod:`.damage` finds; one line each, saying what was done.

        A whole index that SQLite cannot read or check is moved aside as one
        file (all its runs run again); single bad rows and curves are exported
        to a quarantine file and deleted; a bad time-series or spectra part is
        moved; a bad derived table is removed and rebuilt. Runs kept in
        ``pending/`` by a locked-out driver are committed first. Returns (and
        keeps in :attr:`notes`) the lines.
        """
        lines: list[str] = []
        for line, fix, outcome in damage.problems(self, False, PARTS):
            said = fix()  # a fix that reports its own lines (kept runs, temporaries) returns them
            lines += said if isinstance(said, list) and said else [f"{line} -> {outcome}"]
        self.notes += lines
        return lines

    def _quarantine_row(self, run_id: str) -> None:
        raw = self.index.raw_row(run_id)
        self.dir.write_bytes(f"{QUARANTINE}/run_{run_id}.json", json.dumps(raw, default=repr).encode())
        self.index.delete([run_id])
