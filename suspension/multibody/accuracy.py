"""Step convergence: a run's peaks against a finer-step run.

Two checks. ``peak_errors`` compares the sampled signals per obstacle passage
(each bump's window plus its ring-down, so an error at one bump is not hidden by a
larger peak at another) on one shared output grid: forces and accelerations within
1 %, displacements within 0.2 mm of a 10x finer step. ``metric_errors`` compares
what a result table holds -- peak metrics and each lift-off interval -- against a
run with the fine step at ``REFERENCE_BUMP_STEP_S`` sampled at ``REFERENCE_SAMPLE_HZ``,
so a peak missed between output samples shows (the accuracy asked of the default settings:
metrics within 0.3 %, lift-off edges within 0.2 ms of simulated time).
Pure numpy.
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
    out["rest_step_s"] = solver["rest_step_s"] / factor
    out["tail_step_s"] = solver["tail_step_s"] / factor
    return out


#: The reference run of ``metric_errors``: obstacle step and output rate.
REFERENCE_BUMP_STEP_S, REFERENCE_SAMPLE_HZ = 1e-4, 10000.0
#: Peak metrics compared relatively by ``metric_errors``.
PEAK_METRICS = ("tire_load_max_N", "wheel_acc_max_ms2", "wheel_acc_up_max_ms2", "wheel_acc_down_max_ms2",
                "wheel_height_max_mm", "wheel_rise_max_mm")


def reference_solver(solver: dict) -> dict:
    """Solver settings of the accuracy reference: obstacle step and its tail 1e-4 s, output at 10 kHz.

    The tail is refined too: a lift-off on a sharp bump ends by landing there.
    """
    return {**solver, "bump_step_s": min(REFERENCE_BUMP_STEP_S, solver["bump_step_s"]),
            "tail_step_s": min(REFERENCE_BUMP_STEP_S, solver["tail_step_s"]),
            "sample_hz": REFERENCE_SAMPLE_HZ}


def metric_errors(run: dict, ref: dict) -> dict:
    """Relative errors of the peak metrics and the worst lift-off edge error of ``run`` against ``ref``.

    Returns {"<metric>_rel" for each of PEAK_METRICS, "liftoff_edge_s": the largest
    difference between matching lift-off starts or ends [s] (inf when the runs lift off
    a different number of times), "liftoff_count", "worst_peak_rel"}.
    """
    out = {}
    for name in PEAK_METRICS:
        a, b = run["metrics"][name], ref["metrics"][name]
        out[f"{name}_rel"] = abs(a - b) / max(abs(b), 1e-12)
    la, lb = run["extremes"]["liftoff_intervals_s"], ref["extremes"]["liftoff_intervals_s"]
    out["liftoff_count"] = len(lb)
    if len(la) != len(lb):
        out["liftoff_edge_s"] = float("inf")
    else:
        out["liftoff_edge_s"] = max((max(abs(a0 - b0), abs(a1 - b1)) for (a0, a1), (b0, b1) in zip(la, lb)),
                                    default=0.0)
    out["worst_peak_rel"] = max(out[f"{n}_rel"] for n in PEAK_METRICS)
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
