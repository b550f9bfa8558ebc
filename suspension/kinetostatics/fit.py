"""Fit a suspension's dimensions to a reference wheel-load curve (paper section 2.2).

The paper minimises the WL distance at the WT where the reference spring
changes rate, with both end points imposed. Three conditions leave five of
the eight Table 1 variables free, so ``objective="paper"`` stops wherever the
three points first agree. The default, ``"max"``, minimises the largest
relative error over the whole travel (the number the paper quotes, 3.8 %) as
a smooth epigraph problem: minimise t subject to -t <= rel_i <= t at every
grid WT. ``"rms"`` minimises the mean square error.

Two phases, both scipy SLSQP on variables scaled by their start values:

1. restoration, only if the start cannot move over its travel (a +-5 % change
   of the rod length already opens the loop): the nearest design, in scaled
   variables, whose graded transmission margin (loop_margin) clears the limit;
2. the fit itself, subject to the transmission limit at every grid WT, the
   damper stroke, DH < CH, and for ``paper`` the end points.

A trial point that cannot be solved never raises here: its error rows count
as violated and its transmission rows come from the graded margin, so the
line search steps back. ``global_search`` runs differential evolution on the
penalised max error first, for starts far from any good design.
"""
from __future__ import annotations

import time
from typing import Any
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq, differential_evolution, minimize

from suspension.core.errors import InfeasibleError, UsageError
from suspension.kinetostatics import check, solve
from suspension.kinetostatics.curve_error import wheel_load_error
from suspension.kinetostatics.loop_margin import transmission_margin_deg

DEFAULT_VARY = ("geometry.CH_mm", "geometry.DH_mm", "geometry.DE_mm", "geometry.EF_mm", "geometry.FG_mm",
                "geometry.omega_deg", "spring.rate_N_per_mm", "spring.preload_mm")
# A reference start fits its frame mount and spring (any kind can be fitted to any other).
DEFAULT_VARY_BY_KIND = {"eccentric": DEFAULT_VARY,
                        "reference": ("frame.A_x_mm", "frame.A_y_mm", "spring.rate1_N_per_mm", "spring.rate2_N_per_mm",
                                      "spring.rate_change_mm", "spring.preload_mm")}
OBJECTIVES = ("max", "rms", "paper")
DEFAULT_OBJECTIVE = "max"
GRID_STEP_MM = 1.0              # fit grid: the 1 mm grid of `suspension curves`, plus the reference's rate change
RELATIVE_SPAN = 0.30            # default bounds of a positive size: start +- 30 %
COORDINATE_KEYS = ("frame.F_x_mm", "frame.F_y_mm", "frame.A_x_mm", "frame.A_y_mm", "swingarm.C_x_mm",
                   "swingarm.C_y_mm", "travel.wo_extended_mm")
RESTORE_MARGIN_DEG = 2.0        # restoration aims this far inside the transmission limit
MIN_EYE_GAP_MM = 5.0            # D stays this far from H and from C on the lower body
GLOBAL_GENERATIONS = 25         # differential evolution only finds the basin; SLSQP polishes
_FD_STEP = 1e-6                 # forward-difference step in scaled variables
_VIOLATED = -100.0              # error-row value of a point that cannot be solved


@dataclass
class FitResult:
    """A finished fit: full flat params with the fitted values, and how it went."""

    params: dict
    vary: tuple
    objective: str
    objective_value: float      # max: % ; rms and paper: %^2 (on the fit grid)
    max_rel: float
    rms_rel: float
    at_wt_mm: float
    iterations: int
    evaluations: int
    wall_s: float
    restored: bool
    feasible: bool
    message: str = ""
    bounds: dict = field(default_factory=dict)   # key -> (low, high) searched


def default_bounds(key: str, start: float, span: float = RELATIVE_SPAN) -> tuple[float, float]:
    """Search box of one variable: +-``span`` of a size; +-100 ``span`` deg or mm of an angle or a coordinate."""
    if key.endswith("_deg"):
        return max(start - 100 * span, 1.0), min(start + 100 * span, 179.0)
    if key in COORDINATE_KEYS or start == 0.0:
        return start - 100 * span, start + 100 * span
    return start * (1.0 - span), start * (1.0 + span)


