"""An independent 1-DOF model of the reference rear suspension on the Leyni bench.

Written for the tests from the template's numbers alone: it imports nothing from
``suspension`` and shares none of its code, so a defect in the project's geometry,
mass placement, shock law, static preload or tire cannot hide in both.

The system (the project's reference in its linear limit): frame held at the height
where the static tire load is the paper's Eq. 2 load; swing arm turning about the
pivot O (one coordinate, its angle theta from full extension); wheel a point mass at
the axle B (no slip, so its spin is free and drops out); the shock a straight line
A-C whose two bodies each keep a quarter of the extended length from their own hinge;
spring of one rate with preload and gas force, a top-out stop below full extension,
a linear damper; a single-point tire (radial spring and damper, no adhesion) under B.

Lagrange: T = 1/2 M(theta) theta_dot^2, so M theta_ddot + 1/2 M'(theta) theta_dot^2 = Q.
"""
from __future__ import annotations

import bisect
import math
from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

ROOT = Path(__file__).resolve().parents[1]
G = 9.81


def _yaml(kind: str, name: str) -> dict:
    return yaml.safe_load((ROOT / "templates" / kind / f"{name}.yaml").read_text())


def _rot(p, th):
    c, s = math.cos(th), math.sin(th)
    return np.array([c * p[0] - s * p[1], s * p[0] + c * p[1]])


