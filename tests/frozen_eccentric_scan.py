"""The eccentric position solver as it was on 2026-12-22 (commit 0cb0a79), frozen for the tests.

``suspension.kinetostatics.eccentric`` was rewritten for speed (issue 24); the
new solver must give the same curves and the same feasibility verdicts as this
one. It is a verbatim copy of the old module's algorithm with its swing-arm
helpers inlined, importing nothing from ``suspension`` but the error type, so
later edits of the package cannot move the reference the tests compare against.
Do not edit (except to follow a rename of ``InfeasibleError``).
"""
from __future__ import annotations

import numpy as np

from suspension.core.errors import InfeasibleError

_NEWTON_TOL_RAD = 1e-13
_COARSE_STEP_MM = 5.0
_SCAN_POINTS = 721
_MAX_JUMP_RAD = np.deg2rad(20.0)


def _axle_extended_mm(length_mm, wo_extended_mm):
    return np.array([-np.sqrt(length_mm**2 - wo_extended_mm**2), wo_extended_mm])


def _axle_mm(length_mm, wo_mm):
    wo = np.asarray(wo_mm)
    return np.stack([-np.sqrt(length_mm**2 - wo**2), wo], axis=-1)


def _rotate_with_arm(point_extended_mm, length_mm, wo_extended_mm, wo_mm):
    b0 = _axle_extended_mm(length_mm, wo_extended_mm)
    b = _axle_mm(length_mm, wo_mm)
    c = (b[..., 0] * b0[0] + b[..., 1] * b0[1]) / length_mm**2
    s = (b0[0] * b[..., 1] - b0[1] * b[..., 0]) / length_mm**2
    px, py = point_extended_mm
    return np.stack([c * px - s * py, s * px + c * py], axis=-1)


def _norm(v):
    return np.sqrt(v[..., 0] ** 2 + v[..., 1] ** 2)


def _cross(u, v):
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _complex_step(fun, x, h=1e-30):
    return np.imag(fun(np.asarray(x, dtype=complex) + 1j * h)) / h


def points(p, wo_mm, psi):
    f = np.array([p["frame.F_x_mm"], p["frame.F_y_mm"]])
    omega = np.deg2rad(p["geometry.omega_deg"])
    c = _rotate_with_arm((p["swingarm.C_x_mm"], p["swingarm.C_y_mm"]),
                         p["swingarm.length_mm"], p["travel.wo_extended_mm"], wo_mm)
    g = f + p["geometry.FG_mm"] * np.stack([np.cos(psi), np.sin(psi)], axis=-1)
    e = f + p["geometry.EF_mm"] * np.stack([np.cos(psi + omega), np.sin(psi + omega)], axis=-1)
    u = (g - c) / _norm(g - c)[..., None]
    d = c + (p["geometry.CH_mm"] - p["geometry.DH_mm"]) * u
    h = c + p["geometry.CH_mm"] * u
    return {"C": c, "D": d, "E": e, "F": np.broadcast_to(f, np.shape(c)), "G": g, "H": h}


def closure(p, wo_mm, psi):
    pts = points(p, wo_mm, psi)
    return _norm(pts["E"] - pts["D"]) - p["geometry.DE_mm"]


def _length(p, wo_mm, psi):
    pts = points(p, wo_mm, psi)
    return _norm(pts["G"] - pts["C"])


def sin_transmission(p, pts):
    return _cross(pts["E"] - pts["F"], pts["D"] - pts["E"]) / (p["geometry.EF_mm"] * p["geometry.DE_mm"])


def _branch_roots(p, wt_c, psi_grid):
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
    for _ in range(iterations):
        r = closure(p, wo, psi)
        dr = _complex_step(lambda x: closure(p, wo, x), psi)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = r / dr
        step = np.where(np.isfinite(step), np.clip(step, -0.2, 0.2), 0.0)
        psi = psi - step
        if np.all(np.abs(step) < _NEWTON_TOL_RAD):
            break
    ok = np.abs(closure(p, wo, psi)) < 1e-9
    return psi, ok & np.isfinite(psi)


def solve(p, wt_mm):
    """Points, shock length C-G and dl/dWO over ``wt_mm``: the old ``eccentric.solve``."""
    wt = np.asarray(wt_mm, dtype=float)
    wo = p["travel.wo_extended_mm"] + wt
    lo, hi = float(min(wt.min(), 0.0)), float(max(wt.max(), 0.0))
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
    d_dwo = _complex_step(lambda w: closure(p, w, psi), wo)
    d_dpsi = _complex_step(lambda x: closure(p, wo, x), psi)
    l_dwo = _complex_step(lambda w: _length(p, w, psi), wo)
    l_dpsi = _complex_step(lambda x: _length(p, wo, x), psi)
    pts["B"] = _axle_mm(p["swingarm.length_mm"], wo)
    return {
        "wo_mm": wo,
        "points": pts,
        "psi_rad": psi,
        "shock_length_mm": _norm(pts["G"] - pts["C"]),
        "dl_dwo": l_dwo - l_dpsi * d_dwo / d_dpsi,
        "transmission_deg": np.rad2deg(np.arcsin(np.clip(np.abs(sin_mu), 0, 1))),
    }
