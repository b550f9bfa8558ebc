"""Two small sections of a study file: ``tags`` and the nightly gate's ``nightly`` tolerances.

Each function adds its problems to the study (``study.problem(message, key)``)
and sets its attribute, like the sections :mod:`.studies` parses itself.
"""
from __future__ import annotations

from .schema import suggest


def parse_tags(study, value) -> None:
    if not isinstance(value, list) or not all(isinstance(t, str) and t for t in value):
        study.problem("must be a list of names", "tags")
        return
    study.tags = list(value)


def parse_nightly(study, value) -> None:
    """The nightly gate's tolerances: ``{tolerances: {metric: '1%' | '0.5mm'}, default: '0.5%'}``."""
    if value is None:
        return
    if not isinstance(value, dict):
        study.problem("must be a mapping with tolerances and default", "nightly")
        return
    from ..metrics import METRIC_NAMES
    from .tolerances import gate

    for key in value:
        if key not in ("tolerances", "default"):
            study.problem(f"unknown key{suggest(key, ['tolerances', 'default'])}", f"nightly.{key}")
    if not isinstance(value.get("tolerances", {}), dict):
        study.problem("must be a mapping of metric to tolerance", "nightly.tolerances")
        return
    for key, message in gate(value, METRIC_NAMES)[1]:
        study.problem(message, key)
    study.nightly = dict(value)
