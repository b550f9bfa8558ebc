"""Can this geometry move over its whole travel? A cheap pre-pass for studies.

A geometry is infeasible when the eccentric loop does not close somewhere, when
it passes or nears a dead point, or when the travel needs more shock stroke
than the damper has. The transmission limit is the angle between the crank FE
and the rod DE below which the rod can no longer turn the eccentric reliably:
at 0 deg the mechanism locks (dead point) and small errors flip the branch;
20 deg is the customary minimum for linkages (``limits.transmission_min_deg``).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from suspension.core.errors import InfeasibleError


@dataclass(frozen=True)
class Feasibility:
    feasible: bool
    reason: str = ""
    wt_mm: float | None = None

    def raise_if_infeasible(self) -> None:
        if not self.feasible:
            raise InfeasibleError(self.reason, self.wt_mm)


def assess(p: dict, sol: Mapping[str, Any]) -> Feasibility:
    """Check a position solution over the travel (see kinetostatics.solve)."""
    wt = sol["wt_mm"]
    mu = sol["transmission_deg"]
    limit = p.get("limits.transmission_min_deg", 20.0)
    bad = np.flatnonzero(mu < limit)
    if bad.size:
        i = bad[0]
        return Feasibility(False, f"transmission angle {mu[i]:.1f} deg below the {limit:g} deg limit "
                                  "(near a dead point)", float(wt[i]))
    over = np.flatnonzero(sol["compression_mm"] > p["damper.stroke_mm"] + 1e-9)
    if over.size:
        i = over[0]
        return Feasibility(False, f"shock compression {sol['compression_mm'][i]:.1f} mm exceeds the "
                                  f"stroke {p['damper.stroke_mm']:g} mm", float(wt[i]))
    if np.any(np.diff(sol["shock_length_mm"]) >= 0):
        i = int(np.flatnonzero(np.diff(sol["shock_length_mm"]) >= 0)[0])
        return Feasibility(False, "the shock does not shorten as the wheel rises", float(wt[i]))
    return Feasibility(True)
