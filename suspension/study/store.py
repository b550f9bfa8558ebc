"""The result store of one study: ``results/NAME/``.

Layout::

    runs.parquet        one row per (design point, [replicate,] suspension) of the current design
    curves.parquet      long form (run_id, point, suspension, wt_mm, quantity, value), see .curves
    timeseries.parquet  long form (run_id, t_s, signal, value), when outputs.timeseries
    spectra.parquet     long form (run_id, f_hz, signal, psd), when outputs.spectra (see suspension.spectra)
    manifest.json       what was run, with which code, where and when
    runs/RUN_ID.json    one fragment per finished run: the record and its spec
    curves/RUN_ID.json  its kinetostatic curves (not for infeasible runs)
    timeseries/RUN_ID.parquet
    spectra/RUN_ID.parquet

Columns of ``runs.parquet``, in this order::

    run_id, point, suspension,
    replicate, road_seed          only when the design has ``replicates``
    <factors>                     named as in the study, file order
    <metrics>                     metrics.METRIC_NAMES, then any others the model returned
    kin_max_error_pct, <wheel>    RESULT_COLUMNS: responses computed by the driver (.kin_error,
                                  .wheel_columns: rate, damping, modes, unsprung mass at sag, damper_match_k)
    status, error, wall_s

A fragment is written to a temporary name and renamed into place, so a killed
study leaves whole fragments or none: it loses at most the runs in flight.
The tables are rebuilt from the fragments of the current design only, so
results of removed points or older code stay cached on disk (a design edited
back finds them again) but never appear in the tables; :meth:`Store.gc`
deletes them. JSON fragments (not Parquet) because re-reading a thousand of
them must take milliseconds, not seconds.
"""
from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

# RESULT_COLUMNS: responses the driver derives from the stored curves, after the metrics
# (see .kin_error); one list for the study schema's `responses:` and the table.
from ..config.responses import RESULT_COLUMNS
from ..errors import UsageError
from ..metrics import METRIC_NAMES

STATUSES = ("ok", "failed", "infeasible", "timeout")
TAIL_COLUMNS = ("status", "error", "wall_s")
#: Bookkeeping of replicated designs, after ``suspension`` (see .replicates).
REPLICATE_COLUMNS = ("replicate", "road_seed")


