"""Tire contact: tabulated tandem-cam envelope, no adhesion, lift-off, Magic Formula."""
import math

import numpy as np
import pytest

from suspension.config.scenarios import load_tire
from suspension.road.profile import build_road
from suspension.tire.law import TireForce, cam_envelope, cam_height_exact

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
    w, s, dw, _ = tire.road_at(2.1)
    assert w == pytest.approx(0.03) and s == 0.0
    assert tire.road_at(1.9)[0] == 0.0  # no envelope: the bump is not felt ahead
    assert math.isclose(tire.road_at(2.025)[2], 0.6, rel_tol=1e-9)


# ------------------------------------------------------------ issue 10, item 1

def _leyni_road():
    from suspension.config.scenarios import load_scenario
    from suspension.road.profile import bump_windows_m
    road = load_scenario("leyni").road
    return road, build_road(road), bump_windows_m(road)


def test_single_point_road_rate_is_zero_off_the_ramps_and_the_slope_on_them(tire_p):
    """dw/dX is the road's own slope: a flat road does not move, a ramp moves at its slope."""
    spec, road, windows = _leyni_road()
    p = dict(tire_p, **{"contact.model": "single_point"})
    tire = TireForce(p, road, speed_m_per_s=0.0, x_ref_m=0.0)
    reach_m = 0.01  # a point follower touches the road only under the wheel centre
    step_m = p["contact.table_step_mm"] / 1000.0  # a kink may be smeared over one table cell
    seg_slope = np.diff(road.y_m) / np.diff(road.x_m)
    ramps = [(road.x_m[i], road.x_m[i + 1], m) for i, m in enumerate(seg_slope) if m != 0.0]
    assert len(ramps) == 2 * len(windows)
    xs = np.arange(0.0, road.x_m[-1] + 1.0, 0.0005)
    rate = np.array([tire.road_at(x)[2] for x in xs])
    far = np.ones(xs.size, bool)
    for a, b, m in ramps:
        far &= (xs < a - reach_m) | (xs > b + reach_m)
        on = (xs >= a + step_m) & (xs <= b - step_m)
        assert np.allclose(rate[on], m, rtol=1e-9, atol=0.0)
    assert far.sum() > 0.9 * xs.size and np.all(rate[far] == 0.0)


def test_tandem_deflection_rate_is_the_time_derivative_of_the_deflection(tire_p):
    """Along a wheel path over a Leyni bump, rho_dot (read from Fn = k rho + c rho_dot) is d rho/dt.

    The tilt of the effective plane contributes up to several m/s on a bump edge; the
    tolerance (1e-5 of the largest rate) admits only the central difference's round-off.
    """
    _, road, windows = _leyni_road()
    speed = 12.5
    tire = TireForce(tire_p, road, speed_m_per_s=speed, x_ref_m=0.0)
    tire.moving = True
    x0, x1 = windows[0]
    t = np.arange((x0 - 0.4) / speed, (x1 + 0.4) / speed, 2e-5)

    tc = 0.5 * (x0 + x1) / speed

    def path(ti):  # a wheel riding up over the bump, swaying fore and aft (smooth, exact velocities)
        g = np.exp(-((ti - tc) / 0.012) ** 2)
        x = 0.003 * np.sin(2 * np.pi * 9.0 * ti)
        vx = 0.003 * 2 * np.pi * 9.0 * np.cos(2 * np.pi * 9.0 * ti)
        y = 0.303 + 0.02 * g + 0.002 * np.sin(2 * np.pi * 14.0 * ti)
        vy = 0.02 * g * (-2.0 * (ti - tc) / 0.012 ** 2) + 0.002 * 2 * np.pi * 14.0 * np.cos(2 * np.pi * 14.0 * ti)
        return x, y, vx, vy

    def deflection_and_rate(ti):
        x, y, vx, vy = path(ti)
        rho, rate = np.empty(ti.size), np.empty(ti.size)
        for i in range(ti.size):
            _, _, _, fn, rho[i] = tire.force(ti[i], x[i], y[i], vx[i], vy[i], 0.0)
            assert fn > 0.0
            rate[i] = (fn - tire.k * rho[i]) / tire.c
        return rho, rate, speed * ti + x

    delta_s = 1e-8  # central difference over 0.1 um of road
    rho_hi, _, x_hi = deflection_and_rate(t + delta_s)
    rho_lo, _, x_lo = deflection_and_rate(t - delta_s)
    _, rate, _ = deflection_and_rate(t)
    # the road's rates are per table cell: compare where both points lie in one cell
    cell = tire.inv_dx
    same = np.floor((x_hi - tire.x_lo) * cell) == np.floor((x_lo - tire.x_lo) * cell)
    fd = (rho_hi - rho_lo) / (2 * delta_s)
    assert same.mean() > 0.99 and np.max(np.abs(rate)) > 1.0  # the bump loads the tire dynamically
    worst = np.max(np.abs(fd - rate)[same])
    assert worst <= 1e-5 * np.max(np.abs(rate)), worst

def test_slip_stiffness_stays_positive_above_the_fits_load_range(tire_p):
    """Kx takes its load clamped to 3 Fz0: at 14 kN (pkx2 < 0 would make Kx < 0 above 11.4 kN)
    a wheel spinning too fast is still pushed forward, and Kx is what it is at 3 Fz0."""
    tire = TireForce(tire_p, build_road({"kind": "flat", "length_m": 100.0}), speed_m_per_s=12.5, x_ref_m=0.0)
    tire.moving = tire.slip_on = True
    small = 1e-4  # slip ratio in the linear range: Fx = Kx kappa
    for rho in (0.03, 0.0875, 0.12):  # 4.8, 14, 19 kN
        re = tire.r0 - rho / 3.0
        wz = -12.5 * (1.0 + small) / re
        fx, _, _, fn, _ = tire.force(0.0, 0.0, tire.r0 - rho, 0.0, 0.0, wz)
        fz0 = tire_p["magic_formula.Fz0_N"]
        kx_at_3fz0 = 3 * fz0 * (tire_p["magic_formula.pkx1"] + 2 * tire_p["magic_formula.pkx2"])
        assert fx > 0.0
        assert fx / small == pytest.approx(kx_at_3fz0, rel=1e-3), fn


@pytest.mark.parametrize("model", ["tandem", "single_point"])
def test_vectorised_force_is_the_solvers_force(tire_p, model):
    """The post-processing law (arrays) and the solver's (scalars) agree to round-off."""
    _, road, _ = _leyni_road()
    tire = TireForce(dict(tire_p, **{"contact.model": model}), road, speed_m_per_s=12.5, x_ref_m=0.0)
    tire.moving = tire.slip_on = True
    rng = np.random.default_rng(3)
    n = 4000
    t = rng.uniform(-0.1, 3.0, n)  # includes the ends beyond the tables
    x, vx = rng.normal(0.0, 0.01, n), rng.normal(0.0, 0.5, n)
    y, vy = rng.uniform(0.26, 0.36, n), rng.normal(0.0, 1.0, n)
    wz = -12.5 / 0.31 * rng.uniform(0.9, 1.1, n)
    vec = np.column_stack(tire.force_array(t, x, y, vx, vy, wz))
    one = np.array([tire.force(*row) for row in zip(t, x, y, vx, vy, wz)])
    assert (vec[:, 3] > 0).sum() > n / 3 and (vec[:, 3] == 0).sum() > n / 10  # both regimes seen
    assert np.allclose(vec, one, rtol=1e-12, atol=1e-9)
