"""Welch acceleration spectra: right frequency, right level (Parseval), peaks between bins."""
import numpy as np
import pytest

from suspension.signals.spectra import BODY_BAND_HZ, WHEEL_HOP_BAND_HZ, acceleration_psd, peak_hz


def signals(duration_s=24.0, fs_hz=1000.0):
    t = np.arange(0.0, duration_s, 1.0 / fs_hz)
    rng = np.random.default_rng(1)
    return {"t_s": t,
            "frame_ay_ms2": 0.8 * np.sin(2 * np.pi * 1.31 * t) + 0.01 * rng.standard_normal(t.size),
            "wheel_ay_ms2": 9.0 * np.sin(2 * np.pi * 13.7 * t) + 0.1 * rng.standard_normal(t.size),
            "tire_fz_N": np.full(t.size, 2700.0)}


def test_long_form_columns_and_band():
    out = acceleration_psd(signals())
    assert set(out) == {"f_hz", "signal", "psd"}
    assert len(out["f_hz"]) == len(out["signal"]) == len(out["psd"])
    assert set(out["signal"]) == {"frame_ay_ms2", "wheel_ay_ms2"}, "only the acceleration spectra"
    assert out["f_hz"].max() <= 50.0
    f = out["f_hz"][np.array(out["signal"]) == "frame_ay_ms2"]
    assert f[1] - f[0] == pytest.approx(1.0 / 4.096), "4.096 s segments: 0.244 Hz resolution"


def test_peaks_and_parseval():
    out = acceleration_psd(signals())
    sig = np.array(out["signal"])
    for name, amp, f0, band in (("frame_ay_ms2", 0.8, 1.31, BODY_BAND_HZ), ("wheel_ay_ms2", 9.0, 13.7, WHEEL_HOP_BAND_HZ)):
        f, p = out["f_hz"][sig == name], out["psd"][sig == name]
        # interpolated peak within a tenth of a bin (0.024 Hz), where the bin alone is +-0.12 Hz off
        assert peak_hz(f, p, band) == pytest.approx(f0, abs=0.03)
        # one-sided density: its integral is the variance amp^2 / 2 (Hann leakage stays inside)
        assert np.trapezoid(p, f) == pytest.approx(amp ** 2 / 2, rel=0.03)


def test_a_short_run_and_a_run_without_the_signals():
    short = acceleration_psd(signals(duration_s=2.0))
    assert len(short["f_hz"]) > 0, "segment shortened to the record"
    none = acceleration_psd({"t_s": np.linspace(0, 1, 100), "tire_fz_N": np.ones(100)})
    assert len(none["f_hz"]) == 0 and none["signal"] == []
    assert np.isnan(peak_hz([1.0, 2.0], [0.0, 0.0], (0.5, 3.0)))
    with pytest.raises(ValueError, match=">= 16 samples"):
        acceleration_psd({"t_s": np.arange(3.0)})
