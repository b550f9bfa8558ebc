"""Reference suspension: shock straight between frame (A) and swing arm (C).

The shock length is an explicit function of the wheel ordinate, so positions
need no solver. Paper section 2, the Ducati Multistrada MY2010 layout.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from suspension.kinetostatics.swingarm import axle_mm, complex_step, norm, rotate_with_arm


def _frame_mount(p: dict) -> np.ndarray:
    return np.array([p["frame.A_x_mm"], p["frame.A_y_mm"]])


def _lower_mount(p: dict, wo_mm):
    c0 = (p["swingarm.C_x_mm"], p["swingarm.C_y_mm"])
    return rotate_with_arm(c0, p["swingarm.length_mm"], p["travel.wo_extended_mm"], wo_mm)


def shock_length_mm(p: dict, wo_mm: ArrayLike) -> np.ndarray:
    """Eye-to-eye length A-C at wheel ordinate ``wo_mm``."""
    return norm(_frame_mount(p) - _lower_mount(p, wo_mm))


def solve(p: dict, wt_mm: np.ndarray) -> dict:
    """Points, shock length and dl/dWO over ``wt_mm`` (see kinetostatics.solve)."""
    wo = p["travel.wo_extended_mm"] + np.asarray(wt_mm, dtype=float)
    a = np.broadcast_to(_frame_mount(p), (wo.size, 2))
    return {
        "wo_mm": wo,
        "points": {"B": axle_mm(p["swingarm.length_mm"], wo), "C": _lower_mount(p, wo), "A": a.copy()},
        "shock_length_mm": shock_length_mm(p, wo),
        "dl_dwo": complex_step(lambda w: shock_length_mm(p, w), wo),
        "transmission_deg": np.full(wo.size, np.nan),
    }
