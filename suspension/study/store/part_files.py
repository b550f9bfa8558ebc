"""The per-run part files beside the index: one run's signals and spectra as Parquet bytes (long form)."""
from __future__ import annotations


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


def spectra_form(run_id: str, spectra: dict) -> bytes:
    """Parquet bytes of one run's PSDs (``f_hz, signal, psd`` from .spectra) as rows (run_id, f_hz, signal, psd)."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    f = np.asarray(spectra["f_hz"], dtype=float)
    table = pa.table({"run_id": pa.array([run_id] * f.size, pa.string()), "f_hz": pa.array(f),
                      "signal": pa.array([str(x) for x in spectra["signal"]], pa.string()),
                      "psd": pa.array(np.asarray(spectra["psd"], dtype=float))})
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()
