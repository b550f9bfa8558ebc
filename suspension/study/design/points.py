"""Expand a study's ``design:`` block into an ordered list of design points.

The block arrives as a plain dict (already parsed; file/line mapping of errors
is the config layer's job). Every error this module can detect on its own is
raised as :class:`ValueError` with a short message naming the offending
factor or key.

Factor specifications
---------------------
``[v0, v1, ...]``
    Explicit levels. In a sampling design these are *categorical*: a unit
    sample ``u`` picks ``values[min(int(u * len), len - 1)]``.
``{"start", "stop", "num"}``
    ``num`` evenly spaced float levels, both ends included (``numpy.linspace``).
``{"start", "stop", "step"}``
    ``start, start + step, ...`` up to ``stop`` inclusive (within 1e-9 of a
    step, so float round-off never drops the last level).
``{"low", "high"}``
    Continuous bounds; sampling methods only.
scalar
    A constant: one level in grid designs, no sampling dimension otherwise.

Grid specs (list, start/stop/num, start/stop/step) used in a sampling design
are categorical over their levels.

Types: all-``int`` levels (explicit, or start/stop/step with int arguments)
stay ``int``; other numeric levels, linspace and sampled values are ``float``;
strings/mixed lists are kept as given; numpy scalars become Python scalars.

Point numbering is positional: callers number points ``0 .. n-1``.
"""
from __future__ import annotations

import itertools
import math
import warnings
from typing import Any

import numpy as np
from scipy.stats import qmc

from suspension.study.design.factors import (SAMPLING_METHODS, factor_bounds, factor_levels, is_int, is_number, is_scalar, level_count,
                      plain)
from suspension.study.design.salib import salib_points

GRID_METHODS = ("full_factorial", "zip")
#: Sensitivity designs, built by SALib in :mod:`suspension.study.design.salib`.
SALIB_METHODS = ("saltelli", "morris")
METHODS = GRID_METHODS + ("list",) + SAMPLING_METHODS + SALIB_METHODS

# --- grid designs ----------------------------------------------------------
def _full_factorial(factors: dict) -> list[dict]:
    """Cartesian product of the levels; the LAST factor varies fastest.

    This is ``itertools.product`` order, i.e. nested loops written in file
    order, so the design table reads like an odometer.
    """
    names = list(factors)
    levels = [factor_levels(factors[n], n) for n in names]
    return [dict(zip(names, combo)) for combo in itertools.product(*levels)]


def _zip(factors: dict) -> list[dict]:
    """Element-wise pairing; scalar constants are broadcast to every point."""
    names = list(factors)
    levels = {n: factor_levels(factors[n], n) for n in names}
    varying = {n: lv for n, lv in levels.items() if not is_scalar(plain(factors[n]))}
    if not varying:
        return [{n: lv[0] for n, lv in levels.items()}]
    lengths = {n: len(lv) for n, lv in varying.items()}
    length = next(iter(lengths.values()))
    for n, k in lengths.items():
        if k != length:
            first = next(iter(lengths))
            raise ValueError(
                f"zip design: factor {n!r} has {k} levels but {first!r} has {length}")
    return [{n: (levels[n][i] if n in varying else levels[n][0]) for n in names}
            for i in range(length)]


def _rows(rows) -> list[dict]:
    """Points of a ``list`` design, as given (numpy scalars made plain)."""
    if not isinstance(rows, (list, tuple)) or not rows:
        raise ValueError("list design: rows must be a non-empty list")
    points = []
    for i, row in enumerate(rows):
        if not isinstance(row, dict):
            raise ValueError(f"list design: row {i} is not a mapping")
        point = {}
        for name, value in row.items():
            value = plain(value)
            if not isinstance(name, str) or not is_scalar(value):
                raise ValueError(f"list design: row {i}, factor {name!r}: bad entry")
            point[name] = float(value) if is_number(value) and not is_int(value) else value
        points.append(point)
    return points


# --- sampling designs ------------------------------------------------------
def unit_sample(method: str, n: int, d: int, seed: int) -> np.ndarray:
    """Deterministic ``(n, d)`` sample of the unit hypercube ``[0, 1)^d``.

    Parameters
    ----------
    method : {"latin_hypercube", "sobol", "random"}
    n : int
        Number of samples (>= 1).
    d : int
        Number of dimensions (>= 1).
    seed : int
        Non-negative seed; passed as scipy's ``rng=`` (``seed=`` is the
        legacy keyword scheduled for deprecation).

    Notes
    -----
    Sobol uses ``random_base2`` when ``n`` is a power of two. Otherwise it
    draws ``random(n)``: the balance properties are weaker but the points are
    still valid and deterministic, so scipy's warning about it is silenced on
    purpose rather than surfaced to every user of a 100-sample study.
    """
    if method == "latin_hypercube":
        return qmc.LatinHypercube(d, rng=seed).random(n)
    if method == "sobol":
        engine = qmc.Sobol(d, scramble=True, rng=seed)
        if n & (n - 1) == 0:
            return engine.random_base2(n.bit_length() - 1)
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=".*balance properties of Sobol.*")
            return engine.random(n)
    if method == "random":
        return np.random.default_rng(seed).random((n, d))
    raise ValueError(f"unknown sampling method {method!r}")


def _pick(values: list, u: float):
    """Categorical level selected by unit sample ``u`` (u = 1 maps to the last)."""
    return values[min(int(u * len(values)), len(values) - 1)]


