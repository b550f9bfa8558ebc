"""Kinetostatic curves of templates as one tidy table (one row per suspension and WT)."""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np
from numpy.typing import ArrayLike
import pandas as pd

from suspension import kinetostatics
from suspension.kinetostatics import KinematicSolution, chain_drive
from suspension.config.templates import Template

CURVE_COLUMNS = ("suspension", "wt_mm", "wo_mm", "shock_length_mm", "lever_ratio", "spring_force_N",
                 "wheel_load_N", "wheel_rate_N_per_mm", "transmission_deg")


def curve_frame(template: Template, step_mm: float = 1.0, wt_mm: ArrayLike | None = None) -> tuple[pd.DataFrame, KinematicSolution]:
    """Table of one template's curves, and the raw solution it came from."""
    sol = kinetostatics.solve(template.params, wt_mm, step_mm=step_mm)
    table: Mapping[str, Any] = sol
    cols: dict[str, Any] = {"suspension": template.name}
    cols.update({c: table[c] for c in CURVE_COLUMNS[1:]})
    for point in kinetostatics.POINTS[template.kind]:
        xy = sol["points"][point]
        cols[f"{point}_x_mm"] = np.asarray(xy[:, 0], dtype=float)
        cols[f"{point}_y_mm"] = np.asarray(xy[:, 1], dtype=float)
    drive = drive_curves_of(template, sol)
    cols.update(drive or dict.fromkeys(chain_drive.CURVE_COLUMNS, np.nan))
    return pd.DataFrame(cols), sol


def drive_curves_of(template: Template, sol: KinematicSolution) -> dict | None:
    """Contact point, squat point, anti-squat and chain growth over ``sol``'s travel; None without a chain drive.

    ConfigError when the chain cannot run (one pitch circle holds the other).
    """
    if not chain_drive.has_chain(template.params):
        return None
    from suspension.tire.file import load_tire
    from suspension.core.errors import ConfigError

    p = template.params
    _, tire = load_tire(p["tire"], near=template.file)
    try:
        return chain_drive.drive_curves(p, sol["points"]["B"], chain_drive.loaded_radius_mm(p, tire))
    except ValueError as err:
        raise ConfigError(f"{template.file}: {err}") from None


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
        **drive_summary(template, sag),
    }


def drive_summary(template: Template, sag_mm: float) -> dict:
    """Progression over the travel and, with a chain drive, anti-squat at sag and the chain growth.

    Keys ``progression_pct``, ``anti_squat_sag_pct``, ``chain_growth_bump_mm`` (at full bump),
    ``chain_growth_max_mm`` and ``chain_growth_max_at_wt_mm`` (NaN without a chain drive or a sag).
    """
    import math

    p = template.params
    travel = p["travel.wheel_travel_mm"]
    ends = kinetostatics.solve(p, [0.0, travel])
    out = {"progression_pct": chain_drive.progression_pct(ends["lever_ratio"]),
           **dict.fromkeys(("anti_squat_sag_pct", "chain_growth_bump_mm", "chain_growth_max_mm",
                            "chain_growth_max_at_wt_mm"), math.nan)}
    if not chain_drive.has_chain(p):
        return out
    wt = np.linspace(0.0, travel, 1 + max(int(math.ceil(travel)), 1))  # 1 mm grid for the maximum
    over = drive_curves_of(template, kinetostatics.solve(p, wt))
    assert over is not None
    i = int(np.argmax(over["chain_growth_mm"]))
    out.update(chain_growth_bump_mm=float(over["chain_growth_mm"][-1]),
               chain_growth_max_mm=float(over["chain_growth_mm"][i]), chain_growth_max_at_wt_mm=float(wt[i]))
    if math.isfinite(sag_mm):
        at = drive_curves_of(template, kinetostatics.solve(p, [sag_mm]))
        assert at is not None
        out["anti_squat_sag_pct"] = float(at["anti_squat_pct"][0])
    return out


def chain_at_sag(template: Template) -> dict | None:
    """The chain drive drawn at the kinetostatic sag: sprocket centres and radii, tension run, contact, squat point.

    None without a chain drive or without a sag. Points are (2,) arrays in frame coordinates [mm].
    """
    p = template.params
    if not chain_drive.has_chain(p):
        return None
    sag = kinetostatics.sag_mm(p)
    if not np.isfinite(sag):
        return None
    sol = kinetostatics.solve(p, [sag])
    drive = drive_curves_of(template, sol)
    assert drive is not None
    axle = np.asarray(sol["points"]["B"][0], dtype=float)
    sprocket = np.array([p["chain.sprocket_x_mm"], p["chain.sprocket_y_mm"]], dtype=float)
    r_front = chain_drive.pitch_radius_mm(p["chain.pitch_mm"], int(p["chain.front_teeth"]))
    r_rear = chain_drive.pitch_radius_mm(p["chain.pitch_mm"], int(p["chain.rear_teeth"]))
    t_front, t_rear = chain_drive.tension_run_mm(sprocket, r_front, axle, r_rear)
    return {"sag_mm": float(sag), "axle": axle, "sprocket": sprocket, "r_front_mm": r_front, "r_rear_mm": r_rear,
            "t_front": t_front[0], "t_rear": t_rear[0],
            "contact": np.array([drive["contact_x_mm"][0], drive["contact_y_mm"][0]]),
            "squat": np.array([drive["squat_point_x_mm"][0], drive["squat_point_y_mm"][0]]),
            "anti_squat_pct": float(drive["anti_squat_pct"][0])}


def drive_line(s: dict) -> str:
    """The chain-drive part of a summary line (:func:`summary`)."""
    text = f"progression {s['progression_pct']:.1f} %"
    if not np.isnan(s["chain_growth_max_mm"]):
        text = (f"anti-squat at sag {s['anti_squat_sag_pct']:.1f} %, chain growth over the travel "
                f"{s['chain_growth_bump_mm']:+.1f} mm at full bump (largest {s['chain_growth_max_mm']:+.2f} mm at WT "
                f"{s['chain_growth_max_at_wt_mm']:.0f} mm), " + text)
    return text


#: Units of the wheel-referenced numbers as people read them (names carry them too).
WHEEL_UNITS = {"lever_ratio_sag": "", "wheel_rate_sag_N_per_mm": "N/mm", "damping_wheel_bump_Ns_per_m": "N s/m",
               "damping_wheel_rebound_Ns_per_m": "N s/m", "damping_ratio_bump": "", "damping_ratio_rebound": "",
               "sprung_mass_kg": "kg", "unsprung_mass_eff_kg": "kg", "body_freq_hz": "Hz",
               "wheel_hop_freq_hz": "Hz", "damper_match_k": ""}


def wheel_numbers(template: Template, match_reference: dict | None = None) -> dict:
    """Wheel-referenced numbers at sag (``kinetostatics.wheel_referenced``) with the template's own tire and damper.

    ``match_reference``: the params ``damper.match: wheel`` copies (None: the shipped reference).
    """
    from suspension.damper.curve_file import load_damper_curve
    from suspension.tire.file import load_tire
    from suspension.kinetostatics.wheel_referenced import wheel_quantities
    from suspension.config.runspec import damper_match_k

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
