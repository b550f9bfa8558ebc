"""Tolerances of a study's nightly gate: ``1%`` (relative) or ``0.5mm`` (absolute).

An absolute tolerance carries the unit of the metric it applies to, read from
the metric's name (``sag_mm`` -> mm), so that ``sag_mm: 0.5N`` is caught as
a mistake instead of silently compared.
"""
from __future__ import annotations

from typing import Collection

import math
import re
from dataclasses import dataclass

DEFAULT_RELATIVE = 0.005  # 0.5 %: a little above solver noise

_PATTERN = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(%|[A-Za-z][A-Za-z0-9_^/]*)?\s*$")


@dataclass(frozen=True)
class Tolerance:
    """|new - old| <= relative * |old| (relative) or <= absolute (absolute)."""

    relative: float | None = None
    absolute: float | None = None

    def allows(self, old: float, new: float) -> bool:
        """True when ``new`` is within tolerance of ``old``; two NaNs are equal."""
        if math.isnan(old) and math.isnan(new):
            return True
        if math.isnan(old) or math.isnan(new):
            return False
        if self.absolute is not None:
            return abs(new - old) <= self.absolute
        return abs(new - old) <= (self.relative or 0.0) * abs(old)

    def text(self) -> str:
        return f"{100 * (self.relative or 0.0):g}%" if self.absolute is None else f"{self.absolute:g}"


def metric_unit(metric: str) -> str:
    """Unit suffix of a metric name: ``sag_mm`` -> ``mm``, ``wheel_acc_max_ms2`` -> ``ms2``."""
    return metric.rsplit("_", 1)[-1] if "_" in metric else ""


def parse(text: object, metric: str | None = None) -> Tolerance:
    """Parse ``'1%'``, ``'0.5mm'`` or a bare number (relative fraction); ValueError if malformed."""
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        if text < 0:
            raise ValueError(f"must be >= 0, got {text}")
        return Tolerance(relative=float(text))
    m = _PATTERN.match(str(text)) if isinstance(text, str) else None
    if not m:
        raise ValueError(f"must look like '1%' or '0.5mm', got {text!r}")
    value, unit = float(m.group(1)), m.group(2)
    if unit == "%":
        return Tolerance(relative=value / 100.0)
    if unit is None:
        return Tolerance(relative=value)
    if metric is not None and unit != metric_unit(metric):
        raise ValueError(f"unit '{unit}' does not match the metric's unit '{metric_unit(metric)}'")
    return Tolerance(absolute=value)


def gate(spec: dict | None, metrics: Collection[str]) -> tuple[dict[str, Tolerance], list[tuple[str, str]]]:
    """Tolerance per metric from a study's ``nightly`` block, and the problems found.

    ``spec`` is ``{tolerances: {metric: tol}, default: tol}`` (all optional).
    Returns ({metric: Tolerance}, [(key, message)]).
    """
    spec = spec or {}
    problems = []
    try:
        default = parse(spec.get("default", DEFAULT_RELATIVE))
        if default.absolute is not None:
            raise ValueError("the default must be relative (e.g. '0.5%')")
    except ValueError as err:
        problems.append(("nightly.default", str(err)))
        default = Tolerance(relative=DEFAULT_RELATIVE)
    out = {m: default for m in metrics}
    for metric, text in (spec.get("tolerances") or {}).items():
        if metric not in out:
            from suspension.core.fields import suggest

            problems.append((f"nightly.tolerances.{metric}", f"unknown metric{suggest(metric, list(out))}"))
            continue
        try:
            out[metric] = parse(text, metric)
        except ValueError as err:
            problems.append((f"nightly.tolerances.{metric}", str(err)))
    return out, problems
