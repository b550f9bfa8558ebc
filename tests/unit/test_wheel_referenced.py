"""Wheel-referenced quantities at sag against their analytic limits."""
from __future__ import annotations

import math

import numpy as np
import pytest

from suspension import kinetostatics
from suspension.damper.curve_file import load_damper_curve
from suspension.config.templates import load_suspension
from suspension.kinetostatics import statics
from suspension.kinetostatics.damper_match import effective_curve, low_speed_slopes_N_s_per_m, match_k
from suspension.kinetostatics.wheel_referenced import (COLUMNS, kinetic_energy_J, quarter_car_freqs_hz,
                                                       unsprung_mass_eff_kg, wheel_quantities)

LINEAR = {"velocity_m_per_s": [-1.0, 0.0, 1.0], "force_N": [-3000.0, 0.0, 1500.0]}  # c 3000 rebound, 1500 bump


def straight_shock(lever_ratio: float = 2.2) -> dict:
    """A reference whose lever ratio is constant: C on the line O-B, A far above C.

    With the shock along a fixed (vertical) direction and C at r_C = L / LR on
    O-B, y_C = y_B / LR exactly, so dWO/dl = LR at every WT. A sits 1e7 mm up:
    the shock's tilt changes by < 1e-5 over the travel.
    """
    p = dict(load_suspension("reference").params)
    length = p["swingarm.length_mm"]
    b0 = np.array([-math.sqrt(length ** 2 - p["travel.wo_extended_mm"] ** 2), p["travel.wo_extended_mm"]])
    c0 = b0 / lever_ratio
    p.update({"swingarm.C_x_mm": float(c0[0]), "swingarm.C_y_mm": float(c0[1]),
              "frame.A_x_mm": float(c0[0]), "frame.A_y_mm": 1e7,
              "spring.rate2_N_per_mm": p["spring.rate1_N_per_mm"],
              "links.shock.inertia_kg_m2": 1e-3})
    return p


def test_straight_shock_gives_k_over_lr2_and_c_over_lr2():
    lr = 2.2
    p = straight_shock(lr)
    q = wheel_quantities(p, LINEAR, 160000.0)
    # 1e-6: the residual tilt of a shock 1e7 mm long, far below any modelling question
    assert q["lever_ratio_sag"] == pytest.approx(lr, rel=1e-6)
    assert q["wheel_rate_sag_N_per_mm"] == pytest.approx(p["spring.rate1_N_per_mm"] / lr ** 2, rel=1e-6)
    assert q["damping_wheel_bump_Ns_per_m"] == pytest.approx(1500.0 / lr ** 2, rel=1e-6)
    assert q["damping_wheel_rebound_Ns_per_m"] == pytest.approx(3000.0 / lr ** 2, rel=1e-6)
    k_w = 1000.0 * q["wheel_rate_sag_N_per_mm"]
    m_s = statics.suspension_static_load_N(p) / statics.G_M_PER_S2
    assert q["sprung_mass_kg"] == pytest.approx(m_s, rel=1e-12)
    assert q["damping_ratio_bump"] == pytest.approx(1500.0 / lr ** 2 / (2 * math.sqrt(k_w * m_s)), rel=1e-6)
    assert set(q) == set(COLUMNS)


def test_scale_multiplies_the_wheel_damping():
    p = straight_shock()
    base = wheel_quantities(p, LINEAR, 160000.0)
    scaled = wheel_quantities({**p, "damper.scale": 1.5}, LINEAR, 160000.0)
    for side in ("bump", "rebound"):
        assert scaled[f"damping_wheel_{side}_Ns_per_m"] == pytest.approx(1.5 * base[f"damping_wheel_{side}_Ns_per_m"],
                                                                         rel=1e-12)
    assert scaled["wheel_rate_sag_N_per_mm"] == base["wheel_rate_sag_N_per_mm"]


def test_point_mass_wheel_on_massless_arm():
    p = dict(load_suspension("eccentric").params)
    p["masses.swingarm_kg"] = p["masses.swingarm_inertia_kg_m2"] = 1e-12
    for link in ("rod", "eccentric", "damper_lower", "damper_upper"):
        p[f"links.{link}.mass_kg"] = 1e-12
    sag = kinetostatics.sag_mm(p)
    # 1e-9: the 1e-12 kg parts; the wheel's own term is exact by construction of 2T / v_B^2
    assert unsprung_mass_eff_kg(p, sag) == pytest.approx(p["masses.wheel_kg"], rel=1e-9)


def test_rigid_arm_alone_gives_its_pivot_inertia_over_l2():
    p = dict(load_suspension("reference").params)
    p["masses.wheel_kg"] = 1e-12
    p["links.shock.mass_kg"] = 1e-12
    m, d, i_cg, length = (p["masses.swingarm_kg"], p["masses.swingarm_cg_from_pivot_mm"] / 1000.0,
                          p["masses.swingarm_inertia_kg_m2"], p["swingarm.length_mm"] / 1000.0)
    for wt in (0.0, 80.0, 160.0):
        # 1e-7: the central difference in WT (h = 0.01 mm) on a smooth arc
        assert unsprung_mass_eff_kg(p, wt) == pytest.approx((i_cg + m * d ** 2) / length ** 2, rel=1e-7)


