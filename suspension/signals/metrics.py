"""Ride and road-holding metrics from simulated signals.

Ride comfort follows ISO 2631-1:1997 (Wk weighting, weighted RMS, VDV, MTVV);
road holding uses the tire's normal load (minimum, dynamic load coefficient,
lift-off time). The paper itself reports peak wheel-centre height and peak
wheel-centre acceleration, unweighted; those are here too.

numpy and scipy only, so a result table can be recomputed without Exudyn.
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

# ISO 2631-1 Wk (vertical) parameters: corner frequencies [Hz] and quality factors.
_WK = {"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5, "q4": 0.63,
       "f5": 2.37, "q5": 0.91, "f6": 3.35, "q6": 0.91}

#: Unit of each metric, in the order result tables show them.
METRIC_UNITS: dict[str, str] = {
    "sag_mm": "mm",
    "wheel_height_max_mm": "mm",
    "wheel_height_above_r0_max_mm": "mm",
    "wheel_rise_max_mm": "mm",
    "wheel_height_p2p_mm": "mm",
    "wheel_acc_max_ms2": "m/s^2",
    "wheel_acc_up_max_ms2": "m/s^2",
    "wheel_acc_down_max_ms2": "m/s^2",
    "wheel_acc_rms_ms2": "m/s^2",
    "shock_travel_max_mm": "mm",
    "spring_rate2_travel_max_mm": "mm",
    "spring_rate2_time_s": "s",
    "tire_load_min_N": "N",
    "tire_load_min_ratio": "1",
    "tire_load_max_N": "N",
    "tire_load_dlc": "1",
    "liftoff_s": "s",
    "liftoff_max_s": "s",
    "frame_acc_wk_rms_ms2": "m/s^2",
    "frame_vdv_ms175": "m/s^1.75",
    "frame_mtvv_ms2": "m/s^2",
}
METRIC_NAMES: tuple[str, ...] = tuple(METRIC_UNITS)

#: Scenario kind whose frame moves freely; on the Leyni bench the frame is driven.
QUARTER_VEHICLE = "quarter_vehicle"

_SIGNALS_ALWAYS = ("t_s", "wheel_y_mm", "wheel_ay_ms2", "tire_fz_N", "shock_length_mm")
_STATIC_KEYS = ("sag_mm", "shock_length_extended_mm", "tire_fz_static_N")


# --------------------------------------------------------------- Wk weighting

def _wk_sections() -> list[tuple[np.ndarray, np.ndarray, float]]:
    """Wk as four analog sections ``(b, a, f_warp_hz)``, polynomials in s.

    ``f_warp_hz`` is where the bilinear transform should be exact: each section's
    own characteristic frequency, so no single pre-warp point has to serve a
    band-pass that spans 0.4-100 Hz.
    """
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * _WK[k] for k in ("f1", "f2", "f3", "f4", "f5", "f6"))
    q4, q5, q6 = _WK["q4"], _WK["q5"], _WK["q6"]
    r2 = math.sqrt(2.0)
    return [
        # band limiting: high pass at f1, low pass at f2 (2nd-order Butterworth)
        (np.array([1.0, 0.0, 0.0]), np.array([1.0, r2 * w1, w1 ** 2]), _WK["f1"]),
        (np.array([w2 ** 2]), np.array([1.0, r2 * w2, w2 ** 2]), _WK["f2"]),
        # acceleration-velocity transition
        (np.array([1.0 / w3, 1.0]), np.array([1.0 / w4 ** 2, 1.0 / (q4 * w4), 1.0]), _WK["f4"]),
        # upward step
        ((w5 / w6) ** 2 * np.array([1.0 / w5 ** 2, 1.0 / (q5 * w5), 1.0]),
         np.array([1.0 / w6 ** 2, 1.0 / (q6 * w6), 1.0]), math.sqrt(_WK["f5"] * _WK["f6"])),
    ]


def wk_response(f_hz: ArrayLike) -> np.ndarray:
    """Analytic ISO 2631-1 Wk frequency response H(j 2 pi f) (complex).

    Parameters
    ----------
    f_hz : array_like
        Frequencies [Hz].
    """
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    h = np.ones_like(s)
    for b, a, _ in _wk_sections():
        h = h * np.polyval(b, s) / np.polyval(a, s)
    return h


def wk_sos(fs_hz: float) -> np.ndarray:
    """Digital Wk filter as second-order sections for sampling rate ``fs_hz``.

    Each analog section goes through the bilinear transform pre-warped at its own
    characteristic frequency (the high-pass at f1, the low-pass at f2, ...).
    """
    if not fs_hz > 2.0 * _WK["f2"]:
        raise ValueError(f"wk_sos: fs_hz must exceed {2 * _WK['f2']:g} Hz "
                         f"(twice the Wk band limit), got {fs_hz}")
    from scipy import signal  # here, not at import: it brings scipy.stats (a slow import), and only comfort runs filter

    rows = []
    for b, a, f_warp in _wk_sections():
        # bilinear(fs=F) maps s = 2F (z-1)/(z+1); this F makes f_warp map onto itself.
        fs_warp = np.pi * f_warp / np.tan(np.pi * f_warp / fs_hz)
        bz, az = signal.bilinear(b, a, fs=fs_warp)
        bz = np.pad(bz, (3 - bz.size, 0))
        rows.append(np.concatenate([bz, az]) / az[0])
    return np.array(rows)


def wk_filter(a: ArrayLike, fs_hz: float) -> np.ndarray:
    """Weight an acceleration time history with ISO 2631-1 Wk.

    Parameters
    ----------
    a : array_like
        Acceleration samples [m/s^2], uniform at ``fs_hz``; zero before the first.
    fs_hz : float
        Sampling rate [Hz]; must exceed 200 Hz (the filter band ends at 100 Hz).
    """
    from scipy import signal  # see wk_sos

    return signal.sosfilt(wk_sos(fs_hz), np.asarray(a, dtype=float))


# ----------------------------------------------------------- summary values

def _nonempty(a, name: str) -> np.ndarray:
    arr = np.asarray(a, dtype=float)
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name}: need a non-empty 1-D array, got shape {arr.shape}")
    return arr


def rms(a: ArrayLike) -> float:
    """Root mean square of the samples of ``a``."""
    arr = _nonempty(a, "rms")
    return float(np.sqrt(np.mean(arr ** 2)))


def vdv(a_w: ArrayLike, dt_s: float) -> float:
    """Vibration dose value (integral of a_w^4 dt)^(1/4) [m/s^1.75].

    Rectangle rule: each sample stands for one interval ``dt_s``.
    """
    arr = _nonempty(a_w, "vdv")
    return float((np.sum(arr ** 4) * dt_s) ** 0.25)


def mtvv(a_w: ArrayLike, dt_s: float, window_s: float = 1.0) -> float:
    """Maximum transient vibration value: peak of the running RMS [m/s^2].

    Linear integration over the last ``window_s`` (ISO 2631-1 eq. 2), the signal
    taken as zero before its first sample, so a run shorter than the window is
    still divided by the full window.
    """
    arr = _nonempty(a_w, "mtvv")
    n_win = int(round(window_s / dt_s))
    if n_win < 1:
        raise ValueError(f"mtvv: window_s {window_s} shorter than dt_s {dt_s}")
    energy = np.concatenate([[0.0], np.cumsum(arr ** 2)])
    in_window = energy[1:] - energy[np.maximum(np.arange(1, arr.size + 1) - n_win, 0)]
    # Differences of a cumulative sum can dip below zero by rounding.
    return float(np.sqrt(np.max(np.maximum(in_window, 0.0)) / n_win))


def _uniform_dt_s(t_s: np.ndarray) -> float:
    """Sampling interval of ``t_s``; ValueError if it is not uniform to 1e-9."""
    if t_s.size < 2:
        raise ValueError("compute_metrics: need at least two samples")
    steps = np.diff(t_s)
    dt_s = (t_s[-1] - t_s[0]) / (t_s.size - 1)
    if not dt_s > 0.0 or np.max(np.abs(steps - dt_s)) > 1e-9 * dt_s:
        raise ValueError("compute_metrics: t_s must be increasing and uniformly "
                         f"spaced (relative tolerance 1e-9); steps span "
                         f"{steps.min():.9g} to {steps.max():.9g} s")
    return float(dt_s)


def _take_signals(signals: dict, names) -> dict[str, np.ndarray]:
    missing = [n for n in names if n not in signals]
    if missing:
        raise ValueError(f"compute_metrics: missing signals {', '.join(missing)}")
    out = {n: np.asarray(signals[n], dtype=float) for n in names}
    sizes = {n: a.shape for n, a in out.items()}
    if len(set(sizes.values())) != 1 or out["t_s"].ndim != 1:
        raise ValueError(f"compute_metrics: signals must be 1-D and equally long, got {sizes}")
    return out


def intervals_at_or_below_zero(t_s: ArrayLike, f: ArrayLike) -> list[tuple[float, float]]:
    """Intervals where the sampled ``f`` is <= 0, each crossing of 0 placed linearly.

    An interval still open at either end of the record ends there.
    """
    t, f = np.asarray(t_s, float), np.asarray(f, float)
    below = f <= 0.0
    edges = []
    for k in np.flatnonzero(below[1:] != below[:-1]):
        f0, f1 = f[k], f[k + 1]
        frac = f0 / (f0 - f1) if f0 != f1 else 0.0
        edges.append(float(t[k] + frac * (t[k + 1] - t[k])))
    if below[0]:
        edges.insert(0, float(t[0]))
    if len(edges) % 2:
        edges.append(float(t[-1]))
    return list(zip(edges[::2], edges[1::2]))


def liftoff_intervals_s(t_s: ArrayLike, fz_N: ArrayLike) -> list[tuple[float, float]]:
    """Intervals with no tire load, from samples: each crossing of Fz = 0 placed linearly.

    A fallback for signals without a solver history (see ``compute_metrics``'s
    ``extremes``); an interval still open at either end of the record ends there.
    """
    return intervals_at_or_below_zero(t_s, fz_N)


def _second_rate(t_s, compression_mm, rate_change_mm) -> tuple[float, float]:
    """(deepest compression past the rate change [mm], time spent at or past it [s]).

    The spring is on its second rate from ``rate_change_mm`` on (the stiffer side at the
    knot, as ``HingeLaw.rate_N_per_mm``); both are 0 when the run never gets there, and
    NaN when the spring has one rate (``rate_change_mm`` None or NaN): the metric does
    not apply, so a mean over suspensions skips it instead of counting a 0.
    """
    if rate_change_mm is None or not math.isfinite(float(rate_change_mm)):
        return math.nan, math.nan
    past = compression_mm - float(rate_change_mm)
    spans = intervals_at_or_below_zero(t_s, -past)
    return max(float(np.max(past)), 0.0), float(sum(b - a for a, b in spans))


def compute_metrics(signals: dict, *, static: dict, scenario_kind: str,
                    extremes: dict | None = None) -> dict[str, float]:
    """All metrics of one run, keyed and ordered as :data:`METRIC_NAMES`.

    Parameters
    ----------
    signals : dict of str to ndarray
        Equal-length, uniformly sampled arrays ``t_s``, ``wheel_y_mm`` (axle height
        above the flat road), ``wheel_ay_ms2``, ``tire_fz_N``, ``shock_length_mm``
        and, for a quarter vehicle, ``frame_ay_ms2``. t = 0 is static equilibrium.
        Other keys (``tire_fx_N``, ...) are allowed and ignored.
    static : dict
        ``sag_mm``, ``shock_length_extended_mm`` (eye to eye, fully extended),
        ``tire_fz_static_N`` and, optionally, ``tire_radius_mm`` (the unloaded radius R0:
        the paper's Fig. 10 road reference line; without it that metric is NaN) and
        ``spring_rate_change_mm`` (the shock compression where a dual-rate spring changes
        rate; absent, None or NaN for a single-rate spring: the second-rate metrics are NaN).
    scenario_kind : str
        Frame-comfort metrics apply only to ``"quarter_vehicle"``; elsewhere
        (the Leyni bench drives the frame) they are NaN.
    extremes : dict, optional
        Peaks read from the solution between output samples (see
        ``suspension.multibody.extremes.refine``): ``wheel_y_max_mm``, ``wheel_y_min_mm``,
        ``wheel_ay_absmax_ms2``, ``wheel_ay_max_ms2`` and ``wheel_ay_min_ms2`` (signed, y up),
        ``tire_fz_max_N``, ``tire_fz_min_N`` and
        ``liftoff_intervals_s``. Without it peaks are read at the samples and lift-off
        edges placed linearly between them.

    Returns
    -------
    dict of str to float
        Every metric name, NaN where a metric does not apply. Heights: ``wheel_height_max_mm``
        is the axle's peak height above the flat road, ``wheel_height_above_r0_max_mm`` that
        peak less R0, ``wheel_rise_max_mm`` less the static height, ``wheel_height_p2p_mm``
        its peak-to-peak. ``liftoff_s`` is the total time without tire load over the run,
        ``liftoff_max_s`` the longest single interval. ``tire_load_min_ratio`` is
        ``tire_load_min_N`` over the static tire load. ``wheel_acc_up_max_ms2`` is the
        largest upward wheel-centre acceleration and ``wheel_acc_down_max_ms2`` the largest
        downward one, both as positive magnitudes (``wheel_acc_max_ms2`` is the larger of
        the two). ``spring_rate2_travel_max_mm`` is the deepest shock compression past a
        dual-rate spring's rate change, ``spring_rate2_time_s`` the time spent at or past it.
    """
    quarter = scenario_kind == QUARTER_VEHICLE
    names = _SIGNALS_ALWAYS + (("frame_ay_ms2",) if quarter else ())
    sig = _take_signals(signals, names)
    missing = [k for k in _STATIC_KEYS if k not in static]
    if missing:
        raise ValueError(f"compute_metrics: static lacks {', '.join(missing)}")
    dt_s = _uniform_dt_s(sig["t_s"])
    fz_N = sig["tire_fz_N"]
    wheel_y_mm = sig["wheel_y_mm"]

    ex = extremes or {
        "wheel_y_max_mm": float(np.max(wheel_y_mm)), "wheel_y_min_mm": float(np.min(wheel_y_mm)),
        "wheel_ay_absmax_ms2": float(np.max(np.abs(sig["wheel_ay_ms2"]))),
        "wheel_ay_max_ms2": float(np.max(sig["wheel_ay_ms2"])), "wheel_ay_min_ms2": float(np.min(sig["wheel_ay_ms2"])),
        "tire_fz_max_N": float(np.max(fz_N)), "tire_fz_min_N": float(np.min(fz_N)),
        "liftoff_intervals_s": liftoff_intervals_s(sig["t_s"], fz_N)}
    lifts = [b - a for a, b in ex["liftoff_intervals_s"]]
    compression_mm = static["shock_length_extended_mm"] - sig["shock_length_mm"]
    rate2_mm, rate2_s = _second_rate(sig["t_s"], compression_mm, static.get("spring_rate_change_mm"))

    out = dict.fromkeys(METRIC_NAMES, math.nan)
    out.update({
        "sag_mm": float(static["sag_mm"]),
        "wheel_height_max_mm": float(ex["wheel_y_max_mm"]),
        "wheel_height_above_r0_max_mm": float(ex["wheel_y_max_mm"] - static.get("tire_radius_mm", math.nan)),
        "wheel_rise_max_mm": float(ex["wheel_y_max_mm"] - wheel_y_mm[0]),
        "wheel_height_p2p_mm": float(ex["wheel_y_max_mm"] - ex["wheel_y_min_mm"]),
        "wheel_acc_max_ms2": float(ex["wheel_ay_absmax_ms2"]),
        # y is up: the upward peak is the largest ay, the downward one the largest -ay
        "wheel_acc_up_max_ms2": max(float(ex["wheel_ay_max_ms2"]), 0.0),
        "wheel_acc_down_max_ms2": max(-float(ex["wheel_ay_min_ms2"]), 0.0),
        "wheel_acc_rms_ms2": rms(sig["wheel_ay_ms2"]),
        "shock_travel_max_mm": float(np.max(compression_mm)),
        "spring_rate2_travel_max_mm": rate2_mm,
        "spring_rate2_time_s": rate2_s,
        "tire_load_min_N": float(ex["tire_fz_min_N"]),
        # the contact criterion of the Leyni bench (>= 0.15, README) in the static load's units
        "tire_load_min_ratio": float(ex["tire_fz_min_N"] / static["tire_fz_static_N"]),
        "tire_load_max_N": float(ex["tire_fz_max_N"]),
        "tire_load_dlc": float(np.std(fz_N) / static["tire_fz_static_N"]),
        "liftoff_s": float(sum(lifts)),
        "liftoff_max_s": float(max(lifts, default=0.0)),
    })
    if quarter:
        a_w = wk_filter(sig["frame_ay_ms2"], 1.0 / dt_s)
        out["frame_acc_wk_rms_ms2"] = rms(a_w)
        out["frame_vdv_ms175"] = vdv(a_w, dt_s)
        out["frame_mtvv_ms2"] = mtvv(a_w, dt_s)
    return out
