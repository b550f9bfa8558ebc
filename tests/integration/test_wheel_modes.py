"""The multibody model agrees with the kinetostatic wheel rate and effective unsprung mass at sag."""
import math

import numpy as np
import pytest

pytest.importorskip("exudyn")

from suspension import kinetostatics  # noqa: E402
from suspension.damper.curve_file import load_damper_curve  # noqa: E402
from suspension.config.scenarios import load_scenario  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.kinetostatics import statics  # noqa: E402
from suspension.kinetostatics.wheel_referenced import kinetic_energy_J, wheel_quantities  # noqa: E402
from suspension.multibody.simulate import simulate  # noqa: E402
from suspension.config.runspec import resolve  # noqa: E402

BOTH = ["reference", "eccentric"]
TIRE_N_PER_M = 160000.0


@pytest.mark.parametrize("name", BOTH)
def test_static_deflection_gives_the_wheel_rate(name):
    """Multibody statics at the static share +-50 N: dWT/dWL = 1 / wheel rate at sag."""
    t = load_suspension(name)
    share = statics.suspension_static_load_N(t.params)
    scen = load_scenario("static_sweep", {"loads_N": [share - 50.0, share + 50.0]})
    wt = [row["wt_mm"] for row in simulate(resolve(t, scen))["sweep"]]
    q = wheel_quantities(t.params, load_damper_curve("damper"), TIRE_N_PER_M)
    # 0.05 %: the secant over +-2.6 mm against the tangent at sag (measured 2e-6 reference, 1e-4 eccentric)
    assert 100.0 / (wt[1] - wt[0]) == pytest.approx(q["wheel_rate_sag_N_per_mm"], rel=5e-4)


def _frequency_hz(t_s, y):
    """Mean frequency from the upward zero crossings of y - mean(y), interpolated between samples."""
    y = y - y.mean()
    i = np.nonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))[0]
    crossings = t_s[i] - y[i] * (t_s[i + 1] - t_s[i]) / (y[i + 1] - y[i])
    return (crossings.size - 1) / (crossings[-1] - crossings[0])


@pytest.mark.parametrize("name", BOTH)
def test_free_wheel_hop_frequency(name):
    """Frame held, no damper, point tire, at rest: the wheel rings at sqrt((k_w + k_t) / m) / 2 pi.

    m is the kinetostatic 2T / WO_dot^2 at sag: the check covers the effective
    unsprung mass (every moving link's inertia) and the wheel rate together.
    """
    t = load_suspension(name)
    sag = kinetostatics.sag_mm(t.params)
    scen = load_scenario("leyni", {"speed_kmh": 0.0, "duration_s": 0.5, "release.wt_mm": sag + 1.0,
                                   "model.damper_enabled": False, "model.tire_damping_enabled": False,
                                   "model.slip_enabled": False, "tire.contact.model": "single_point"})
    res = simulate(resolve(t, scen, {"step_s": 2e-4, "bump_step_s": 2e-4, "sample_hz": 20000.0}))
    sig = res["signals"]
    got = _frequency_hz(np.asarray(sig["t_s"]), np.asarray(sig["wheel_y_mm"]))
    q = wheel_quantities(t.params, load_damper_curve("damper"), TIRE_N_PER_M)
    m_wo = 2.0 * kinetic_energy_J(t.params, sag)[0]
    want = math.sqrt((1000.0 * q["wheel_rate_sag_N_per_mm"] + TIRE_N_PER_M) / m_wo) / (2 * math.pi)
    # 0.3 %: the multibody rings about where the parts' weights put it, not exactly at the
    # massless sag (measured -0.13 % reference, +0.04 % eccentric); a wrong link inertia or a
    # mm/m slip in 2T moves it by several %
    assert got == pytest.approx(want, rel=3e-3)


def _overshoot(name, over, reference):
    """Free decay from 0.5 mm above sag, frame held, undamped point tire: undershoot / release offset.

    0.5 mm keeps the shaft below 0.05 m/s, on the curve's low-speed segments.
    """
    t = load_suspension(name, over)
    sag = kinetostatics.sag_mm(t.params)
    scen = load_scenario("leyni", {"speed_kmh": 0.0, "duration_s": 0.2, "release.wt_mm": sag + 0.5,
                                   "model.tire_damping_enabled": False, "model.slip_enabled": False,
                                   "tire.contact.model": "single_point"})
    res = simulate(resolve(t, scen, {"step_s": 2e-4, "bump_step_s": 2e-4}, match_reference=reference))
    y = np.asarray(res["signals"]["wheel_y_mm"])
    y = y - y[-1]  # decayed by the end: e^(-2 pi 0.3 x 3 periods)
    return -y.min() / y[0]


def test_match_wheel_gives_the_reference_decay_in_the_multibody_model():
    """The same damper lets the eccentric's wheel overshoot twice as far; match: wheel restores the reference's."""
    ref = load_suspension("reference").params
    r_ref = _overshoot("reference", None, ref)
    r_same = _overshoot("eccentric", None, ref)
    r_match = _overshoot("eccentric", {"damper.match": "wheel"}, ref)
    assert r_same > 1.5 * r_ref  # measured 0.107 vs 0.054
    # a tenth of the gap: what is left comes from the small differences in wheel rate and
    # unsprung mass (measured 0.057 vs 0.054, against a gap of 0.053)
    assert abs(r_match - r_ref) < 0.1 * (r_same - r_ref)
