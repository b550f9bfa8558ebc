"""How far one wheel-load curve is from another (the fit's and the paper's error)."""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np


def wheel_load_error(reference: Mapping[str, Any], other: Mapping[str, Any]) -> dict:
    """Relative wheel-load difference of ``other`` against ``reference``.

    Both are solutions from :func:`suspension.kinetostatics.solve` on the same
    WT grid. Relative to the reference load at each WT, over the common grid.
    """
    wt = reference["wt_mm"]
    if other["wt_mm"].shape != wt.shape or not np.allclose(other["wt_mm"], wt):
        raise ValueError("wheel-load curves must share their WT grid")
    rel = (other["wheel_load_N"] - reference["wheel_load_N"]) / reference["wheel_load_N"]
    i = int(np.argmax(np.abs(rel)))
    return {
        "max_rel": float(abs(rel[i])),
        "rms_rel": float(np.sqrt(np.mean(rel**2))),
        "at_wt_mm": float(wt[i]),
        "rel": rel,
    }
