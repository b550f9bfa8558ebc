"""``sag_kin_mm``: the kinetostatic static sag of every row, beside the multibody ``sag_mm``.

Two sags, on purpose: ``sag_kin_mm`` is where the massless mechanism's wheel
load equals the suspension's static share (``kinetostatics.sag_mm``, the number
``suspension curves`` prints), ``sag_mm`` is where the multibody model settles
under that load (tire, masses and the frame held by the bench). They differ by
a fraction of a millimetre; the table keeps both so neither is mistaken for the other.
"""
from __future__ import annotations

import math

from . import curve_records as run_curves

COLUMN = "sag_kin_mm"  # one of config.responses.RESULT_COLUMNS


def sags(rows_by_id: dict) -> dict[str, float]:
    """``{run_id: sag_kin_mm}`` of planned rows; NaN where the geometry cannot be solved."""
    from .. import kinetostatics

    by_geometry: dict[str, float] = {}
    out = {}
    for run_id, row in rows_by_id.items():
        params = run_curves.params_of(row)
        key = run_curves.geometry_key(params)
        if key not in by_geometry:
            try:
                by_geometry[key] = float(kinetostatics.sag_mm(params))
            except Exception:  # noqa: BLE001 -- an unsolvable geometry has no sag, the row says so
                by_geometry[key] = math.nan
        out[run_id] = by_geometry[key]
    return out
