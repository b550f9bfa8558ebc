"""Quiet solver settings and a step that is fine only where the contact needs it.

Generalized-alpha error on force and acceleration peaks is set by how finely
the contact event is resolved; on the flat between bumps the response is
smooth and a coarse step is exact enough. So the run is split into segments:
``bump_step_s`` while the tire's cams can touch an obstacle, ``tail_step_s`` in
the ring-down tail after it (``event_tail_s``: the free wheel-hop oscillation, no
contact event, where a lift-off ends by landing between steps and its edge is
found by root-finding), ``step_s`` between and after the obstacles, and
``rest_step_s`` before the first one: there the bench rolls on the flat road in the
static equilibrium it started from, so no step size changes the solution (and a
bench's run-in is a large share of its simulated time). One solver is initialised once and stepped
through the segments, so sensor histories and the integrator state carry over.
"""
from __future__ import annotations

import math
from typing import Any, Iterable, Sequence

import numpy as np
import exudyn as exu

from suspension.road.profile import bump_windows_m, road_section


class SolverFailure(RuntimeError):
    """The integrator did not converge: a failed run (not bad input, so not a SuspensionError)."""


def quiet() -> None:
    exu.config.printToConsole = False
    exu.config.suppressWarnings = True


def settings(solver: dict, *, end_s: float = 1.0) -> "exu.SimulationSettings":
    ss = exu.SimulationSettings()
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = 0.0      # store every step; resampled afterwards
    ss.solution.sensors.writeHeader = False
    ss.show.computationTime = False
    ss.show.statistics = False
    ss.timeIntegration.verboseMode = 0
    ss.staticSolver.verboseMode = 0
    ss.timeIntegration.endTime = end_s
    ss.timeIntegration.generalizedAlpha.spectralRadius = solver["spectral_radius"]
    ss.timeIntegration.newton.relativeTolerance = solver["newton_rtol"]
    ss.timeIntegration.newton.absoluteTolerance = 1e-10
    # Modified Newton keeps one Jacobian per segment; on an obstacle the shock's damping
    # slope and the geometry change under it and a step took 2.8 iterations. Refreshing the
    # Jacobian as soon as one iteration is not enough costs ~4 residuals and saves more
    # (eccentric Leyni: 2300 -> ~1570 iterations for 9 -> ~70 Jacobians; the converged
    # answer is the same to the Newton tolerance).
    ss.timeIntegration.newton.maxModifiedNewtonIterations = 1
    # Statics: full Newton (modified Newton stalls at round-off on the stiff stops), to 1e-9 of the load.
    ss.staticSolver.newton.useModifiedNewton = False
    # A connector's analytic Jacobian uses its stiffness parameter, not the user function:
    # differentiate connectors numerically so Newton sees the shock's real rate.
    ss.staticSolver.newton.numericalDifferentiation.forODE2Connectors = True
    ss.staticSolver.newton.relativeTolerance = 1e-9
    ss.staticSolver.newton.absoluteTolerance = 1e-8
    ss.staticSolver.newton.maxIterations = 50
    # linearSolverType is Exudyn's deprecated alias of linearSolver.solverType (same setting).
    ss.linearSolver.solverType = exu.LinearSolverType.EXUdense  # ~20 coordinates: dense is fastest
    return ss


def event_spans_s(scenario: dict, tire: dict, solver: dict, end_s: float) -> list[tuple[float, float, float]]:
    """(start, end of contact, end of tail) of each refined interval, merged and clipped to [0, end_s].

    Contact runs from when the tire's cams can first touch an obstacle to when
    they have left it; the tail (``event_tail_s``) follows. Where an obstacle starts
    inside the previous one's tail, the two merge and the step stays fine from the
    first contact to the last.
    """
    speed = scenario["speed_kmh"] / 3.6
    tail = solver["event_tail_s"]
    if scenario.get("release.wt_mm") is not None:
        return [(0.0, end_s, end_s)]  # released from rest: the whole run is one event
    if speed <= 0.0:
        return []
    road = road_section(scenario)
    windows = bump_windows_m(road, where="scenario.road")
    if road["kind"] == "iso8608":
        windows = [(road["run_in_m"], road["run_in_m"] + road["length_m"])]
    reach = _cam_reach_m(tire, road)
    out: list[Any] = []
    for x0, x1 in windows:
        t0 = max(0.0, (x0 - reach) / speed - 0.005)
        t_contact = min(end_s, (x1 + reach) / speed)
        t1 = min(end_s, t_contact + tail)
        if out and t0 <= out[-1][2]:
            out[-1] = (out[-1][0], max(out[-1][1], t_contact), max(out[-1][2], t1))
        elif t1 > t0:
            out.append((t0, max(t0, t_contact), t1))
    return out


def event_windows_s(scenario: dict, tire: dict, solver: dict, end_s: float) -> list[tuple[float, float]]:
    """Time intervals in which the step is refined (contact and tail), merged and clipped to [0, end_s]."""
    return [(t0, t1) for t0, _, t1 in event_spans_s(scenario, tire, solver, end_s)]


