"""Chain drive of a swing arm: tension run, squat point, anti-squat, chain growth, progression.

The quantities every rear-suspension tool reports for a chain-driven swing
arm (Foale, *Motorcycle Handling and Chassis Design*, ch. "Squat"), in frame
coordinates (x forward, y up, origin at the swing-arm pivot O, mm):

- sprocket pitch radius r = p / (2 sin(pi / N)): the roller centres of a
  chain of pitch p on a sprocket of N teeth lie on this circle;
- the chain's tension run is the upper common external tangent of the
  countershaft sprocket (centre S, ``chain.sprocket_*``) and the rear
  sprocket (centred on the axle B);
- the rear contact P lies directly below B at the tire's loaded radius
  under the static rear load (frame pitch over the travel neglected);
- the squat point I is where the tension run's line meets the swing-arm
  line O-B; for parallel lines I is at infinity and the line P-I is
  parallel to both (the limit, computed without a special case);
- anti-squat % = 100 (slope of P-I) / (h / wheelbase), h the laden centre
  of gravity above the ground: 100 % means the chain pull and the swing
  arm's thrust hold the rear up exactly as much as the load transfer
  under acceleration pushes it down;
- chain growth: the open-belt length around both pitch circles minus its
  value at full extension;
- progression % = 100 (LR(0) - LR(full bump)) / LR(0), LR the paper's lever
  ratio dWO/dl: positive for a rising rate.

Numpy only: the study driver writes these as result columns (``COLUMNS``),
``suspension curves`` as curve columns (``CURVE_COLUMNS``). The figure of the
construction is ``suspension curves NAME --plot FILE.png``: its panel "Chain
and squat lines at sag" draws both pitch circles, the tension run, the arm O-B,
their meeting point I and the line P-I (``figures.kinetostatics``).
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

#: The template keys the chain drive reads; a template sets all of them or none (schema).
KEYS = ("chain.front_teeth", "chain.rear_teeth", "chain.pitch_mm", "chain.sprocket_x_mm",
        "chain.sprocket_y_mm", "vehicle.cg_height_mm")
#: Result columns of a run, in the order the tables show them.
COLUMNS = ("anti_squat_sag_pct", "anti_squat_min_pct", "anti_squat_max_pct", "chain_growth_max_mm",
           "progression_pct")
#: Curve columns over the travel (``suspension curves``).
CURVE_COLUMNS = ("contact_x_mm", "contact_y_mm", "squat_point_x_mm", "squat_point_y_mm", "anti_squat_pct",
                 "chain_growth_mm")
#: Lines closer to parallel than this (sine of the angle between them) meet at infinity:
#: far below any real geometry's ~0.05, far above the round-off of a cross product (~1e-16).
PARALLEL_SIN = 1e-12


def has_chain(params: dict) -> bool:
    """Whether ``params`` describe a chain drive (every one of :data:`KEYS` set)."""
    return all(k in params for k in KEYS)


def pitch_radius_mm(pitch_mm: float, teeth: int) -> float:
    """Pitch-circle radius of a sprocket: p / (2 sin(pi / N)).

    Parameters
    ----------
    pitch_mm : float
        Chain pitch (15.875 mm for 520, 525 and 530 chains).
    teeth : int
        Number of teeth, >= 3.
    """
    if teeth < 3:
        raise ValueError(f"a sprocket has at least 3 teeth, got {teeth}")
    return pitch_mm / (2.0 * math.sin(math.pi / teeth))


def _xy(a) -> np.ndarray:
    return np.atleast_2d(np.asarray(a, dtype=float))


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def tension_run_mm(front_xy: ArrayLike, front_r_mm: float, rear_xy: ArrayLike,
                   rear_r_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """Tangent points (front, rear) of the upper common external tangent of two circles.

    The tangent line has the unit normal m pointing up with both centres on
    its lower side at their radii: m . (rear - front) = r_front - r_rear.
    With u the unit vector front -> rear and n its upward normal,
    m = cos(a) n + sin(a) u, sin(a) = (r_front - r_rear) / d.

    Parameters
    ----------
    front_xy, rear_xy : array_like, shape (2,) or (n, 2)
        Sprocket centres [mm] (broadcast against each other).
    front_r_mm, rear_r_mm : float
        Pitch radii [mm].

    Returns
    -------
    (ndarray, ndarray)
        Tangent points on the front and on the rear circle, each (n, 2).

    Raises
    ------
    ValueError
        One circle holds the other (no external tangent), or the centres are
        one above the other (no "upper" run).
    """
    f, r = np.broadcast_arrays(_xy(front_xy), _xy(rear_xy))
    d_vec = r - f
    d = np.hypot(d_vec[:, 0], d_vec[:, 1])
    s = (front_r_mm - rear_r_mm) / d
    if np.any(np.abs(s) >= 1.0):
        raise ValueError("chain: one sprocket's pitch circle holds the other's, they have no common tangent")
    u = d_vec / d[:, None]
    n = np.stack([-u[:, 1], u[:, 0]], axis=1)
    n *= np.where(n[:, 1] >= 0.0, 1.0, -1.0)[:, None]
    if np.any(n[:, 1] <= 1e-9):
        raise ValueError("chain: the sprocket centres are one above the other, no upper run")
    m = np.sqrt(1.0 - s * s)[:, None] * n + s[:, None] * u
    return f + front_r_mm * m, r + rear_r_mm * m


def open_belt_length_mm(front_xy: ArrayLike, front_r_mm: float, rear_xy: ArrayLike, rear_r_mm: float) -> np.ndarray:
    """Length of a closed open belt around two circles: 2 sqrt(d^2 - dr^2) + pi (R + r) + 2 dr asin(dr / d).

    dr = R - r (either sign); the chain's pitch line around both sprockets.
    """
    f, r = np.broadcast_arrays(_xy(front_xy), _xy(rear_xy))
    d = np.hypot(*(r - f).T)
    dr = rear_r_mm - front_r_mm
    if np.any(np.abs(dr) >= d):
        raise ValueError("chain: one sprocket's pitch circle holds the other's")
    return 2.0 * np.sqrt(d * d - dr * dr) + math.pi * (rear_r_mm + front_r_mm) + 2.0 * dr * np.arcsin(dr / d)


def _meeting(pivot, axle, t_front, t_rear):
    """Arm line O + t a against chain line T + s c: cross(a, c), cross(T - O, c), a, O and |a| |c|."""
    o, b, tf, tr = np.broadcast_arrays(_xy(pivot), _xy(axle), _xy(t_front), _xy(t_rear))
    a, c = b - o, tr - tf
    return _cross(a, c), _cross(tf - o, c), a, o, np.hypot(*a.T) * np.hypot(*c.T)


def squat_point_mm(pivot_xy: ArrayLike, axle_xy: ArrayLike, t_front: np.ndarray, t_rear: np.ndarray) -> np.ndarray:
    """Where the tension run's line meets the swing-arm line, (n, 2) [mm]; NaN where they are parallel."""
    den, num, a, o, scale = _meeting(pivot_xy, axle_xy, t_front, t_rear)
    parallel = np.abs(den) <= PARALLEL_SIN * scale
    t = num / np.where(parallel, 1.0, den)
    return np.where(parallel[:, None], np.nan, o + t[:, None] * a)


