"""Kinetostatic curves of templates as one tidy table (one row per suspension and WT)."""
from __future__ import annotations

import numpy as np
import pandas as pd

from . import kinetostatics
from .config.templates import Template

CURVE_COLUMNS = ("suspension", "wt_mm", "wo_mm", "shock_length_mm", "lever_ratio", "spring_force_N",
                 "wheel_load_N", "wheel_rate_N_per_mm", "transmission_deg")


def curve_frame(template: Template, step_mm: float = 1.0, wt_mm=None) -> tuple[pd.DataFrame, dict]:
    """Table of one template's curves, and the raw solution it came from."""
    sol = kinetostatics.solve(template.params, wt_mm, step_mm=step_mm)
    cols = {"suspension": template.name}
    cols.update({c: sol[c] for c in CURVE_COLUMNS[1:]})
    for point in kinetostatics.POINTS[template.kind]:
        xy = sol["points"][point]
        cols[f"{point}_x_mm"] = np.asarray(xy[:, 0], dtype=float)
        cols[f"{point}_y_mm"] = np.asarray(xy[:, 1], dtype=float)
    return pd.DataFrame(cols), sol


def summary(template: Template, sol: dict) -> dict:
    """Sag and the static numbers a suspension engineer reads first."""
    p = template.params
    sag = kinetostatics.sag_mm(p)
    static = kinetostatics.statics.suspension_static_load_N(p)
    return {
        "suspension": template.name,
        "rear_static_load_N": kinetostatics.statics.rear_static_load_N(p),
        "suspension_static_load_N": static,
        "sag_mm": sag,
        "sag_pct": 100.0 * sag / p["travel.wheel_travel_mm"],
        "lever_ratio_at_sag": float(np.interp(sag, sol["wt_mm"], sol["lever_ratio"])),
        "shock_stroke_used_mm": float(sol["compression_mm"].max()),
    }
