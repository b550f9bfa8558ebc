"""Building ``runs.parquet``, ``curves.parquet``, ``timeseries.parquet`` and ``spectra.parquet``.

The first two come from the run index, the long tables from the per-run parts.

The plan arrives as columns (:class:`PlanColumns`: one list per column, no
spec, no dict per row), the records as one SQL query; the two are joined by
pandas. ``curves.parquet`` repeats each row's curve (258 values) and so is
written in row groups of :data:`CHUNK_ROWS` table rows, never whole in
memory: at 100 000 rows it has 25.8 million.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Iterable

from suspension.config.responses import RESULT_COLUMNS
from suspension.signals.metrics import METRIC_NAMES

from suspension.study.store.files import SPECTRA_DIR, TS_DIR, StoreFiles
if TYPE_CHECKING:
    import pandas as pd

#: Table rows per row group of curves.parquet (~0.5 M long rows, ~25 MB in memory).
CHUNK_ROWS = 2000
_KEYS = ("run_id", "point", "suspension")
#: Bookkeeping of replicated designs, after ``suspension`` (see .replicates).
REPLICATE_COLUMNS = ("replicate", "road_seed")
#: An optimisation's trial number, after ``suspension`` (-1 on the reference rows; see .optimize.loop).
TRIAL_COLUMNS = ("trial",)
#: A tolerance study's draw number, after ``suspension`` (-1 on the nominal rows; see .uncertainty_plan).
SAMPLE_COLUMNS = ("sample",)


class PlanColumns:
    """The table's key and factor columns of a plan, appended row by row.

    Parameters
    ----------
    factors : list of str
        Factor column names, in table order.
    """

    def __init__(self, factors: list[str] | None = None):
        self.factors = list(factors or [])
        self.cols: dict[str, list] = {k: [] for k in _KEYS}
        self.replicated: dict[str, list] = {}
        self.values: dict[str, list] = {f: [] for f in self.factors}

    def __len__(self) -> int:
        return len(self.cols["run_id"])

    def add(self, row: dict) -> None:
        """Append one planned row (``run_id, point, suspension, factors`` [, ``replicate, road_seed``])."""
        for k in _KEYS:
            self.cols[k].append(row[k])
        for c in REPLICATE_COLUMNS + TRIAL_COLUMNS + SAMPLE_COLUMNS:  # integer bookkeeping, when the plan has it
            if c in row:
                self.replicated.setdefault(c, []).append(row[c])
        factors = row.get("factors") or {}
        for f in factors:
            if f not in self.values:
                self.factors.append(f)
                self.values[f] = [None] * (len(self) - 1)
        for f in self.factors:
            self.values[f].append(factors.get(f))

    @classmethod
    def of(cls, rows: Iterable[dict]) -> "PlanColumns":
        out = cls()
        for row in rows:
            out.add(row)
        return out

    def frame(self, factors: list[str]) -> pd.DataFrame:
        import pandas as pd

        data = {**self.cols, **self.replicated}
        data.update({f: self.values.get(f, [None] * len(self)) for f in factors})
        return pd.DataFrame(data)


def compact(store: StoreFiles, plan: PlanColumns, factors: list[str], timeseries: bool, results: dict,
            spectra: bool = False) -> pd.DataFrame:
    """Rewrite the study's tables for the rows of ``plan`` that have a stored run; return runs.

    ``store``'s runs are committed (the store flushes before it calls this).

    ``results`` maps some of :data:`RESULT_COLUMNS` to ``{run_id: value}`` or a
    Series indexed by run_id (missing: NaN); the others come from each
    record's ``wheel`` entry (.wheel_columns).
    """
    import numpy as np
    import pandas as pd

    has_index = store.index_path.is_file()
    names = store.index.metric_names() if has_index else []
    metric_cols = list(METRIC_NAMES) + sorted(set(names) - set(METRIC_NAMES))
    kept = [c for c in RESULT_COLUMNS if c not in results]  # the driver stored these with each run
    records = store.index.records_frame(metric_cols, kept) if has_index else \
        pd.DataFrame(columns=["run_id", "status", "error", "wall_s", *metric_cols, *kept])
    replicated = list(plan.replicated)
    base = plan.frame(factors)
    frame = base.merge(records, on="run_id", how="inner", sort=False)  # inner keeps the plan's order
    for c in results:
        frame[c] = frame["run_id"].map(results[c]).astype(float) if len(frame) else np.nan
    frame["error"] = frame["error"].fillna("").astype(str)
    columns = ["run_id", "point", "suspension", *replicated, *factors, *metric_cols, *RESULT_COLUMNS,
               "status", "error", "wall_s"]
    frame = frame[columns]
    for m in (*metric_cols, *RESULT_COLUMNS, "wall_s"):
        frame[m] = frame[m].astype(float)
    for c in ("point", *replicated):
        frame[c] = frame[c].astype("int64")
    frame["status"] = frame["status"].astype(str)
    frame = frame.reset_index(drop=True)
    with store.dir.open_write("runs.parquet") as fh:
        frame.to_parquet(fh, index=False)
    _curves(store, frame, has_index)
    ok_ids = frame.loc[frame["status"] == "ok", "run_id"].unique()
    if timeseries:
        _long_table(store, ok_ids, TS_DIR, "timeseries.parquet", ("t_s", "value"), store.timeseries_ids())
    if spectra:
        _long_table(store, ok_ids, SPECTRA_DIR, "spectra.parquet", ("f_hz", "psd"), store.spectra_ids())
    return frame


def _curves(store, frame, has_index: bool) -> None:
    """``curves.parquet``: one block per table row (a shared run repeats under each point)."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    from suspension.study.store.curve_records import COLUMNS, QUANTITIES

    schema = pa.schema([("run_id", pa.string()), ("point", pa.int64()), ("suspension", pa.string()),
                        ("wt_mm", pa.float64()), ("quantity", pa.string()), ("value", pa.float64())])
    quantities = pa.array(list(QUANTITIES), pa.string())
    digests = store.index.curve_digests() if has_index else {}
    blocks: dict[str, tuple] = {}
    with store.dir.open_write("curves.parquet") as fh, pq.ParquetWriter(fh, schema) as writer:
        feasible = frame.loc[frame["status"] != "infeasible", list(_KEYS)]
        wrote = False
        for start in range(0, len(feasible), CHUNK_ROWS):
            part = feasible.iloc[start:start + CHUNK_ROWS]
            rows, parts = [], []  # table rows with a curve; their (wt, quantity index, value) blocks
            for i, run_id in enumerate(part["run_id"].tolist()):
                digest = digests.get(run_id)
                if digest is None:
                    continue
                if digest not in blocks:
                    if len(blocks) > 4096:  # bounded: a design of distinct geometries never holds them all
                        blocks.clear()
                    curve = store.index.curve_text(digest)
                    wt = np.asarray(curve["wt_mm"], dtype=float)
                    blocks[digest] = (np.tile(wt, len(QUANTITIES)),
                                      np.repeat(np.arange(len(QUANTITIES), dtype=np.int32), wt.size),
                                      np.concatenate([np.asarray(curve[q], dtype=float) for q in QUANTITIES]))
                rows.append(i)
                parts.append(blocks[digest])
            if not rows:
                continue
            # Each row's keys repeated over its block by Arrow's take (in C), not as Python strings.
            take = pa.array(np.repeat(np.asarray(rows, dtype=np.int64), [p[0].size for p in parts]))
            cols = {c: pa.array(part[c].to_numpy(), schema.field(c).type).take(take) for c in _KEYS}
            cols["wt_mm"] = pa.array(np.concatenate([p[0] for p in parts]))
            cols["quantity"] = quantities.take(pa.array(np.concatenate([p[1] for p in parts])))
            cols["value"] = pa.array(np.concatenate([p[2] for p in parts]))
            writer.write_table(pa.table({c: cols[c] for c in COLUMNS}, schema=schema))
            wrote = True
        if not wrote:
            writer.write_table(schema.empty_table())


def _long_table(store, run_ids, folder: str, name: str, floats: tuple[str, str], have: set) -> None:
    """``name``: the parts ``folder/RUN_ID.parquet`` of ``run_ids`` as one (run_id, floats[0], signal, floats[1])."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    schema = pa.schema([("run_id", pa.string()), (floats[0], pa.float64()), ("signal", pa.string()),
                        (floats[1], pa.float64())])
    with store.dir.open_write(name) as fh, pq.ParquetWriter(fh, schema) as writer:
        for run_id in run_ids:
            if run_id in have:
                data = store.dir.read_bytes(f"{folder}/{run_id}.parquet")  # never through a symlink
                writer.write_table(pq.read_table(pa.BufferReader(data)).cast(schema))
        writer.write_table(schema.empty_table())