def _cam_reach_m(tire: dict, road: dict) -> float:
    """How far ahead of the wheel centre the tire can first touch an obstacle."""
    if tire["contact.model"] == "single_point":
        return 0.01
    a, b, c = tire["contact.cam_a_m"], tire["contact.cam_b_m"], tire["contact.cam_exponent"]
    h = max(abs(road.get("height_mm", 0.0)), abs(road.get("amplitude_mm", 0.0)), 50.0) / 1000.0
    lift = min(h / b, 1.0)  # cam base rises b (1 - g(u)): solve g(u) = 1 - lift
    u = a * (1.0 - (1.0 - lift) ** c) ** (1.0 / c)
    return 0.5 * tire["contact.cam_spacing_m"] + u


def segments(spans: Iterable[tuple[float, float, float]], end_s: float, step_s: float, fine_s: float, sample_s: float,
             rest_s: float | None = None, tail_s: float | None = None) -> list[tuple[float, float]]:
    """[(segment end time, step)] covering [0, end_s].

    ``spans`` are :func:`event_spans_s` triples: the step is ``fine_s`` from each
    start to the end of contact and ``tail_s`` (default ``fine_s``; never above
    ``step_s`` nor below ``fine_s``) through the tail. Segment ends lie on the output
    sample grid and the fine step divides the sample period, so on obstacles every
    output sample is a solver step: a sharp peak is then read from the solution,
    not from an interpolation. ``rest_s`` (default ``step_s``) is the step before
    the first span.
    """
    def steps_per_period(h):  # a step that divides (h < period) or is a multiple of the period
        return sample_s / math.ceil(sample_s / h - 1e-9) if h < sample_s else sample_s * math.floor(h / sample_s + 1e-9)

    def on_grid(t):
        return min(end_s, math.ceil(t / sample_s) * sample_s)

    coarse, fine = steps_per_period(step_s), steps_per_period(min(fine_s, step_s))
    rest = coarse if rest_s is None else steps_per_period(rest_s)
    tail = fine if tail_s is None else max(fine, steps_per_period(min(tail_s, step_s)))
    marks: list[tuple[float, float]] = []

    def mark(t_end, h):  # one segment per step size: a tail at the fine step extends the contact
        if marks and marks[-1][1] == h:
            marks[-1] = (t_end, h)
        else:
            marks.append((t_end, h))

    t = 0.0
    for t0, t_contact, t1 in spans:
        t0 = max(t, math.floor(t0 / sample_s) * sample_s)
        t_contact, t1 = on_grid(t_contact), on_grid(t1)
        if t0 > t:
            mark(t0, rest if t == 0.0 else coarse)
        if t_contact > t0:
            mark(t_contact, fine)
        if t1 > max(t0, t_contact):
            mark(t1, tail)
        t = max(t, t0, t_contact, t1)
    if t < end_s:
        mark(end_s, coarse)
    out, start = [], 0.0
    for t_end, h in marks:
        if t_end - start > 1e-12:
            n = max(1, math.ceil((t_end - start) / h - 1e-6))  # never a step above h
            out.append((t_end, (t_end - start) / n))
            start = t_end
    return out


def run_segments(mbs: exu.MainSystem, ss: exu.SimulationSettings, plan: Sequence[tuple[float, float]]) -> dict:
    """Integrate with generalized-alpha through ``plan``; returns solver statistics."""
    # Any: Exudyn's stubs declare this class's methods without ``self``, so mypy miscounts every call.
    solver: Any = exu.MainSolverImplicitSecondOrder()
    ss.timeIntegration.endTime = plan[-1][0]
    ss.timeIntegration.numberOfSteps = max(1, int(round(plan[0][0] / plan[0][1])))
    try:
        solver.InitializeSolver(mbs, ss)
        for t_end, h in plan:
            solver.it.endTime = t_end
            solver.it.currentStepSize = h
            solver.it.minStepSize = min(h, solver.it.minStepSize)
            solver.it.maxStepSize = h
            if not solver.SolveSteps(mbs, ss):
                raise SolverFailure(f"integrator failed near t = {solver.it.currentTime:.4f} s")
        stats = {"newton_iterations": int(solver.it.newtonStepsCount), "jacobians": int(solver.it.newtonJacobiCount)}
        solver.FinalizeSolver(mbs, ss)
    except exu.ExudynError as err:  # solver errors are run failures with a reason
        raise SolverFailure(f"integrator failed: {str(err).splitlines()[0] if str(err) else type(err).__name__}") \
            from None
    return stats


def unique_history(data: np.ndarray) -> np.ndarray:
    """Sensor history without the repeated rows at segment boundaries."""
    keep = np.concatenate([[True], np.diff(data[:, 0]) > 1e-12])
    return data[keep]