def _classify(factors: dict) -> tuple[dict, list]:
    """Split sampling factors into constants and sampled columns.

    Returns
    -------
    constants : dict
        ``name -> value`` for scalar factors (they use no dimension).
    columns : list of (name, kind, payload)
        ``kind`` is ``"continuous"`` with ``(low, high)`` or
        ``"categorical"`` with the list of levels; one sample dimension each,
        in factor order.
    """
    constants: dict[str, Any] = {}
    columns: list[tuple[str, str, Any]] = []
    for name, spec in factors.items():
        spec = plain(spec)
        if isinstance(spec, dict) and set(spec) == {"low", "high"}:
            columns.append((name, "continuous", factor_bounds(name, spec)))
        elif isinstance(spec, (list, tuple, dict)):
            columns.append((name, "categorical", factor_levels(spec, name)))
        else:
            constants[name] = factor_levels(spec, name)[0]
    return constants, columns


def _sampled(method: str, design: dict, factors: dict) -> list[dict]:
    """Points of a latin_hypercube / sobol / random design."""
    n = plain(design.get("samples"))
    if not is_int(n) or n < 1:
        raise ValueError(f"{method} design: samples must be an integer >= 1, got {n!r}")
    seed = plain(design.get("seed"))
    if not is_int(seed) or seed < 0:
        raise ValueError(f"{method} design: seed must be an integer >= 0, got {seed!r}")
    constants, columns = _classify(factors)
    if not columns:
        return [dict(constants) for _ in range(n)]
    unit = unit_sample(method, int(n), len(columns), int(seed))
    cont = [j for j, (_, kind, _) in enumerate(columns) if kind == "continuous"]
    values = unit.copy()
    if cont:
        lows = [columns[j][2][0] for j in cont]
        highs = [columns[j][2][1] for j in cont]
        # Clip: low + u*(high-low) may overshoot high by an ulp in floats.
        values[:, cont] = np.clip(qmc.scale(unit[:, cont], lows, highs), lows, highs)
    points = []
    for i in range(n):
        point = {name: (float(values[i, j]) if kind == "continuous"
                        else _pick(payload, float(unit[i, j])))
                 for j, (name, kind, payload) in enumerate(columns)}
        # Rebuild in file order so constants sit where they were declared.
        points.append({name: constants.get(name, point.get(name)) for name in factors})
    return points


# --- public entry points ---------------------------------------------------
def size(design: dict | None) -> int:
    """Number of points :func:`expand` would make, from the design's arithmetic alone.

    Checked against a study's ``execution.max_runs`` before anything is
    expanded or sampled, so that ``samples: 1000000000`` is a one-line error,
    not a MemoryError. Malformed options count as 1 (their own checks report them).

    Returns
    -------
    int
    """
    if not isinstance(design, dict):
        return 1
    method = design.get("method", "full_factorial")
    factors = design.get("factors") if isinstance(design.get("factors"), dict) else {}

    def option(key, default=1):
        value = plain(design.get(key, default))
        return int(value) if is_int(value) and value >= 1 else 1

    if method == "list":
        rows = design.get("rows")
        return len(rows) if isinstance(rows, list) else 1
    if not factors:
        return 1
    if method == "full_factorial":
        return math.prod(level_count(f) for f in factors.values())
    if method == "zip":
        return max(level_count(f) for f in factors.values())
    bounded = sum(1 for f in factors.values() if isinstance(f, dict) and set(f) == {"low", "high"})
    if method == "saltelli":
        second = design.get("calc_second_order", True) is not False
        return option("samples") * (2 * bounded + 2 if second else bounded + 2)
    if method == "morris":
        return option("trajectories", 2) * (bounded + 1)
    return option("samples")


def expand(design: dict | None) -> list[dict]:
    """Expand a ``design:`` block into its ordered list of points.

    Parameters
    ----------
    design : dict or None
        Keys ``method`` (default ``"full_factorial"``), ``factors`` (ordered
        mapping name -> spec), ``rows`` (``list`` method), ``samples`` and
        ``seed`` (sampling methods); ``saltelli`` and ``morris`` take the
        options documented in :mod:`suspension.study.design.salib`.

    Returns
    -------
    list of dict
        One ``{factor: value}`` per point; the point index is the position.
        ``None`` or no factors gives ``[{}]`` (the base configuration once).
        The same input always gives the same points in the same order.

    Raises
    ------
    ValueError
        Unknown method, unequal zip lengths, ``num < 1``, ``low >= high``,
        ``samples < 1``, missing seed, or a malformed factor spec.
    """
    if design is None:
        return [{}]
    method = design.get("method", "full_factorial")
    if method not in METHODS:
        raise ValueError(f"unknown design method {method!r}; expected one of {', '.join(METHODS)}")
    if method == "list":
        return _rows(design.get("rows"))
    factors = design.get("factors") or {}
    if not isinstance(factors, dict):
        raise ValueError("design: factors must be a mapping")
    for name in factors:
        if not isinstance(name, str) or not name:
            raise ValueError(f"design: factor name {name!r} must be a non-empty string")
    if not factors:
        return [{}]
    if method == "full_factorial":
        return _full_factorial(factors)
    if method == "zip":
        return _zip(factors)
    if method in SALIB_METHODS:
        return salib_points(method, design, factors)
    return _sampled(method, design, factors)
