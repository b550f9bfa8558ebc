"""Time series of stored runs: from the study's table, or repeated like ``suspension rerun``.

A study run with ``outputs: {timeseries: false}`` keeps only metrics; a
comparison figure still needs the signals of a few runs. Every stored run
keeps its spec by value, so the run is repeated exactly (``rerun``'s way)
and the result is kept in ``results/NAME/rerun/RUN_ID/timeseries.parquet``,
where ``suspension rerun`` writes too, so it is computed once.
"""
from __future__ import annotations

from typing import Iterable

from pathlib import Path

import numpy as np
import pandas as pd

from suspension.study.store.store import Store


def long_to_signals(frame: pd.DataFrame) -> dict:
    """``{"t_s": ..., signal: ...}`` arrays of one run's long-form rows."""
    wide = frame.pivot_table(index="t_s", columns="signal", values="value", sort=True)
    out = {"t_s": wide.index.to_numpy(dtype=float)}
    out.update({c: wide[c].to_numpy(dtype=float) for c in wide.columns})
    return out


def _signals_frame(run_id: str, signals: dict) -> pd.DataFrame:
    t = np.asarray(signals["t_s"], dtype=float)
    keys = [k for k in signals if k != "t_s"]
    return pd.DataFrame({"run_id": run_id, "t_s": np.tile(t, len(keys)),
                         "signal": np.repeat(keys, t.size),
                         "value": np.concatenate([np.asarray(signals[k], dtype=float) for k in keys])})


def run_signals(store: Store, run_ids: Iterable[str], timeseries: pd.DataFrame | None = None,
                simulate: str | None = None) -> tuple[dict, dict]:
    """Signals and specs of ``run_ids``: stored, cached from a rerun, or repeated now.

    Parameters
    ----------
    store : Store
        The study's store (specs and the rerun cache live there).
    run_ids : iterable of str
    timeseries : DataFrame, optional
        The study's ``timeseries.parquet`` (long form), used first.
    simulate : str, optional
        ``module:function`` to repeat a run with (default the runner's).

    Returns
    -------
    (dict, dict)
        ``run_id -> signals`` and ``run_id -> spec``; a run without a spec
        (infeasible) is left out of both.
    """
    from suspension.study.run.worker import DEFAULT_SIMULATE, load_callable

    signals, specs = {}, {}
    have = set(timeseries["run_id"].unique()) if timeseries is not None and len(timeseries) else set()
    for run_id in dict.fromkeys(run_ids):
        spec = store.read(run_id).get("spec")
        if spec is None:
            continue
        specs[run_id] = spec
        cache = store.root / "rerun" / run_id / "timeseries.parquet"
        if timeseries is not None and run_id in have:
            signals[run_id] = long_to_signals(timeseries[timeseries["run_id"] == run_id])
        elif cache.is_file():
            signals[run_id] = long_to_signals(pd.read_parquet(cache))
        else:
            result = load_callable(simulate or DEFAULT_SIMULATE)(spec)
            sig = result.get("signals") or {}
            if not sig:
                continue
            signals[run_id] = {k: np.asarray(v, dtype=float) for k, v in sig.items()}
            frame = _signals_frame(run_id, sig).to_parquet(index=False)
            store.dir.write_bytes(f"rerun/{run_id}/timeseries.parquet", frame)  # no symlink on the way
    return signals, specs


def store_of(results_dir: str | Path) -> Store:
    """The store of a results folder."""
    return Store(Path(results_dir))
