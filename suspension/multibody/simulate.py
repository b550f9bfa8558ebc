"""One run: build the model, static preload, dynamic run, signals and metrics.

``simulate(spec)`` takes a run spec (``suspension.config.runspec.resolve``) and
returns plain data. The Exudyn system lives and dies inside this call, so the
function can run in any worker process.
"""
from __future__ import annotations

import math

import numpy as np
import exudyn as exu

from suspension import kinetostatics
from suspension.config.runspec import RunSpec
from suspension.core.errors import InfeasibleError
from suspension.kinetostatics import shock_law
from suspension.signals.metrics import compute_metrics
from suspension.multibody import kinetostatic_cache
from suspension.multibody.extremes import Dense, refine
from suspension.multibody.integrate import SolverFailure, event_spans_s, quiet, run_segments, segments, settings, unique_history
from suspension.multibody.model import G_M_PER_S2, OVT, build, freeing_systems

INITIAL = exu.ConfigurationType.Initial
#: Largest WT change of one static solve in the sweep [mm].
_SWEEP_STEP_MM = 5.0


def simulate(spec: RunSpec) -> dict:
    """Run one spec; see the module doc. Raises InfeasibleError for a geometry that cannot assemble."""
    quiet()
    feasibility = kinetostatic_cache.feasibility(spec["params"])
    feasibility.raise_if_infeasible()
    with freeing_systems():  # the results are plain data when it ends; the systems would otherwise leak
        if spec["scenario"]["kind"] == "static_sweep":
            return static_sweep(spec)
        return _bench(spec)


# ------------------------------------------------------------------ statics

def _solve_static(model, ss) -> None:
    if not model.mbs.SolveStatic(ss, updateInitialValues=True):
        raise SolverFailure("static equilibrium not found")


def static_sweep(spec: RunSpec) -> dict:
    """Equilibrium WT under each axle load: frame fixed, no tire, the parts weightless.

    A free static solve of the loop converges only linearly (the joints' analytic
    Jacobians lack part of the constraint-force stiffness) and can cycle on the
    stops' kinks. So the arm's angle is prescribed by a constraint, Exudyn solves
    the loop and the forces at that angle, and the constraint's reaction -- the
    out-of-balance torque of shock force against axle load -- is driven to zero
    by a bracketing root finder over the travel.
    """
    from scipy.optimize import brentq  # here, not at import: only this scenario needs it (and every worker would pay)

    p = spec["params"]
    travel = p["travel.wheel_travel_mm"]
    wt_start = 0.5 * travel  # built mid-travel, away from the kinetostatic answer
    model = build(spec, wt0_mm=wt_start, frame_y_m=0.0, mode="sweep")
    ss = settings(spec["solver"])
    ss.staticSolver.adaptiveStep = False
    mbs, hold = model.mbs, model.holds["arm"]
    b_start = model.points_m["B"] - model.points_m["O"]

    at = [wt_start]

    def reaction(wt_mm: float) -> float:
        # Walk there in small steps: one big jump could close the loop on its other branch.
        n = max(1, math.ceil(abs(wt_mm - at[0]) / _SWEEP_STEP_MM))
        for wt in np.linspace(at[0], wt_mm, n + 1)[1:]:
            b = kinetostatics.positions(p, [wt])["points"]["B"][0] / 1000.0  # not cached: one WT of many
            turn = math.atan2(b_start[0] * b[1] - b_start[1] * b[0], b_start[0] * b[0] + b_start[1] * b[1])
            mbs.SetObjectParameter(hold, "offset", float(turn))
            _solve_static(model, ss)
        at[0] = wt_mm
        return float(mbs.GetObjectOutput(hold, OVT.Force))

    rows = []
    for load in spec["scenario"]["loads_N"]:
        mbs.SetLoadParameter(model.axle_load, "loadVector", [0.0, float(load), 0.0])
        bracket = _bracket(reaction, at[0], travel)
        wt = math.nan if bracket is None else brentq(reaction, *bracket, xtol=1e-7, rtol=1e-12)
        rows.append({"wheel_load_N": float(load), "wt_mm": float(wt)})  # NaN: load beyond the travel
    return {"sweep": rows, "metrics": {}, "signals": {}, "static": {}}


