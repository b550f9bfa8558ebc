"""Kinetostatics of both suspensions (paper sections 2.1-2.3): numpy and scipy only.

``solve(params, wt_mm)`` is the single entry point the fit, the study
pre-pass and the multibody initial positions all use.
"""
from __future__ import annotations

from typing import TypedDict, TypeVar, cast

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
#: The feasibility check's WT step (mm): coarser grids of the travel come from its solve.
CHECK_STEP_MM = 1.0
#: Checked solutions remembered per process (:func:`check_with_curves`; ~0.1 MB each): a
#: run's pre-pass and then its model ask for one geometry's, one right after the other.
MEMO_CHECKS = 16
_CHECKS = Memo(MEMO_CHECKS)
#: Single-WT positions remembered per process (:func:`positions`): a few per geometry.
MEMO_POINTS = 64
_POINTS = Memo(MEMO_POINTS)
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
    if span_mm is not None and wt.size == 1:
        # One WT on the travel's coarse curve (full extension: the run's and the link table's): remembered.
        key = (float(wt[0]), *map(float, span_mm))
        sol = _POINTS.get(params, lambda: _read_only(_positions(params, wt, span_mm)), key)
        return {**sol, "points": dict(sol["points"])}
    return _positions(params, wt, span_mm)


def _positions(params: dict, wt: np.ndarray, span_mm) -> dict:
    sol = eccentric.solve(params, wt, span_mm) if params["kind"] == "eccentric" else reference.solve(params, wt)
    sol["wt_mm"] = wt
    return sol


def travel_grid_mm(travel_mm: float, step_mm: float) -> np.ndarray:
    """:func:`solve`'s default WTs: 0 to ``travel_mm`` every ``step_mm``, the travel's end always in (mm)."""
    n = int(round(travel_mm / step_mm))
    if abs(n * step_mm - travel_mm) < 1e-9:
        return np.linspace(0.0, travel_mm, n + 1)
    return np.append(np.arange(0.0, travel_mm, step_mm), travel_mm)


