"""One 200-point kinetostatic curve per suspension (goal < 10 ms each)."""
from __future__ import annotations

import numpy as np

from suspension import kinetostatics
from suspension.config.templates import load_suspension
from timing import median_s


def main() -> None:
    for name in ("reference", "eccentric"):
        p = load_suspension(name).params
        wt = np.linspace(0.0, p["travel.wheel_travel_mm"], 200)
        t = median_s(lambda: kinetostatics.solve(p, wt))
        print(f"  curve, 200 points, {name:10s}: median {1000 * t:6.2f} ms  (goal < 10 ms)")