def _bracket(fun, x0: float, x_max: float):
    """A sign-changing interval of ``fun`` next to x0 within [0, x_max], walking downhill in |fun|."""
    f0 = fun(x0)
    up = fun(min(x0 + _SWEEP_STEP_MM, x_max))
    direction = 1.0 if abs(up) < abs(f0) or x0 <= 0.0 else -1.0
    x, f = x0, f0
    while True:
        x_next = min(max(x + direction * _SWEEP_STEP_MM, 0.0), x_max)
        if x_next == x:
            return None
        f_next = fun(x_next)
        if f * f_next <= 0.0:
            return (min(x, x_next), max(x, x_next))
        x, f = x_next, f_next


# -------------------------------------------------------------------- bench

def _bench(spec: RunSpec) -> dict:
    p, sc, tire_p, solver = spec["params"], spec["scenario"], spec["tire"], spec["solver"]
    load = sc["static_load_N"]
    sag_ks = kinetostatic_cache.sag_mm(p)
    wt0 = sag_ks if math.isfinite(sag_ks) else 0.5 * p["travel.wheel_travel_mm"]
    b_y_m = kinetostatic_cache.positions_mm(p, wt0)[0]["B"][1] / 1000.0
    # Quasi-static guess: the tire deflected by the static load under the kinetostatic sag.
    frame_y = tire_p["radius_m"] - load / tire_p["vertical.stiffness_N_per_m"] - b_y_m
    model = build(spec, wt0_mm=wt0, frame_y_m=frame_y)
    ss = settings(solver)
    if model.node("frame") is None:
        _preload(model, ss, load)
    else:  # the quarter vehicle's frame settles on its own
        _solve_static(model, ss)
        model.frame_y_m = frame_y + model.mbs.GetNodeOutput(model.node("frame"), OVT.Displacement)[1]
    if sc.get("release.wt_mm") is not None:
        model = _released(spec, sc["release.wt_mm"], model.frame_y_m)
    mbs, tire = model.mbs, model.tire
    assert tire is not None  # a bench model always has its tire (only the static sweep has none)
    mbs.SetObjectParameter(model.holds["spin"], "activeConnector", False)
    tire.moving, tire.slip_on = True, tire.slip_on_config
    _set_rolling_spin(model)
    end_s = sc["duration_s"]
    plan = segments(event_spans_s(sc, tire_p, solver, end_s), end_s, solver["step_s"], solver["bump_step_s"],
                    1.0 / solver["sample_hz"], rest_s=solver["rest_step_s"], tail_s=solver["tail_step_s"])
    stats = run_segments(mbs, ss, plan)
    signals, static, checks, extremes = _signals(model, end_s, solver["sample_hz"])
    checks.update(stats, steps=int(sum(round((t1 - t0) / h) for (t0, _), (t1, h) in zip([(0.0, 0)] + plan, plan))),
                  kinetostatic_sag_mm=float(sag_ks))
    metrics = compute_metrics(signals, static=static, scenario_kind=sc["kind"], extremes=extremes)
    return {"metrics": metrics, "signals": signals, "static": static, "checks": checks,
            "extremes": extremes}


#: The preload's target: the static tire load to this fraction of the scenario's load. The
#: static solves scatter the load by ~2e-8 of itself (their tolerance is on the residual),
#: so a tighter target would chase round-off.
_PRELOAD_RTOL = 1e-7
_PRELOAD_MAX_SOLVES = 40
#: Largest frame move of one preload step before the answer is bracketed [m]: each solve
#: then starts near its equilibrium, also where the wheel tops out or the tire lets go.
_PRELOAD_STEP_M = 0.02


