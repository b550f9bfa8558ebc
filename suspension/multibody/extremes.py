"""Peaks and lift-off read from the solution between solver steps, not from output samples.

A peak of tire load or wheel acceleration on a bump is sharp: read at the output
samples (1 kHz) it is under-read by about 1 %, and a lift-off interval is only
known to a sample. The integrator's steps carry more than the samples: at each
step the wheel's position, velocity and acceleration. Between two steps the
position is the cubic Hermite of (y, v) and the velocity the cubic Hermite of
(v, a), the same dense output an implicit Runge-Kutta or Newmark scheme gives,
accurate to O(h^4) in the values; the acceleration between steps is that
velocity's derivative, a quadratic whose integral over the step is the step's
velocity change, so a peak the step skipped over still shows; where the tire lets
go the acceleration has a kink, read from the flight side. Peaks are refined
only in the steps next to the candidates (a handful of force evaluations), and
lift-off instants by repeated subdivision of the two steps that bracket them, so the results do not depend on the output rate and cost a few
milliseconds.

Pure numpy; the tire force is passed in as a function of the wheel state.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

#: Sub-points per step interval where a peak is refined. No parabola through the best
#: three: peaks sit at kinks (a cam's contact point jumping, lift-off), where one overshoots.
SUB_POINTS = 32
#: A lift-off instant: ROUNDS rounds of SUBDIVISIONS points in its bracket (1 ms / 64^3 ~ 4 ns).
SUBDIVISIONS, ROUNDS = 64, 3
#: Local maxima of the samples within this fraction of the global maximum are refined.
CANDIDATE_FRACTION = 0.97


class Dense:
    """Dense output of the wheel centre between solver steps.

    Parameters
    ----------
    t_s : ndarray
        Solver step times [s], increasing.
    pos_m, vel_m_per_s, acc_m_per_s2 : ndarray
        The wheel centre's (x, y) position, velocity and acceleration at the steps,
        shape (n, 2) in world metres.
    omega_rad_per_s : ndarray
        Wheel spin rate at the steps (linear between them; the slip force only).
    """

    def __init__(self, t_s, pos_m, vel_m_per_s, acc_m_per_s2, omega_rad_per_s):
        self.t = np.asarray(t_s, float)
        self.q, self.v, self.a = (np.asarray(v, float) for v in (pos_m, vel_m_per_s, acc_m_per_s2))
        self.w = np.asarray(omega_rad_per_s, float)
        # One contiguous column per component: gathering rows of the (n, 2) arrays was
        # the slowest part of the post-processing.
        self._cols = [np.ascontiguousarray(c) for c in (self.q[:, 0], self.q[:, 1], self.v[:, 0], self.v[:, 1],
                                                        self.a[:, 0], self.a[:, 1])]

    def interval(self, t: np.ndarray) -> np.ndarray:
        """Index i of the step interval [t_i, t_{i+1}] holding each time (clipped)."""
        return np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, self.t.size - 2)

    def state(self, t: ArrayLike) -> tuple[np.ndarray, ...]:
        """(x, y, vx, vy, ax, ay, wz) at times ``t`` (array), interpolated within steps."""
        t = np.atleast_1d(np.asarray(t, float))
        i = self.interval(t)
        j = i + 1
        t0 = self.t[i]
        hh = self.t[j] - t0
        s = (t - t0) / hh
        s2, s3 = s * s, s * s * s
        h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
        d00, d10, d01, d11 = 6 * s2 - 6 * s, 3 * s2 - 4 * s + 1, -6 * s2 + 6 * s, 3 * s2 - 2 * s
        h10, h11 = h10 * hh, h11 * hh  # (h10 hh) v0 as in the Hermite form h10 h v0, same rounding per element
        out = []
        for k in range(2):  # x, then y
            q, v, a = self._cols[k], self._cols[2 + k], self._cols[4 + k]
            q0, q1, v0, v1, a0, a1 = q[i], q[j], v[i], v[j], a[i], a[j]
            out.append((h00 * q0 + h10 * v0 + h01 * q1 + h11 * v1,
                        h00 * v0 + h10 * a0 + h01 * v1 + h11 * a1,
                        (d00 * v0 + d01 * v1) / hh + d10 * a0 + d11 * a1))
        (x, vx, ax), (y, vy, ay) = out
        w = self.w[i] + s * (self.w[j] - self.w[i])
        return x, y, vx, vy, ax, ay, w


def _refined_max(values_at, dense: Dense, t_candidates) -> float:
    """Largest value of ``values_at(times)`` over the step intervals around each candidate time.

    All candidates' sub-points go through ``values_at`` in one call.
    """
    i = np.atleast_1d(dense.interval(np.asarray(t_candidates, float)))
    lo, hi = np.maximum(i - 1, 0), np.minimum(i + 2, dense.t.size - 1)
    frac = np.linspace(0.0, 1.0, 3 * SUB_POINTS + 1)
    tt = dense.t[lo][:, None] + (dense.t[hi] - dense.t[lo])[:, None] * frac[None, :]
    return float(np.max(values_at(tt.ravel())))


def _candidates(t, values, fraction=CANDIDATE_FRACTION):
    """Times of the sampled local maxima within ``fraction`` of the largest (only the largest if it is <= 0)."""
    top = float(np.max(values))
    if top <= 0.0:
        return t[[int(np.argmax(values))]]
    peaks = np.flatnonzero((values[1:-1] >= values[:-2]) & (values[1:-1] >= values[2:])) + 1
    idx = np.concatenate([peaks, [i for i in (0, values.size - 1) if values[i] >= top]]).astype(int)
    return t[idx[values[idx] >= fraction * top]]


def _contact_changes(in_contact, t_lo, t_hi):
    """Instants in each (t_lo, t_hi) where ``in_contact`` changes (all brackets at once).

    Each round evaluates SUBDIVISIONS points in every bracket in one call and keeps
    the sub-interval where the state first changes: a few vectorised calls instead of
    one per bisection step.
    """
    t_lo, t_hi = np.array(t_lo, float), np.array(t_hi, float)
    c_lo = in_contact(t_lo)
    frac = np.linspace(0.0, 1.0, SUBDIVISIONS + 1)[1:]
    for _ in range(ROUNDS):
        tt = t_lo[:, None] + (t_hi - t_lo)[:, None] * frac[None, :]
        changed = in_contact(tt.ravel()).reshape(tt.shape) != c_lo[:, None]
        first = np.argmax(changed, axis=1)  # the bracket's end has changed by construction
        width = (t_hi - t_lo) / SUBDIVISIONS
        t_hi = tt[np.arange(tt.shape[0]), first]
        t_lo = t_hi - width
    return 0.5 * (t_lo + t_hi)


def refine(dense: Dense, fz_at: Callable[..., np.ndarray], samples: dict) -> dict:
    """Peaks and lift-off intervals from the dense solution.

    Parameters
    ----------
    dense : Dense
        The wheel's step history.
    fz_at : callable
        ``fz_at(t, x, y, vx, vy, wz)`` -> tire normal load [N] (arrays in, array out).
    samples : dict
        The sampled signals ``t_s``, ``wheel_y_mm``, ``wheel_ay_ms2``, ``tire_fz_N``,
        used only to find where to look.

    Returns
    -------
    dict
        ``wheel_y_max_mm``, ``wheel_y_min_mm``, ``wheel_ay_absmax_ms2``, ``wheel_ay_max_ms2``
        and ``wheel_ay_min_ms2`` (the signed extremes, y up), ``tire_fz_max_N``,
        ``tire_fz_min_N`` and ``liftoff_intervals_s`` (list of (start, end) [s]; a lift-off
        still going on at the end of the run ends there).
    """
    ts = samples["t_s"]

    def fz(tt):
        x, y, vx, vy, _, _, w = dense.state(tt)
        return fz_at(tt, x, y, vx, vy, w)

    def y_mm(tt):
        return 1000.0 * dense.state(tt)[1]

    def ay(tt):
        return dense.state(tt)[5]

    fz_s, ay_signed = samples["tire_fz_N"], np.asarray(samples["wheel_ay_ms2"], float)
    y_s = samples["wheel_y_mm"]
    out: dict[str, Any] = {
        "wheel_y_max_mm": max(_refined_max(y_mm, dense, _candidates(ts, y_s)), float(np.max(y_s))),
        "wheel_y_min_mm": -max(_refined_max(lambda tt: -y_mm(tt), dense, _candidates(ts, -y_s)), -float(np.min(y_s))),
        "wheel_ay_max_ms2": max(_refined_max(ay, dense, _candidates(ts, ay_signed)), float(np.max(ay_signed))),
        "wheel_ay_min_ms2": -max(_refined_max(lambda tt: -ay(tt), dense, _candidates(ts, -ay_signed)),
                                 -float(np.min(ay_signed))),
        "tire_fz_max_N": max(_refined_max(fz, dense, _candidates(ts, fz_s)), float(np.max(fz_s))),
    }
    out["liftoff_intervals_s"] = _liftoffs(dense, fz)
    edges = _flight_edge_acc(dense, out["liftoff_intervals_s"])
    if edges:
        out["wheel_ay_max_ms2"] = max(out["wheel_ay_max_ms2"], max(edges))
        out["wheel_ay_min_ms2"] = min(out["wheel_ay_min_ms2"], min(edges))
    # |a| peaks where a does or where -a does: the larger of the two signed peaks, each refined
    # over every local peak near its own top (one search fewer than refining |a| as well).
    out["wheel_ay_absmax_ms2"] = max(out["wheel_ay_max_ms2"], -out["wheel_ay_min_ms2"])
    if out["liftoff_intervals_s"] or np.min(fz_s) <= 0.0:
        out["tire_fz_min_N"] = 0.0
    else:
        out["tire_fz_min_N"] = -_refined_max(lambda tt: -fz(tt), dense, _candidates(ts, -fz_s))
    return out


def _flight_edge_acc(dense: Dense, intervals) -> list[float]:
    """The vertical acceleration (signed) at the ends of the lift-offs, from the flight side.

    The wheel's acceleration peaks where the tire lets go: there it has a kink (the
    load falls to zero), which a step straddling it rounds off. In flight the motion
    is smooth, so the steps inside the interval, extrapolated back to its ends
    (quadratic through the three nearest), give the value at the kink.
    """
    values = []
    for t0, t1 in intervals:
        inside = np.flatnonzero((dense.t > t0) & (dense.t < t1))
        if inside.size == 0:
            continue
        for edge, idx in ((t0, inside[:3]), (t1, inside[-3:])):
            tk, ak = dense.t[idx], dense.a[idx, 1]
            coef = np.polyfit(tk - edge, ak, idx.size - 1)
            values.append(float(coef[-1]))
    return values


def _liftoffs(dense: Dense, fz) -> list[tuple[float, float]]:
    """Intervals with no contact, their ends found between the steps that bracket them."""
    t = dense.t
    # Contact at the steps and at mid-steps: a lift-off shorter than half a step is not
    # missed unless it falls between two of these points.
    tt = np.sort(np.concatenate([t, 0.5 * (t[1:] + t[:-1])]))
    contact = fz(tt) > 0.0

    changes = np.flatnonzero(contact[1:] != contact[:-1])
    edges = list(_contact_changes(lambda x: fz(x) > 0.0, tt[changes], tt[changes + 1])) if changes.size else []
    if not contact[0]:
        edges.insert(0, float(tt[0]))
    if len(edges) % 2:
        edges.append(float(tt[-1]))
    return [(float(a), float(b)) for a, b in zip(edges[::2], edges[1::2])]
