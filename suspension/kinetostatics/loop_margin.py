"""How far an eccentric geometry is from moving freely, graded even where it cannot.

``kinetostatics.check`` answers yes or no. An optimiser that starts from (or
steps into) a geometry whose loop does not close needs more: a number that
is continuous across the feasibility boundary, so that its gradient points
back towards closing geometries. We scan the eccentric angle at each WT (the
same closure residual the position solver uses) and return, per WT:

* where the loop closes: the crank-rod transmission angle (deg) of the root
  on the template's branch -- the two closures are mirror images about F-D,
  so the branch only picks the sign;
* where it does not close: minus ``GAP_DEG_PER_MM`` times the smallest rod
  length error over a full turn of the eccentric.

At the boundary both tend to zero (the rod is stretched straight along the
crank: a dead point), so the measure is continuous there. It does not follow
the branch in WT, so it cannot see a branch change between two closing WTs;
``kinetostatics.check`` still has the last word on a finished design.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from suspension.kinetostatics.eccentric import closure, points, sin_transmission
from suspension.kinetostatics.swingarm import complex_step

GAP_DEG_PER_MM = 5.0  # weight of a rod-length gap against a transmission deficit
_SCAN_POINTS = 361
_NEWTON_STEPS = 4


def transmission_margin_deg(p: dict, wt_mm: ArrayLike) -> np.ndarray:
    """Signed transmission angle (deg) at each WT; negative where the loop does not close."""
    wt = np.atleast_1d(np.asarray(wt_mm, dtype=float))
    wo = p["travel.wo_extended_mm"] + wt
    grid = np.linspace(-np.pi, np.pi, _SCAN_POINTS)
    res = closure(p, wo[:, None], grid[None, :])
    rows, k = np.nonzero(np.sign(res[:, :-1]) * np.sign(res[:, 1:]) < 0)
    r0, r1 = res[rows, k], res[rows, k + 1]
    psi = grid[k] - r0 * (grid[k + 1] - grid[k]) / (r1 - r0)
    # A few Newton steps make the root (and so the angle) smooth in the parameters:
    # a bare linear interpolation would kink whenever a root crosses a grid node.
    for _ in range(_NEWTON_STEPS):
        dr = complex_step(lambda x: closure(p, wo[rows], x), psi)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = closure(p, wo[rows], psi) / dr
        psi = psi - np.where(np.isfinite(step), np.clip(step, -0.05, 0.05), 0.0)
    sin_mu = p["geometry.branch"] * sin_transmission(p, points(p, wo[rows], psi))
    best = np.full(wt.size, -np.inf)
    np.maximum.at(best, rows, np.clip(sin_mu, -1.0, 1.0))
    out = np.degrees(np.arcsin(np.clip(best, -1.0, 1.0)))
    gap = np.min(np.abs(res), axis=1)
    return np.where(np.isfinite(best), out, -GAP_DEG_PER_MM * gap)
