"""Typed, ranged, documented keys and the validation of a flat key -> value map.

A schema is an ordered mapping of dotted key paths to :class:`Field`. Validation
collects every problem of a document (unknown key with a suggestion, missing
key, wrong type, value out of range) and raises them together, so that a user
fixes a file in one pass.
"""
from __future__ import annotations

import difflib
import math
from dataclasses import dataclass
from typing import Any, Mapping

from suspension.core.errors import ConfigError, Problem

_TYPE_NAMES = {float: "a number", int: "an integer", str: "a string", bool: "true or false", list: "a list"}
#: Bounds by meaning for a key without a stated upper bound, by its unit: no part of a motorcycle,
#: its bench or its road is beyond these, and each keeps the arithmetic and the grids finite
#: (1e308 mm overflowed a length, 1e7 mm of travel made a 3.4 GB curve grid).
PHYSICAL_LIMITS = {"mm": 5000.0, "m": 10000.0, "N": 1e6, "N/mm": 1e5, "N/m": 1e9, "N s/m": 1e7, "kg": 5000.0,
                   "kg m^2": 1e3, "kg/m^3": 1e5, "MPa": 1e6, "s": 1e5, "Hz": 1e5, "m/s": 200.0, "km/h": 400.0,
                   "deg": 3600.0, "": 1e6}


@dataclass(frozen=True)
class Field:
    """One key of a template: its type, unit, allowed range and meaning."""

    type: type = float
    unit: str = ""
    low: float | None = None          # allowed range; None = open
    high: float | None = None
    low_open: bool = False            # True: value must be > low (not >=)
    high_open: bool = False
    required: bool = True
    default: Any = None
    choices: tuple = ()
    doc: str = ""

    def limit(self) -> float | None:
        """The bound by meaning (:data:`PHYSICAL_LIMITS`) of a number key without its own upper bound."""
        if self.type is not float or self.high is not None or self.choices:
            return None
        return PHYSICAL_LIMITS.get(self.unit)

    def range_text(self) -> str:
        if self.choices:
            return " | ".join(str(c) for c in self.choices)
        limit = self.limit()
        if limit is not None:
            lo = f"{'(' if self.low_open else '['}{self.low:g}" if self.low is not None else f"[-{limit:g}"
            return f"{lo}, {limit:g}]"
        if self.low is None and self.high is None:
            return "any"
        lo = "" if self.low is None else f"{'(' if self.low_open else '['}{self.low:g}"
        hi = "" if self.high is None else f"{self.high:g}{')' if self.high_open else ']'}"
        if self.low is not None and self.high is not None:
            return f"{lo}, {hi}"
        if self.low is not None:
            return f"{'>' if self.low_open else '>='} {self.low:g}"
        return f"{'<' if self.high_open else '<='} {self.high:g}"

    def check(self, value: Any) -> str | None:
        """Return a problem text for ``value``, or None when it is acceptable."""
        if self.type in (float, int):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return f"must be {_TYPE_NAMES[self.type]}, got {value!r}"
            if self.type is int and not float(value).is_integer():
                return f"must be an integer, got {value!r}"
            if not math.isfinite(value):
                return f"must be finite, got {value!r}"
            if self.low is not None and (value <= self.low if self.low_open else value < self.low):
                return f"must be {'>' if self.low_open else '>='} {self.low:g}, got {value:g}"
            if self.high is not None and (value >= self.high if self.high_open else value > self.high):
                return f"must be {'<' if self.high_open else '<='} {self.high:g}, got {value:g}"
            limit = self.limit()
            if limit is not None and abs(value) > limit:
                unit = f" {self.unit}" if self.unit else ""
                return f"must be within {self.range_text()}{unit} (a bound by meaning), got {value:g}"
        elif self.type is list:
            if not isinstance(value, list):
                return f"must be a list, got {value!r}"
        elif not isinstance(value, self.type):
            return f"must be {_TYPE_NAMES.get(self.type, self.type.__name__)}, got {value!r}"
        if self.choices and value not in self.choices:
            return f"must be one of {', '.join(map(str, self.choices))}; got {value!r}"
        return None


Schema = dict  # dotted path -> Field


def suggest(key: str, known: list[str]) -> str:
    """' did you mean ...?' for the closest known key, or ''."""
    leaf = key.rsplit(".", 1)[-1]
    by_leaf = {k.rsplit(".", 1)[-1]: k for k in known}
    close = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
    if not close:
        leaves = difflib.get_close_matches(leaf, list(by_leaf), n=1, cutoff=0.6)
        close = [by_leaf[leaves[0]]] if leaves else []
    if not close:
        return ""
    hint = close[0]
    # Show only the part that differs when the parents agree: the line names the key already.
    if hint.rsplit(".", 1)[0] == key.rsplit(".", 1)[0] and "." in key:
        hint = hint.rsplit(".", 1)[-1]
    return f"; did you mean '{hint}'?"


def validate(flat: dict[str, Any], schema: Schema, *, file: str | None = None,
             lines: Mapping[str, int | None] | None = None, prefix: str = "",
             ignore: tuple[str, ...] = ()) -> tuple[dict[str, Any], list[Problem]]:
    """Check ``flat`` against ``schema``; return (values with defaults, problems).

    ``prefix`` is prepended to key names in messages (e.g. 'design.factors.').
    Keys starting with one of ``ignore`` are passed through unchecked.
    """
    lines = lines or {}
    problems: list[Problem] = []
    out: dict[str, Any] = {}
    known = list(schema)
    parents = {k.rsplit(".", 1)[0] for k in known if "." in k}
    for key, value in flat.items():
        if key.startswith(ignore):
            out[key] = value
            continue
        line = _line_of(key, lines)
        if key not in schema:
            if key in parents:
                problems.append(Problem("must be a mapping of keys", file, line, prefix + key))
            else:
                problems.append(Problem(f"unknown key{suggest(key, known)}", file, line, prefix + key))
            continue
        text = schema[key].check(value)
        if text:
            problems.append(Problem(text, file, line, prefix + key))
        out[key] = value
    for key, fld in schema.items():
        if key in out:
            continue
        if fld.required and fld.default is None:
            parent = key.rsplit(".", 1)[0] if "." in key else ""
            line = _line_of(parent, lines) if parent else None
            problems.append(Problem("missing key", file, line, prefix + key))
        elif fld.default is not None:
            out[key] = fld.default
    return out, problems


def _line_of(key: str, lines: Mapping[str, int | None]) -> int | None:
    """Line of ``key`` or of its nearest parent present in the file."""
    while key:
        if key in lines:
            return lines[key]
        key = key.rsplit(".", 1)[0] if "." in key else ""
    return None


def raise_if(problems: list[Problem]) -> None:
    if problems:
        raise ConfigError(sorted(problems, key=lambda p: (p.file or "", p.line or 0)))
