"""The kinetostatic numbers a run starts from, computed once per geometry in a process.

Every run asks for the feasibility over the travel, the static sag, the
positions at the start and the links' masses; for the eccentric that was four
loop-closure solves (a cost of the same order as a short run), and a study's runs, a bench's
repetitions and a worker's queue share them whenever only the scenario, the
solver or the damper changes. Each answer is cached keyed on the *whole*
parameter dict (every key, exact values), so a different value of any
parameter -- geometry or not -- is a different entry: a cached answer is always
what the same inputs computed. Arrays come back read-only and dicts as copies,
so no caller can change a cached entry. Parameters that cannot be hashed
(none today) bypass the cache.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Any, Callable, Mapping

import numpy as np

from suspension import kinetostatics
from suspension.kinetostatics.feasibility import Feasibility
from suspension.kinetostatics import masses
from suspension.kinetostatics.masses import link_properties as _link_properties
from suspension.core.value_keys import value_key

#: Geometries kept per process (each entry is a few kB).
MAX_GEOMETRIES = 256


def _key(params: dict):
    # By value and type, in the dict's order: the same params resolved twice come in the
    # same order, and another order is only a miss. None (no caching) for a -0.0 or a
    # value that is not a plain scalar.
    return value_key(params)


def _as_params(key) -> dict:
    return dict(key[0])


def _cached(compute: Callable, params: dict, cache: Callable, *extra):
    key = _key(params)
    return compute(params, *extra) if key is None else cache(key, *extra)


def _frozen(points: dict) -> dict:
    out = {}
    for name, xy in points.items():
        a = np.array(xy, dtype=float)
        a.flags.writeable = False
        out[name] = a
    return out


# ------------------------------------------------------------ computations

def _feasibility(params: dict) -> Feasibility:
    return kinetostatics.check(params)


def _sag(params: dict) -> tuple[float, float]:
    return kinetostatics.sag_and_rate(params)


def _positions(params: dict, wt_mm: float) -> tuple[dict, float]:
    # A geometry that closes over its travel is solved on the full travel's coarse curve,
    # the one its feasibility check and sag scanned (one scan a geometry); one that does
    # not on its own, as kinetostatics.positions would.
    # At the sag, the solve that found it has them (the same numbers as solving the sag's WT again).
    span = kinetostatics.travel_span_mm(params) if feasibility(params).feasible else None
    known = kinetostatics.known_sag_solution(params) if span is not None else None
    sol: Mapping[str, Any]
    if known is not None and known[1] is not None and known[0] == wt_mm:
        sol = known[1]
    else:
        sol = kinetostatics.positions(params, [wt_mm], span)
    return _frozen({k: v[0] for k, v in sol["points"].items()}), float(sol["shock_length_mm"][0])


@lru_cache(maxsize=MAX_GEOMETRIES)
def _feasibility_c(key) -> Feasibility:
    return _feasibility(_as_params(key))


@lru_cache(maxsize=MAX_GEOMETRIES)
def _sag_c(key) -> tuple[float, float]:
    return _sag(_as_params(key))


@lru_cache(maxsize=4 * MAX_GEOMETRIES)  # the start and full extension of each geometry, and a release point
def _positions_c(key, wt_mm: float) -> tuple[dict, float]:
    return _positions(_as_params(key), wt_mm)


# ------------------------------------------------------------ public

def feasibility(params: dict) -> Feasibility:
    """``kinetostatics.check(params)`` (a frozen dataclass)."""
    return _cached(_feasibility, params, _feasibility_c)


def sag_mm(params: dict) -> float:
    """``kinetostatics.sag_mm(params)`` [mm]."""
    return _cached(_sag, params, _sag_c)[0]


def wheel_rate_at_sag_N_per_mm(params: dict) -> float:
    """The kinetostatic wheel rate at :func:`sag_mm` [N/mm]; NaN where the sag is 0 or NaN."""
    return _cached(_sag, params, _sag_c)[1]


def positions_mm(params: dict, wt_mm: float) -> tuple[dict[str, np.ndarray], float]:
    """Mechanism points at wheel travel ``wt_mm`` in frame millimetres (name -> read-only (2,)) and the shock length [mm].

    ``kinetostatics.positions(params, [wt_mm], span)``, with the full travel's
    span (``kinetostatics.travel_span_mm``) for a geometry that closes over it.
    """
    points, length_mm = _cached(_positions, params, _positions_c, float(wt_mm))
    return dict(points), length_mm


def link_properties(params: dict) -> dict[str, Any]:
    """``kinetostatics.masses.link_properties(params, span)``, a copy (remembered there).

    ``span`` as in :func:`positions_mm`: the full travel's for a geometry that
    closes over it, so the table and the wheel columns' share one solve. Copied
    level by level, not deep-copied (a deep copy would be paid on every build).
    """
    return _link_properties(params, kinetostatics.travel_span_mm(params) if feasibility(params).feasible else None)


def clear() -> None:
    """Forget every cached geometry (tests)."""
    for f in (_feasibility_c, _sag_c, _positions_c):
        f.cache_clear()
    kinetostatics.forget()
    masses.forget()
