"""Kinetostatics of both suspensions (paper sections 2.1-2.3): numpy and scipy only.

``solve(params, wt_mm)`` is the single entry point the fit, the study
pre-pass and the multibody initial positions all use.
"""
from __future__ import annotations

from typing import TypedDict, cast

import numpy as np
from numpy.typing import ArrayLike

from suspension.core.errors import InfeasibleError
from suspension.core.value_keys import Memo
from suspension.kinetostatics import eccentric, reference, statics
from suspension.kinetostatics.feasibility import Feasibility, assess
from suspension.kinetostatics.shock_force import HingeLaw, shock_law

POINTS = {"reference": ("B", "C", "A"), "eccentric": ("B", "C", "D", "E", "F", "G", "H")}


class KinematicSolution(TypedDict, total=False):
    """What :func:`solve` returns: equal-length arrays over ``wt_mm``, plus the points and the extended length."""

    wt_mm: np.ndarray                   # wheel travel [mm]
    wo_mm: np.ndarray                   # swing-arm rotation as axle travel [mm]
    points: dict[str, np.ndarray]       # mechanism point -> (n, 2) in frame coordinates [mm]
    psi_rad: np.ndarray                 # eccentric's angle (eccentric only)
    shock_length_mm: np.ndarray
    dl_dwo: np.ndarray                  # shock length per wheel travel [-]
    transmission_deg: np.ndarray        # rod-eccentric transmission angle (NaN for the reference)
    extended_length_mm: float
    compression_mm: np.ndarray
    lever_ratio: np.ndarray
    spring_force_N: np.ndarray
    wheel_load_N: np.ndarray
    wheel_rate_N_per_mm: np.ndarray


#: WT half-step of the wheel rate's lever curvature in :func:`solve` (mm).
_H_MM = 1e-3
#: Sags remembered per process (:func:`sag_and_rate`).
MEMO_SAGS = 1024
_SAGS = Memo(MEMO_SAGS)


def travel_span_mm(params: dict) -> tuple[float, float]:
    """The WT span a full-travel :func:`solve` follows the eccentric's branch over (mm).

    Pass it as ``span_mm`` to solve a few WTs of a geometry known to close over
    its travel (its sag, its start): they then share the full-travel solve's
    coarse scan (``eccentric._coarse``) instead of scanning again, and a WT
    is solved from the same coarse curve whoever asks.
    """
    return -_H_MM, float(params["travel.wheel_travel_mm"]) + _H_MM


def positions(params: dict, wt_mm: ArrayLike, span_mm: tuple[float, float] | None = None) -> dict:
    """Mechanism points, shock length and dl/dWO at each wheel travel (mm).

    ``span_mm``: the eccentric follows its branch over this WT span as well as
    ``wt_mm``'s (see :func:`travel_span_mm`); the reference ignores it.
    """
    wt = np.atleast_1d(np.asarray(wt_mm, dtype=float))
    sol = eccentric.solve(params, wt, span_mm) if params["kind"] == "eccentric" else reference.solve(params, wt)
    sol["wt_mm"] = wt
    return sol


def solve(params: dict, wt_mm: ArrayLike | None = None, *, step_mm: float = 1.0,
          span_mm: tuple[float, float] | None = None) -> KinematicSolution:
    """Positions, lever ratio, shock force, wheel load and wheel rate over the travel.

    Returns a dict of equal-length arrays plus ``points`` (name -> (n, 2)) and
    ``extended_length_mm``. Raises InfeasibleError when the loop cannot close.
    ``span_mm`` as in :func:`positions`.
    """
    travel = params["travel.wheel_travel_mm"]
    if wt_mm is None:
        n = int(round(travel / step_mm))
        wt_mm = np.linspace(0.0, travel, n + 1) if abs(n * step_mm - travel) < 1e-9 \
            else np.append(np.arange(0.0, travel, step_mm), travel)
    wt = np.atleast_1d(np.asarray(wt_mm, dtype=float))
    n = wt.size
    # One batched solve: the table, +-h beside it for the curvature of the lever
    # (a re-solve, so the rate does not depend on the table's grid), and WT = 0.
    h = _H_MM
    both = positions(params, np.concatenate([wt, wt + h, wt - h, [0.0]]), span_mm)
    sol = {k: (v[:n] if isinstance(v, np.ndarray) else v) for k, v in both.items()}
    sol["points"] = {k: v[:n] for k, v in both["points"].items()}
    sol["wt_mm"] = wt
    l_ext = float(both["shock_length_mm"][-1])
    dlever = (np.abs(both["dl_dwo"][n:2 * n]) - np.abs(both["dl_dwo"][2 * n:3 * n])) / (2 * h)
    law = shock_law(params)
    s = l_ext - sol["shock_length_mm"]
    force = law.force_N(s)
    sol.update(
        extended_length_mm=l_ext,
        compression_mm=s,
        lever_ratio=statics.lever_ratio(sol["dl_dwo"]),
        spring_force_N=force,
        wheel_load_N=statics.wheel_load_N(force, sol["dl_dwo"]),
        wheel_rate_N_per_mm=law.rate_N_per_mm(s) * sol["dl_dwo"] ** 2 + force * dlever,
    )
    return cast(KinematicSolution, sol)


