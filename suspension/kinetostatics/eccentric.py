"""Novel suspension: damper C-H-G with an eccentric link EFG in its head.

Paper section 2.1, Fig. 3. The damper's lower body carries C (hinged on the
swing arm), H (where the upper body slides) and D (DH from H, on the line C-H);
the upper body carries G. The eccentric EFG turns about F on the frame, with
FG and FE at the angle omega; the connecting rod DE closes the loop. One
unknown, the eccentric's angle psi (direction of FG), is found from the rod
length for each wheel ordinate; everything else follows explicitly.

Convention: E lies omega counter-clockwise from G about F (seen with x forward,
y up). ``geometry.branch`` picks the assembly closure by the sign of the
transmission: +1 when the rod's pull on E turns the eccentric counter-clockwise.

How :func:`solve` finds psi (cheaply, because a sweep solves many new geometries,
and with the answers of the full scan): the rod-length residual bracketed over 721 angles at
coarse wheel travels 5 mm apart, the branch's root followed from full extension
(``eccentric_scan``: a window of those angles around the previous root where
that provably gives the full scan's roots, the full scan otherwise), then
Newton at every requested travel from a cubic start through the refined coarse
roots. The residual, its slope and the lever's derivatives are written out on
plain float arrays (``eccentric_loop``) instead of the point dictionaries and
complex steps of :func:`points`, which stay as the readable definition (and the
loop margin's). The coarse curve is remembered per geometry and span
(:func:`_coarse`), so a geometry's check, sag and start positions scan once.
The 2026-12-22 solver is kept in ``tests/frozen_eccentric_scan.py``; the tests
hold the curves within 1e-9 of it and the shipped designs' verdicts equal.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from suspension.core.errors import InfeasibleError
from suspension.core.value_keys import negative_zero
from suspension.kinetostatics.eccentric_loop import Loop, newton
from suspension.kinetostatics.eccentric_scan import both_ways_roots, branch_roots
from suspension.kinetostatics.swingarm import axle_mm, cross, norm, rotate_with_arm

_COARSE_STEP_MM = 5.0
#: Coarse curves remembered per process (a few hundred bytes each; see :func:`_coarse`).
MEMO_SPANS = 256
_MEMO: dict = {}


def points(p: dict, wo_mm: ArrayLike, psi: np.ndarray) -> dict[str, np.ndarray]:
    """All mechanism points for wheel ordinate(s) and eccentric angle(s)."""
    f = np.array([p["frame.F_x_mm"], p["frame.F_y_mm"]])
    omega = np.deg2rad(p["geometry.omega_deg"])
    c = rotate_with_arm((p["swingarm.C_x_mm"], p["swingarm.C_y_mm"]),
                        p["swingarm.length_mm"], p["travel.wo_extended_mm"], wo_mm)
    g = f + p["geometry.FG_mm"] * np.stack([np.cos(psi), np.sin(psi)], axis=-1)
    e = f + p["geometry.EF_mm"] * np.stack([np.cos(psi + omega), np.sin(psi + omega)], axis=-1)
    u = (g - c) / norm(g - c)[..., None]
    d = c + (p["geometry.CH_mm"] - p["geometry.DH_mm"]) * u
    h = c + p["geometry.CH_mm"] * u
    return {"C": c, "D": d, "E": e, "F": np.broadcast_to(f, np.shape(c)), "G": g, "H": h}


def closure(p: dict, wo_mm: ArrayLike, psi: np.ndarray) -> np.ndarray:
    """Rod-length residual |E - D| - DE in mm (zero when the loop is closed)."""
    pts = points(p, wo_mm, psi)
    return norm(pts["E"] - pts["D"]) - p["geometry.DE_mm"]


def sin_transmission(p: dict, pts: dict[str, np.ndarray]) -> np.ndarray:
    """sin of the angle between the crank FE and the rod ED, signed."""
    return cross(pts["E"] - pts["F"], pts["D"] - pts["E"]) / (p["geometry.EF_mm"] * p["geometry.DE_mm"])


def _coarse_rows(loop: Loop, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """The branch's psi at coarse WTs from ``lo`` to ``hi`` (mm, lo <= 0 <= hi)."""
    # Coarse rows start at full extension so the branch is picked where the template defines it.
    up = np.linspace(0.0, hi, max(2, int(np.ceil(hi / _COARSE_STEP_MM)) + 1))
    down = np.linspace(0.0, lo, max(2, int(np.ceil(-lo / _COARSE_STEP_MM)) + 1))[1:] if lo < 0 else np.empty(0)
    if hi == 0.0 and not down.size:  # full extension alone (the link table's): two equal rows, one root
        return up, np.repeat(branch_roots(loop, up[:1]), 2)
    if not down.size:
        return up, branch_roots(loop, up)
    psi_up, psi_dn = both_ways_roots(loop, up, down)
    return np.concatenate([down[::-1], up]), np.concatenate([psi_dn[::-1], psi_up])


