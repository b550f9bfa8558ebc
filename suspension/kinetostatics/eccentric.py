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
"""
from __future__ import annotations

import numpy as np

from ..errors import InfeasibleError
from .swingarm import axle_mm, complex_step, cross, norm, rotate_with_arm

_NEWTON_TOL_RAD = 1e-13
_COARSE_STEP_MM = 5.0
_SCAN_POINTS = 721
_MAX_JUMP_RAD = np.deg2rad(20.0)


def points(p: dict, wo_mm, psi):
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


def closure(p, wo_mm, psi):
    """Rod-length residual |E - D| - DE in mm (zero when the loop is closed)."""
    pts = points(p, wo_mm, psi)
    return norm(pts["E"] - pts["D"]) - p["geometry.DE_mm"]


def _length(p, wo_mm, psi):
    """Shock length C-G, eye to eye."""
    pts = points(p, wo_mm, psi)
    return norm(pts["G"] - pts["C"])


def sin_transmission(p, pts):
    """sin of the angle between the crank FE and the rod ED, signed."""
    return cross(pts["E"] - pts["F"], pts["D"] - pts["E"]) / (p["geometry.EF_mm"] * p["geometry.DE_mm"])


def _branch_roots(p, wt_c, psi_grid):
    """Closure roots on the template's branch at each coarse WT, followed in WT.

    One vectorised evaluation of the residual over (WT, psi) brackets every
    closure; among those with the branch's transmission sign we follow the one
    nearest the previous WT's. Cheaper than sequential continuation and it
    finds the extended assembly the same way as every other position.
    """
    wo = p["travel.wo_extended_mm"] + wt_c
    res = closure(p, wo[:, None], psi_grid[None, :])
    rows, k = np.nonzero(np.sign(res[:, :-1]) * np.sign(res[:, 1:]) < 0)
    r0, r1 = res[rows, k], res[rows, k + 1]
    cand = psi_grid[k] - r0 * (psi_grid[k + 1] - psi_grid[k]) / (r1 - r0)
    branch = p["geometry.branch"]
    on_branch = np.sign(sin_transmission(p, points(p, wo[rows], cand))) == branch
    psi = np.empty(wt_c.size)
    for i in range(wt_c.size):
        here = cand[(rows == i) & on_branch]
        if not here.size:
            closes = np.any(rows == i)
            reason = (f"no closure on assembly branch {branch:+d}" if closes and i == 0
                      else "the eccentric loop does not close")
            raise InfeasibleError(reason, float(wt_c[i]))
        if i == 0:
            psi[i] = here[0]
            continue
        gap = np.angle(np.exp(1j * (here - psi[i - 1])))
        j = int(np.argmin(np.abs(gap)))
        if abs(gap[j]) > _MAX_JUMP_RAD:
            raise InfeasibleError("the loop passes a dead point (branch change)", float(wt_c[i]))
        psi[i] = psi[i - 1] + gap[j]
    return psi


def _newton(p, wo, psi, iterations=30):
    """Vectorised Newton on the closure; returns (psi, converged mask)."""
    for _ in range(iterations):
        r = closure(p, wo, psi)
        dr = complex_step(lambda x: closure(p, wo, x), psi)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = r / dr
        step = np.where(np.isfinite(step), np.clip(step, -0.2, 0.2), 0.0)
        psi = psi - step
        if np.all(np.abs(step) < _NEWTON_TOL_RAD):
            break
    ok = np.abs(closure(p, wo, psi)) < 1e-9
    return psi, ok & np.isfinite(psi)


def solve(p: dict, wt_mm: np.ndarray) -> dict:
    """Points, shock length C-G and dl/dWO over ``wt_mm`` (see kinetostatics.solve)."""
    wt = np.asarray(wt_mm, dtype=float)
    wo = p["travel.wo_extended_mm"] + wt
    lo, hi = float(min(wt.min(), 0.0)), float(max(wt.max(), 0.0))
    # Coarse rows start at full extension so the branch is picked where the template defines it.
    up = np.linspace(0.0, hi, max(2, int(np.ceil(hi / _COARSE_STEP_MM)) + 1))
    down = np.linspace(0.0, lo, max(2, int(np.ceil(-lo / _COARSE_STEP_MM)) + 1))[1:] if lo < 0 else np.empty(0)
    grid = np.linspace(-np.pi, np.pi, _SCAN_POINTS)
    psi_up = _branch_roots(p, up, grid)
    wt_c, psi_c = up, psi_up
    if down.size:
        psi_dn = _branch_roots(p, np.concatenate([[0.0], down]), grid)[1:]
        wt_c, psi_c = np.concatenate([down[::-1], up]), np.concatenate([psi_dn[::-1], psi_up])
    psi, ok = _newton(p, wo, np.interp(wt, wt_c, psi_c))
    if not np.all(ok):
        raise InfeasibleError("the eccentric loop does not close", float(wt[~ok][0]))
    pts = points(p, wo, psi)
    sin_mu = sin_transmission(p, pts)
    if np.any(np.sign(sin_mu) != p["geometry.branch"]):
        raise InfeasibleError("the loop passes a dead point (branch change)",
                              float(wt[np.sign(sin_mu) != p["geometry.branch"]][0]))
    d_dwo = complex_step(lambda w: closure(p, w, psi), wo)
    d_dpsi = complex_step(lambda x: closure(p, wo, x), psi)
    l_dwo = complex_step(lambda w: _length(p, w, psi), wo)
    l_dpsi = complex_step(lambda x: _length(p, wo, x), psi)
    pts["B"] = axle_mm(p["swingarm.length_mm"], wo)
    return {
        "wo_mm": wo,
        "points": pts,
        "psi_rad": psi,
        "shock_length_mm": norm(pts["G"] - pts["C"]),
        "dl_dwo": l_dwo - l_dpsi * d_dwo / d_dpsi,
        "transmission_deg": np.rad2deg(np.arcsin(np.clip(np.abs(sin_mu), 0, 1))),
    }