def _preload(model, ss, load_N: float) -> None:
    """Static equilibrium with the frame held at the height where the tire carries ``load_N``.

    The tire load falls as the frame is lifted, at the series rate of tire and
    suspension: Newton on the frame height, with the kinetostatic wheel rate at
    the sag (where the model starts) for the first step and secants after it,
    bisection once the answer is bracketed and a secant would leave the bracket
    (the rate jumps where the wheel tops out or the tire lets go). Each solve
    starts from the last equilibrium lifted with the frame, so it takes two or
    three iterations. A free frame finds the same equilibrium in one solve, but
    costs three coordinates and three constraints at every step of the run after it.
    """
    tire = model.tire
    wheel_rate = 1000.0 * kinetostatic_cache.wheel_rate_at_sag_N_per_mm(model.spec["params"])
    # Where the sag is 0 (topped out) the tire's own rate is the right one.
    rate = -tire.k * wheel_rate / (tire.k + wheel_rate) if wheel_rate > 0.0 else -tire.k
    low = high = last = None  # (frame height, load error) below / above the answer; the last solve
    error = math.nan
    for _ in range(_PRELOAD_MAX_SOLVES):
        _solve_static(model, ss)
        h = model.frame_y_m
        x, y = model.axle_position_m()
        error = tire.force(0.0, x, y, 0.0, 0.0, 0.0)[1] - load_N
        if abs(error) <= _PRELOAD_RTOL * load_N:
            return
        if error > 0.0:
            low = (h, error)
        else:
            high = (h, error)
        if last is not None and abs(h - last[0]) > 1e-9 and error != last[1]:  # a secant over round-off is noise
            rate = (error - last[1]) / (h - last[0])
        last = (h, error)
        target = h - error / rate if rate < 0.0 else math.nan
        if low is not None and high is not None:
            if not low[0] < target < high[0]:
                target = 0.5 * (low[0] + high[0])
        elif not abs(target - h) <= _PRELOAD_STEP_M:
            target = h + math.copysign(_PRELOAD_STEP_M, error)
        model.lift_frame(target - h)
    raise SolverFailure(f"static preload: tire load {load_N + error:.6g} N after {_PRELOAD_MAX_SOLVES} solves, "
                        f"wanted {load_N:.6g} N")


def _released(spec: RunSpec, wt_mm: float, frame_y_m: float):
    """The same bench rebuilt at rest at ``wt_mm``, frame held at its static height."""
    if not 0.0 <= wt_mm <= spec["params"]["travel.wheel_travel_mm"]:
        raise InfeasibleError("release position outside the travel", wt_mm)
    model = build(spec, wt0_mm=wt_mm, frame_y_m=frame_y_m)
    return model


def _set_rolling_spin(model) -> None:
    """Start the wheel rolling without slip at the bench speed."""
    mbs, tire = model.mbs, model.tire
    if tire.speed == 0.0:
        return
    y = model.axle_position_m(INITIAL)[1]
    w, s = tire.road_at(tire.x_start)[:2]
    rho = max(tire.r0 - (y - w) / math.sqrt(1.0 + s * s), 0.0)
    v = mbs.systemData.GetODE2Coordinates_t(configuration=INITIAL)
    v[mbs.GetNodeODE2Index(model.node("wheel"))] = tire.rolling_spin(rho, tire.speed)
    mbs.systemData.SetODE2Coordinates_t(v, configuration=INITIAL)


# ------------------------------------------------------------------ signals

def _history(model, key):
    return unique_history(model.mbs.GetSensorStoredData(model.sensors[key]))