def anti_squat_pct(contact_xy: ArrayLike, pivot_xy: ArrayLike, axle_xy: ArrayLike, t_front: np.ndarray,
                   t_rear: np.ndarray, cg_height_mm: float,
                   wheelbase_mm: float) -> np.ndarray:
    """Anti-squat [%]: 100 (slope of contact -> squat point) / (cg height / wheelbase).

    The direction P -> I is taken as den (O - P) + num a (den, num as in
    :func:`_meeting`, I = O + (num / den) a), which is (I - P) times den: the
    slope is the same, and it stays finite as den -> 0, where it tends to the
    direction a of the (parallel) lines. NaN when the two lines coincide.
    """
    den, num, a, o, _ = _meeting(pivot_xy, axle_xy, t_front, t_rear)
    p = np.broadcast_to(_xy(contact_xy), o.shape)
    v = den[:, None] * (o - p) + num[:, None] * a
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(np.hypot(*v.T) > 0.0, v[:, 1] / v[:, 0], np.nan)
    return 100.0 * slope * wheelbase_mm / cg_height_mm


def progression_pct(lever_ratio: ArrayLike) -> float:
    """100 (LR at full extension - LR at full bump) / LR at full extension, from a curve over the travel."""
    lr = np.asarray(lever_ratio, dtype=float)
    return float(100.0 * (lr[0] - lr[-1]) / lr[0])


def loaded_radius_mm(params: dict, tire: dict) -> float:
    """Tire radius under the static rear load (paper Eq. 2): R0 - F / k_t [mm]."""
    from suspension.kinetostatics.statics import rear_static_load_N

    return 1000.0 * float(tire["radius_m"]) - 1000.0 * rear_static_load_N(params) / float(
        tire["vertical.stiffness_N_per_m"])


