"""Ride and road-holding metrics against closed forms and ISO 2631-1 values."""
import math

import numpy as np
import pytest

from suspension.signals.metrics import (
    METRIC_NAMES, METRIC_UNITS, compute_metrics, mtvv, rms, vdv, wk_filter, wk_response,
)

# |Wk| from ISO 2631-1 (docs/explanations/domain.md, "Ride and road-holding metrics")
WK_GAINS = {1.0: 0.482, 6.3: 1.05, 31.5: 0.405}
STATIC = {"sag_mm": 31.0, "shock_length_extended_mm": 330.0, "tire_fz_static_N": 2700.0, "tire_radius_mm": 320.0}


def steady_gain(f_hz, fs_hz, duration_s=12.0):
    """Amplitude ratio of wk_filter for a unit sine, fitted after the transient."""
    t = np.arange(int(duration_s * fs_hz)) / fs_hz
    y = wk_filter(np.sin(2 * np.pi * f_hz * t), fs_hz)
    late = t > duration_s / 2
    basis = np.column_stack([np.sin(2 * np.pi * f_hz * t[late]),
                             np.cos(2 * np.pi * f_hz * t[late])])
    coef = np.linalg.lstsq(basis, y[late], rcond=None)[0]
    return float(np.hypot(*coef))


@pytest.mark.parametrize("f_hz, gain", WK_GAINS.items())
def test_wk_analytic_gain(f_hz, gain):
    assert abs(wk_response(f_hz)) == pytest.approx(gain, rel=0.02)


@pytest.mark.parametrize("fs_hz", [1000.0, 2000.0])
@pytest.mark.parametrize("f_hz, gain", WK_GAINS.items())
def test_wk_discrete_gain(f_hz, gain, fs_hz):
    assert steady_gain(f_hz, fs_hz) == pytest.approx(gain, rel=0.02)


def test_wk_response_shape_and_limits():
    h = wk_response(np.array([0.0, 0.01, 1000.0]))
    assert h.shape == (3,) and np.iscomplexobj(h)
    assert abs(h[0]) == 0.0 and abs(h[1]) < 1e-3 and abs(h[2]) < 0.01


def test_wk_filter_rejects_low_sampling_rate():
    with pytest.raises(ValueError):
        wk_filter(np.zeros(10), 150.0)


def test_rms_of_sine():
    t = np.arange(4000) / 1000.0
    assert rms(3.0 * np.sin(2 * np.pi * 5.0 * t)) == pytest.approx(3.0 / math.sqrt(2), rel=1e-9)


def test_vdv_of_sine_closed_form():
    amp, f_hz, dt_s, dur_s = 2.0, 2.0, 1e-3, 5.0
    t = np.arange(int(round(dur_s / dt_s))) * dt_s
    expected = (3.0 / 8.0) ** 0.25 * amp * dur_s ** 0.25
    assert vdv(amp * np.sin(2 * np.pi * f_hz * t), dt_s) == pytest.approx(expected, rel=1e-9)


def test_mtvv_of_burst_and_sine():
    dt_s = 1e-3
    a = np.zeros(10000)
    a[3000:3500] = 4.0  # 0.5 s burst inside a 1 s window: sqrt(16 * 0.5 / 1)
    assert mtvv(a, dt_s) == pytest.approx(math.sqrt(8.0), rel=1e-9)
    t = np.arange(10000) * dt_s
    assert mtvv(np.sin(2 * np.pi * 3.0 * t), dt_s) == pytest.approx(1 / math.sqrt(2), rel=1e-6)


def synthetic_signals(n=4001, dt_s=1e-3):
    t = np.arange(n) * dt_s
    wheel_y = 320.0 - 12.0 + 25.0 * np.exp(-((t - 2.0) / 0.1) ** 2)
    wheel_ay = 40.0 * np.sin(2 * np.pi * 3.0 * t)
    wheel_ay[1500] = -95.0
    fz = np.full(n, 2700.0)
    fz[2000:2501] = 0.0  # airborne from 2.0 to 2.5 s inclusive
    fz[1000] = 6100.0
    shock = 300.0 + 10 * np.cos(2 * np.pi * t)
    shock[3333] = 250.0
    return {"t_s": t, "wheel_y_mm": wheel_y, "wheel_ay_ms2": wheel_ay, "tire_fz_N": fz,
            "tire_fx_N": np.zeros(n), "shock_length_mm": shock,
            "frame_ay_ms2": np.zeros(n)}


