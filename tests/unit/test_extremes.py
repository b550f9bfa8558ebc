"""Peaks and lift-off between solver steps: dense output, refinement, bisection."""
import numpy as np
import pytest

from suspension.multibody.extremes import Dense, refine


def _dense(fun, dfun, ddfun, t):
    q = np.column_stack([0.0 * t, fun(t)])
    v = np.column_stack([0.0 * t, dfun(t)])
    a = np.column_stack([0.0 * t, ddfun(t)])
    return Dense(t, q, v, a, 0.0 * t)


def test_hermite_is_exact_for_a_cubic_and_its_derivative():
    t = np.array([0.0, 0.3, 1.0, 1.1])
    d = _dense(lambda s: s ** 3 - s, lambda s: 3 * s ** 2 - 1, lambda s: 6 * s, t)
    tt = np.linspace(0.0, 1.1, 57)
    _, y, _, vy, _, _, _ = d.state(tt)
    assert np.allclose(y, tt ** 3 - tt, atol=1e-12)
    # velocity is a cubic Hermite of (v, a): exact for a quadratic velocity
    assert np.allclose(vy, 3 * tt ** 2 - 1, atol=1e-12)


def test_a_peak_between_steps_and_a_liftoff_are_found():
    """A load pulse peaking between 1 ms steps and falling below zero for a while.

    The samples (every step) miss the peak by up to ~1 %; the refinement must get it
    to 1e-4 and the lift-off edges to 1 us (the model's own interpolation error).
    """
    t = np.arange(0.0, 0.2, 1e-3)
    w = 2 * np.pi * 7.0
    def y(s): return 0.01 * np.sin(w * s + 0.4)
    def vy(s): return 0.01 * w * np.cos(w * s + 0.4)
    def ay(s): return -0.01 * w * w * np.sin(w * s + 0.4)
    d = _dense(y, vy, ay, t)

    def fz_at(tt, x, yy, vx, vyy, wz):  # a "tire" load: 1000 N + 2e5 N/m * y, none below 0
        return np.maximum(1000.0 + 2e5 * yy, 0.0)

    samples = {"t_s": t, "wheel_y_mm": 1000 * y(t), "wheel_ay_ms2": ay(t), "tire_fz_N": fz_at(t, 0, y(t), 0, 0, 0)}
    out = refine(d, fz_at, samples)
    assert out["tire_fz_max_N"] == pytest.approx(3000.0, rel=1e-4)
    assert out["wheel_y_max_mm"] == pytest.approx(10.0, rel=1e-4)
    assert out["wheel_ay_absmax_ms2"] == pytest.approx(0.01 * w * w, rel=1e-3)
    # Fz = 0 where sin(w t + 0.4) = -0.5: w t + 0.4 = 7 pi / 6 and 11 pi / 6
    edges = [((7 * np.pi / 6 - 0.4) / w, (11 * np.pi / 6 - 0.4) / w)]
    assert len(out["liftoff_intervals_s"]) == 1
    assert np.allclose(out["liftoff_intervals_s"], edges, atol=1e-6)
    assert out["tire_fz_min_N"] == 0.0


def test_signed_acceleration_peaks_between_steps():
    """ay = 5 - 0.01 w^2 sin(w t + 0.4): upward peak 5 + 0.01 w^2, downward 0.01 w^2 - 5.

    Steps of 1 ms miss either peak by up to ~1e-3 of it; the refined peaks must hold 1e-4.
    """
    t = np.arange(0.0, 0.2, 1e-3)
    w = 2 * np.pi * 7.0
    def y(s): return 0.01 * np.sin(w * s + 0.4) + 2.5 * s * s
    def vy(s): return 0.01 * w * np.cos(w * s + 0.4) + 5.0 * s
    def ay(s): return -0.01 * w * w * np.sin(w * s + 0.4) + 5.0
    d = _dense(y, vy, ay, t)

    def fz_at(tt, x, yy, vx, vyy, wz):  # always in contact: no lift-off edge to read
        return np.full(np.shape(tt), 1000.0)

    samples = {"t_s": t, "wheel_y_mm": 1000 * y(t), "wheel_ay_ms2": ay(t), "tire_fz_N": fz_at(t, 0, 0, 0, 0, 0)}
    out = refine(d, fz_at, samples)
    amp = 0.01 * w * w
    assert out["wheel_ay_max_ms2"] == pytest.approx(amp + 5.0, rel=1e-4)
    assert out["wheel_ay_min_ms2"] == pytest.approx(5.0 - amp, rel=1e-4)
    assert out["wheel_ay_absmax_ms2"] == max(out["wheel_ay_max_ms2"], -out["wheel_ay_min_ms2"])
