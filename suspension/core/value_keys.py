"""Typed by-value keys of plain data, for the caches that remember texts and checks by value.

One definition for every floor (config remembers checked roads, study the run_id
and stored texts of a sweep's repeated entries): 1, 1.0 and True stay apart, and
a -0.0 is never remembered, because it equals 0.0 as a key yet writes another text.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Collection, Hashable, TypeVar

#: The types a key or a text is built from directly.
SCALAR_TYPES = frozenset({str, int, float, bool, type(None)})

T = TypeVar("T")


def is_negative_zero(value: object) -> bool:
    """Whether ``value`` is the float -0.0 (equal to 0.0 as a key, yet another text)."""
    return type(value) is float and value == 0.0 and math.copysign(1.0, value) < 0


def negative_zero(values: Collection[object]) -> bool:
    """Whether a -0.0 is among ``values``."""
    if 0.0 not in values:
        return False
    # is_negative_zero inlined: a suspension's ~80 params are scanned on every cached kinetostatic call
    return any(type(v) is float and v == 0.0 and math.copysign(1.0, v) < 0 for v in values)


def value_key(value: Any) -> tuple | None:
    """A typed by-value key (1, 1.0 and True stay apart) of an entry, or None when it is not remembered.

    Scalars; flat tables of scalars (a suspension's params, a tire, the solver, a
    road); tables of lists of scalars (a damper curve). None for anything else
    and when a -0.0 is present (equal to 0.0 as a key, yet another text).
    """
    t = type(value)
    if t in SCALAR_TYPES:
        return None if is_negative_zero(value) else (t, value)
    if t is not dict:
        return None
    values = tuple(value.values())
    types = tuple(map(type, values))
    if SCALAR_TYPES.issuperset(types):
        return None if negative_zero(values) else (tuple(value.items()), types)
    if len(values) > 8 or not all(v is list for v in types):
        return None
    lists = tuple(tuple(v) for v in values)
    if any(not SCALAR_TYPES.issuperset(map(type, v)) or negative_zero(v) for v in lists):
        return None
    return (tuple(value), lists, tuple(tuple(map(type, v)) for v in lists))


class Memo:
    """A bounded per-process memo of ``compute()`` by the value of ``value`` (and a hashable ``extra``).

    What :func:`value_key` cannot key (a -0.0, nested data) is computed afresh,
    never remembered. At ``limit`` entries the memo starts over: a sweep's
    repeated geometries are few, and an unbounded memo would grow with a
    100 000-run study.
    """

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self._entries: dict = {}

    def get(self, value: object, compute: Callable[[], T], extra: Hashable = None) -> T:
        key = value_key(value)
        if key is None:
            return compute()
        key = (key, extra)
        if key not in self._entries:
            if len(self._entries) >= self.limit:
                self._entries.clear()
            self._entries[key] = compute()
        return self._entries[key]

    def peek(self, value, extra=None):
        """What :meth:`get` remembers for ``value`` (and ``extra``), or None, computing nothing."""
        key = value_key(value)
        return None if key is None else self._entries.get((key, extra))

    def clear(self) -> None:
        self._entries.clear()
