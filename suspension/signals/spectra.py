"""Acceleration spectra of one run: Welch PSDs of the frame and the wheel centre.

A random road is judged by where its energy lands: the body mode (~1.3 Hz,
where ISO 2631-1 Wk weights most) and the wheel hop (~14 Hz). This module
turns a run's signals into one-sided PSDs in long form, and finds those two
peaks. numpy and scipy only, like :mod:`suspension.signals.metrics`, so stored
signals can be re-analysed without Exudyn.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

#: Signals with a spectrum, and the part each one belongs to.
SPECTRUM_SIGNALS = {"frame_ay_ms2": "frame", "wheel_ay_ms2": "wheel"}
#: Welch segment length [s]: 0.24 Hz resolution at any sampling rate, fine enough
#: to place a ~1.3 Hz body peak; a 200 m course at 90 km/h (8 s) still averages 3 segments.
SEGMENT_S = 4.096
#: Highest frequency kept [Hz]: above the wheel hop and the Wk band's upper knee
#: (12.5 Hz) with room; the store keeps ~200 rows per signal, not 2000.
F_MAX_HZ = 50.0
#: Bands searched for the two peaks [Hz]: the body mode in the frame PSD, the wheel
#: hop in the wheel PSD (domain sheet: ~1.2-1.4 Hz and ~14 Hz).
BODY_BAND_HZ = (0.5, 4.0)
WHEEL_HOP_BAND_HZ = (6.0, 30.0)


def acceleration_psd(signals: dict, *, segment_s: float = SEGMENT_S, f_max_hz: float = F_MAX_HZ) -> dict:
    """Welch PSDs of the acceleration signals a run has, in long form.

    Parameters
    ----------
    signals : dict of str to ndarray
        A run's signals: uniformly sampled ``t_s`` [s] and any of
        :data:`SPECTRUM_SIGNALS` (``frame_ay_ms2``, ``wheel_ay_ms2``) [m/s^2].
    segment_s : float
        Welch segment length [s] (Hann window, 50 % overlap, mean removed);
        shortened to the record when the run is shorter.
    f_max_hz : float
        Highest frequency kept [Hz].

    Returns
    -------
    dict
        Equal-length columns ``f_hz`` [Hz], ``signal`` (name), ``psd``
        [(m/s^2)^2/Hz, one-sided: its integral over f is the variance].
        Empty columns when the run has none of the signals.
    """
    from scipy import signal  # here, not at import: it brings scipy.stats (a slow import in every worker), and few studies ask

    t = np.asarray(signals["t_s"], dtype=float)
    if t.ndim != 1 or t.size < 16:
        raise ValueError(f"acceleration_psd: need a 1-D t_s with >= 16 samples, got shape {t.shape}")
    fs_hz = (t.size - 1) / (t[-1] - t[0])
    nperseg = min(int(round(segment_s * fs_hz)), t.size)
    f_parts, names, psd_parts = [], [], []
    for name in (n for n in SPECTRUM_SIGNALS if n in signals):
        f, p = signal.welch(np.asarray(signals[name], dtype=float), fs=fs_hz, window="hann",
                            nperseg=nperseg, detrend="constant", scaling="density")
        keep = f <= f_max_hz
        f_parts.append(f[keep])
        psd_parts.append(p[keep])
        names += [name] * int(keep.sum())
    if not names:
        return {"f_hz": np.array([]), "signal": [], "psd": np.array([])}
    return {"f_hz": np.concatenate(f_parts), "signal": names, "psd": np.concatenate(psd_parts)}


def peak_hz(f_hz: ArrayLike, psd: ArrayLike, band_hz: tuple[float, float]) -> float:
    """Frequency of the largest PSD value inside ``band_hz`` [Hz] (NaN if the band is empty).

    Parabolic interpolation through the peak bin and its neighbours (on the
    log PSD) places it between bins, so a 0.24 Hz grid still gives the body
    mode to a few hundredths of a hertz.
    """
    f, p = np.asarray(f_hz, dtype=float), np.asarray(psd, dtype=float)
    inside = np.flatnonzero((f >= band_hz[0]) & (f <= band_hz[1]) & (p > 0))
    if inside.size == 0:
        return float("nan")
    i = inside[np.argmax(p[inside])]
    if 0 < i < f.size - 1 and np.all(p[i - 1:i + 2] > 0):
        ya, yb, yc = np.log(p[i - 1:i + 2])
        denom = ya - 2 * yb + yc
        shift = 0.5 * (ya - yc) / denom if denom < 0 else 0.0
        return float(f[i] + np.clip(shift, -0.5, 0.5) * (f[i + 1] - f[i]))
    return float(f[i])