def _signals(model, end_s: float, sample_hz: float):
    mbs, tire, p = model.mbs, model.tire, model.spec["params"]
    t = np.arange(0.0, end_s + 0.5 / sample_hz, 1.0 / sample_hz)
    t = t[t <= end_s + 1e-12]
    pos, vel, acc = _history(model, "wheel_pos"), _history(model, "wheel_vel"), _history(model, "wheel_acc")
    spin = _history(model, "wheel_spin")
    shock = _history(model, "shock_length")
    ts = pos[:, 0]

    def at(data, col):
        return np.interp(t, data[:, 0], data[:, col])

    # The wheel between solver steps from its own step history (Hermite), so samples and
    # peaks do not depend on where the output grid falls.
    dense = Dense(ts, pos[:, 1:3], vel[:, 1:3], acc[:, 1:3], np.interp(ts, spin[:, 0], spin[:, 1]))
    x, y, vx, vy, _, ay, wz = dense.state(t)
    forces = np.column_stack(tire.force_array(t, x, y, vx, vy, wz))
    signals = {
        "t_s": t,
        "wheel_y_mm": 1000.0 * y,
        "wheel_ay_ms2": ay,
        "tire_fz_N": forces[:, 1],
        "tire_fx_N": forces[:, 0],
        "shock_length_mm": 1000.0 * at(shock, 1),
        "frame_ay_ms2": at(_history(model, "frame_acc"), 2) if "frame_acc" in model.sensors else np.zeros(t.size),
    }
    frame_y0 = model.frame_y_m
    static = {
        "sag_mm": float(1000.0 * (y[0] - frame_y0) - p["travel.wo_extended_mm"]),
        "shock_length_extended_mm": 1000.0 * model.extended_length_m,
        "tire_fz_static_N": float(forces[0, 1]),
        "wheel_y_static_mm": float(1000.0 * y[0]),
        "tire_deflection_static_mm": float(1000.0 * forces[0, 4]),
        "tire_radius_mm": 1000.0 * tire.r0,
        # where a dual-rate spring changes rate (shock compression); NaN: one rate, nothing to reach
        "spring_rate_change_mm": float(p.get("spring.rate_change_mm", math.nan)),
        "frame_mass_kg": float(model.frame_mass_kg),
        "parts_mass_kg": float(model.parts_mass_kg),
    }
    checks = {"loop_gap_max_m": 0.0}
    for sa, sb in model.sensors["loop"]:
        da, db = mbs.GetSensorStoredData(sa), mbs.GetSensorStoredData(sb)
        checks["loop_gap_max_m"] = max(checks["loop_gap_max_m"],
                                       float(np.max(np.hypot(da[:, 1] - db[:, 1], da[:, 2] - db[:, 2]))))
    if "energy" in model.sensors:
        e_t, e = _energy(model, ts)
        signals["energy_J"] = np.interp(t, e_t, e)
    extremes = refine(dense, lambda *state: tire.force_array(*state)[1], signals)
    return signals, static, checks, extremes


def _energy(model, ts):
    """Total mechanical energy at the solver steps: kinetic (bodies and the wheel's spin) + weight + shock spring + tire."""
    mbs, pl, tire = model.mbs, model.planar, model.tire
    total = 0.5 * pl.bodies["wheel"]["inertia"] * _history(model, "wheel_spin")[:, 1] ** 2
    for name, (s_pos, s_vel, s_om) in model.sensors["energy"].items():
        body = pl.bodies[name]
        pos, vel, om = (unique_history(mbs.GetSensorStoredData(s)) for s in (s_pos, s_vel, s_om))
        total += 0.5 * body["mass"] * (vel[:, 1] ** 2 + vel[:, 2] ** 2) + 0.5 * body["inertia"] * om[:, 3] ** 2
        weight = (model.frame_mass_kg if name == "frame" else body["mass"]) * pl.g
        if name == "frame":  # the frame's weight is a force: the static load less the parts'
            weight = (model.frame_mass_kg * G_M_PER_S2) if pl.g else model.spec["scenario"]["static_load_N"]
        total += weight * pos[:, 2]
    s_mm = 1000.0 * (model.extended_length_m - unique_history(mbs.GetSensorStoredData(model.sensors["shock_length"]))[:, 1])
    total += shock_law(model.spec["params"]).energy_J(0.0, s_mm)
    wheel = unique_history(mbs.GetSensorStoredData(model.sensors["wheel_pos"]))
    rho = np.array([tire.force(ti, xi, yi, 0.0, 0.0, 0.0)[4] for ti, xi, yi in wheel[:, :3]])
    total += 0.5 * tire.k * np.maximum(rho, 0.0) ** 2
    return ts, total
