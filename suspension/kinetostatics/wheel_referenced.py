"""Wheel-referenced numbers at the kinetostatic sag: rate, damping, modes, unsprung mass.

What a suspension engineer compares between two linkages, all at the static
sag (``sag_mm``) of the massless mechanism:

- wheel rate k_w = dWL/dWO (``solve``'s ``wheel_rate_N_per_mm``, lever curvature included);
- damping at the wheel c_w = c / LR^2 in bump and rebound, c the effective
  damper curve's low-speed slope (``damper.effective_curve``);
- damping ratios c_w / (2 sqrt(k_w m_s)), m_s the sprung corner mass
  (the suspension's static share of the rear load over g);
- the quarter car's two undamped natural frequencies (sprung m_s on k_w, the
  effective unsprung mass on the tire's vertical stiffness k_t);
- the effective unsprung mass at the axle, 2 T / v_B^2: T the kinetic energy
  of every moving part (swing arm, wheel translation, shock bodies, linkage)
  when the axle moves at speed v_B, frame fixed. The wheel's spin is left
  out: the hub bearing decouples it from the heave motion.

Pure numpy/scipy, no Exudyn: the study driver writes these as result columns.
The moving bodies are the multibody model's (``masses.link_properties``,
and the reference shock split in two bodies as ``masses.SHOCK_LOWER_SHARE``).
"""
from __future__ import annotations

import math

import numpy as np

from suspension.kinetostatics import positions, statics, travel_span_mm
from suspension.kinetostatics.damper_match import at_sag, effective_curve, low_speed_slopes_N_s_per_m
from suspension.kinetostatics.masses import SHOCK_LOWER_SHARE, link_properties

#: Result columns, in the order the tables show them.
COLUMNS = ("sag_kin_mm", "lever_ratio_sag", "wheel_rate_sag_N_per_mm", "damping_wheel_bump_Ns_per_m",
           "damping_wheel_rebound_Ns_per_m", "damping_ratio_bump", "damping_ratio_rebound",
           "sprung_mass_kg", "unsprung_mass_eff_kg", "body_freq_hz", "wheel_hop_freq_hz", "damper_match_k")

#: WT half-step of the velocity finite difference (mm): positions are smooth on
#: the scale of tens of mm, so this is exact to ~1e-8 relative and far above round-off.
_H_MM = 1e-2


def _bodies(params: dict, span_mm: tuple[float, float] | None = None) -> list[dict]:
    """Moving rigid bodies: mass, inertia, and the frame that carries each centre of mass.

    A body is carried by an anchor point and the direction between two of its
    points (both from ``positions``); its centre of mass is fixed in that frame.
    The reference shock is two bodies (the multibody prismatic pair): the lower
    one turns with the shock line about C, the upper one about A.
    """
    links = link_properties(params, span_mm)
    out = []
    for name, link in links.items():
        names = list(link["points_mm"])
        cg = np.asarray(link["cg_mm"], dtype=float)
        if name == "shock":
            c, a = (np.asarray(link["points_mm"][k], dtype=float) for k in ("C", "A"))
            m, inertia, share = link["mass_kg"], link["inertia_kg_m2"], SHOCK_LOWER_SHARE
            out.append({"mass_kg": m * share, "inertia_kg_m2": inertia * share / 4, "anchor": "C",
                        "axis": ("C", "A"), "cg0_mm": 0.75 * c + 0.25 * a})
            out.append({"mass_kg": m * (1 - share), "inertia_kg_m2": inertia * (1 - share) / 4, "anchor": "A",
                        "axis": ("C", "A"), "cg0_mm": 0.25 * c + 0.75 * a})
            continue
        out.append({"mass_kg": link["mass_kg"], "inertia_kg_m2": link["inertia_kg_m2"], "anchor": names[0],
                    "axis": (names[0], names[1]), "cg0_mm": cg})
    out.append({"mass_kg": params["masses.wheel_kg"], "inertia_kg_m2": 0.0, "anchor": "B", "axis": ("O", "B"),
                "cg0_mm": None})  # spin left out (module doc): a point mass at B
    return out


def _frames(pts: dict, body: dict, i: int) -> tuple[np.ndarray, np.ndarray, float]:
    p, q = (pts[k][i] for k in body["axis"])
    u = (q - p) / np.linalg.norm(q - p)
    return pts[body["anchor"]][i], u, math.atan2(u[1], u[0])