def rate_change_wt_mm(ref: dict) -> float:
    """WT where a dual-rate reference spring changes rate (the paper's target WT)."""
    if ref["kind"] != "reference":
        raise UsageError("--objective paper: the reference must be a dual-rate 'reference' template")
    s_b = ref["spring.rate_change_mm"]
    travel = ref["travel.wheel_travel_mm"]

    def compression(w):
        return float(solve(ref, [w])["compression_mm"][0]) - s_b
    if compression(travel) <= 0:
        raise UsageError("--objective paper: the reference spring does not change rate within the travel")
    return float(brentq(compression, 0.0, travel, xtol=1e-9))


def _has_kink(ref: dict) -> bool:
    try:
        rate_change_wt_mm(ref)
    except UsageError:
        return False
    return True


class _Problem:
    """Scaled variables, cached trial evaluations and their finite-difference Jacobians."""

    def __init__(self, ref: dict, start: dict, vary, bounds, objective):
        self.start, self.vary, self.objective = dict(start), tuple(vary), objective
        self.scale = np.array([abs(start[k]) if k not in COORDINATE_KEYS else 100.0 for k in vary])
        self.z0 = np.array([start[k] for k in vary]) / self.scale
        self.lo = np.array([bounds[k][0] for k in vary]) / self.scale
        self.hi = np.array([bounds[k][1] for k in vary]) / self.scale
        travel = min(ref["travel.wheel_travel_mm"], start["travel.wheel_travel_mm"])
        n = int(np.ceil(travel / GRID_STEP_MM))
        wt = np.linspace(0.0, travel, n + 1)
        # The reference's kink is where the two curves part most: always a grid point.
        self.wt_break = rate_change_wt_mm(ref) if objective == "paper" or _has_kink(ref) else None
        if self.wt_break is not None:
            wt = np.unique(np.append(wt, self.wt_break))
        self.wt = wt
        self.ref_wl = solve(ref, wt)["wheel_load_N"]
        self.limit = start.get("limits.transmission_min_deg", 20.0)
        self.cache: dict[bytes, dict] = {}
        self.solves = 0

    def params(self, z) -> dict:
        p = dict(self.start)
        p.update({k: float(v) for k, v in zip(self.vary, np.asarray(z) * self.scale)})
        return p

    def evaluate(self, z) -> dict:
        """Error (%), transmission margin (deg), stroke margin (mm) and eye gaps of one trial."""
        key = np.asarray(z, dtype=float).tobytes()
        if key in self.cache:
            return self.cache[key]
        p = self.params(z)
        eye = np.array([p["geometry.CH_mm"] - p["geometry.DH_mm"] - MIN_EYE_GAP_MM,
                        p["geometry.DH_mm"] - MIN_EYE_GAP_MM]) if p["kind"] == "eccentric" else np.zeros(0)
        self.solves += 1
        out = {"ok": False, "eye": eye, "stroke": np.zeros(1)}
        try:
            if eye.size and np.any(eye < -MIN_EYE_GAP_MM):
                raise InfeasibleError("D is off the lower body")
            sol = solve(p, self.wt)
            mu = sol["transmission_deg"]
            out.update(ok=True, rel=100.0 * (sol["wheel_load_N"] - self.ref_wl) / self.ref_wl,
                       stroke=np.array([p["damper.stroke_mm"] - float(sol["compression_mm"].max())]),
                       mu=np.where(np.isfinite(mu), mu - self.limit, 90.0))
        except InfeasibleError:
            n = self.wt.size
            mu = (transmission_margin_deg(p, self.wt) - self.limit) if p["kind"] == "eccentric" \
                else np.full(n, _VIOLATED)
            out.update(rel=np.full(n, np.nan), mu=mu)
        self.cache[key] = out
        return out

    def jacobian(self, fun, z, same_side: bool = True):
        """Forward differences, backward where the forward point fails (near the boundary).

        ``same_side``: a step is used only if it stays on the same side of
        "solvable" as ``z`` -- the error rows jump there. The graded margin
        of the restoration is continuous across it and needs no such test.
        """
        z = np.asarray(z, dtype=float)
        f0 = fun(z)
        jac = np.zeros((f0.size, z.size))
        for j in range(z.size):
            for h in (_FD_STEP, -_FD_STEP):
                zj = z.copy()
                zj[j] += h
                fj = fun(zj)
                if np.all(np.isfinite(fj)) and (not same_side or self.evaluate(zj)["ok"] == self.evaluate(z)["ok"]):
                    jac[:, j] = (fj - f0) / h
                    break
        return jac