def test_compute_metrics_values():
    sig = synthetic_signals()
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    assert tuple(m) == METRIC_NAMES
    assert m["sag_mm"] == 31.0
    assert m["wheel_height_max_mm"] == pytest.approx(333.0)
    assert m["wheel_rise_max_mm"] == pytest.approx(25.0, rel=1e-9)
    assert m["wheel_acc_max_ms2"] == 95.0
    assert m["wheel_acc_rms_ms2"] == pytest.approx(40 / math.sqrt(2), rel=0.01)
    assert m["shock_travel_max_mm"] == 80.0
    assert m["tire_load_min_N"] == 0.0 and m["tire_load_max_N"] == 6100.0
    assert m["tire_load_min_ratio"] == 0.0
    assert m["tire_load_dlc"] == pytest.approx(np.std(sig["tire_fz_N"]) / 2700.0)
    # airborne from 2.0 to 2.5 s: each edge where Fz crosses 0 between the samples
    assert m["liftoff_s"] == pytest.approx(0.5, rel=1e-9) and m["liftoff_max_s"] == m["liftoff_s"]
    assert m["wheel_height_above_r0_max_mm"] == pytest.approx(13.0)  # 333 mm peak, R0 320 mm
    assert m["wheel_height_p2p_mm"] == pytest.approx(25.0, rel=1e-9)
    for name in ("frame_acc_wk_rms_ms2", "frame_vdv_ms175", "frame_mtvv_ms2"):
        assert math.isnan(m[name])


def test_upward_and_downward_peaks_are_told_apart():
    """y is up: a +30 spike is the upward peak, a -70 one the downward (as a magnitude)."""
    sig = synthetic_signals()
    sig["wheel_ay_ms2"] = np.zeros(sig["t_s"].size)
    sig["wheel_ay_ms2"][[700, 2300]] = 30.0, -70.0
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    assert (m["wheel_acc_up_max_ms2"], m["wheel_acc_down_max_ms2"], m["wheel_acc_max_ms2"]) == (30.0, 70.0, 70.0)
    sig["wheel_ay_ms2"] = -sig["wheel_ay_ms2"]  # mirrored: the two swap, |a| stays
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    assert (m["wheel_acc_up_max_ms2"], m["wheel_acc_down_max_ms2"], m["wheel_acc_max_ms2"]) == (70.0, 30.0, 70.0)
    sig["wheel_ay_ms2"] = np.full(sig["t_s"].size, -9.81)  # never upward: 0, not a negative "peak"
    assert compute_metrics(sig, static=STATIC, scenario_kind="leyni")["wheel_acc_up_max_ms2"] == 0.0


def _rate2(rate_change_mm):
    """Second-rate metrics of a shock compressed 60 + 10 sin(2 pi t) mm for 4 s."""
    sig = synthetic_signals()
    compression = 60.0 + 10.0 * np.sin(2 * np.pi * sig["t_s"])
    sig["shock_length_mm"] = STATIC["shock_length_extended_mm"] - compression
    m = compute_metrics(sig, static={**STATIC, "spring_rate_change_mm": rate_change_mm}, scenario_kind="leyni")
    return m["spring_rate2_travel_max_mm"], m["spring_rate2_time_s"]


def test_second_rate_depth_and_time():
    # past 65 mm where sin >= 0.5: 1/3 of each of the 4 periods, at most 5 mm deep (t = 0.25 s is a sample)
    depth, time_s = _rate2(65.0)
    assert depth == pytest.approx(5.0, abs=1e-9)
    # the crossings placed linearly between 1 ms samples: off by ~1e-7 s each on this sine
    assert time_s == pytest.approx(4.0 / 3.0, abs=1e-5)
    assert _rate2(80.0) == (0.0, 0.0)  # never reached: zero, the run did not get there
    assert _rate2(60.0)[1] == pytest.approx(2.0, abs=1e-5)  # half of every period


@pytest.mark.parametrize("rate_change", [None, math.nan])
def test_second_rate_is_nan_for_a_single_rate_spring(rate_change):
    assert all(math.isnan(v) for v in _rate2(rate_change))
    sig = synthetic_signals()
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")  # no key at all: the same
    assert math.isnan(m["spring_rate2_travel_max_mm"]) and math.isnan(m["spring_rate2_time_s"])


