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

How :func:`solve` finds psi (issue 24: ~1 ms a geometry instead of ~7 ms,
the same answers): a scan of the rod-length residual over 721 angles at coarse
wheel travels 5 mm apart brackets every closure, the branch's root is followed
from full extension, and Newton refines every requested travel from the coarse
curve. The residual, its psi-derivative and the lever's derivatives are written
out by hand on plain float arrays (:class:`_Loop`) instead of the point
dictionaries and complex steps of :func:`points`, which stay as the readable
definition (and the loop margin's). The scan and the following are unchanged,
so the verdict on a geometry is the one the 2026-12-22 solver gave
(``tests/frozen_eccentric_scan.py`` holds that solver; the tests compare).
"""
from __future__ import annotations

import numpy as np

from ..errors import InfeasibleError
from ..value_keys import negative_zero
from .swingarm import axle_mm, cross, norm, rotate_with_arm

_NEWTON_TOL_RAD = 1e-13
_COARSE_STEP_MM = 5.0
_SCAN_POINTS = 721
_MAX_JUMP_RAD = np.deg2rad(20.0)
_GRID = np.linspace(-np.pi, np.pi, _SCAN_POINTS)
#: Coarse curves remembered per process (a few hundred bytes each; see :func:`_coarse`).
MEMO_SPANS = 256
_MEMO: dict = {}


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


def sin_transmission(p, pts):
    """sin of the angle between the crank FE and the rod ED, signed."""
    return cross(pts["E"] - pts["F"], pts["D"] - pts["E"]) / (p["geometry.EF_mm"] * p["geometry.DE_mm"])


class _Loop:
    """One geometry's loop on float arrays: C(WO) with dC/dWO, the residual and its derivatives.

    The same formulas as :func:`points` and :func:`closure` with the
    intermediate quantities kept, so that Newton's slope and the lever's
    dl/dWO come from one evaluation each.
    """

    def __init__(self, p: dict):
        self.fx, self.fy = float(p["frame.F_x_mm"]), float(p["frame.F_y_mm"])
        self.omega = float(np.deg2rad(p["geometry.omega_deg"]))
        self.fg, self.ef, self.de = float(p["geometry.FG_mm"]), float(p["geometry.EF_mm"]), float(p["geometry.DE_mm"])
        self.cd = float(p["geometry.CH_mm"] - p["geometry.DH_mm"])  # C to D along the shock
        self.ch = float(p["geometry.CH_mm"])
        self.arm = float(p["swingarm.length_mm"])
        self.wo0 = float(p["travel.wo_extended_mm"])
        self.px, self.py = float(p["swingarm.C_x_mm"]), float(p["swingarm.C_y_mm"])
        self.branch = int(p["geometry.branch"])
        self.b0x, self.b0y = -np.sqrt(self.arm ** 2 - self.wo0 ** 2), self.wo0
        #: Every number the scan depends on.
        self.key = (self.fx, self.fy, self.omega, self.fg, self.ef, self.de, self.cd, self.arm, self.wo0,
                    self.px, self.py, float(self.branch))

    def c(self, wo):
        """C at wheel ordinate ``wo`` and dC/dWO, as (cx, cy, dcx, dcy) (see swingarm.rotate_with_arm)."""
        l2 = self.arm ** 2
        bx = -np.sqrt(l2 - wo ** 2)
        cos = (bx * self.b0x + wo * self.b0y) / l2
        sin = (self.b0x * wo - self.b0y * bx) / l2
        dbx = -wo / bx
        dcos = (dbx * self.b0x + self.b0y) / l2
        dsin = (self.b0x - self.b0y * dbx) / l2
        return (cos * self.px - sin * self.py, sin * self.px + cos * self.py,
                dcos * self.px - dsin * self.py, dsin * self.px + dcos * self.py)

    def residual(self, cx, cy, psi):
        """|E - D| - DE for C at (cx, cy) and angle psi (broadcasting), mm."""
        gx, gy = self.fx + self.fg * np.cos(psi), self.fy + self.fg * np.sin(psi)
        ex, ey = self.fx + self.ef * np.cos(psi + self.omega), self.fy + self.ef * np.sin(psi + self.omega)
        ux, uy = gx - cx, gy - cy
        k = self.cd / np.sqrt(ux * ux + uy * uy)
        rx, ry = ex - (cx + k * ux), ey - (cy + k * uy)
        return np.sqrt(rx * rx + ry * ry) - self.de

    def state(self, cx, cy, psi) -> dict:
        """Points and derivatives at (C, psi): what Newton and the lever need."""
        cos, sin = np.cos(psi), np.sin(psi)
        cos_e, sin_e = np.cos(psi + self.omega), np.sin(psi + self.omega)
        gx, gy = self.fx + self.fg * cos, self.fy + self.fg * sin
        ex, ey = self.fx + self.ef * cos_e, self.fy + self.ef * sin_e
        ux, uy = gx - cx, gy - cy
        length = np.sqrt(ux * ux + uy * uy)
        ux, uy = ux / length, uy / length
        dx, dy = cx + self.cd * ux, cy + self.cd * uy
        rx, ry = ex - dx, ey - dy
        rod = np.sqrt(rx * rx + ry * ry)
        tx, ty = rx / rod, ry / rod
        # dD/dpsi: D turns with u, and u with G (its part across u, over the length C-G).
        dgx, dgy = -self.fg * sin, self.fg * cos
        across = (dgx * -uy + dgy * ux) / length
        ddx, ddy = self.cd * across * -uy, self.cd * across * ux
        slope = tx * (-self.ef * sin_e - ddx) + ty * (self.ef * cos_e - ddy)
        return {"gx": gx, "gy": gy, "ex": ex, "ey": ey, "ux": ux, "uy": uy, "length": length,
                "dx": dx, "dy": dy, "tx": tx, "ty": ty, "residual": rod - self.de, "slope": slope,
                "dgx": dgx, "dgy": dgy}

    def sin_transmission(self, s: dict):
        """As :func:`sin_transmission`, from a :meth:`state`."""
        return ((s["ex"] - self.fx) * (s["dy"] - s["ey"]) - (s["ey"] - self.fy) * (s["dx"] - s["ex"])) \
            / (self.ef * self.de)


def _branch_roots(loop: _Loop, wt_c, psi_grid):
    """Closure roots on the template's branch at each coarse WT, followed in WT.

    One vectorised evaluation of the residual over (WT, psi) brackets every
    closure; among those with the branch's transmission sign we follow the one
    nearest the previous WT's. Cheaper than sequential continuation and it
    finds the extended assembly the same way as every other position.
    """
    cx, cy, _, _ = loop.c(loop.wo0 + wt_c)
    res = loop.residual(cx[:, None], cy[:, None], psi_grid[None, :])
    rows, k = np.nonzero(np.sign(res[:, :-1]) * np.sign(res[:, 1:]) < 0)
    r0, r1 = res[rows, k], res[rows, k + 1]
    cand = psi_grid[k] - r0 * (psi_grid[k + 1] - psi_grid[k]) / (r1 - r0)
    branch = loop.branch
    on_branch = np.sign(loop.sin_transmission(loop.state(cx[rows], cy[rows], cand))) == branch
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


def _newton(loop: _Loop, cx, cy, psi, iterations: int = 30):
    """Vectorised Newton on the closure; returns (psi, the state there, converged mask)."""
    for _ in range(iterations):
        s = loop.state(cx, cy, psi)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = s["residual"] / s["slope"]
        step = np.where(np.isfinite(step), np.clip(step, -0.2, 0.2), 0.0)
        psi = psi - step
        if np.all(np.abs(step) < _NEWTON_TOL_RAD):
            break
    s = loop.state(cx, cy, psi)
    return psi, s, (np.abs(s["residual"]) < 1e-9) & np.isfinite(psi)


def _coarse_rows(loop: _Loop, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """The branch's psi at coarse WTs from ``lo`` to ``hi`` (mm, lo <= 0 <= hi)."""
    # Coarse rows start at full extension so the branch is picked where the template defines it.
    up = np.linspace(0.0, hi, max(2, int(np.ceil(hi / _COARSE_STEP_MM)) + 1))
    down = np.linspace(0.0, lo, max(2, int(np.ceil(-lo / _COARSE_STEP_MM)) + 1))[1:] if lo < 0 else np.empty(0)
    psi_up = _branch_roots(loop, up, _GRID)
    if not down.size:
        return up, psi_up
    psi_dn = _branch_roots(loop, np.concatenate([[0.0], down]), _GRID)[1:]
    return np.concatenate([down[::-1], up]), np.concatenate([psi_dn[::-1], psi_up])


def _coarse(loop: _Loop, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_coarse_rows`, remembered by value: the scan is most of a solve.

    The feasibility check, the sag's solves, the stored curves and the run's
    start positions of one geometry all ask for the same span (see
    ``kinetostatics.solve``), so they share one scan. An entry is what the same
    numbers computed (the key holds every input of the scan), so a remembered
    answer is the computed one, bit for bit; a closure that fails is
    remembered too, as its error.
    """
    key = loop.key + (float(lo), float(hi))
    if negative_zero(key):  # -0.0 equals 0.0 as a key, yet may round otherwise
        return _coarse_rows(loop, lo, hi)
    hit = _MEMO.get(key)
    if hit is None:
        try:
            wt_c, psi_c = _coarse_rows(loop, lo, hi)
        except InfeasibleError as err:
            hit = (None, err.reason, err.wt_mm)
        else:
            wt_c.flags.writeable = psi_c.flags.writeable = False
            hit = (wt_c, psi_c, None)
        if len(_MEMO) >= MEMO_SPANS:
            _MEMO.clear()
        _MEMO[key] = hit
    if hit[0] is None:
        raise InfeasibleError(hit[1], hit[2])
    return hit[0], hit[1]


def forget() -> None:
    """Forget every remembered coarse curve (tests, benchmarks of a first solve)."""
    _MEMO.clear()


def solve(p: dict, wt_mm: np.ndarray, span_mm: tuple[float, float] | None = None) -> dict:
    """Points, shock length C-G and dl/dWO over ``wt_mm`` (see kinetostatics.solve).

    The branch is followed on coarse rows from full extension over ``span_mm``
    (widened to cover ``wt_mm``; default: ``wt_mm``'s own range).
    """
    loop = _Loop(p)
    wt = np.asarray(wt_mm, dtype=float)
    wo = loop.wo0 + wt
    lo, hi = span_mm if span_mm is not None else (0.0, 0.0)
    wt_c, psi_c = _coarse(loop, float(min(wt.min(), lo, 0.0)), float(max(wt.max(), hi, 0.0)))
    cx, cy, dcx, dcy = loop.c(wo)
    psi, s, ok = _newton(loop, cx, cy, np.interp(wt, wt_c, psi_c))
    if not np.all(ok):
        raise InfeasibleError("the eccentric loop does not close", float(wt[~ok][0]))
    sin_mu = loop.sin_transmission(s)
    if np.any(np.sign(sin_mu) != loop.branch):
        raise InfeasibleError("the loop passes a dead point (branch change)",
                              float(wt[np.sign(sin_mu) != loop.branch][0]))
    ux, uy, length, tx, ty = s["ux"], s["uy"], s["length"], s["tx"], s["ty"]
    # With psi held: C moves by dC, u turns by dC's part across u over the length C-G.
    across = -(dcx * -uy + dcy * ux) / length
    d_dwo = -(tx * (dcx + loop.cd * across * -uy) + ty * (dcy + loop.cd * across * ux))
    l_dwo = -(ux * dcx + uy * dcy)
    l_dpsi = ux * s["dgx"] + uy * s["dgy"]
    c = np.stack([cx, cy], axis=-1)
    u = np.stack([ux, uy], axis=-1)
    f = np.array([loop.fx, loop.fy])
    pts = {"C": c, "D": np.stack([s["dx"], s["dy"]], axis=-1), "E": np.stack([s["ex"], s["ey"]], axis=-1),
           "F": np.broadcast_to(f, c.shape), "G": np.stack([s["gx"], s["gy"]], axis=-1), "H": c + loop.ch * u,
           "B": axle_mm(loop.arm, wo)}
    return {
        "wo_mm": wo,
        "points": pts,
        "psi_rad": psi,
        "shock_length_mm": length,
        "dl_dwo": l_dwo - l_dpsi * d_dwo / s["slope"],
        "transmission_deg": np.rad2deg(np.arcsin(np.clip(np.abs(sin_mu), 0, 1))),
    }