def solve(params: dict, wt_mm: ArrayLike | None = None, *, step_mm: float = 1.0,
          span_mm: tuple[float, float] | None = None) -> KinematicSolution:
    """Positions, lever ratio, shock force, wheel load and wheel rate over the travel.

    Returns a dict of equal-length arrays plus ``points`` (name -> (n, 2)) and
    ``extended_length_mm``. Raises InfeasibleError when the loop cannot close.
    ``span_mm`` as in :func:`positions`.
    """
    if wt_mm is None:
        wt_mm = travel_grid_mm(params["travel.wheel_travel_mm"], step_mm)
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
    eccentric scans once. (Its bracket and start stay as they are: the sag's
    last bits are in every ``damper.match: wheel`` run's spec and run_id.)

    Remembered by value per process (the study pre-pass's wheel columns and
    the run after it ask for the same sag, see ``study.worker_prepass``); a
    remembered answer is what the same params computed.
    """
    return _SAGS.get(params, lambda: _sag_and_rate(params, tol_rel), tol_rel)[:2]


def sag_solution(params: dict) -> tuple[float, KinematicSolution | None]:
    """(:func:`sag_mm`, the solve at the sag that ended its Newton steps, or None).

    ``solve(params, [sag], span_mm=travel_span_mm(params))``, the very solve that
    found the sag (remembered with it): the numbers at the sag without solving
    them again. Its arrays are read-only. None where the sag is 0 or NaN.
    """
    sag, _, sol = _SAGS.get(params, lambda: _sag_and_rate(params, 1e-12), 1e-12)
    if sol is None:
        return sag, None
    return sag, cast(KinematicSolution, {**sol, "points": dict(sol["points"])})


def known_sag_solution(params: dict) -> tuple[float, KinematicSolution | None] | None:
    """:func:`sag_solution` if this process has found the sag of ``params`` already, else None (nothing solved)."""
    hit = _SAGS.peek(params, 1e-12)
    if hit is None:
        return None
    sag, _, sol = hit
    return sag, None if sol is None else cast(KinematicSolution, {**sol, "points": dict(sol["points"])})


_Table = TypeVar("_Table", dict, KinematicSolution)


def _read_only(sol: _Table) -> _Table:
    for v in (*sol.values(), *sol["points"].values()):
        if isinstance(v, np.ndarray):
            v.flags.writeable = False
    return sol


def _sag_and_rate(params: dict, tol_rel: float) -> tuple[float, float, KinematicSolution | None]:
    target = statics.suspension_static_load_N(params)
    span = travel_span_mm(params)
    coarse = solve(params, step_mm=5.0, span_mm=span)
    wt, f = coarse["wt_mm"], coarse["wheel_load_N"] - target
    if f[0] >= 0.0:
        return 0.0, float("nan"), None
    if f[-1] < 0.0:
        return float("nan"), float("nan"), None
    i = int(np.argmax(f >= 0.0))
    lo, hi = float(wt[i - 1]), float(wt[i])
    w = lo - f[i - 1] * (hi - lo) / (f[i] - f[i - 1])
    rate = float("nan")
    for _ in range(50):
        here = solve(params, [w], span_mm=span)
        g = float(here["wheel_load_N"][0]) - target
        rate = float(here["wheel_rate_N_per_mm"][0])
        if abs(g) <= tol_rel * target:
            return float(w), rate, _read_only(here)
        lo, hi = (w, hi) if g < 0.0 else (lo, w)
        step = w - g / rate if rate > 0.0 else 0.5 * (lo + hi)
        w = step if lo < step < hi else 0.5 * (lo + hi)
    return float(w), rate, None  # w moved after the last solve: no solve at it in hand


def forget() -> None:
    """Forget every remembered sag and coarse curve (tests, benchmarks of a first solve; see also masses.forget)."""
    _SAGS.clear()
    _CHECKS.clear()
    _POINTS.clear()
    eccentric.forget()


def check(params: dict, step_mm: float = 1.0) -> Feasibility:
    """Feasibility over the whole travel, never raising: the study pre-pass."""
    return check_with_curves(params, step_mm)[0]


def check_with_curves(params: dict, step_mm: float = 1.0) -> tuple[Feasibility, KinematicSolution | None]:
    """Feasibility on :func:`travel_grid_mm` and, when the loop closes there, the solution it was judged on.

    One solve serves both the pre-pass and the stored curves of a study run.
    Remembered by value (the run's pre-pass and then its model ask for one
    geometry's, on the curves' 2 mm grid and the check's 1 mm one); the
    solution's arrays are read-only. A grid that is part of the
    :data:`CHECK_STEP_MM` grid is taken from that grid's solve when it closes
    instead of solving again: the same numbers to round-off (a WT solved among
    more WTs may take one more Newton step, below 1e-13 rad; on the shipped
    boxes they agree to the bit), and always this way, so a geometry's curves
    do not depend on who asked first. Where that solve raised, its own solve
    says where the loop fails on its own grid.
    """
    verdict, sol = _CHECKS.get(params, lambda: _checked(params, step_mm), step_mm)
    return verdict, None if sol is None else cast(KinematicSolution, {**sol, "points": dict(sol["points"])})


def _checked(params: dict, step_mm: float) -> tuple[Feasibility, dict | None]:
    if step_mm != CHECK_STEP_MM:
        fine = check_with_curves(params, CHECK_STEP_MM)[1]
        part = None if fine is None else on_grid(fine, travel_grid_mm(params["travel.wheel_travel_mm"], step_mm))
        if part is not None:
            return assess(params, part), _read_only(part)
    try:
        sol = solve(params, step_mm=step_mm)
    except InfeasibleError as err:
        return Feasibility(False, err.reason, err.wt_mm), None
    return assess(params, sol), _read_only(cast(dict, sol))


def axle_on_grid(sol: KinematicSolution, wt_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """(lever ratio, axle B) of ``sol`` at the WTs ``wt_mm``, or None where one is not among ``sol``'s."""
    at = _rows(sol["wt_mm"], wt_mm)
    return None if at is None else (sol["lever_ratio"][at], sol["points"]["B"][at])


def _rows(have: np.ndarray, wt_mm: np.ndarray) -> np.ndarray | None:
    at = np.minimum(np.searchsorted(have, wt_mm), have.size - 1)
    return at if np.array_equal(have[at], wt_mm) else None


def on_grid(sol: KinematicSolution, wt_mm: np.ndarray) -> dict | None:
    """``sol`` at the WTs ``wt_mm`` (each one of ``sol``'s own, exactly), or None where one is not."""
    at = _rows(sol["wt_mm"], wt_mm)
    if at is None:
        return None
    n = sol["wt_mm"].size
    table = cast(dict, sol)  # the solution as the plain dict it is, to walk its keys
    out = {k: (v[at] if isinstance(v, np.ndarray) and v.shape[:1] == (n,) else v) for k, v in table.items()}
    out["points"] = {k: v[at] for k, v in sol["points"].items()}
    return out


__all__ = ["solve", "positions", "travel_span_mm", "forget", "sag_mm", "sag_solution", "known_sag_solution", "check", "check_with_curves", "on_grid", "axle_on_grid", "travel_grid_mm", "Feasibility", "HingeLaw", "shock_law", "POINTS", "statics"]