def sag_mm(params: dict, *, tol_rel: float = 1e-12) -> float:
    """Static sag: WT where the wheel load equals the suspension's static share.

    0 when the preload alone carries the load, NaN when the full travel does
    not. See :func:`sag_and_rate`.
    """
    return sag_and_rate(params, tol_rel=tol_rel)[0]


def sag_and_rate(params: dict, *, tol_rel: float = 1e-12) -> tuple[float, float]:
    """Static sag [mm] and the wheel rate there [N/mm] (NaN where the sag is 0 or NaN).

    A coarse solve brackets the sag; Newton steps on the exact wheel rate refine
    it inside the bracket (bisection if a step would leave it). A few solves
    instead of the dozen a bracketing root finder needs: the multibody model
    asks for the sag before every run, and its preload for the rate, which the
    last Newton step computed anyway. Every solve follows the branch over the
    full travel (:func:`travel_span_mm`), the coarse solve's span, so that the
    eccentric scans once.

    Remembered by value per process (the study pre-pass's wheel columns and
    the run after it ask for the same sag, see ``study.worker_prepass``); a
    remembered answer is what the same params computed.
    """
    return _SAGS.get(params, lambda: _sag_and_rate(params, tol_rel), tol_rel)


def _sag_and_rate(params: dict, tol_rel: float) -> tuple[float, float]:
    target = statics.suspension_static_load_N(params)
    span = travel_span_mm(params)
    coarse = solve(params, step_mm=5.0, span_mm=span)
    wt, f = coarse["wt_mm"], coarse["wheel_load_N"] - target
    if f[0] >= 0.0:
        return 0.0, float("nan")
    if f[-1] < 0.0:
        return float("nan"), float("nan")
    i = int(np.argmax(f >= 0.0))
    lo, hi = float(wt[i - 1]), float(wt[i])
    w = lo - f[i - 1] * (hi - lo) / (f[i] - f[i - 1])
    rate = float("nan")
    for _ in range(50):
        here = solve(params, [w], span_mm=span)
        g = float(here["wheel_load_N"][0]) - target
        rate = float(here["wheel_rate_N_per_mm"][0])
        if abs(g) <= tol_rel * target:
            break
        lo, hi = (w, hi) if g < 0.0 else (lo, w)
        step = w - g / rate if rate > 0.0 else 0.5 * (lo + hi)
        w = step if lo < step < hi else 0.5 * (lo + hi)
    return float(w), rate


def forget() -> None:
    """Forget every remembered sag and coarse curve (tests, benchmarks of a first solve; see also masses.forget)."""
    _SAGS.clear()
    eccentric.forget()


def check(params: dict, step_mm: float = 1.0) -> Feasibility:
    """Feasibility over the whole travel, never raising: the study pre-pass."""
    return check_with_curves(params, step_mm)[0]


def check_with_curves(params: dict, step_mm: float = 1.0) -> tuple[Feasibility, KinematicSolution | None]:
    """Feasibility and, when the loop closes everywhere, the solution it was judged on.

    One solve serves both the pre-pass and the stored curves of a study run.
    """
    try:
        sol = solve(params, step_mm=step_mm)
    except InfeasibleError as err:
        return Feasibility(False, err.reason, err.wt_mm), None
    return assess(params, sol), sol


__all__ = ["solve", "positions", "travel_span_mm", "forget", "sag_mm", "check", "check_with_curves", "Feasibility", "HingeLaw", "shock_law", "POINTS", "statics"]