def test_kinetic_energy_scales_with_speed_squared():
    p = load_suspension("eccentric").params
    t1, v1 = kinetic_energy_J(p, 90.0, 1.0)
    t2, v2 = kinetic_energy_J(p, 90.0, 2.0)
    assert t2 == pytest.approx(4.0 * t1, rel=1e-12) and v2 == pytest.approx(2.0 * v1, rel=1e-12)
    assert v1 >= 1.0  # the axle moves at least as fast as its vertical component (dWT/dt = 1 m/s)


def test_quarter_car_limits():
    ms, kw, kt = 250.0, 20000.0, 160000.0
    body, hop = quarter_car_freqs_hz(ms, 1e-6, kw, kt)
    assert body == pytest.approx(math.sqrt(kw * kt / (kw + kt) / ms) / (2 * math.pi), rel=1e-8)
    body, hop = quarter_car_freqs_hz(1e9, 20.0, kw, kt)
    assert hop == pytest.approx(math.sqrt((kw + kt) / 20.0) / (2 * math.pi), rel=1e-6)
    # A rigid tire leaves the single sprung mass on the wheel rate.
    body, _ = quarter_car_freqs_hz(ms, 20.0, kw, 1e15)
    assert body == pytest.approx(math.sqrt(kw / ms) / (2 * math.pi), rel=1e-8)
    # Both roots satisfy det(K - w^2 M) = 0.
    mu = 20.0
    for f in quarter_car_freqs_hz(ms, mu, kw, kt):
        w2 = (2 * math.pi * f) ** 2
        det = (kw - w2 * ms) * (kw + kt - w2 * mu) - kw * kw
        assert abs(det) < 1e-9 * (kw + kt) ** 2


def test_low_speed_slopes():
    curve = load_damper_curve("damper")
    bump, rebound = low_speed_slopes_N_s_per_m(curve["velocity_m_per_s"], curve["force_N"])
    assert (bump, rebound) == pytest.approx((5500.0, 11000.0), rel=1e-12)  # 275 N at 0.05, -550 N at -0.05
    # zero inside a segment: both sides read that segment
    assert low_speed_slopes_N_s_per_m([-1.0, 2.0], [-700.0, 1400.0]) == pytest.approx((700.0, 700.0))


def test_matched_curve_is_k_f_of_kv():
    curve = load_damper_curve("damper")
    k, s = 1.079, 1.5
    g = effective_curve(curve["velocity_m_per_s"], curve["force_N"], s, k)
    for v in np.linspace(-1.8, 1.8, 41):  # inside both tables (np.interp does not extrapolate)
        ref = s * k * np.interp(k * v, curve["velocity_m_per_s"], curve["force_N"])
        got = np.interp(v, g["velocity_m_per_s"], g["force_N"])
        assert got == pytest.approx(ref, rel=1e-12, abs=1e-9)


def test_match_wheel_gives_the_reference_wheel_damping():
    curve = load_damper_curve("damper")
    ref, ecc = load_suspension("reference").params, load_suspension("eccentric").params
    matched = {**ecc, "damper.match": "wheel"}
    k = match_k(matched, ref)
    q_ref = wheel_quantities(ref, curve, 160000.0)
    q_ecc = wheel_quantities(ecc, curve, 160000.0)
    q_match = wheel_quantities(matched, curve, 160000.0, k)
    assert k == pytest.approx(q_ecc["lever_ratio_sag"] / q_ref["lever_ratio_sag"], rel=1e-12)
    assert k > 1.0  # the eccentric's higher lever ratio: the same damper gives it less wheel damping
    for side in ("bump", "rebound"):
        assert q_match[f"damping_wheel_{side}_Ns_per_m"] == pytest.approx(q_ref[f"damping_wheel_{side}_Ns_per_m"],
                                                                          rel=1e-12)
        assert q_ecc[f"damping_wheel_{side}_Ns_per_m"] < q_ref[f"damping_wheel_{side}_Ns_per_m"]
    assert q_match["damper_match_k"] == k
    assert match_k(ecc, ref) == 1.0
    assert match_k({**ref, "damper.match": "wheel"}, ref) == 1.0


def test_match_wheel_at_every_speed():
    """G(w / LR) / LR of the eccentric equals F(w / LR_ref) / LR_ref at every axle speed w."""
    curve = load_damper_curve("damper")
    ref, ecc = load_suspension("reference").params, load_suspension("eccentric").params
    lr_ref = wheel_quantities(ref, curve, 1.6e5)["lever_ratio_sag"]
    lr = wheel_quantities(ecc, curve, 1.6e5)["lever_ratio_sag"]
    g = effective_curve(curve["velocity_m_per_s"], curve["force_N"], 1.0, lr / lr_ref)
    for w in np.linspace(-3.0, 3.0, 25):
        at_wheel = np.interp(w / lr, g["velocity_m_per_s"], g["force_N"]) / lr
        want = np.interp(w / lr_ref, curve["velocity_m_per_s"], curve["force_N"]) / lr_ref
        assert at_wheel == pytest.approx(want, rel=1e-12, abs=1e-9)