def drive_curves(params: dict, axle_xy: ArrayLike, loaded_radius: float) -> dict[str, np.ndarray]:
    """:data:`CURVE_COLUMNS` at the axle positions ``axle_xy`` (chain growth from the axle at full extension).

    Parameters
    ----------
    params : dict
        Flat suspension params with every one of :data:`KEYS`.
    axle_xy : array_like, shape (n, 2)
        Axle B over the travel [mm], frame coordinates.
    loaded_radius : float
        Tire radius at the static load [mm] (:func:`loaded_radius_mm`).
    """
    b = _xy(axle_xy)
    s = np.array([params["chain.sprocket_x_mm"], params["chain.sprocket_y_mm"]], dtype=float)
    r_front = pitch_radius_mm(params["chain.pitch_mm"], int(params["chain.front_teeth"]))
    r_rear = pitch_radius_mm(params["chain.pitch_mm"], int(params["chain.rear_teeth"]))
    tf, tr = tension_run_mm(s, r_front, b, r_rear)
    contact = b - np.array([0.0, loaded_radius])
    squat = squat_point_mm(np.zeros(2), b, tf, tr)
    from suspension.kinetostatics.swingarm import axle_extended_mm

    length = open_belt_length_mm(s, r_front, b, r_rear)
    extended = open_belt_length_mm(s, r_front, axle_extended_mm(params["swingarm.length_mm"],
                                                                params["travel.wo_extended_mm"]), r_rear)
    return {"contact_x_mm": contact[:, 0], "contact_y_mm": contact[:, 1],
            "squat_point_x_mm": squat[:, 0], "squat_point_y_mm": squat[:, 1],
            "anti_squat_pct": anti_squat_pct(contact, np.zeros(2), b, tf, tr, params["vehicle.cg_height_mm"],
                                             params["vehicle.wheelbase_mm"]),
            "chain_growth_mm": length - extended[0]}


def drive_quantities(params: dict, tire: dict, sag_mm: float, step_mm: float = 2.0) -> dict[str, float]:
    """:data:`COLUMNS` of one suspension: anti-squat at sag and its range, chain growth, progression.

    Parameters
    ----------
    params : dict
        Flat suspension params; without a chain drive (:func:`has_chain`) only
        the progression is a number, the other columns NaN.
    tire : dict
        Flat tire template (``radius_m``, ``vertical.stiffness_N_per_m``).
    sag_mm : float
        Kinetostatic sag (WT) [mm]; NaN gives a NaN anti-squat at sag.
    step_mm : float
        WT grid of the range and the growth's maximum (the study curves' 2 mm:
        anti-squat and growth are smooth on the scale of tens of mm).

    Returns
    -------
    dict
        Floats keyed by :data:`COLUMNS`. Raises InfeasibleError when the loop does not close.
    """
    travel = float(params["travel.wheel_travel_mm"])
    n = max(int(math.ceil(travel / step_mm - 1e-9)), 1)
    grid = np.linspace(0.0, travel, n + 1)
    lever, axle = _on_travel(params, grid, sag_mm if math.isfinite(sag_mm) else 0.0)
    out = dict.fromkeys(COLUMNS, math.nan)
    out["progression_pct"] = progression_pct(lever)
    if not has_chain(params):
        return out
    curves = drive_curves(params, axle, loaded_radius_mm(params, tire))
    over = curves["anti_squat_pct"][:-1]
    out.update(anti_squat_sag_pct=float(curves["anti_squat_pct"][-1]) if math.isfinite(sag_mm) else math.nan,
               anti_squat_min_pct=float(np.min(over)), anti_squat_max_pct=float(np.max(over)),
               chain_growth_max_mm=float(np.max(curves["chain_growth_mm"][:-1])))
    return out

def _on_travel(params: dict, grid: np.ndarray, wt_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """The lever ratio on ``grid`` and the axle on ``grid`` and at ``wt_mm`` (its last row).

    From the feasibility check's solve and the sag's when they hold these WTs
    (a study run's pre-pass has solved both; the axle is a function of the WT
    alone), else one solve of them all. InfeasibleError when the loop does not close.
    """
    from suspension.kinetostatics import axle_on_grid, check_with_curves, sag_solution, solve

    checked = check_with_curves(params)[1]
    part = None if checked is None else axle_on_grid(checked, grid)
    if part is not None:
        sag, at_sag = sag_solution(params)
        if wt_mm == 0.0:
            return part[0], np.concatenate([part[1], part[1][:1]])
        if at_sag is not None and sag == wt_mm:
            b = at_sag["points"]["B"]
            return part[0], np.concatenate([part[1], b])
    sol = solve(params, np.append(grid, wt_mm))
    return sol["lever_ratio"][:-1], sol["points"]["B"]


__all__ = ["KEYS", "COLUMNS", "CURVE_COLUMNS", "has_chain", "pitch_radius_mm", "tension_run_mm",
           "open_belt_length_mm", "squat_point_mm", "anti_squat_pct", "progression_pct", "loaded_radius_mm",
           "drive_curves", "drive_quantities"]
