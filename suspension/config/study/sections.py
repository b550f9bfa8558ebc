"""Small sections of a study file: ``tags``, the nightly gate's ``nightly`` tolerances, ``analysis`` limits.

Each function adds its problems to the study (``study.problem(message, key)``)
and sets its attribute, like the sections :mod:`.studies` parses itself.
"""
from __future__ import annotations

from typing import Any, Sequence

from suspension.config.limits import FORMS, number, split_limit
from suspension.core.fields import suggest


def keyed_block(study: Any, value: object, section: str, keys: Sequence[str], shape: str) -> dict | None:
    """``value`` when it is a mapping, each key outside ``keys`` reported with a suggestion; else None.

    A block that is not a mapping is one problem, "must be a mapping with ``shape``";
    its keys are then not looked at.
    """
    if not isinstance(value, dict):
        study.problem(f"must be a mapping with {shape}", section)
        return None
    for key in value:
        if key not in keys:
            study.problem(f"unknown key{suggest(str(key), list(keys))}", f"{section}.{key}")
    return value


def parse_tags(study: Any, value: object) -> None:
    if not isinstance(value, list) or not all(isinstance(t, str) and t for t in value):
        study.problem("must be a list of names", "tags")
        return
    study.tags = list(value)


def parse_nightly(study: Any, value: object) -> None:
    """The nightly gate's tolerances: ``{tolerances: {metric: '1%' | '0.5mm'}, default: '0.5%'}``."""
    if value is None:
        return
    block = keyed_block(study, value, "nightly", ("tolerances", "default"), "tolerances and default")
    if block is None:
        return
    from suspension.signals.metrics import METRIC_NAMES
    from suspension.config.tolerances import gate

    if not isinstance(block.get("tolerances", {}), dict):
        study.problem("must be a mapping of metric to tolerance", "nightly.tolerances")
        return
    for key, message in gate(block, METRIC_NAMES)[1]:
        study.problem(message, key)
    study.nightly = dict(block)


#: Most limits an ``analysis:`` block may hold (each is a pass over the table).
MAX_LIMITS = 50


def parse_analysis(study: Any, value: object) -> None:
    """``analysis: {constraints: {column: "<= X" | ">= X" | "LOW .. HIGH"}}``, X a number.

    The grammar of ``optimize.constraints`` (:mod:`.limits`); the report keeps
    rows that break a limit off its Pareto front and best rows. Bounds are
    numbers: a DoE row's template values are its factors, not one design member's.
    """
    if value is None:
        return
    if not isinstance(value, dict):
        study.problem("must be a mapping with constraints", "analysis")
        return
    for key in value:
        if key != "constraints":
            study.problem(f"unknown key{suggest(key, ['constraints']) or '; the one key here is constraints'}",
                          f"analysis.{key}")
    limits = value.get("constraints", {})
    if not isinstance(limits, dict):
        study.problem(f"must be a mapping of column -> {FORMS}", "analysis.constraints")
        return
    if len(limits) > MAX_LIMITS:
        study.problem(f"at most {MAX_LIMITS} limits, got {len(limits)}", "analysis.constraints")
        return
    from suspension.config.responses import known_responses

    known = known_responses()
    bad = False
    for column, text in limits.items():
        key = f"analysis.constraints.{column}"
        if column not in known:
            study.problem(f"unknown result column '{column}'{suggest(str(column), known)}", key)
            bad = True
            continue
        split = split_limit(text)
        if split is None:
            study.problem(f"must be {FORMS} (X a number), got {text!r}", key)
            bad = True
            continue
        pairs, between = split
        maybe = [number(b) for _, b in pairs]
        bounds = [b for b in maybe if b is not None]
        if len(bounds) < len(maybe):
            study.problem(f"the bound must be a number, got {text!r}", key)
            bad = True
        elif between and not bounds[0] < bounds[1]:
            study.problem(f"needs LOW < HIGH, got {text!r}", key)
            bad = True
    if not bad:
        study.analysis = {"constraints": dict(limits)}


def section_int(study: Any, value: dict, key: str, low: int, high: int, section: str, *, default: Any = None,
                missing_at: str | None = None) -> Any:
    """``value[key]``, an integer in [low, high], or ``default`` with the problem added to ``study``.

    A missing key is a problem only without a ``default`` (reported at
    ``missing_at``, else ``section.key``); a present key of another type or
    range always is. Shared by the optimize: and uncertainty: blocks.
    """
    where = f"{section}.{key}"
    if key not in value:
        if default is None:
            study.problem("missing key", missing_at or where)
        return default
    v = value[key]
    if isinstance(v, bool) or not isinstance(v, int) or not low <= v <= high:
        study.problem(f"must be an integer in [{low}, {high}], got {v!r}", where)
        return default
    return v
