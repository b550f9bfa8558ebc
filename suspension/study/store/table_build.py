"""The study's tables (runs, curves, time series, spectra) rebuilt from the store once per change.

The runner calls :func:`rebuild` at the end of every run, also after Ctrl-C;
a fingerprint of what the tables show makes a cached re-run of a finished
study cost no rebuild.
"""
from __future__ import annotations

from suspension.study.store.store import Store
from typing import TYPE_CHECKING


if TYPE_CHECKING:
    import pandas as pd

    from suspension.config.study.parse import Study
    from suspension.study.store.tables import PlanColumns

#: Part of the tables' fingerprint: bump when the table layout changes.
TABLES_FORMAT = 1


def rebuild(study: Study, store: Store, plan: PlanColumns, factors: list[str], outputs: tuple[bool, bool],
            plan_fp: str | None) -> pd.Series:
    """Rebuild the tables unless nothing they show changed since the last rebuild; their statuses.

    The fingerprint covers the plan (its inputs' fingerprint, else its
    columns), the index's change counter and the reference curve, so a cached
    re-run of a large finished study costs neither planning nor a rebuild.
    """
    import hashlib

    import pandas as pd

    from suspension.study.store import kin_error

    store.flush()
    reference = kin_error.reference_curve(study)
    h = hashlib.sha256()
    if plan_fp is not None:
        h.update(plan_fp.encode())
    else:
        for col in (*plan.cols.values(), *plan.replicated.values(), *(plan.values.get(f, ()) for f in factors)):
            h.update("\x1f".join(map(repr, col)).encode())
    h.update(repr((factors, outputs, reference, store.index.generation(), TABLES_FORMAT)).encode())
    fingerprint = h.hexdigest()
    timeseries, spectra = outputs
    paths = [store.table_path, store.curves_path] + ([store.timeseries_path] if timeseries else []) \
        + ([store.spectra_path] if spectra else [])
    if store.index.get_meta("compacted") == fingerprint and all(p.is_file() for p in paths):
        return pd.read_parquet(store.table_path, columns=["status"])["status"]
    results = {kin_error.COLUMN: kin_errors(study, store, plan, reference)}
    table = store.compact(plan, factors, timeseries, results, spectra)
    store.index.set_meta("compacted", fingerprint)
    return table["status"]


def kin_errors(study: Study, store: Store, plan: PlanColumns, reference: dict | None) -> dict:
    """``{run_id: kin_max_error_pct}``: computed once per distinct stored curve."""
    import math

    from suspension.study.store import kin_error

    kinds = {n: m.template.kind for n, m in study.members.items()}
    digests = store.index.curve_digests()
    per_digest: dict = {}
    out = {}
    for rid, suspension in zip(plan.cols["run_id"], plan.cols["suspension"]):
        if rid in out:
            continue
        digest = digests.get(rid)
        if kinds.get(suspension) == kin_error.REFERENCE_KIND or digest is None:
            out[rid] = math.nan
            continue
        if digest not in per_digest:
            per_digest[digest] = kin_error.max_error_pct(reference, store.index.curve_text(digest))
        out[rid] = per_digest[digest]
    return out
