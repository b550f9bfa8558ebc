"""A road spec checked, and its course laid out, before any polyline is built.

The schema of a scenario's ``road`` section (which keys each kind needs, their
defaults and bounds) and the arithmetic of where its obstacles lie and how long
its course is. Both are needed before a road exists: validation bounds a road
before its arrays are allocated, and the step plan asks where the bumps are.
``suspension.road.profile`` builds the polylines from what this module returns.
"""
from __future__ import annotations

import math
from typing import Any
from numbers import Integral, Real

from suspension.core.errors import ConfigError, Problem

#: Horizontal run of the step's riser: short enough to act as a step, long
#: enough to keep the polyline a function of x.
STEP_RISE_M = 0.001

#: ISO 8608 displacement PSD at n0 = 0.1 cycles/m, geometric mean of each class [m^3].
ISO8608_GD_N0_M3 = {
    "A": 16e-6, "B": 64e-6, "C": 256e-6, "D": 1024e-6,
    "E": 4096e-6, "F": 16384e-6, "G": 65536e-6, "H": 262144e-6,
}

#: Spatial-frequency band of the random profile [cycles/m] (ISO 8608's range).
ISO8608_BAND_CYCLES_PER_M = (0.011, 2.83)

# For each kind: required keys, then optional keys with defaults.
_REQUIRED: dict[str, tuple[str, ...]] = {
    "flat": ("length_m",),
    "bumps": ("height_mm", "top_mm", "spacing_m", "count", "run_in_m", "run_out_m"),
    "step": ("height_mm", "run_in_m", "run_out_m"),
    "sine": ("amplitude_mm", "wavelength_m", "cycles", "run_in_m", "run_out_m"),
    "iso8608": ("class", "seed", "length_m", "run_in_m"),
}
_OPTIONAL: dict[str, dict[str, Any]] = {
    # Filled from ramp_mm when not given (see _fill_ramps); None means "not given".
    "bumps": {"ramp_mm": None, "ramp_up_mm": None, "ramp_down_mm": None},
    "iso8608": {"dx_m": 0.01, "n0_cycles_per_m": 0.1, "waviness": 2.0, "fade_m": 2.0},
}
# Keys that may be zero (a bump with no flat top is a triangle); all others must be > 0.
_MAY_BE_ZERO = {"top_mm"}
ROAD_KINDS = tuple(sorted(_REQUIRED))


def _is_number(value) -> bool:
    return isinstance(value, Real) and not isinstance(value, bool)


def check_spec(spec: object, where: str) -> dict:
    """Validate a road spec; return it with defaults filled in and numbers as floats.

    Collects every problem first so the user fixes the spec in one pass.
    """
    if not isinstance(spec, dict):
        raise ConfigError([Problem(f"must be a mapping, got {type(spec).__name__}",
                                   key=where)])
    kind = spec.get("kind")
    if not isinstance(kind, str) or kind not in _REQUIRED:
        msg = (f"unknown road {kind!r}; expected one of {', '.join(ROAD_KINDS)}"
               if "kind" in spec else f"missing; expected one of {', '.join(ROAD_KINDS)}")
        raise ConfigError([Problem(msg, key=f"{where}.kind")])

    problems = []
    optional = _OPTIONAL.get(kind, {})
    known = {"kind", *_REQUIRED[kind], *optional}
    for key in spec:
        if key not in known:
            problems.append(Problem(
                f"unknown key for a {kind} road; expected {', '.join(sorted(known - {'kind'}))}",
                key=f"{where}.{key}"))
    out: dict[str, Any] = {"kind": kind, **optional}
    for key in _REQUIRED[kind]:
        if key not in spec:
            problems.append(Problem("missing", key=f"{where}.{key}"))
    for key in (k for k in spec if k in known and k != "kind"):
        value = spec[key]
        bad = _check_value(key, value)
        if bad:
            problems.append(Problem(bad, key=f"{where}.{key}"))
        else:
            out[key] = value.upper() if key == "class" else (
                int(value) if key in ("seed", "count") else float(value))
    if kind == "bumps":
        problems.extend(_fill_ramps(out, spec, where))
    if not problems:
        problems.extend(_check_consistency(out, where))
    if problems:
        raise ConfigError(problems)
    return out


def _check_value(key: str, value) -> str | None:
    """Problem message for one key's value, or None if it is fine."""
    if key == "class":
        if not isinstance(value, str) or value.upper() not in ISO8608_GD_N0_M3:
            return f"must be one of {', '.join(ISO8608_GD_N0_M3)}, got {value!r}"
        return None
    if not _is_number(value) or not math.isfinite(value):
        return f"must be a number, got {value!r}"
    if key in ("seed", "count") and not (isinstance(value, Integral) or float(value).is_integer()):
        return f"must be an integer, got {value!r}"
    if key == "seed":
        return None if value >= 0 else f"must be >= 0, got {value!r}"
    if key in _MAY_BE_ZERO:
        return None if value >= 0 else f"must be >= 0, got {value!r}"
    if value <= 0:
        return f"must be > 0, got {value!r}"
    bound = MAX_HEIGHT_MM if "height" in key else MAX_LENGTH_MM if key.endswith("_mm") else None
    if bound is not None and value > bound:
        return f"must be <= {bound:g} mm (a bound by meaning: no road obstacle is larger), got {value:g}"
    if key == "cycles" and not float(2 * value).is_integer():
        # A sine returns to y = 0 only after whole half cycles; anything else would
        # leave a jump into the run-out.
        return f"must be a multiple of 0.5, got {value!r}"
    return None


