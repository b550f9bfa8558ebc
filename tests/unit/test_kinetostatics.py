"""Kinetostatics: exact geometry, virtual work against finite differences and energy."""
from __future__ import annotations

import numpy as np
import pytest

from suspension import kinetostatics
from suspension.config.templates import load_suspension
from suspension.kinetostatics import statics
from suspension.kinetostatics.curve_error import wheel_load_error
from suspension.kinetostatics.shock_force import shock_law


@pytest.fixture(scope="module")
def ecc():
    return load_suspension("eccentric").params


@pytest.fixture(scope="module")
def ref():
    return load_suspension("reference").params


def _dist(a, b):
    return np.hypot(*(a - b).T)


def test_eccentric_links_keep_their_lengths(ecc):
    sol = kinetostatics.solve(ecc, step_mm=0.5)
    pts = sol["points"]
    o = np.zeros(2)
    for (a, b), length in {("E", "F"): ecc["geometry.EF_mm"], ("F", "G"): ecc["geometry.FG_mm"],
                           ("D", "E"): ecc["geometry.DE_mm"], ("C", "H"): ecc["geometry.CH_mm"],
                           ("D", "H"): ecc["geometry.DH_mm"]}.items():
        assert np.max(np.abs(_dist(pts[a], pts[b]) - length)) < 1e-6, (a, b)
    # swing arm: pivot distances of B and C never change
    assert np.ptp(_dist(pts["B"], o)) < 1e-6 and np.ptp(_dist(pts["C"], o)) < 1e-6
    fe, fg = pts["E"] - pts["F"], pts["G"] - pts["F"]
    omega = np.degrees(np.arccos(np.sum(fe * fg, axis=1) / (np.hypot(*fe.T) * np.hypot(*fg.T))))
    assert np.max(np.abs(omega - ecc["geometry.omega_deg"])) < 1e-6
    # C, H and G on one line (prismatic pair)
    cg, ch = pts["G"] - pts["C"], pts["H"] - pts["C"]
    assert np.max(np.abs(cg[:, 0] * ch[:, 1] - cg[:, 1] * ch[:, 0]) / np.hypot(*cg.T)) < 1e-6


def test_reference_links_keep_their_lengths(ref):
    sol = kinetostatics.solve(ref)
    assert np.ptp(_dist(sol["points"]["C"], np.zeros(2))) < 1e-6
    assert np.allclose(sol["points"]["A"], [ref["frame.A_x_mm"], ref["frame.A_y_mm"]])
    assert np.allclose(sol["points"]["B"][:, 1], ref["travel.wo_extended_mm"] + sol["wt_mm"], atol=1e-9)


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_wheel_load_matches_finite_difference_of_re_solved_positions(name):
    p = load_suspension(name).params
    wt = np.linspace(1.0, p["travel.wheel_travel_mm"] - 1.0, 23)
    sol = kinetostatics.solve(p, wt)
    h = 0.01
    l_up = kinetostatics.positions(p, wt + h)["shock_length_mm"]
    l_dn = kinetostatics.positions(p, wt - h)["shock_length_mm"]
    wl_fd = sol["spring_force_N"] * np.abs(l_up - l_dn) / (2 * h)
    assert np.max(np.abs(sol["wheel_load_N"] / wl_fd - 1)) < 1e-4


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_work_at_the_wheel_equals_energy_stored_in_the_shock(name):
    p = load_suspension(name).params
    sol = kinetostatics.solve(p, step_mm=0.25)
    work_J = np.trapezoid(sol["wheel_load_N"], sol["wt_mm"]) / 1000.0
    stored_J = shock_law(p).energy_J(0.0, sol["compression_mm"][-1])
    assert abs(work_J / stored_J - 1) < 0.005


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_wheel_rate_is_the_derivative_of_the_wheel_load(name):
    p = load_suspension(name).params
    sol = kinetostatics.solve(p, step_mm=0.1)
    fd = np.gradient(sol["wheel_load_N"], sol["wt_mm"])
    smooth = np.abs(np.gradient(fd, sol["wt_mm"])) < 5  # away from the dual-rate kink
    smooth[[0, -1]] = False  # one-sided differences at the ends
    assert np.max(np.abs(sol["wheel_rate_N_per_mm"] - fd)[smooth] / fd[smooth]) < 2e-3