def _restore(prob: _Problem, z_from):
    """Nearest design to ``z_from`` (scaled variables) whose loop closes with margin at every grid WT."""
    # a coarse grid with both ends finds a closing design; phase 2 holds the limit on the full grid
    wt = np.unique(np.append(prob.wt[::5], prob.wt[-1]))

    def margin(z):
        p = prob.params(z)
        eye = [p["geometry.CH_mm"] - p["geometry.DH_mm"] - MIN_EYE_GAP_MM, p["geometry.DH_mm"] - MIN_EYE_GAP_MM]
        return np.concatenate([transmission_margin_deg(p, wt) - prob.limit - RESTORE_MARGIN_DEG, eye]) / 10.0
    res = minimize(lambda z: 0.5 * np.sum((z - z_from) ** 2), z_from, jac=lambda z: z - z_from,
                   method="SLSQP", bounds=list(zip(prob.lo, prob.hi)),
                   constraints=[{"type": "ineq", "fun": margin,
                                 "jac": lambda z: prob.jacobian(margin, z, same_side=False)}],
                   options={"maxiter": 100, "ftol": 1e-10})
    return res.x, res.nit


def _feasibility_rows(prob, z):
    """Transmission (deg / 10), stroke (mm / 10) and eye gaps (mm / 10): all >= 0 when feasible."""
    e = prob.evaluate(z)
    return np.concatenate([e["mu"], e["stroke"], e["eye"]]) / 10.0


def _local(prob: _Problem, z_start, maxiter: int):
    """Phase 2: SLSQP on the chosen objective from ``z_start``."""
    def rel(z):
        e = prob.evaluate(z)
        return e["rel"] if e["ok"] else np.full(prob.wt.size, np.nan)

    bounds = list(zip(prob.lo, prob.hi))
    feas: dict[str, Any] = {"type": "ineq", "fun": lambda z: _feasibility_rows(prob, z),
            "jac": lambda z: prob.jacobian(lambda y: _feasibility_rows(prob, y), z)}
    opts = {"maxiter": maxiter, "ftol": 1e-9}
    if prob.objective == "max":
        nz = z_start.size

        def band(x):
            r = rel(x[:nz])
            if not np.all(np.isfinite(r)):
                return np.full(2 * r.size, _VIOLATED)
            return np.concatenate([x[nz] - r, x[nz] + r])

        def band_jac(x):
            jr = prob.jacobian(rel, x[:nz])
            ones = np.ones((prob.wt.size, 1))
            return np.block([[-jr, ones], [jr, ones]])
        r0 = rel(z_start)
        t0 = float(np.nanmax(np.abs(r0))) if np.any(np.isfinite(r0)) else 10.0
        cons = [{"type": "ineq", "fun": band, "jac": band_jac},
                {"type": "ineq", "fun": lambda x: feas["fun"](x[:nz]),
                 "jac": lambda x: np.hstack([feas["jac"](x[:nz]), np.zeros((feas["fun"](x[:nz]).size, 1))])}]
        res = minimize(lambda x: x[nz], np.append(z_start, t0), jac=lambda x: np.eye(nz + 1)[nz],
                       method="SLSQP", bounds=bounds + [(0.0, None)], constraints=cons, options=opts)
        return res.x[:nz], res.nit, res.message
    if prob.objective == "rms":
        def f(z):
            r = rel(z)
            return float(np.mean(r**2)) if np.all(np.isfinite(r)) else 1e4

        def g(z):
            r = rel(z)
            return 2.0 * r @ prob.jacobian(rel, z) / r.size if np.all(np.isfinite(r)) else np.zeros(z.size)
        res = minimize(f, z_start, jac=g, method="SLSQP", bounds=bounds, constraints=[feas], options=opts)
        return res.x, res.nit, res.message
    # paper: the error at the rate-change WT, with both end points imposed.
    ib = int(np.argmin(np.abs(prob.wt - prob.wt_break)))
    ends = [0, prob.wt.size - 1]

    def f_break(z):
        r = rel(z)
        return float(r[ib] ** 2) if np.all(np.isfinite(r)) else 1e4

    def g_break(z):
        r = rel(z)
        return 2.0 * r[ib] * prob.jacobian(rel, z)[ib] if np.all(np.isfinite(r)) else np.zeros(z.size)
    end_rows = {"type": "eq", "fun": lambda z: np.nan_to_num(rel(z)[ends], nan=-_VIOLATED),
                "jac": lambda z: prob.jacobian(rel, z)[ends]}
    res = minimize(f_break, z_start, jac=g_break, method="SLSQP", bounds=bounds, constraints=[feas, end_rows],
                   options=opts)
    return res.x, res.nit, res.message


