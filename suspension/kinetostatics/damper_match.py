"""The damper curve a suspension actually runs: ``damper.scale`` and ``damper.match``.

A template names a force-velocity curve F(v) at the shaft (v > 0 bump, m/s;
F in N). Two keys turn it into the curve G(v) the shock applies:

``damper.scale`` s multiplies the force: G(v) = s F(v).

``damper.match: wheel`` gives this suspension the *reference's* damping at
the wheel, at every speed. The wheel force of a damper at axle speed w is
G(w / LR) / LR (LR = dWO/dl, the lever ratio at sag). Asking it to equal
the reference's F(w / LR_ref) / LR_ref gives

    G(v) = k F(k v),   k = LR_this / LR_ref   (both at their kinetostatic sags),

so with both keys G(v) = s k F(k v). A piecewise-linear table maps to a
piecewise-linear table (points v_i / k, s k F_i), and the continued end
slopes map the same way, so the multibody shock evaluates G as exactly as F.
``match: none`` is k = 1. Pure numpy: the study driver resolves k once per run
spec and stores it as a number (``damper_match_k``), the shock only reads it.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the package imports this module's users; the type only for checkers
    from suspension.kinetostatics import KinematicSolution

import math

import numpy as np
from numpy.typing import ArrayLike

from suspension.core.errors import InfeasibleError

MATCH_CHOICES = ("none", "wheel")


def effective_curve(velocity_m_per_s: ArrayLike, force_N: ArrayLike, scale: float = 1.0,
                    match_k: float = 1.0) -> dict:
    """Points of G(v) = scale * k * F(k v) from the points of F.

    Parameters
    ----------
    velocity_m_per_s, force_N : array-like
        The template's curve F (strictly increasing velocities through 0).
    scale : float
        ``damper.scale`` (> 0).
    match_k : float
        k = LR_this / LR_reference at sag (> 0); 1 for ``damper.match: none``.

    Returns
    -------
    dict
        ``velocity_m_per_s`` and ``force_N`` as float lists.
    """
    if not (scale > 0.0 and match_k > 0.0 and math.isfinite(scale) and math.isfinite(match_k)):
        raise ValueError(f"damper scale and match factor must be finite and > 0, got {scale!r}, {match_k!r}")
    v = np.asarray(velocity_m_per_s, dtype=float) / match_k
    f = np.asarray(force_N, dtype=float) * (scale * match_k)
    return {"velocity_m_per_s": v.tolist(), "force_N": f.tolist()}


def low_speed_slopes_N_s_per_m(velocity_m_per_s: ArrayLike, force_N: ArrayLike) -> tuple[float, float]:
    """(bump, rebound) slopes of a piecewise-linear curve just above and just below v = 0.

    Returns
    -------
    tuple of float
        dF/dv at 0+ (bump) and 0- (rebound), N s/m at the shaft.
    """
    v, f = np.asarray(velocity_m_per_s, dtype=float), np.asarray(force_N, dtype=float)
    slopes = np.diff(f) / np.diff(v)
    # Segment i spans [v_i, v_i+1]; bump: the one with v_i <= 0 < v_i+1, rebound: v_i < 0 <= v_i+1.
    bump = int(np.searchsorted(v, 0.0, side="right")) - 1
    rebound = int(np.searchsorted(v, 0.0, side="left")) - 1
    bump = min(max(bump, 0), slopes.size - 1)
    rebound = min(max(rebound, 0), slopes.size - 1)
    return float(slopes[bump]), float(slopes[rebound])


def at_sag(params: dict) -> tuple[float, KinematicSolution]:
    """(sag WT in mm, ``solve`` at the sag) of a suspension; InfeasibleError without a sag."""
    from suspension.kinetostatics import sag_mm, solve, travel_span_mm

    sag = sag_mm(params)
    if not math.isfinite(sag):
        raise InfeasibleError("no static sag within the travel (the full travel does not carry the static load)")
    # Finite: the sag's solve over the whole travel closed, so the sag's own solve follows its coarse curve.
    return sag, solve(params, [sag], span_mm=travel_span_mm(params))


def lever_ratio_at_sag(params: dict) -> tuple[float, float]:
    """(sag WT in mm, lever ratio dWO/dl there) of a suspension; InfeasibleError without a sag."""
    sag, sol = at_sag(params)
    return sag, float(sol["lever_ratio"][0])


def match_k(params: dict, reference_params: dict | None) -> float:
    """k of ``damper.match`` for ``params``: 1 for ``none``, LR_this / LR_reference at sag for ``wheel``.

    Raises
    ------
    InfeasibleError
        ``wheel`` and either suspension has no static sag within its travel.
    ValueError
        ``wheel`` without a reference.
    """
    match = params.get("damper.match", "none")
    if match == "none":
        return 1.0
    if match != "wheel":
        raise ValueError(f"damper.match: must be one of {', '.join(MATCH_CHOICES)}; got {match!r}")
    if reference_params is None:
        raise ValueError("damper.match: wheel needs a reference suspension")
    try:
        _, lr_this = lever_ratio_at_sag(params)
    except InfeasibleError as err:
        raise InfeasibleError(f"damper.match: wheel: {err.reason}") from None
    try:
        _, lr_ref = lever_ratio_at_sag(reference_params)
    except InfeasibleError as err:
        raise InfeasibleError(f"damper.match: wheel: the reference has {err.reason}") from None
    return lr_this / lr_ref


__all__ = ["MATCH_CHOICES", "effective_curve", "low_speed_slopes_N_s_per_m", "at_sag", "lever_ratio_at_sag", "match_k"]