def test_liftoff_total_and_longest_interval():
    sig = synthetic_signals()
    fz = sig["tire_fz_N"]
    fz[2000:2501] = 2700.0
    fz[1000:1101], fz[3000:3041] = -1.0, -1.0  # two lift-offs, 0.1 s and 0.04 s (plus the crossings)
    fz[999], fz[1101], fz[2999], fz[3041] = 1.0, 1.0, 1.0, 1.0  # crossings half-way to the next sample
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    assert m["liftoff_s"] == pytest.approx(0.101 + 0.041, rel=1e-9)
    assert m["liftoff_max_s"] == pytest.approx(0.101, rel=1e-9)


def test_extremes_from_the_solver_win_over_the_samples():
    sig = synthetic_signals()
    ex = {"wheel_y_max_mm": 334.0, "wheel_y_min_mm": 300.0, "wheel_ay_absmax_ms2": 99.0, "tire_fz_max_N": 6200.0,
          "wheel_ay_max_ms2": 41.0, "wheel_ay_min_ms2": -99.0,
          "tire_fz_min_N": 0.0, "liftoff_intervals_s": [(1.0, 1.25), (2.0, 2.5)]}
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni", extremes=ex)
    assert (m["wheel_height_max_mm"], m["wheel_acc_max_ms2"], m["tire_load_max_N"]) == (334.0, 99.0, 6200.0)
    assert (m["wheel_acc_up_max_ms2"], m["wheel_acc_down_max_ms2"]) == (41.0, 99.0)
    assert m["wheel_rise_max_mm"] == pytest.approx(334.0 - sig["wheel_y_mm"][0])
    assert m["wheel_height_p2p_mm"] == 34.0 and m["wheel_height_above_r0_max_mm"] == 14.0
    assert m["liftoff_s"] == 0.75 and m["liftoff_max_s"] == 0.5


def test_no_liftoff_is_zero_not_nan():
    sig = synthetic_signals()
    sig["tire_fz_N"] = np.full(sig["t_s"].size, 2700.0)
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    assert m["liftoff_s"] == 0.0 and m["tire_load_dlc"] == 0.0


def test_tire_load_min_ratio_is_over_the_static_load():
    sig = synthetic_signals()
    sig["tire_fz_N"] = np.full(sig["t_s"].size, 2700.0)
    sig["tire_fz_N"][10] = 405.0  # 15 % of the 2700 N static load
    m = compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    assert m["tire_load_min_N"] == 405.0 and m["tire_load_min_ratio"] == pytest.approx(0.15, rel=1e-12)


def test_quarter_vehicle_frame_metrics():
    sig = synthetic_signals(n=20001)
    t = sig["t_s"]
    sig["frame_ay_ms2"] = np.sin(2 * np.pi * 6.3 * t)
    m = compute_metrics(sig, static=STATIC, scenario_kind="quarter_vehicle")
    gain = abs(wk_response(6.3))
    assert m["frame_acc_wk_rms_ms2"] == pytest.approx(gain / math.sqrt(2), rel=0.02)
    assert m["frame_mtvv_ms2"] == pytest.approx(gain / math.sqrt(2), rel=0.02)
    dur_s = t.size * 1e-3
    assert m["frame_vdv_ms175"] == pytest.approx((3 / 8) ** 0.25 * gain * dur_s ** 0.25,
                                                 rel=0.02)


def test_quarter_vehicle_needs_frame_signal():
    sig = synthetic_signals()
    del sig["frame_ay_ms2"]
    with pytest.raises(ValueError, match="frame_ay_ms2"):
        compute_metrics(sig, static=STATIC, scenario_kind="quarter_vehicle")
    assert math.isnan(compute_metrics(sig, static=STATIC,
                                      scenario_kind="leyni")["frame_vdv_ms175"])


def test_non_uniform_time_rejected():
    sig = synthetic_signals()
    sig["t_s"] = sig["t_s"].copy()
    sig["t_s"][100] += 1e-6
    with pytest.raises(ValueError, match="uniform"):
        compute_metrics(sig, static=STATIC, scenario_kind="leyni")


def test_unequal_lengths_and_missing_static_rejected():
    sig = synthetic_signals()
    sig["tire_fz_N"] = sig["tire_fz_N"][:-1]
    with pytest.raises(ValueError):
        compute_metrics(sig, static=STATIC, scenario_kind="leyni")
    with pytest.raises(ValueError, match="tire_fz_static_N"):
        compute_metrics(synthetic_signals(), static={"sag_mm": 1.0,
                        "shock_length_extended_mm": 1.0}, scenario_kind="leyni")


def test_units_cover_names():
    assert tuple(METRIC_UNITS) == METRIC_NAMES
    assert METRIC_UNITS["frame_vdv_ms175"] == "m/s^1.75"
    assert len(set(METRIC_NAMES)) == 21