def _global(prob: _Problem, seed: int, maxiter: int):
    """Differential evolution on the max error plus a penalty on every violated row."""
    def penalised(z):
        e = prob.evaluate(z)
        rows = _feasibility_rows(prob, z)
        violation = float(np.sum(np.maximum(-rows, 0.0)))
        if not e["ok"]:
            return 1000.0 + 10.0 * violation
        return float(np.max(np.abs(e["rel"]))) + 10.0 * violation
    res = differential_evolution(penalised, list(zip(prob.lo, prob.hi)), x0=prob.z0, seed=seed, maxiter=maxiter,
                                 popsize=8, tol=1e-2, polish=False, init="sobol")
    return res.x, res.nit


def fit(reference: dict, start: dict, *, vary=None, objective: str = DEFAULT_OBJECTIVE,
        bounds: dict | None = None, span: float = RELATIVE_SPAN, global_search: bool = False, seed: int = 1,
        maxiter: int = 200) -> FitResult:
    """Fit ``vary`` of ``start`` (flat params) to the wheel-load curve of ``reference``.

    ``vary`` defaults to the Table 1 variables (gas force fixed); ``bounds``
    {key: (low, high)} replaces the default box (:func:`default_bounds`).
    Raises UsageError for a bad choice and InfeasibleError when a reference
    start cannot move (only an eccentric start can be restored).
    """
    t0 = time.perf_counter()
    vary = tuple(vary or DEFAULT_VARY_BY_KIND[start["kind"]])
    if objective not in OBJECTIVES:
        raise UsageError(f"--objective: must be one of {', '.join(OBJECTIVES)}; got {objective!r}")
    bad = [k for k in vary if not isinstance(start.get(k), (int, float)) or isinstance(start.get(k), bool)
           or k == "geometry.branch"]
    if bad:
        raise UsageError(f"--vary: not a numeric parameter of the start template: {', '.join(bad)}")
    box = {k: default_bounds(k, float(start[k]), span) for k in vary}
    box.update(bounds or {})
    prob = _Problem(reference, start, vary, box, objective)
    z, iterations, restored = prob.z0.copy(), 0, False
    if global_search:
        z, nit = _global(prob, seed, maxiter=GLOBAL_GENERATIONS)
        iterations += nit
    if not prob.evaluate(z)["ok"] or np.any(_feasibility_rows(prob, z) < 0):
        if start["kind"] == "eccentric":
            z, nit = _restore(prob, z)
            iterations, restored = iterations + nit, True
        else:  # no graded margin for a straight shock: it moves or it does not
            check(prob.params(z)).raise_if_infeasible()
    z, nit, message = _local(prob, z, maxiter)
    iterations += nit
    params = prob.params(z)
    result = _finish(reference, params, prob, objective, iterations, restored, message, t0)
    result.bounds = box
    return result


def _finish(reference, params, prob, objective, iterations, restored, message, t0) -> FitResult:
    """Errors on the 1 mm grid of `suspension curves`, with the final design re-checked."""
    feasible = check(params)
    travel = min(reference["travel.wheel_travel_mm"], params["travel.wheel_travel_mm"])
    wt = np.linspace(0.0, travel, int(round(travel)) + 1)
    if not feasible.feasible:
        return FitResult(params, prob.vary, objective, float("nan"), float("nan"), float("nan"), float("nan"),
                         iterations, prob.solves, time.perf_counter() - t0, restored, False,
                         f"no feasible design found: {feasible.reason} at WT {feasible.wt_mm}")
    err = wheel_load_error(solve(reference, wt), solve(params, wt))
    e = prob.evaluate(np.array([params[k] for k in prob.vary]) / prob.scale)
    value = {"max": float(np.max(np.abs(e["rel"]))), "rms": float(np.mean(e["rel"] ** 2)),
             "paper": float(np.interp(prob.wt_break, prob.wt, e["rel"]) ** 2) if prob.wt_break is not None
             else float("nan")}[objective]
    return FitResult(params, prob.vary, objective, value, err["max_rel"], err["rms_rel"], err["at_wt_mm"],
                     iterations, prob.solves, time.perf_counter() - t0, restored, True, str(message))
