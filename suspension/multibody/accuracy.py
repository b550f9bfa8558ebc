"""Step convergence: peak values per obstacle of a run against a finer-step run.

The issue's accuracy target is on peaks: forces and accelerations within 1 %
and displacements within 0.2 mm of a 10x finer step. Peaks are compared per
obstacle passage (each bump's window plus its ring-down), so an error at one
bump is not hidden by a larger peak at another. Pure numpy.
"""
from __future__ import annotations

import numpy as np

#: Signals whose peaks are compared relatively (force, acceleration) ...
RELATIVE = ("tire_fz_N", "wheel_ay_ms2", "tire_fx_N")
#: ... and absolutely (displacement, mm).
ABSOLUTE = ("wheel_y_mm", "shock_length_mm")


def finer(solver: dict, factor: float = 10.0) -> dict:
    """Solver settings with every step divided by ``factor``."""
    out = dict(solver)
    out["step_s"] = solver["step_s"] / factor
    out["bump_step_s"] = solver["bump_step_s"] / factor
    return out


def peak_errors(run: dict, ref: dict, windows_s: list[tuple[float, float]]) -> dict:
    """Worst per-window peak errors of ``run`` against ``ref`` (both simulate() results).

    Returns {"<signal>_rel": worst relative error of max |x|, "<signal>_mm": worst
    absolute error of max x and min x, "worst_force_acc_rel", "worst_disp_mm"}.
    """
    a, b = run["signals"], ref["signals"]
    t = a["t_s"]
    if t.shape != b["t_s"].shape or np.max(np.abs(t - b["t_s"])) > 1e-9:
        raise ValueError("peak_errors: both runs must be sampled on the same grid")
    out = {}
    for name in RELATIVE:
        worst = 0.0
        for t0, t1 in windows_s:
            m = (t >= t0) & (t <= t1)
            pa, pb = np.max(np.abs(a[name][m])), np.max(np.abs(b[name][m]))
            worst = max(worst, abs(pa - pb) / max(pb, 1e-12))
        out[f"{name}_rel"] = worst
    for name in ABSOLUTE:
        worst = 0.0
        for t0, t1 in windows_s:
            m = (t >= t0) & (t <= t1)
            worst = max(worst, abs(np.max(a[name][m]) - np.max(b[name][m])),
                        abs(np.min(a[name][m]) - np.min(b[name][m])))
        out[f"{name}_mm"] = worst
    out["worst_force_acc_rel"] = max(out["tire_fz_N_rel"], out["wheel_ay_ms2_rel"])
    out["worst_disp_mm"] = max(out["wheel_y_mm_mm"], out["shock_length_mm_mm"])
    return out