def kinetic_energy_J(params: dict, wt_mm: float, wt_rate_m_per_s: float = 1.0,
                     span_mm: tuple[float, float] | None = None) -> tuple[float, float]:
    """(T, v_B): kinetic energy of the moving parts and axle speed when WT changes at ``wt_rate_m_per_s``.

    Parameters
    ----------
    params : dict
        Flat suspension params.
    wt_mm : float
        Wheel travel of the configuration (mm).
    wt_rate_m_per_s : float
        dWT/dt; T scales with its square, v_B with it.
    span_mm : tuple of float, optional
        ``kinetostatics.positions``'s: the travel span for a geometry known to close over it.

    Returns
    -------
    tuple of float
        T in J and v_B (the axle's full speed, along its arc) in m/s.
    """
    sol = positions(params, np.array([0.0, wt_mm - _H_MM, wt_mm + _H_MM]), span_mm)
    pts = {k: np.asarray(v, dtype=float) for k, v in sol["points"].items()}
    pts["O"] = np.zeros((3, 2))
    # d/dt = dWT/dt d/dWT: a point's mm per mm of WT times m/s is m/s; an angle's
    # rad per mm of WT times the rate in mm/s is rad/s.
    scale = wt_rate_m_per_s / (2 * _H_MM)
    total = 0.0
    for body in _bodies(params, span_mm):
        a0, u0, _ = _frames(pts, body, 0)
        if body["cg0_mm"] is None:
            local = np.zeros(2)
        else:
            d = body["cg0_mm"] - a0
            local = np.array([d @ u0, u0[0] * d[1] - u0[1] * d[0]])
        cgs, angles = [], []
        for i in (1, 2):
            a, u, ang = _frames(pts, body, i)
            cgs.append(a + local[0] * u + local[1] * np.array([-u[1], u[0]]))
            angles.append(ang)
        v = (cgs[1] - cgs[0]) * scale
        omega = math.remainder(angles[1] - angles[0], 2 * math.pi) * scale * 1000.0
        total += 0.5 * body["mass_kg"] * float(v @ v) + 0.5 * body["inertia_kg_m2"] * omega ** 2
    v_b = float(np.linalg.norm(pts["B"][2] - pts["B"][1])) * scale
    return total, v_b


def unsprung_mass_eff_kg(params: dict, wt_mm: float) -> float:
    """Effective unsprung mass at the axle, 2 T / v_B^2, at wheel travel ``wt_mm`` (kg)."""
    t, v_b = kinetic_energy_J(params, wt_mm)
    return 2.0 * t / v_b ** 2


def quarter_car_freqs_hz(sprung_kg: float, unsprung_kg: float, wheel_rate_N_per_m: float,
                         tire_rate_N_per_m: float) -> tuple[float, float]:
    """Undamped natural frequencies (body, wheel hop) of the two-mass quarter car (Hz).

    Sprung mass on the wheel rate, unsprung mass between it and the tire.
    The exact eigenvalues of the 2x2 problem: the body mode tends to
    sqrt(k_w k_t / (k_w + k_t) / m_s) / 2 pi and the wheel hop to
    sqrt((k_w + k_t) / m_u) / 2 pi as m_u / m_s -> 0.
    """
    ms, mu, kw, kt = sprung_kg, unsprung_kg, wheel_rate_N_per_m, tire_rate_N_per_m
    # det(K - w^2 M) = 0: ms mu w^4 - (kw mu + (kw + kt) ms) w^2 + kw kt = 0
    b = kw * mu + (kw + kt) * ms
    disc = math.sqrt(b * b - 4.0 * ms * mu * kw * kt)
    low = 2.0 * kw * kt / (b + disc)      # the small root without cancellation
    high = (b + disc) / (2.0 * ms * mu)
    return math.sqrt(low) / (2 * math.pi), math.sqrt(high) / (2 * math.pi)


def wheel_quantities(params: dict, damper_curve: dict, tire_rate_N_per_m: float, match_k: float = 1.0) -> dict:
    """Every column of :data:`COLUMNS` for one suspension (see module doc).

    Parameters
    ----------
    params : dict
        Flat suspension params (``damper.scale`` applies; default 1).
    damper_curve : dict
        The template's curve ``velocity_m_per_s``, ``force_N`` (before scale and match).
    tire_rate_N_per_m : float
        Tire vertical stiffness.
    match_k : float
        The resolved ``damper.match`` factor (``runspec`` resolves it).

    Returns
    -------
    dict
        Floats keyed by :data:`COLUMNS`. Raises InfeasibleError without a sag.
    """
    sag, sol = at_sag(params)
    lr = float(sol["lever_ratio"][0])
    rate_N_per_m = 1000.0 * float(sol["wheel_rate_N_per_mm"][0])
    curve = effective_curve(damper_curve["velocity_m_per_s"], damper_curve["force_N"],
                            params.get("damper.scale", 1.0), match_k)
    bump, rebound = (c / lr ** 2 for c in low_speed_slopes_N_s_per_m(curve["velocity_m_per_s"], curve["force_N"]))
    ms = statics.suspension_static_load_N(params) / statics.G_M_PER_S2
    t, v_b = kinetic_energy_J(params, sag, span_mm=travel_span_mm(params))  # a sag: it closes over its travel
    # The heave coordinate is WO (dWO/dt = 1 m/s here), so the mass the wheel
    # rate and the tire act on is 2T; the axle's arc makes v_B slightly larger
    # (the two masses are < 0.01 % apart at the shipped sags).
    body, hop = quarter_car_freqs_hz(ms, 2.0 * t, rate_N_per_m, tire_rate_N_per_m)
    critical = 2.0 * math.sqrt(rate_N_per_m * ms) if rate_N_per_m > 0 else math.nan
    return {"sag_kin_mm": float(sag), "lever_ratio_sag": lr, "wheel_rate_sag_N_per_mm": rate_N_per_m / 1000.0,
            "damping_wheel_bump_Ns_per_m": bump, "damping_wheel_rebound_Ns_per_m": rebound,
            "damping_ratio_bump": bump / critical, "damping_ratio_rebound": rebound / critical,
            "sprung_mass_kg": ms, "unsprung_mass_eff_kg": 2.0 * t / v_b ** 2, "body_freq_hz": body,
            "wheel_hop_freq_hz": hop, "damper_match_k": float(match_k)}


__all__ = ["COLUMNS", "kinetic_energy_J", "unsprung_mass_eff_kg", "quarter_car_freqs_hz", "wheel_quantities"]
