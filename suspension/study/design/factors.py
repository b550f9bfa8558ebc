"""A design factor's levels and bounds, and the scalar checks every design shares.

See :mod:`.design` for the factor specifications; errors are ValueError with
a message naming the factor. Shared by the grid, sampling and SALib designs
and the replicate checks, so none of them imports another's helpers.
"""
from __future__ import annotations

from typing import Any

import math
import numbers

import numpy as np

#: Methods that sample {low, high} bounds (the designs' own list starts from this one).
SAMPLING_METHODS = ("latin_hypercube", "sobol", "random")

_STEP_TOL = 1e-9


def is_int(x: object) -> bool:
    """True for integers, excluding ``bool`` (YAML ``true`` is not a level 1)."""
    return isinstance(x, numbers.Integral) and not isinstance(x, (bool, np.bool_))


def is_number(x: object) -> bool:
    """True for real numbers, excluding ``bool``."""
    return isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))


def is_scalar(x: object) -> bool:
    """True for values allowed as a level: numbers, strings and booleans."""
    return isinstance(x, (numbers.Real, str, bool, np.bool_))


def plain(x: Any) -> Any:
    """Convert a numpy scalar to the matching Python scalar.

    Downstream code serialises points (YAML/CSV/JSON), which chokes on
    numpy types.
    """
    return x.item() if isinstance(x, np.generic) else x


def finite(name: str, key: str, x: Any) -> float:
    """Return ``x`` as a float, or raise if it is not a finite number."""
    if not is_number(x) or not math.isfinite(float(x)):
        raise ValueError(f"factor {name!r}: {key} must be a finite number, got {x!r}")
    return float(x)


def _normalise_levels(name: str, values) -> list:
    """Apply the type rules of the module docstring to a list of levels."""
    values = [plain(v) for v in values]
    for v in values:
        if not is_scalar(v):
            raise ValueError(f"factor {name!r}: level {v!r} is not a scalar")
    if all(is_int(v) for v in values):
        return [int(v) for v in values]
    if all(is_number(v) for v in values):
        bad = [v for v in values if not math.isfinite(float(v))]
        if bad:  # every bad level in one message, not one per pass
            raise ValueError(f"factor {name!r}: level{'s' if len(bad) > 1 else ''} must be finite numbers, "
                             f"got {', '.join(map(repr, bad))}")
        return [float(v) for v in values]
    return values


# --- factor levels ---------------------------------------------------------
def _step_levels(name: str, spec: dict) -> list:
    """Levels of a ``{start, stop, step}`` spec, ``stop`` included."""
    start = finite(name, "start", spec["start"])
    stop = finite(name, "stop", spec["stop"])
    step = finite(name, "step", spec["step"])
    if step == 0.0:
        raise ValueError(f"factor {name!r}: step must be non-zero")
    ratio = (stop - start) / step
    if ratio < -_STEP_TOL:
        raise ValueError(f"factor {name!r}: step points away from stop")
    count = int(math.floor(ratio + _STEP_TOL)) + 1
    if all(is_int(spec[k]) for k in ("start", "stop", "step")):
        return [int(spec["start"]) + i * int(spec["step"]) for i in range(count)]
    levels = [start + i * step for i in range(count)]
    # Snap the last level onto stop so 0..1 step 0.1 ends at 1.0, not 0.9999...
    if abs(levels[-1] - stop) <= _STEP_TOL * abs(step):
        levels[-1] = stop
    return levels


def _linspace_levels(name: str, spec: dict) -> list:
    """Levels of a ``{start, stop, num}`` spec (both ends included)."""
    start = finite(name, "start", spec["start"])
    stop = finite(name, "stop", spec["stop"])
    num = plain(spec["num"])
    if not is_int(num) or num < 1:
        raise ValueError(f"factor {name!r}: num must be an integer >= 1, got {num!r}")
    return [float(v) for v in np.linspace(start, stop, int(num))]


def factor_levels(spec: Any, name: str = "?") -> list:
    """Levels of one grid factor.

    Parameters
    ----------
    spec : list, dict or scalar
        ``[v, ...]``, ``{start, stop, num}``, ``{start, stop, step}`` or a
        scalar constant (one level).
    name : str, optional
        Factor name, used only in error messages.

    Returns
    -------
    list
        The levels, in order, as Python scalars.

    Raises
    ------
    ValueError
        Empty list, ``num < 1``, zero or wrong-signed step, bounds given
        (those belong to sampling methods), or an unrecognised spec.
    """
    spec = plain(spec)
    if isinstance(spec, (list, tuple)):
        if not spec:
            raise ValueError(f"factor {name!r}: empty list of levels")
        return _normalise_levels(name, spec)
    if isinstance(spec, dict):
        if set(spec) == {"start", "stop", "num"}:
            return _linspace_levels(name, spec)
        if set(spec) == {"start", "stop", "step"}:
            return _step_levels(name, spec)
        if set(spec) == {"low", "high"}:
            raise ValueError(
                f"factor {name!r}: low/high bounds need a sampling method "
                f"({', '.join(SAMPLING_METHODS)})")
        raise ValueError(
            f"factor {name!r}: expected start/stop/num, start/stop/step or "
            f"low/high, got keys {sorted(spec)}")
    if is_scalar(spec):
        return _normalise_levels(name, [spec])
    raise ValueError(f"factor {name!r}: unsupported specification {spec!r}")


def level_count(spec: Any) -> int:
    """Levels of one factor from its spec's arithmetic, without making them (1 if malformed)."""
    spec = plain(spec)
    if isinstance(spec, (list, tuple)):
        return max(1, len(spec))
    if not isinstance(spec, dict):
        return 1
    try:
        if set(spec) == {"start", "stop", "num"} and is_int(plain(spec["num"])):
            return max(1, int(spec["num"]))
        if set(spec) == {"start", "stop", "step"}:
            ratio = (float(spec["stop"]) - float(spec["start"])) / float(spec["step"])
            return max(1, int(math.floor(ratio + _STEP_TOL)) + 1) if math.isfinite(ratio) else 1
    except (TypeError, ValueError, ZeroDivisionError, OverflowError):
        return 1
    return 1


def factor_bounds(name: str, spec: dict) -> tuple[float, float]:
    """Validated ``(low, high)`` of a continuous factor."""
    low = finite(name, "low", spec["low"])
    high = finite(name, "high", spec["high"])
    if not low < high:
        raise ValueError(f"factor {name!r}: low ({low:g}) must be < high ({high:g})")
    return low, high
