"""The solves one geometry shares give the numbers of the solves they stand in for.

A run's pre-pass and its model ask for one geometry's kinetostatics several
times (the 1 mm check, the 2 mm curves, the sag, the chain drive's columns);
they are taken from one another's solves (``kinetostatics.check_with_curves``,
``sag_solution``, ``chain_drive._on_travel``). Each test here computes the same
numbers the way they were computed before, each from a solve of its own, and
holds the shared ones to them: exactly where the very same numbers are reused,
and within round-off where a WT is solved among others.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from suspension import kinetostatics
from suspension.config.templates import load_suspension
from suspension.kinetostatics import chain_drive, feasibility, statics

TIRE = {"radius_m": 0.320, "vertical.stiffness_N_per_m": 160000.0}
#: A WT solved among other WTs may take one more Newton step than alone, each below 1e-13 rad:
#: round-off, relative and in mm. The wheel rate divides such a difference by its 2e-3 mm lever step.
ROUND_OFF, RATE_ROUND_OFF = 1e-12, 1e-9


def _geometries(name: str, n: int = 12) -> list[dict]:
    base = load_suspension(name).params
    rng = np.random.default_rng(3)
    out = [base]
    for _ in range(n):
        q = {**base, "spring.rate_N_per_mm": float(rng.uniform(70.0, 110.0))}
        if name == "eccentric":
            q.update({"geometry.FG_mm": float(rng.uniform(7.5, 10.0)),
                      "geometry.omega_deg": float(rng.uniform(80.0, 90.0)),
                      "geometry.EF_mm": float(rng.uniform(42.0, 46.0))})
        out.append(q)
    return out


@pytest.fixture(autouse=True)
def _fresh():
    kinetostatics.forget()
    yield
    kinetostatics.forget()


@pytest.mark.parametrize("name", ["eccentric", "reference"])
@pytest.mark.parametrize("step_mm", [2.0, 5.0, 2.5])
def test_coarser_check_is_its_own_solve(name, step_mm):
    """The 2 mm curves' check taken from the 1 mm solve (2.5 mm does not nest: solved on its own): same verdict."""
    for p in _geometries(name):
        verdict, sol = kinetostatics.check_with_curves(p, step_mm)
        own = kinetostatics.solve(p, step_mm=step_mm)
        assert verdict == feasibility.assess(p, own)
        assert np.array_equal(sol["wt_mm"], own["wt_mm"])
        for key in ("wheel_load_N", "lever_ratio", "shock_length_mm"):
            assert np.abs(sol[key] / own[key] - 1.0).max() < ROUND_OFF, key
        assert np.abs(sol["wheel_rate_N_per_mm"] / own["wheel_rate_N_per_mm"] - 1.0).max() < RATE_ROUND_OFF
        for point, xy in own["points"].items():
            assert np.abs(sol["points"][point] - xy).max() < ROUND_OFF, point


def test_infeasible_on_the_check_grid_keeps_the_coarse_grids_own_verdict():
    """A loop that fails to close: each grid says where it fails on its own grid, as before."""
    p = {**load_suspension("eccentric").params, "geometry.DE_mm": 240.0}
    for step_mm in (1.0, 2.0):
        verdict, sol = kinetostatics.check_with_curves(p, step_mm)
        try:
            kinetostatics.solve(p, step_mm=step_mm)
        except Exception as err:  # noqa: BLE001 -- InfeasibleError, compared below
            assert sol is None and (verdict.reason, verdict.wt_mm) == (err.reason, err.wt_mm)
        else:
            pytest.fail("this geometry must not close")


def test_shared_solutions_are_read_only():
    p = load_suspension("eccentric").params
    sol = kinetostatics.check_with_curves(p, 2.0)[1]
    with pytest.raises(ValueError):
        sol["wheel_load_N"][0] = 0.0
    sag, at_sag = kinetostatics.sag_solution(p)
    with pytest.raises(ValueError):
        at_sag["points"]["B"][0, 0] = 0.0


def _sag_on_its_own(p: dict) -> float:
    """The sag by its definition: a 5 mm solve brackets, Newton from the linear start (no bisection needed here)."""
    target = statics.suspension_static_load_N(p)
    span = kinetostatics.travel_span_mm(p)
    coarse = kinetostatics.solve(p, step_mm=5.0, span_mm=span)
    f = coarse["wheel_load_N"] - target
    i = int(np.argmax(f >= 0.0))
    lo, hi = float(coarse["wt_mm"][i - 1]), float(coarse["wt_mm"][i])
    w = lo - f[i - 1] * (hi - lo) / (f[i] - f[i - 1])
    for _ in range(50):
        here = kinetostatics.solve(p, [w], span_mm=span)
        g = float(here["wheel_load_N"][0]) - target
        if abs(g) <= 1e-12 * target:
            return w
        w = w - g / float(here["wheel_rate_N_per_mm"][0])
    raise AssertionError("no sag")


@pytest.mark.parametrize("name", ["eccentric", "reference"])
def test_sag_and_its_solve_are_the_sags_own(name):
    """To the last bit: the sag is in every damper.match: wheel spec (its run_id)."""
    for p in _geometries(name):
        sag, at_sag = kinetostatics.sag_solution(p)
        assert sag == _sag_on_its_own(p)
        # the solve handed out with it is the solve at the sag
        own = kinetostatics.solve(p, [sag], span_mm=kinetostatics.travel_span_mm(p))
        for key in ("wheel_load_N", "lever_ratio", "wheel_rate_N_per_mm"):
            assert np.array_equal(at_sag[key], own[key]), key
        target = statics.suspension_static_load_N(p)
        assert abs(at_sag["wheel_load_N"][0] - target) <= 1e-12 * target


def test_chain_drive_columns_are_those_of_their_own_solve():
    """Lever and axle from the check's and the sag's solves: the columns of one solve of the grid and the sag."""
    for p in _geometries("eccentric"):
        sag = kinetostatics.sag_mm(p)
        for at in (sag, math.nan):
            shared = chain_drive.drive_quantities(p, TIRE, at)
            travel = float(p["travel.wheel_travel_mm"])
            grid = np.linspace(0.0, travel, int(math.ceil(travel / 2.0 - 1e-9)) + 1)
            sol = kinetostatics.solve(p, np.append(grid, at if math.isfinite(at) else 0.0))
            curves = chain_drive.drive_curves(p, sol["points"]["B"], chain_drive.loaded_radius_mm(p, TIRE))
            assert shared["progression_pct"] == chain_drive.progression_pct(sol["lever_ratio"][:-1])
            assert shared["anti_squat_min_pct"] == float(np.min(curves["anti_squat_pct"][:-1]))
            assert shared["chain_growth_max_mm"] == float(np.max(curves["chain_growth_mm"][:-1]))
            if math.isfinite(at):
                assert shared["anti_squat_sag_pct"] == float(curves["anti_squat_pct"][-1])
            else:
                assert math.isnan(shared["anti_squat_sag_pct"])
