"""The eccentric loop of one geometry on plain float arrays: residual, slope, lever derivatives, Newton.

The same formulas as ``eccentric.points`` and ``eccentric.closure`` (the
readable definition), written out with their intermediate quantities kept, so
that Newton's slope d(residual)/dpsi and the lever's dl/dWO come from one
evaluation each, with no point dictionaries and no complex steps (the solve of a new geometry is
on the path of every run, see ``eccentric``).
"""
from __future__ import annotations

import numpy as np

NEWTON_TOL_RAD = 1e-13
#: The angle grid the closures are bracketed on (``eccentric_scan``), its trigonometry tabled.
SCAN_POINTS = 721
GRID = np.linspace(-np.pi, np.pi, SCAN_POINTS)
STEP_RAD = 2.0 * np.pi / (SCAN_POINTS - 1)
_COS, _SIN = np.cos(GRID), np.sin(GRID)


class Loop:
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
        self._tables: tuple[np.ndarray, np.ndarray] | None = None
        #: Every number the scan depends on.
        self.key = (self.fx, self.fy, self.omega, self.fg, self.ef, self.de, self.cd, self.arm, self.wo0,
                    self.px, self.py, float(self.branch))

    def c(self, wo: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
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

    def residual(self, cx: np.ndarray, cy: np.ndarray, psi: np.ndarray) -> np.ndarray:
        """|E - D| - DE for C at (cx, cy) and angle psi (broadcasting), mm."""
        return self._residual(cx, cy, np.cos(psi), np.sin(psi), np.cos(psi + self.omega), np.sin(psi + self.omega))

    def residual_on_grid(self, cx: np.ndarray, cy: np.ndarray, k: np.ndarray) -> np.ndarray:
        """:meth:`residual` at the scan grid's angles ``GRID[k mod 720]`` (their trigonometry tabled)."""
        if self._tables is None:
            self._tables = (np.cos(GRID + self.omega), np.sin(GRID + self.omega))
        k = k % (SCAN_POINTS - 1)
        cos_e, sin_e = self._tables
        return self._residual(cx, cy, _COS[k], _SIN[k], cos_e[k], sin_e[k])

    def _residual(self, cx, cy, cos, sin, cos_e, sin_e):
        ux, uy = self.fx + self.fg * cos - cx, self.fy + self.fg * sin - cy
        k = self.cd / np.sqrt(ux * ux + uy * uy)
        rx, ry = self.fx + self.ef * cos_e - (cx + k * ux), self.fy + self.ef * sin_e - (cy + k * uy)
        return np.sqrt(rx * rx + ry * ry) - self.de

    def state(self, cx: np.ndarray, cy: np.ndarray, psi: np.ndarray) -> dict[str, np.ndarray]:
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

    def sin_transmission(self, s: dict[str, np.ndarray]) -> np.ndarray:
        """As :func:`sin_transmission`, from a :meth:`state`."""
        return ((s["ex"] - self.fx) * (s["dy"] - s["ey"]) - (s["ey"] - self.fy) * (s["dx"] - s["ex"])) \
            / (self.ef * self.de)


    def d_residual_dwo(self, s: dict[str, np.ndarray], dcx: np.ndarray, dcy: np.ndarray) -> np.ndarray:
        """d(residual)/dWO with psi held, from a :meth:`state` and dC/dWO."""
        # C moves by dC, u turns by dC's part across u over the length C-G.
        ux, uy = s["ux"], s["uy"]
        across = -(dcx * -uy + dcy * ux) / s["length"]
        return -(s["tx"] * (dcx + self.cd * across * -uy) + s["ty"] * (dcy + self.cd * across * ux))


def newton(loop: Loop, cx: np.ndarray, cy: np.ndarray, psi: np.ndarray,
           iterations: int = 30) -> tuple[np.ndarray, dict[str, np.ndarray], np.ndarray]:
    """Vectorised Newton on the closure; returns (psi, the state there, converged mask).

    Stops when every step is below :data:`NEWTON_TOL_RAD`, without taking
    that last step: psi is then the root to within it, and the state in hand
    is psi's (one evaluation fewer than re-evaluating after it).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        for _ in range(iterations):
            s = loop.state(cx, cy, psi)
            step = s["residual"] / s["slope"]
            # minimum/maximum: np.clip's value, without its Python wrapper (these solves are tiny and many)
            step = np.where(np.isfinite(step), np.minimum(np.maximum(step, -0.2), 0.2), 0.0)
            if (np.abs(step) < NEWTON_TOL_RAD).all():
                break
            psi = psi - step
        else:
            s = loop.state(cx, cy, psi)
    return psi, s, (np.abs(s["residual"]) < 1e-9) & np.isfinite(psi)
