"""Road profiles for the planar bench, as piecewise-linear polylines.

Every road, smooth or not, is a polyline ``(x_m, y_m)`` in metres: x forward
along the road, y up, the flat road at y = 0. One representation keeps the tire
model simple: its contact cams only ever slide over straight segments.

Pure numpy on purpose (no Exudyn): scenarios can be validated and plotted, and
metrics can ask where the obstacles are, without building a model.

A spec is the plain dict of a scenario's ``road`` section, keys carrying units::

    {kind: flat, length_m}
    {kind: bumps, height_mm, ramp_mm | (ramp_up_mm, ramp_down_mm), top_mm, spacing_m,
     count, run_in_m, run_out_m}     (ramp_mm: both ramps; ramp_up_mm / ramp_down_mm win)
    {kind: step, height_mm, run_in_m, run_out_m}
    {kind: sine, amplitude_mm, wavelength_m, cycles, run_in_m, run_out_m}
    {kind: iso8608, class, seed, length_m, run_in_m,
     dx_m: 0.01, n0_cycles_per_m: 0.1, waviness: 2, fade_m: 2.0}
"""
from __future__ import annotations

from typing import overload

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from suspension.road.spec import (  # noqa: F401  (the schema's names, re-exported for callers)
    ISO8608_BAND_CYCLES_PER_M, ISO8608_GD_N0_M3, MAX_COUNTS, MAX_COURSE_M, MAX_ROAD_POINTS, ROAD_KINDS, STEP_RISE_M,
    check_spec, course_length, obstacle_windows,
)

#: Sine roads are sampled at this many points per wavelength (error in height
#: below 0.12 % of the amplitude).
SINE_POINTS_PER_WAVELENGTH = 64


@dataclass(frozen=True)
class Road:
    """A road profile: polyline through ``(x_m[i], y_m[i])``, x strictly increasing.

    Beyond either end the road continues flat at the end vertex's height.
    """

    x_m: np.ndarray
    y_m: np.ndarray

    def __post_init__(self):
        x = np.array(self.x_m, dtype=float)
        y = np.array(self.y_m, dtype=float)
        if x.ndim != 1 or x.shape != y.shape or x.size < 2:
            raise ValueError("Road needs two 1-D arrays of equal length >= 2")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise ValueError("Road vertices must be finite")
        if np.any(np.diff(x) <= 0.0):
            raise ValueError("Road x_m must be strictly increasing")
        # Read-only copies: a frozen Road must not change under the tire's feet.
        x.flags.writeable = False
        y.flags.writeable = False
        object.__setattr__(self, "x_m", x)
        object.__setattr__(self, "y_m", y)

    @property
    def length_m(self) -> float:
        """Length of the polyline along x [m]."""
        return float(self.x_m[-1] - self.x_m[0])

    @overload
    def height_m(self, x: float) -> float: ...
    @overload
    def height_m(self, x: np.ndarray) -> np.ndarray: ...
    def height_m(self, x: float | np.ndarray) -> float | np.ndarray:
        """Road height at ``x`` [m] (scalar or array); flat beyond the ends."""
        return np.interp(x, self.x_m, self.y_m)

    @overload
    def slope(self, x: float) -> float: ...
    @overload
    def slope(self, x: np.ndarray) -> np.ndarray: ...
    def slope(self, x: float | np.ndarray) -> float | np.ndarray:
        """Road slope dy/dx at ``x`` (scalar or array); 0 beyond the ends.

        At a vertex the slope of the segment starting there is returned, so a
        wheel moving forward sees the slope it is about to climb.
        """
        seg_slopes = np.diff(self.y_m) / np.diff(self.x_m)
        xa = np.asarray(x, dtype=float)
        i = np.searchsorted(self.x_m, xa, side="right") - 1
        inside = (i >= 0) & (i < seg_slopes.size)
        out = np.where(inside, seg_slopes[np.clip(i, 0, seg_slopes.size - 1)], 0.0)
        return float(out) if out.ndim == 0 else out

    def segments_in(self, x_lo: float, x_hi: float) -> range:
        """Indices of the vertices that describe the road over ``[x_lo, x_hi]``.

        Returns ``range(start, stop)``: the last vertex at or before ``x_lo``,
        every vertex inside, and the first vertex at or after ``x_hi`` (clipped
        to the ends). Segments ``i, i+1`` for consecutive indices are exactly the
        segments overlapping the interval. O(log n), so the tire can call it
        every step.
        """
        if x_hi < x_lo:
            raise ValueError(f"segments_in: x_hi {x_hi} < x_lo {x_lo}")
        n = self.x_m.size
        start = max(int(np.searchsorted(self.x_m, x_lo, side="right")) - 1, 0)
        stop = min(int(np.searchsorted(self.x_m, x_hi, side="left")) + 1, n)
        # Both ends beyond the last vertex: the last vertex alone carries the height.
        start = min(start, stop - 1)
        return range(start, stop)


def course_length_m(spec: dict, *, where: str = "road") -> float:
    """Length of the whole course from x = 0 to its last vertex [m]."""
    return float(course_length(check_spec(spec, where)))


def bump_windows_m(spec: dict, *, where: str = "road") -> list[tuple[float, float]]:
    """``(x_start, x_end)`` of each obstacle [m], in order; empty for flat and random.

    A sine road counts as one obstacle spanning all its cycles; a step spans its riser.
    """
    return [(float(a), float(b)) for a, b in obstacle_windows(check_spec(spec, where))]


