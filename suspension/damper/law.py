"""The damper curve a suspension actually runs: ``damper.scale`` and ``damper.match``.

The damper's home: its curve file (:mod:`.curve_file`) and this law; k, the
lever ratios' quotient at sag, is the kinetostatics' (``kinetostatics.damper_match``).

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

import math

import numpy as np
from numpy.typing import ArrayLike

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
