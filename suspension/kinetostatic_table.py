"""Kinetostatic curves of templates as one tidy table (one row per suspension and WT)."""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np
import pandas as pd

from . import kinetostatics
from .kinetostatics import KinematicSolution
from .config.templates import Template

CURVE_COLUMNS = ("suspension", "wt_mm", "wo_mm", "shock_length_mm", "lever_ratio", "spring_force_N",
                 "wheel_load_N", "wheel_rate_N_per_mm", "transmission_deg")


def curve_frame(template: Template, step_mm: float = 1.0, wt_mm=None) -> tuple[pd.DataFrame, KinematicSolution]:
    """Table of one template's curves, and the raw solution it came from."""
    sol = kinetostatics.solve(template.params, wt_mm, step_mm=step_mm)
    table: Mapping[str, Any] = sol
    cols: dict[str, Any] = {"suspension": template.name}
    cols.update({c: table[c] for c in CURVE_COLUMNS[1:]})
    for point in kinetostatics.POINTS[template.kind]:
        xy = sol["points"][point]
        cols[f"{point}_x_mm"] = np.asarray(xy[:, 0], dtype=float)
        cols[f"{point}_y_mm"] = np.asarray(xy[:, 1], dtype=float)
    return pd.DataFrame(cols), sol


def summary(template: Template, sol: KinematicSolution) -> dict:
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


#: Units of the wheel-referenced numbers as people read them (names carry them too).
WHEEL_UNITS = {"lever_ratio_sag": "", "wheel_rate_sag_N_per_mm": "N/mm", "damping_wheel_bump_Ns_per_m": "N s/m",
               "damping_wheel_rebound_Ns_per_m": "N s/m", "damping_ratio_bump": "", "damping_ratio_rebound": "",
               "sprung_mass_kg": "kg", "unsprung_mass_eff_kg": "kg", "body_freq_hz": "Hz",
               "wheel_hop_freq_hz": "Hz", "damper_match_k": ""}


def wheel_numbers(template: Template, match_reference: dict | None = None) -> dict:
    """Wheel-referenced numbers at sag (``kinetostatics.wheel_referenced``) with the template's own tire and damper.

    ``match_reference``: the params ``damper.match: wheel`` copies (None: the shipped reference).
    """
    from .config.damper_curve import load_damper_curve
    from .config.scenarios import load_tire
    from .kinetostatics.wheel_referenced import wheel_quantities
    from .config.runspec import damper_match_k

    p = template.params
    curve = load_damper_curve(p["damper.curve"], near=template.file)
    _, tire = load_tire(p["tire"], near=template.file)
    return wheel_quantities(p, curve, tire["vertical.stiffness_N_per_m"], damper_match_k(p, match_reference))


def wheel_line(template: Template, q: dict) -> str:
    """One line of :func:`wheel_numbers` for a terminal."""
    p = template.params
    return (f"{template.name} at sag: wheel rate {q['wheel_rate_sag_N_per_mm']:.2f} N/mm, damping at the wheel "
            f"{q['damping_wheel_bump_Ns_per_m']:.0f} bump / {q['damping_wheel_rebound_Ns_per_m']:.0f} rebound N s/m "
            f"(ratio {q['damping_ratio_bump']:.3f} / {q['damping_ratio_rebound']:.3f}), body "
            f"{q['body_freq_hz']:.2f} Hz, wheel hop {q['wheel_hop_freq_hz']:.1f} Hz, unsprung mass "
            f"{q['unsprung_mass_eff_kg']:.2f} kg, sprung {q['sprung_mass_kg']:.1f} kg; damper scale "
            f"{p.get('damper.scale', 1.0):g}, match {p.get('damper.match', 'none')} (k {q['damper_match_k']:.4f})")
