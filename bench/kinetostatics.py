"""One 200-point kinetostatic curve per suspension (goal < 10 ms each).

The eccentric's solver remembers the coarse scan of a geometry (issue 24), so
its curve is timed twice: a geometry seen before, and a new one (the scan
forgotten before each call, as for every geometry of a geometry sweep).
"""
from __future__ import annotations

import numpy as np

from suspension import kinetostatics
from suspension.config.templates import load_suspension
from timing import median_s


def _new_geometry(p: dict, wt) -> None:
    kinetostatics.forget()
    kinetostatics.solve(p, wt)


def main() -> None:
    for name in ("reference", "eccentric"):
        p = load_suspension(name).params
        wt = np.linspace(0.0, p["travel.wheel_travel_mm"], 200)
        t = median_s(lambda: kinetostatics.solve(p, wt))
        new = f", new geometry {1000 * median_s(lambda: _new_geometry(p, wt)):6.2f} ms" if name == "eccentric" else ""
        print(f"  curve, 200 points, {name:10s}: median {1000 * t:6.2f} ms{new}  (goal < 10 ms)")