def _bumps_vertices(s: dict):
    h_m = s["height_mm"] / 1000.0
    up_m, top_m = s["ramp_up_mm"] / 1000.0, s["top_mm"] / 1000.0
    xs, ys = [0.0], [0.0]
    for x0, x1 in obstacle_windows(s):
        corners_x = [x0, x0 + up_m, x0 + up_m + top_m, x1]
        corners_y = [0.0, h_m, h_m, 0.0]
        if top_m == 0.0:  # triangle: one apex, not two coincident vertices
            del corners_x[2], corners_y[2]
        xs += corners_x
        ys += corners_y
    xs.append(course_length(s))
    ys.append(0.0)
    return xs, ys


def _step_vertices(s: dict):
    x0, h_m = s["run_in_m"], s["height_mm"] / 1000.0
    return ([0.0, x0, x0 + STEP_RISE_M, course_length(s)], [0.0, 0.0, h_m, h_m])


def _sine_vertices(s: dict):
    n_seg = int(round(SINE_POINTS_PER_WAVELENGTH * s["cycles"]))
    phase = np.linspace(0.0, s["cycles"], n_seg + 1)  # in cycles
    xs = np.concatenate([[0.0], s["run_in_m"] + phase * s["wavelength_m"],
                         [course_length(s)]])
    ys = np.concatenate([[0.0], s["amplitude_mm"] / 1000.0 * np.sin(2 * np.pi * phase),
                         [0.0]])
    ys[-2] = 0.0  # sin(k pi) is 1e-16, not 0: keep the join with the run-out exact
    return xs, ys


def iso8608_gd_m3(n_cycles_per_m: ArrayLike, road_class: str, n0_cycles_per_m: float = 0.1,
                  waviness: float = 2.0) -> np.ndarray:
    """ISO 8608 displacement PSD Gd(n) = Gd(n0) (n / n0)^-w [m^3], one-sided."""
    gd0 = ISO8608_GD_N0_M3[road_class.upper()]
    return gd0 * (np.asarray(n_cycles_per_m, dtype=float) / n0_cycles_per_m) ** -waviness


def _iso8608_vertices(s: dict):
    """Random profile as a sum of cosines with random phases, on the FFT grid.

    Frequencies n_k = k / L (L the rough length) let one inverse real FFT sum all
    cosines at once; each has amplitude sqrt(2 Gd(n_k) dn), so the variance in
    any band equals the integral of Gd over it.
    """
    dx_m, run_in_m = s["dx_m"], s["run_in_m"]
    n_pts = int(round(s["length_m"] / dx_m))
    rough_m = n_pts * dx_m
    dn = 1.0 / rough_m
    k = np.arange(n_pts // 2 + 1)
    n_k = k * dn
    lo, hi = ISO8608_BAND_CYCLES_PER_M
    # Strictly below Nyquist: the Nyquist line of a real FFT has no phase freedom.
    in_band = (n_k >= lo) & (n_k <= hi) & (k < n_pts / 2.0)
    amp_m = np.zeros(k.size)
    amp_m[in_band] = np.sqrt(2.0 * dn * iso8608_gd_m3(
        n_k[in_band], s["class"], s["n0_cycles_per_m"], s["waviness"]))
    rng = np.random.default_rng(s["seed"])
    phase = rng.uniform(0.0, 2.0 * np.pi, size=k.size)
    # irfft sums (2/N) Re(c_k e^{i 2 pi k j / N}); scale so each line has amplitude amp_m.
    y = np.fft.irfft(0.5 * n_pts * amp_m * np.exp(1j * phase), n=n_pts)
    y = np.append(y, y[0])  # the sum is L-periodic: close the last segment
    x = np.arange(n_pts + 1) * dx_m
    fade_m = min(s["fade_m"], rough_m / 4.0)
    ramp = np.clip(x / fade_m, 0.0, 1.0)
    # Raised-cosine fade: starts at 0 with zero slope, so no kink leaving the run-in.
    y *= 0.5 * (1.0 - np.cos(np.pi * ramp))
    return np.concatenate([[0.0], run_in_m + x]), np.concatenate([[0.0], y])


_BUILDERS = {
    "flat": lambda s: ([0.0, s["length_m"]], [0.0, 0.0]),
    "bumps": _bumps_vertices,
    "step": _step_vertices,
    "sine": _sine_vertices,
    "iso8608": _iso8608_vertices,
}


def road_section(params: dict) -> dict:
    """A scenario's ``road.*`` keys without their prefix: the spec the functions here take.

    Parameters
    ----------
    params : dict
        Flat scenario keys (``speed_kmh``, ``road.kind``, ``road.height_mm``, ...).

    Returns
    -------
    dict
        ``{kind: ..., height_mm: ..., ...}``; empty when the scenario has no road.
    """
    return {k[len("road."):]: v for k, v in params.items() if k.startswith("road.")}


def build_road(spec: dict, *, where: str = "road") -> Road:
    """Build the road a scenario's ``road`` section describes.

    Parameters
    ----------
    spec : dict
        The road section, e.g. ``{"kind": "bumps", "height_mm": 30, ...}``.
    where : str
        Key path of the section, used in error messages.

    Raises
    ------
    ConfigError
        With one problem per bad key (unknown kind, missing key, bad value).
    """
    s = check_spec(spec, where)
    xs, ys = _BUILDERS[s["kind"]](s)
    return Road(np.asarray(xs, dtype=float), np.asarray(ys, dtype=float))
