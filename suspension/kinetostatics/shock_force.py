"""Axial shock force against compression, as a hinge sum.

Every piecewise-linear law we need (dual-rate spring, preload, gas force, stiff
top-out and bump stops) is written as

    F(s) = a + b s + sum_i c_i max(s - s_i, 0)

with s the shock compression from full extension in mm and F in N, positive
when the shock pushes its eyes apart. The same coefficients evaluate in numpy
here and in a compiled Exudyn user function in ``suspension.multibody.shock``,
so kinetostatics and multibody use one law by construction.
"""
from __future__ import annotations

from typing import Sequence

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class HingeLaw:
    """F(s) = a + b s + sum c_i max(s - s_i, 0); s in mm, F in N."""

    a_N: float
    b_N_per_mm: float
    knots_mm: tuple[float, ...]
    slope_changes_N_per_mm: tuple[float, ...]

    def force_N(self, s_mm: ArrayLike) -> np.ndarray:
        s = np.asarray(s_mm, dtype=float)
        f = self.a_N + self.b_N_per_mm * s
        for s_i, c_i in zip(self.knots_mm, self.slope_changes_N_per_mm):
            f = f + c_i * np.maximum(s - s_i, 0.0)
        return f

    def rate_N_per_mm(self, s_mm: ArrayLike) -> np.ndarray:
        """dF/ds; at a knot the rate of the stiffer (compressed) side."""
        s = np.asarray(s_mm, dtype=float)
        k = np.full_like(s, self.b_N_per_mm)
        for s_i, c_i in zip(self.knots_mm, self.slope_changes_N_per_mm):
            k = k + c_i * (s >= s_i)
        return k

    def energy_J(self, s0_mm: ArrayLike, s1_mm: ArrayLike) -> np.ndarray:
        """Work done on the shock compressing it from s0 to s1 (N mm / 1000)."""
        def prim(s):
            p = self.a_N * s + 0.5 * self.b_N_per_mm * s * s
            for s_i, c_i in zip(self.knots_mm, self.slope_changes_N_per_mm):
                p = p + 0.5 * c_i * np.maximum(s - s_i, 0.0) ** 2
            return p
        return (prim(np.asarray(s1_mm, float)) - prim(np.asarray(s0_mm, float))) / 1000.0


def _law(preload_force_N, rates, breaks_mm, stroke_mm, topout, bumpstop):
    """Spring + gas between the stops.

    Below s = 0 the top-out stop (rate ``topout``) takes the preload: the force
    falls from its full-extension value to zero within a fraction of a mm, which
    keeps the law continuous for the implicit solver. Beyond ``stroke_mm`` the
    bump stop adds ``bumpstop``.
    """
    knots = [0.0, *breaks_mm, stroke_mm]
    slopes = [topout, *rates, rates[-1] + bumpstop]
    changes = tuple(float(slopes[i + 1] - slopes[i]) for i in range(len(knots)))
    return HingeLaw(float(preload_force_N), float(topout), tuple(float(k) for k in knots), changes)


def shock_law(params: dict) -> HingeLaw:
    """The shock force law of a suspension template (flat dotted keys)."""
    kind = params["kind"]
    gas = params["spring.gas_force_N"]
    stroke = params["damper.stroke_mm"]
    topout = params["stops.topout_rate_N_per_mm"]
    bump = params["stops.bumpstop_rate_N_per_mm"]
    if kind == "reference":
        k1, k2 = params["spring.rate1_N_per_mm"], params["spring.rate2_N_per_mm"]
        s_b = params["spring.rate_change_mm"]
        f0 = k1 * params["spring.preload_mm"] + gas
        return _law(f0, [k1, k2], [s_b], stroke, topout, bump)
    k = params["spring.rate_N_per_mm"]
    return _law(k * params["spring.preload_mm"] + gas, [k], [], stroke, topout, bump)


def hinge_coefficients(v: ArrayLike, f: ArrayLike) -> tuple[float, float, tuple, tuple]:
    """(a, b, knots, slope changes) of the piecewise-linear curve through (v, f).

    The damper curve's hinge sum (v in m/s, f in N), beside the spring's so that
    the compiled shock and the numpy reference share one law.
    """
    v, f = np.asarray(v, float), np.asarray(f, float)
    slopes = np.diff(f) / np.diff(v)
    b = float(slopes[0])
    a = float(f[0] - b * v[0])
    return a, b, tuple(float(x) for x in v[1:-1]), tuple(float(x) for x in np.diff(slopes))


def hinge_eval(coeffs: tuple[float, float, Sequence[float], Sequence[float]], x: ArrayLike) -> np.ndarray:
    """Evaluate a hinge sum (numpy) -- the reference for the compiled version."""
    a, b, knots, changes = coeffs
    x = np.asarray(x, float)
    out = a + b * x
    for k, c in zip(knots, changes):
        out = out + c * np.maximum(x - k, 0.0)
    return out
