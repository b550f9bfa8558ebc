"""The solver settings a run accepts (``solver.<key>`` in studies and ``--set``), with defaults.

Apart from the run spec so that the study parser can check ``solver.*``
factors without importing the spec resolver.
"""
from __future__ import annotations

from typing import Any, Mapping

from suspension.core.errors import Problem
from suspension.core.fields import Field, raise_if, suggest, validate

SOLVER_SCHEMA = {
    # 8 ms between obstacles: the peaks are all on the obstacles, where bump_step_s holds, and
    # the ring-down after them is resolved by the 60 ms tail. Against a run at 1e-4 s throughout
    # every peak metric of leyni and leyni_sharp (both suspensions, 20-90 km/h) is as close as
    # with 4 ms; RMS, DLC and Wk moved by < 0.15 points (README "Benchmarks"). A 30 ms tail
    # would cost up to 0.8 points of DLC and Wk RMS.
    "step_s": Field(float, "s", low=1e-7, high=0.01, required=False, default=8e-3,
                    doc="largest time step once the first obstacle is near (caps bump_step_s)"),
    "bump_step_s": Field(float, "s", low=1e-7, high=0.01, required=False, default=1e-3,
                         doc="time step while the tire passes an obstacle and its response rings down"),
    "rest_step_s": Field(float, "s", low=1e-7, high=0.05, required=False, default=0.02,
                         doc="time step before the first obstacle, where the bench rests in its static "
                             "equilibrium and nothing changes (not capped by step_s)"),
    "event_tail_s": Field(float, "s", low=0.0, high=2.0, required=False, default=0.06,
                          doc="how long the response rings down at tail_step_s after the tire leaves an obstacle"),
    # 3 ms in the ring-down tail: there the wheel hops freely (14 Hz, ~24 steps a period) and no
    # obstacle is touched. Against a run 8x finer everywhere (leyni, leyni_sharp, quarter_vehicle;
    # 20-70 km/h; both suspensions; `bench/run.py tail_step`) the peak errors move by at most
    # 0.01 point, DLC and RMS stay within 0.54 % (as with the 1 ms tail) and lift-off edges within
    # 0.15 ms (a landing can fall in the tail; bisection finds it between steps); 160 steps fewer
    # a run (883 -> 723 on leyni).
    "tail_step_s": Field(float, "s", low=1e-7, high=0.01, required=False, default=3e-3,
                         doc="time step in the ring-down tail after each obstacle "
                             "(event_tail_s; between bump_step_s and step_s)"),
    "sample_hz": Field(float, "Hz", low=1000.0, high=100000.0, required=False, default=1000.0,
                       doc="sampling rate of the output signals"),
    "newton_rtol": Field(float, "", low=1e-12, high=1e-3, required=False, default=1e-4,
                         doc="Newton relative tolerance (1e-4 moves the Leyni peaks < 1 um, 0.01 % from 1e-6)"),
    "spectral_radius": Field(float, "", low=0.0, high=1.0, required=False, default=0.8,
                             doc="generalized-alpha spectral radius at infinity"),
    "record_energy": Field(bool, required=False, default=False, doc="add the total mechanical energy signal"),
}


def solver_settings(solver: Mapping[str, Any] | None, where: str = "--set") -> dict[str, Any]:
    """Solver settings with defaults; ConfigError naming any unknown or bad key."""
    solver = dict(solver or {})
    problems = []
    for key, value in solver.items():
        if key not in SOLVER_SCHEMA:
            problems.append(Problem(f"unknown parameter{suggest(key, list(SOLVER_SCHEMA))}", where, None,
                                    f"solver.{key}"))
        else:
            text = SOLVER_SCHEMA[key].check(value)
            if text:
                problems.append(Problem(text, where, None, f"solver.{key}"))
    raise_if(problems)
    values, _ = validate(solver, SOLVER_SCHEMA)
    return values
