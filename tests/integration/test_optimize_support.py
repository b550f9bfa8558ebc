"""Test double for optimisation runs: ZDT1 in two variables, importable by worker processes.

The two variables are template keys that the kinetostatics never reads (the
wheel's and the swing arm's inertia), so every trial passes the pre-pass
with the shipped geometry and only the simulated numbers differ:

    x1 = wheel_inertia - 0.5, x2 = swingarm_inertia - 0.1   (both in [0, 1])
    f1 = x1, g = 1 + 9 x2, f2 = g (1 - sqrt(f1 / g))        (ZDT1, n = 2)

The Pareto front is x2 = 0, f2 = 1 - sqrt(f1). ``tire_load_min_N`` = 300 - 100 f1
makes "tire_load_min_N >= 270" cut the front at f1 = 0.3.
"""
from __future__ import annotations

import math
import os
import time

TARGET = "test_optimize_support:zdt1"
X1_KEY, X2_KEY = "masses.wheel_inertia_kg_m2", "masses.swingarm_inertia_kg_m2"
X1_LOW, X2_LOW = 0.5, 0.1
DELAY_ENV = "FAKE_SIMULATE_S"


def objectives(x1: float, x2: float) -> tuple[float, float]:
    g = 1.0 + 9.0 * x2
    return x1, g * (1.0 - math.sqrt(x1 / g))


def zdt1(spec: dict) -> dict:
    p = spec["params"]
    x1 = min(max(p[X1_KEY] - X1_LOW, 0.0), 1.0)
    x2 = min(max(p[X2_KEY] - X2_LOW, 0.0), 1.0)
    f1, f2 = objectives(x1, x2)
    time.sleep(float(os.environ.get(DELAY_ENV, "0")))
    return {"metrics": {"wheel_acc_max_ms2": f1, "wheel_rise_max_mm": f2, "tire_load_min_N": 300.0 - 100.0 * f1,
                        "shock_travel_max_mm": 50.0 + 10.0 * x2},
            "signals": {"t_s": [0.0, 0.5, 1.0], "wheel_y_mm": [0.0, f1, f2], "wheel_ay_ms2": [0.0, f2, f1]},
            "static": {}}