#: Bounds by meaning of an obstacle: a wheel of ~0.3 m radius meets nothing taller, no bump is longer.
MAX_HEIGHT_MM = 500.0
MAX_LENGTH_MM = 10_000.0
#: Upper bounds that keep a road's arrays (and the run's time steps) small:
#: a road is checked before anything is built from it.
MAX_COUNTS = {"count": 1000, "cycles": 1000}
MAX_COURSE_M = 10_000.0
MAX_ROAD_POINTS = 2_000_000


def _fill_ramps(s: dict, spec: dict, where: str) -> list[Problem]:
    """Each ramp from its own key or from ramp_mm (one factor for a symmetric bump)."""
    problems = []
    for key in ("ramp_up_mm", "ramp_down_mm"):
        if key in spec:
            continue  # its own value (or its own problem)
        if "ramp_mm" not in spec:
            problems.append(Problem("missing (or give ramp_mm for both ramps)", key=f"{where}.{key}"))
        else:
            s[key] = s["ramp_mm"]  # None when ramp_mm itself is bad: reported already
    if "ramp_mm" in spec and "ramp_up_mm" in spec and "ramp_down_mm" in spec:
        problems.append(Problem("has no effect: ramp_up_mm and ramp_down_mm are both given; drop one of the three",
                                key=f"{where}.ramp_mm"))
    if "ramp_mm" not in spec:
        del s["ramp_mm"]
    return problems


def _check_consistency(s: dict, where: str) -> list[Problem]:
    """Problems between keys (each key on its own is already valid)."""
    problems = [Problem(f"must be <= {high}, got {s[key]!r}", key=f"{where}.{key}")
                for key, high in MAX_COUNTS.items() if key in s and s[key] > high]
    if problems:
        return problems
    length_m = course_length(s)
    if not length_m <= MAX_COURSE_M:
        key = next((k for k in ("spacing_m", "length_m", "wavelength_m", "run_in_m", "run_out_m")
                    if k in s and s[k] * s.get("count", s.get("cycles", 1)) >= length_m / 3), "length_m")
        return [Problem(f"makes a course of {length_m:.4g} m; at most {MAX_COURSE_M:g} m", key=f"{where}.{key}")]
    if s["kind"] == "iso8608" and s["length_m"] / s["dx_m"] > MAX_ROAD_POINTS:
        return [Problem(f"gives {s['length_m'] / s['dx_m']:.3g} road points; at most {MAX_ROAD_POINTS}",
                        key=f"{where}.dx_m")]
    if s["kind"] == "bumps" and s["count"] > 1:
        base_m = _bump_base_m(s)
        if s["spacing_m"] <= base_m:
            problems.append(Problem(
                f"must exceed the bump base ramp_up + top + ramp_down = {base_m:g} m "
                f"so that bumps do not overlap, got {s['spacing_m']!r}",
                key=f"{where}.spacing_m"))
    if s["kind"] == "iso8608":
        if s["dx_m"] * 4 > s["length_m"]:
            problems.append(Problem(f"must be <= length_m / 4, got {s['dx_m']!r}",
                                    key=f"{where}.dx_m"))
        if 1.0 / (2.0 * s["dx_m"]) <= ISO8608_BAND_CYCLES_PER_M[0]:
            problems.append(Problem("Nyquist frequency below the ISO 8608 band",
                                    key=f"{where}.dx_m"))
    return problems


def _bump_base_m(s: dict) -> float:
    return (s["ramp_up_mm"] + s["top_mm"] + s["ramp_down_mm"]) / 1000.0


# ------------------------------------------------------------------ layout

def obstacle_windows(s: dict) -> list[tuple[float, float]]:
    if s["kind"] == "bumps":
        base_m = _bump_base_m(s)
        starts = [s["run_in_m"] + i * s["spacing_m"] for i in range(s["count"])]
        return [(x0, x0 + base_m) for x0 in starts]
    if s["kind"] == "step":
        return [(s["run_in_m"], s["run_in_m"] + STEP_RISE_M)]
    if s["kind"] == "sine":
        return [(s["run_in_m"], s["run_in_m"] + s["cycles"] * s["wavelength_m"])]
    return []


def course_length(s: dict) -> float:
    if s["kind"] == "flat":
        return s["length_m"]
    if s["kind"] == "iso8608":
        return s["run_in_m"] + s["length_m"]
    return obstacle_windows(s)[-1][1] + s["run_out_m"]