def test_shipped_eccentric_approximates_reference_within_paper_error(ecc, ref):
    wt = np.linspace(0, 170, 341)
    err = wheel_load_error(kinetostatics.solve(ref, wt), kinetostatics.solve(ecc, wt))
    assert err["max_rel"] <= 0.038


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_static_sag_within_30_to_60_percent_and_in_equilibrium(name):
    p = load_suspension(name).params
    sag = kinetostatics.sag_mm(p)
    assert 0.3 < sag / p["travel.wheel_travel_mm"] < 0.6
    load = kinetostatics.solve(p, [sag])["wheel_load_N"][0]
    assert load == pytest.approx(statics.suspension_static_load_N(p), rel=1e-9)


def test_eq2_static_load_is_2700_N(ecc):
    assert statics.rear_static_load_N(ecc) == pytest.approx(2700.0, abs=1.0)
    # unsprung: wheel plus the swing arm's share by the lever rule
    expected = (14.7 + 9.0 * 250.0 / 541.0) * 9.81
    assert statics.unsprung_weight_N(ecc) == pytest.approx(expected)


def test_reference_vertical_shock_lever_ratio_is_the_arm_ratio(ref):
    """Analytic limit: shock vertical above C at full extension -> LR = B_x / C_x."""
    p = {**ref, "frame.A_x_mm": ref["swingarm.C_x_mm"], "frame.A_y_mm": 300.0}
    sol = kinetostatics.solve(p, [0.0])
    bx = -np.sqrt(p["swingarm.length_mm"] ** 2 - p["travel.wo_extended_mm"] ** 2)
    assert sol["lever_ratio"][0] == pytest.approx(bx / p["swingarm.C_x_mm"], rel=1e-9)


def test_eccentric_with_vanishing_crank_is_a_direct_shock(ecc, ref):
    """FG -> 0 pins G on F: the eccentric becomes a straight shock from C to F."""
    p = {**ecc, "geometry.FG_mm": 1e-9}
    direct = {**ref, "frame.A_x_mm": ecc["frame.F_x_mm"], "frame.A_y_mm": ecc["frame.F_y_mm"],
              "swingarm.C_x_mm": ecc["swingarm.C_x_mm"], "swingarm.C_y_mm": ecc["swingarm.C_y_mm"],
              "swingarm.length_mm": ecc["swingarm.length_mm"], "travel.wo_extended_mm": ecc["travel.wo_extended_mm"]}
    wt = np.linspace(0, 100, 11)
    a, b = kinetostatics.positions(p, wt), kinetostatics.positions(direct, wt)
    assert np.allclose(a["shock_length_mm"], b["shock_length_mm"], atol=1e-6)
    assert np.allclose(a["dl_dwo"], b["dl_dwo"], rtol=1e-7)


def test_branch_continuity_no_jumps(ecc):
    sol = kinetostatics.solve(ecc, step_mm=0.2)
    assert np.max(np.abs(np.diff(sol["psi_rad"]))) < np.deg2rad(0.5)
    assert np.all(np.diff(sol["shock_length_mm"]) < 0)


@pytest.mark.parametrize("change, reason, near_wt", [
    ({"geometry.DE_mm": 400.0}, "does not close", 0.0),
    ({"geometry.DE_mm": 266.0}, "does not close", None),
    ({"damper.stroke_mm": 50.0}, "exceeds the stroke", None),
    ({"limits.transmission_min_deg": 30.0}, "transmission angle", None),
])
def test_infeasible_geometries_are_reported_with_reason_and_wt(ecc, change, reason, near_wt):
    result = kinetostatics.check({**ecc, **change})
    assert not result.feasible
    assert reason in result.reason
    assert result.wt_mm is not None and 0.0 <= result.wt_mm <= 170.0
    if near_wt is not None:
        assert result.wt_mm == near_wt


def test_shipped_templates_are_feasible(ecc, ref):
    assert kinetostatics.check(ecc).feasible and kinetostatics.check(ref).feasible


def test_other_branch_is_a_different_mechanism(ecc):
    a = kinetostatics.positions(ecc, [0.0])
    b = kinetostatics.positions({**ecc, "geometry.branch": -1}, [0.0])
    assert abs(a["psi_rad"][0] - b["psi_rad"][0]) > 0.1
