"""Tire contact: tabulated tandem-cam envelope, no adhesion, lift-off, Magic Formula."""
import math

import numpy as np
import pytest

from suspension.config.scenarios import load_tire
from suspension.road import build_road
from suspension.multibody.tire import TireForce, cam_envelope, cam_height_exact

BUMPS = {"kind": "bumps", "height_mm": 30.0, "ramp_up_mm": 50.0, "top_mm": 100.0, "ramp_down_mm": 50.0,
         "spacing_m": 6.0, "count": 2, "run_in_m": 2.0, "run_out_m": 2.0}


@pytest.fixture(scope="module")
def tire_p():
    return load_tire("rear_190_55_17")[1]


def test_envelope_matches_brute_force_and_its_derivative():
    road = build_road(BUMPS)
    xc = np.arange(1.5, 2.6, 0.0005)
    w, dw = cam_envelope(road.x_m, road.y_m, xc, 0.32, 0.32, 1.8)
    for i in range(0, xc.size, 97):
        assert w[i] == pytest.approx(cam_height_exact(road.x_m, road.y_m, xc[i], 0.32, 0.32, 1.8), abs=5e-6)
    fd = np.gradient(w, xc)
    smooth = np.abs(np.gradient(dw, xc)) < 50.0  # away from switches between contact points
    assert np.max(np.abs(fd - dw)[smooth]) < 2e-3


def test_envelope_smooths_the_edge_and_keeps_the_top():
    road = build_road(BUMPS)
    xc = np.array([1.85, 1.95, 2.10, 2.30])
    w, _ = cam_envelope(road.x_m, road.y_m, xc, 0.32, 0.32, 1.8)
    assert w[0] == 0.0 and 0.0 < w[1] < 0.03 and w[2] == pytest.approx(0.03) and w[3] == 0.0


def test_static_force_on_flat_and_lift_off(tire_p):
    tire = TireForce(tire_p, build_road({"kind": "flat", "length_m": 10.0}), speed_m_per_s=0.0, x_ref_m=0.0)
    fx, fy, mz, fn, rho = tire.force(0.0, 0.0, 0.32 - 0.01, 0.0, 0.0, 0.0)
    assert fy == pytest.approx(1600.0) and fx == 0.0 and rho == pytest.approx(0.01)
    assert tire.force(0.0, 0.0, 0.33, 0.0, 0.0, 0.0)[:4] == (0.0, 0.0, 0.0, 0.0)
    # no adhesion: a fast rebound with little deflection would pull; the force stays 0
    assert tire.force(0.0, 0.0, 0.3199, 0.0, 5.0, 0.0)[1] == 0.0


def test_bump_edge_pushes_the_wheel_back(tire_p):
    tire = TireForce(tire_p, build_road(BUMPS), speed_m_per_s=12.5, x_ref_m=0.0)
    tire.moving = True
    fx, fy, _, fn, _ = tire.force(1.98 / 12.5, 0.0, 0.30, 0.0, 0.0, 0.0)
    assert fn > 0.0 and fx < 0.0 and fy > 0.0


def test_magic_formula_zero_at_free_rolling_and_opposes_spin_excess(tire_p):
    tire = TireForce(tire_p, build_road({"kind": "flat", "length_m": 100.0}), speed_m_per_s=12.5, x_ref_m=0.0)
    tire.moving = tire.slip_on = True
    rho = 0.0169
    wz = tire.rolling_spin(rho, 12.5)
    assert tire.force(0.0, 0.0, 0.32 - rho, 0.0, 0.0, wz)[0] == pytest.approx(0.0, abs=1e-9)
    fx, _, mz, fn, _ = tire.force(0.0, 0.0, 0.32 - rho, 0.0, 0.0, 1.05 * wz)  # spinning 5 % too fast
    assert fx > 0.0 and mz > 0.0 and fx < tire_p["magic_formula.pdx1"] * fn


def test_single_point_follows_the_road_vertically(tire_p):
    p = dict(tire_p, **{"contact.model": "single_point"})
    tire = TireForce(p, build_road(BUMPS), speed_m_per_s=0.0, x_ref_m=0.0)
    w, s, dw = tire.road_at(2.1)
    assert w == pytest.approx(0.03) and s == 0.0
    assert tire.road_at(1.9)[0] == 0.0  # no envelope: the bump is not felt ahead
    assert math.isclose(tire.road_at(2.025)[2], 0.6, rel_tol=1e-9)
