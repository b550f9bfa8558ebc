"""The swing-arm pivot moved up in the frame, as the template keys that say it.

Template points are in pivot coordinates (origin at the swing-arm pivot O). A
pivot raised by d in the frame, with the engine, the ride height and the
centre of gravity kept, changes three things relative to O:

- the countershaft sprocket (in the engine) is d lower: ``chain.sprocket_y_mm`` minus d;
- the axle stays at its height in the frame, so ``travel.wo_extended_mm``
  (its y at full extension) is minus d: the arm is steeper by the angle t
  that takes the extended axle there (its length kept);
- the linkage is re-placed with the arm, as a designer moving the pivot
  would: every linkage point, on the arm (``swingarm.C_*``) and on the frame
  (``frame.*``: the shock's upper eye A, the eccentric's pivot F), turns by t
  about O. The linkage then works as designed (at full extension it is the
  same linkage, turned), and what changes besides the anti-squat is only the
  direction of the wheel's travel relative to the linkage.

Left out: the axle's fore-aft shift along the arm's arc (< 1 mm per 10 mm of
d at the shipped angles, so the wheelbase is kept). Foale's first lever on
anti-squat: a higher pivot raises the swing-arm line and with it the squat
point. Pure Python. The rows of ``studies/swingarm_pivot.yaml`` are these
overrides of the shipped templates (``tests/unit/test_pivot_move.py`` holds
them and prints them when they differ).
"""
from __future__ import annotations

import math

from suspension.kinetostatics.swingarm import axle_extended_mm


def moved_pivot(params: dict, raise_mm: float) -> dict[str, float]:
    """The overrides that raise the swing-arm pivot by ``raise_mm`` in the frame (see module doc).

    Parameters
    ----------
    params : dict
        Flat suspension params.
    raise_mm : float
        Pivot raise in the frame [mm]; negative lowers it.

    Returns
    -------
    dict
        ``{key: value}`` for every key that changes, rounded to 1e-6 mm
        (exact enough for any geometry, short enough for a study file).

    Raises
    ------
    ValueError
        The axle would leave the arm's reach (|WO| >= length).
    """
    d = float(raise_mm)
    length, wo0 = float(params["swingarm.length_mm"]), float(params["travel.wo_extended_mm"])
    wo1 = wo0 - d
    if abs(wo1) >= length:
        raise ValueError(f"pivot raise {d:g} mm: the axle at full extension (WO {wo1:g} mm) is out of the arm's reach")
    b0, b1 = axle_extended_mm(length, wo0), axle_extended_mm(length, wo1)
    turn = math.atan2(b1[1], b1[0]) - math.atan2(b0[1], b0[0])
    c, s = math.cos(turn), math.sin(turn)
    out: dict[str, float] = {}
    for key in params:
        if key.startswith(("frame.", "swingarm.C_")) and key.endswith("_x_mm"):
            y_key = key[:-len("_x_mm")] + "_y_mm"
            x, y = float(params[key]), float(params[y_key])
            out[key], out[y_key] = c * x - s * y, s * x + c * y
    out["travel.wo_extended_mm"] = wo1
    if "chain.sprocket_y_mm" in params:
        out["chain.sprocket_y_mm"] = float(params["chain.sprocket_y_mm"]) - d
    return {k: round(v, 6) + 0.0 for k, v in out.items()}  # + 0.0: no -0.0 in a study file


__all__ = ["moved_pivot"]