def atomic_write(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see the old file or the new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


class Store:
    """Fragments, tables and manifest of one study, under ``root``."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        self.runs_dir = self.root / "runs"
        self.ts_dir = self.root / "timeseries"
        self.curves_dir = self.root / "curves"
        self.curves_path = self.root / "curves.parquet"
        self.table_path = self.root / "runs.parquet"
        self.timeseries_path = self.root / "timeseries.parquet"
        self.spectra_dir = self.root / "spectra"
        self.spectra_path = self.root / "spectra.parquet"
        self.manifest_path = self.root / "manifest.json"

    # --- locking -----------------------------------------------------------
    @contextmanager
    def lock(self):
        """Hold the study's lock; a second run of the same study is refused at once.

        ``filelock`` uses ``flock``: the kernel drops it when its holder dies,
        so a study killed with -9 never leaves a stale lock behind.
        """
        from filelock import FileLock, Timeout

        self.root.mkdir(parents=True, exist_ok=True)
        lock = FileLock(str(self.root / ".lock"), timeout=0)
        try:
            lock.acquire()
        except Timeout:
            raise UsageError(f"{self.root}: another run of this study is in progress; "
                             "wait for it to finish (the lock is released when it ends)") from None
        try:
            yield
        finally:
            lock.release()

    # --- fragments ---------------------------------------------------------
    def stored_ids(self) -> set[str]:
        if not self.runs_dir.is_dir():
            return set()
        return {name[:-5] for name in os.listdir(self.runs_dir) if name.endswith(".json")}

    def timeseries_ids(self) -> set[str]:
        if not self.ts_dir.is_dir():
            return set()
        return {name[:-8] for name in os.listdir(self.ts_dir) if name.endswith(".parquet")}

    def spectra_ids(self) -> set[str]:
        if not self.spectra_dir.is_dir():
            return set()
        return {name[:-8] for name in os.listdir(self.spectra_dir) if name.endswith(".parquet")}

    def curves_ids(self) -> set[str]:
        if not self.curves_dir.is_dir():
            return set()
        return {name[:-5] for name in os.listdir(self.curves_dir) if name.endswith(".json")}

    def write_curves(self, run_id: str, curve: dict) -> None:
        """Store one run's curves: ``wt_mm`` and each quantity as lists (see .curves)."""
        atomic_write(self.curves_dir / f"{run_id}.json", json.dumps(curve).encode())

    def read_curves(self, run_id: str) -> dict | None:
        try:
            with open(self.curves_dir / f"{run_id}.json", encoding="utf-8") as fh:
                return json.load(fh)
        except FileNotFoundError:
            return None

    def write(self, record: dict, spec: dict | None) -> None:
        """Store one finished run (signals and spectra first, so a record implies them)."""
        record = dict(record)
        signals = record.pop("signals", None)
        if signals and "t_s" in signals:
            atomic_write(self.ts_dir / f"{record['run_id']}.parquet", long_form(record["run_id"], signals))
        spectra = record.pop("spectra", None)
        if spectra is not None:
            atomic_write(self.spectra_dir / f"{record['run_id']}.parquet", _spectra_table(record["run_id"], spectra))
        record["spec"] = spec
        atomic_write(self.runs_dir / f"{record['run_id']}.json",
                     json.dumps(record, default=_json_default).encode())

    def read(self, run_id: str) -> dict:
        with open(self.runs_dir / f"{run_id}.json", encoding="utf-8") as fh:
            return json.load(fh)

    def find(self, prefix: str) -> str:
        """The stored run_id starting with ``prefix`` (UsageError unless exactly one)."""
        hits = sorted(i for i in self.stored_ids() if i.startswith(prefix))
        if len(hits) != 1:
            what = "no stored run" if not hits else f"{len(hits)} stored runs"
            raise UsageError(f"{self.root}: {what} with run_id {prefix!r}")
        return hits[0]

    # --- tables ------------------------------------------------------------
    def compact(self, rows: list[dict], factors: list[str], timeseries: bool, results: dict | None = None,
                spectra: bool = False):
        """Rewrite the tables from the fragments of ``rows`` (the current design).

        ``rows`` carry ``run_id, point, suspension`` (and ``replicate,
        road_seed`` in a replicated design) and the factor values; a row whose
        run has no fragment yet (an interrupted study) is left out.
        ``results`` maps some of :data:`RESULT_COLUMNS` to ``{run_id: value}``
        (missing: NaN); the others come from the record's ``"wheel"`` entry
        (``.wheel_columns``). Returns the DataFrame written.
        """
        import pandas as pd

        records = {}
        for run_id in dict.fromkeys(r["run_id"] for r in rows):
            path = self.runs_dir / f"{run_id}.json"
            if path.is_file():
                records[run_id] = self.read(run_id)
        extra = sorted({m for rec in records.values() for m in rec["metrics"]} - set(METRIC_NAMES))
        metric_cols = list(METRIC_NAMES) + extra
        results = results or {}
        replicated = [c for c in REPLICATE_COLUMNS if any(c in row for row in rows)]
        out = []
        for row in rows:
            rec = records.get(row["run_id"])
            if rec is None:
                continue
            line = {"run_id": row["run_id"], "point": row["point"], "suspension": row["suspension"]}
            line.update({c: row[c] for c in replicated})
            line.update({f: row["factors"].get(f) for f in factors})
            line.update({m: rec["metrics"].get(m, float("nan")) for m in metric_cols})
            kept = rec.get("wheel") or {}  # the numbers at sag the driver stored with the run
            line.update({c: results[c].get(row["run_id"], float("nan")) if c in results else
                         kept.get(c, float("nan")) for c in RESULT_COLUMNS})
            line.update(status=rec["status"], error=rec["error"] or "", wall_s=rec["wall_s"])
            out.append(line)
        columns = ["run_id", "point", "suspension", *replicated, *factors, *metric_cols, *RESULT_COLUMNS,
                   *TAIL_COLUMNS]
        frame = pd.DataFrame(out, columns=columns)
        for m in (*metric_cols, *RESULT_COLUMNS):
            frame[m] = frame[m].astype(float)
        for c in ("point", *replicated):
            frame[c] = frame[c].astype("int64")
        self.root.mkdir(parents=True, exist_ok=True)
        tmp = self.root / ".runs.parquet.tmp"
        frame.to_parquet(tmp, index=False)
        os.replace(tmp, self.table_path)
        self._compact_curves(rows, records)
        ok_ids = [i for i, rec in records.items() if rec["status"] == "ok"]
        if timeseries:
            self._compact_long(ok_ids, self.ts_dir, self.timeseries_path, ("t_s", "value"))
        if spectra:
            self._compact_long(ok_ids, self.spectra_dir, self.spectra_path, ("f_hz", "psd"))
        return frame

    def _compact_curves(self, rows: list[dict], records: dict) -> None:
        """``curves.parquet``: one block per table row (a shared run repeats under each point)."""
        import numpy as np
        import pandas as pd

        from .curve_records import COLUMNS, curve_columns

        cache: dict = {}
        blocks = []
        for row in rows:
            rec = records.get(row["run_id"])
            if rec is None or rec["status"] == "infeasible":
                continue  # an infeasible geometry has no curve, whatever an old fragment says
            if row["run_id"] not in cache:
                cache[row["run_id"]] = self.read_curves(row["run_id"])
            curve = cache[row["run_id"]]
            if curve is not None:
                blocks.append(curve_columns(row["run_id"], row["point"], row["suspension"], curve))
        # Columns, not a million small dicts: a 1000-run table is 260 000 rows.
        frame = pd.DataFrame({c: np.concatenate([b[c] for b in blocks]) if blocks else [] for c in COLUMNS},
                             columns=list(COLUMNS))
        frame = frame.astype({"run_id": str, "point": "int64", "suspension": str, "wt_mm": float,
                              "quantity": str, "value": float})
        tmp = self.root / ".curves.parquet.tmp"
        frame.to_parquet(tmp, index=False)
        os.replace(tmp, self.curves_path)

    def _compact_long(self, run_ids: list[str], folder: Path, path: Path, floats: tuple[str, str]) -> None:
        """One long table (run_id, floats[0], signal, floats[1]) from the runs' fragments."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        parts = [pq.read_table(folder / f"{i}.parquet") for i in run_ids if (folder / f"{i}.parquet").is_file()]
        table = pa.concat_tables(parts) if parts else pa.table(
            {"run_id": pa.array([], pa.string()), floats[0]: pa.array([], pa.float64()),
             "signal": pa.array([], pa.string()), floats[1]: pa.array([], pa.float64())})
        tmp = self.root / f".{path.name}.tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, path)

    # --- manifest and clean-up --------------------------------------------
    def write_manifest(self, manifest: dict) -> None:
        atomic_write(self.manifest_path, json.dumps(manifest, indent=2, default=_json_default).encode())

    def manifest(self) -> dict | None:
        try:
            return json.loads(self.manifest_path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    def gc(self, keep: set[str]) -> tuple[int, int]:
        """Delete fragments whose run_id is not in ``keep``: (runs deleted, bytes freed)."""
        count = freed = 0
        for run_id in self.stored_ids() | self.timeseries_ids() | self.curves_ids() | self.spectra_ids():
            if run_id in keep:
                continue
            count += 1
            for path in (self.runs_dir / f"{run_id}.json", self.ts_dir / f"{run_id}.parquet",
                         self.curves_dir / f"{run_id}.json", self.spectra_dir / f"{run_id}.parquet"):
                if path.is_file():
                    freed += path.stat().st_size
                    path.unlink()
        return count, freed


def long_form(run_id: str, signals: dict) -> bytes:
    """Parquet bytes of one run's signals as rows (run_id, t_s, signal, value)."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    t = np.asarray(signals["t_s"], dtype=float)
    names = [k for k in signals if k != "t_s"]
    values = [np.asarray(signals[k], dtype=float) for k in names]
    table = pa.table({
        "run_id": pa.array([run_id] * (t.size * len(names)), pa.string()),
        "t_s": pa.array(np.tile(t, len(names))),
        "signal": pa.array([n for n in names for _ in range(t.size)], pa.string()),
        "value": pa.array(np.concatenate(values) if values else np.array([], dtype=float)),
    })
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()


def _spectra_table(run_id: str, spectra: dict) -> bytes:
    """Parquet bytes of one run's PSDs as rows (run_id, f_hz, signal, psd)."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    f = np.asarray(spectra["f_hz"], dtype=float)
    table = pa.table({"run_id": pa.array([run_id] * f.size, pa.string()), "f_hz": pa.array(f),
                      "signal": pa.array(list(spectra["signal"]), pa.string()),
                      "psd": pa.array(np.asarray(spectra["psd"], dtype=float))})
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()


def _json_default(value):
    """numpy scalars and arrays inside specs and records, as plain JSON."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"not JSON-serialisable: {type(value).__name__}")