class SwingArm1DOF:
    """The reference template as a 1-DOF model; SI units, world frame with the flat road at y = 0.

    Parameters
    ----------
    damping_N_s_per_m : float
        Linear damper coefficient at the shock (force per shaft speed).
    road_x_m, road_y_m : array_like
        Road polyline (flat beyond its ends).
    speed_m_per_s : float
        Bench speed (the road moves under the wheel).
    """

    def __init__(self, damping_N_s_per_m: float, road_x_m, road_y_m, speed_m_per_s: float):
        ref, tire = _yaml("suspensions", "reference"), _yaml("tires", "rear_190_55_17")
        mm = 1e-3
        arm, tr, sp, ms, veh = ref["swingarm"], ref["travel"], ref["spring"], ref["masses"], ref["vehicle"]
        L, wo = arm["length_mm"] * mm, tr["wo_extended_mm"] * mm
        self.B0 = np.array([-math.sqrt(L * L - wo * wo), wo])  # axle behind and below the pivot
        self.C0 = np.array([arm["C_x_mm"], arm["C_y_mm"]]) * mm
        self.A = np.array([ref["frame"]["A_x_mm"], ref["frame"]["A_y_mm"]]) * mm
        self.G0 = self.B0 * ms["swingarm_cg_from_pivot_mm"] * mm / L  # arm's centre of mass on O-B
        self.m_w, self.m_a, self.I_a = ms["wheel_kg"], ms["swingarm_kg"], ms["swingarm_inertia_kg_m2"]
        shock = ref["links"]["shock"]
        self.l_ext = float(np.linalg.norm(self.A - self.C0))
        m_s = shock["mass_kg"]
        self.m_lo, self.m_up = m_s * 1.2 / 2.1, m_s * 0.9 / 2.1
        # each shock body as a slender rod of half the shock's length (a small term: the shock turns little)
        self.I_lo, self.I_up = (m * (0.5 * self.l_ext) ** 2 / 12.0 for m in (self.m_lo, self.m_up))
        self.k_s = sp["rate1_N_per_mm"] / mm  # single rate: the linear limit
        self.f0 = sp["rate1_N_per_mm"] * sp["preload_mm"] + sp["gas_force_N"]
        self.k_top = ref["stops"]["topout_rate_N_per_mm"] / mm
        self.c_d = damping_N_s_per_m
        self.r0, self.k_t = tire["radius_m"], tire["vertical"]["stiffness_N_per_m"]
        self.c_t = tire["vertical"]["damping_N_s_per_m"]
        i = veh["wheelbase_mm"]
        self.load = G * (veh["mass_kg"] * (i - veh["cg_from_rear_mm"]) + veh["payload_kg"]
                         * (i - veh["payload_from_rear_mm"])) / i  # paper Eq. 2, rear share
        self.rx, self.ry = np.asarray(road_x_m, float), np.asarray(road_y_m, float)
        self._rx, self._ry = self.rx.tolist(), self.ry.tolist()
        self._slopes = (np.diff(self.ry) / np.diff(self.rx)).tolist()
        self.v = speed_m_per_s
        self.theta_s, self.frame_y = self._statics()
        self.xB_s = self.kin(self.theta_s)["B"][0]

    # ---------------------------------------------------------------- geometry
    def kin(self, th: float) -> dict:
        """Points (frame coordinates) and their derivatives with respect to theta (plain floats: fast)."""
        c, s = math.cos(th), math.sin(th)
        (bx0, by0), (cx0, cy0), (gx0, gy0) = self.B0, self.C0, self.G0
        bx, by = c * bx0 - s * by0, s * bx0 + c * by0
        cx, cy = c * cx0 - s * cy0, s * cx0 + c * cy0
        gx, gy = c * gx0 - s * gy0, s * gx0 + c * gy0
        dcx, dcy = -cy, cx  # d/dtheta of a point turning about O
        dx, dy = self.A[0] - cx, self.A[1] - cy
        l = math.hypot(dx, dy)
        ux, uy = dx / l, dy / l
        dl = -(ux * dcx + uy * dcy)
        dux, duy = (-dcx - ux * dl) / l, (-dcy - uy * dl) / l
        q = 0.25 * self.l_ext
        return {"B": (bx, by), "dB": (-by, bx), "l": l, "dl": dl, "G": (gx, gy), "dG": (-gy, gx),
                "dlo": (dcx + q * dux, dcy + q * duy), "dup": (-q * dux, -q * duy), "dphi": ux * duy - uy * dux}

    def mass(self, th: float) -> float:
        k = self.kin(th)

        def sq(v):
            return v[0] * v[0] + v[1] * v[1]
        return (self.m_w * sq(k["dB"]) + self.m_a * sq(k["dG"]) + self.I_a + self.m_lo * sq(k["dlo"])
                + self.m_up * sq(k["dup"]) + (self.I_lo + self.I_up) * k["dphi"] ** 2)

    def _q_static(self, th: float, k: dict) -> float:
        """Generalised force of weights and the shock spring [N m]."""
        weight = -G * (self.m_w * k["dB"][1] + self.m_a * k["dG"][1] + self.m_lo * k["dlo"][1]
                       + self.m_up * k["dup"][1])
        s = self.l_ext - k["l"]
        spring = self.f0 + (self.k_s * s if s >= 0.0 else self.k_top * s)
        return weight + spring * k["dl"]

    def _statics(self):
        """Arm angle with the static tire load at the axle in balance, and the frame height."""
        def balance(th):
            k = self.kin(th)
            return self._q_static(th, k) + self.load * k["dB"][1]
        th = brentq(balance, -0.35, 0.0, xtol=1e-14)
        frame_y = self.r0 - self.load / self.k_t - self.kin(th)["B"][1]
        return th, frame_y

    # ----------------------------------------------------------------- dynamics
    def road(self, X: float):
        """Road height [m] and slope under the axle (flat beyond the polyline's ends)."""
        xs, ys = self._rx, self._ry
        if X <= xs[0]:
            return ys[0], 0.0
        if X >= xs[-1]:
            return ys[-1], 0.0
        i = bisect.bisect_right(xs, X) - 1
        return ys[i] + self._slopes[i] * (X - xs[i]), self._slopes[i]

    def tire_load(self, t: float, th: float, om: float, k: dict | None = None) -> float:
        k = k or self.kin(th)
        xB, yB = k["B"][0], k["B"][1] + self.frame_y
        vx, vy = k["dB"][0] * om, k["dB"][1] * om
        X, Xdot = self.v * t + (xB - self.xB_s), self.v + vx
        w, dw = self.road(X)
        rho = self.r0 - (yB - w)
        if rho <= 0.0:
            return 0.0
        return max(self.k_t * rho + self.c_t * (-(vy - dw * Xdot)), 0.0)

    def rhs(self, t, z):
        th, om = z
        k = self.kin(th)
        h = 1e-7
        dM = (self.mass(th + h) - self.mass(th - h)) / (2 * h)
        q = self._q_static(th, k) + self.c_d * (-k["dl"] * om) * k["dl"]  # damper force c s_dot, s = l_ext - l
        q += self.tire_load(t, th, om, k) * k["dB"][1]
        return [om, (q - 0.5 * dM * om * om) / self.mass(th)]

    def run(self, t_eval, max_step=1e-3):
        """Wheel-centre height [mm] and vertical acceleration [m/s^2] at ``t_eval``."""
        sol = solve_ivp(self.rhs, (0.0, float(t_eval[-1])), [self.theta_s, 0.0], method="DOP853",
                        t_eval=t_eval, rtol=1e-9, atol=1e-12, max_step=max_step)
        assert sol.success, sol.message
        y_mm, ay = np.empty(t_eval.size), np.empty(t_eval.size)
        h = 1e-6
        for j, (t, th, om) in enumerate(zip(sol.t, sol.y[0], sol.y[1])):
            acc = self.rhs(t, [th, om])[1]
            dyB = self.kin(th)["dB"][1]
            d2yB = (self.kin(th + h)["dB"][1] - self.kin(th - h)["dB"][1]) / (2 * h)
            y_mm[j] = 1000.0 * (self.kin(th)["B"][1] + self.frame_y)
            ay[j] = dyB * acc + d2yB * om * om
        return y_mm, ay