def _seeds(loop: Loop, lo: float, hi: float) -> tuple:
    """Newton's start over the span: (coarse WT, psi there, dpsi/dWT there or None).

    The coarse roots refined and their slopes (implicit function: dpsi/dWO =
    -(dr/dWO) / (dr/dpsi)) make a cubic Hermite start that Newton finishes in
    one or two steps instead of four or five from the bracketing's linear
    interpolation; both converge to the same root. Where a coarse root does
    not refine on the branch, the linear start of the scan is kept.
    """
    wt_c, psi_c = _coarse_rows(loop, lo, hi)
    cx, cy, dcx, dcy = loop.c(loop.wo0 + wt_c)
    psi_r, s, ok = newton(loop, cx, cy, psi_c)
    if not (np.all(ok) and np.all(np.sign(loop.sin_transmission(s)) == loop.branch)):
        return wt_c, psi_c, None
    return wt_c, psi_r, -loop.d_residual_dwo(s, dcx, dcy) / s["slope"]


def _start(seeds: tuple, wt: np.ndarray) -> np.ndarray:
    wt_c, psi_c, slope = seeds
    if slope is None:
        return np.interp(wt, wt_c, psi_c)
    j = np.minimum(np.maximum(np.searchsorted(wt_c, wt) - 1, 0), wt_c.size - 2)
    h = wt_c[j + 1] - wt_c[j]
    t = np.divide(wt - wt_c[j], h, out=np.zeros_like(wt), where=h > 0)  # the span [0, 0] has two rows at 0
    t2, t3 = t * t, t * t * t
    return ((2 * t3 - 3 * t2 + 1) * psi_c[j] + (t3 - 2 * t2 + t) * h * slope[j]
            + (3 * t2 - 2 * t3) * psi_c[j + 1] + (t3 - t2) * h * slope[j + 1])


def _coarse(loop: Loop, lo: float, hi: float) -> tuple:
    """:func:`_seeds`, remembered by value: the scan is most of a solve.

    The feasibility check, the sag's solves, the stored curves and the run's
    start positions of one geometry all ask for the same span (see
    ``kinetostatics.travel_span_mm``), so they share one scan. An entry is what
    the same numbers computed (the key holds every input of the scan), so a
    remembered answer is the computed one, bit for bit; a closure that fails is
    remembered too, as its error.
    """
    key = loop.key + (float(lo), float(hi))
    if negative_zero(key):  # -0.0 equals 0.0 as a key, yet may round otherwise
        return _seeds(loop, lo, hi)
    hit = _MEMO.get(key)
    if hit is None:
        try:
            hit = _seeds(loop, lo, hi)
        except InfeasibleError as err:
            hit = (None, err.reason, err.wt_mm)
        else:
            for a in hit:
                if a is not None:
                    a.flags.writeable = False
        if len(_MEMO) >= MEMO_SPANS:
            _MEMO.clear()
        _MEMO[key] = hit
    if hit[0] is None:
        raise InfeasibleError(hit[1], hit[2])
    return hit


def _xy(x, y) -> np.ndarray:
    """``np.stack([x, y], axis=-1)`` of two 1-D arrays, without its general machinery."""
    out = np.empty((x.size, 2))
    out[:, 0], out[:, 1] = x, y
    return out


def forget() -> None:
    """Forget every remembered coarse curve (tests, benchmarks of a first solve)."""
    _MEMO.clear()


def solve(p: dict, wt_mm: np.ndarray, span_mm: tuple[float, float] | None = None) -> dict:
    """Points, shock length C-G and dl/dWO over ``wt_mm`` (see kinetostatics.solve).

    The branch is followed on coarse rows from full extension over ``span_mm``
    (widened to cover ``wt_mm``; default: ``wt_mm``'s own range).
    """
    loop = Loop(p)
    wt = np.asarray(wt_mm, dtype=float)
    wo = loop.wo0 + wt
    lo, hi = span_mm if span_mm is not None else (0.0, 0.0)
    seeds = _coarse(loop, float(min(wt.min(), lo, 0.0)), float(max(wt.max(), hi, 0.0)))
    cx, cy, dcx, dcy = loop.c(wo)
    psi, s, ok = newton(loop, cx, cy, _start(seeds, wt))
    if not ok.all():
        raise InfeasibleError("the eccentric loop does not close", float(wt[~ok][0]))
    sin_mu = loop.sin_transmission(s)
    if (np.sign(sin_mu) != loop.branch).any():
        raise InfeasibleError("the loop passes a dead point (branch change)",
                              float(wt[np.sign(sin_mu) != loop.branch][0]))
    ux, uy, length = s["ux"], s["uy"], s["length"]
    l_dwo = -(ux * dcx + uy * dcy)
    l_dpsi = ux * s["dgx"] + uy * s["dgy"]
    c = _xy(cx, cy)
    f = np.array([loop.fx, loop.fy])
    pts = {"C": c, "D": _xy(s["dx"], s["dy"]), "E": _xy(s["ex"], s["ey"]),
           "F": np.broadcast_to(f, c.shape), "G": _xy(s["gx"], s["gy"]),
           "H": c + loop.ch * _xy(ux, uy), "B": axle_mm(loop.arm, wo)}
    return {
        "wo_mm": wo,
        "points": pts,
        "psi_rad": psi,
        "shock_length_mm": length,
        "dl_dwo": l_dwo - l_dpsi * loop.d_residual_dwo(s, dcx, dcy) / s["slope"],
        "transmission_deg": np.rad2deg(np.arcsin(np.minimum(np.abs(sin_mu), 1.0))),
    }
