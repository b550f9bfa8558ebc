"""Wheel load by virtual work (Eq. 1), the static load (Eq. 2) and the sag.

Massless mechanism: the vertical axle force F_B that holds the shock force F
satisfies F_B dWO = F d(compression), so F_B = F |dl/dWO| (Eq. 1 in the limit
of small increments). The lever ratio is the paper's dWO/dl.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

G_M_PER_S2 = 9.81


def rear_static_load_N(p: dict) -> float:
    """Static rear tire-road load, paper Eq. 2.

    The paper writes F_p p / i with p measured from the rear contact, which is
    the front wheel's share; the moment balance about the front contact gives
    F_p (i - p) / i, which we use, with both a and p measured from the rear
    contact as the paper defines them.
    """
    i = p["vehicle.wheelbase_mm"]
    f_p = p["vehicle.mass_kg"] * G_M_PER_S2
    f_pr = p["vehicle.payload_kg"] * G_M_PER_S2
    return f_pr * (i - p["vehicle.payload_from_rear_mm"]) / i + f_p * (i - p["vehicle.cg_from_rear_mm"]) / i


def unsprung_weight_N(p: dict) -> float:
    """Weight carried by the tire but not by the shock: wheel, and the share of
    the swing arm's weight that its pivot does not take (lever rule)."""
    share = p["masses.swingarm_kg"] * p["masses.swingarm_cg_from_pivot_mm"] / p["swingarm.length_mm"]
    return (p["masses.wheel_kg"] + share) * G_M_PER_S2


def suspension_static_load_N(p: dict) -> float:
    """The part of the static rear load that the suspension carries at the axle."""
    return rear_static_load_N(p) - unsprung_weight_N(p)


def wheel_load_N(force_N: ArrayLike, dl_dwo: ArrayLike) -> np.ndarray:
    """Eq. 1: axle force in equilibrium with the shock force."""
    return np.asarray(force_N) * np.abs(dl_dwo)


def lever_ratio(dl_dwo: ArrayLike) -> np.ndarray:
    """dWO/dl as the paper defines it (magnitude)."""
    return 1.0 / np.abs(dl_dwo)
