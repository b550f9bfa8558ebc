"""A run's identity: the run_id, a content hash of everything that makes its result.

A run_id hashes the resolved run spec (by value, see ``config.runspec.resolve``),
the model code version and the Exudyn version, so equal simulations (the
reference at two levels of an eccentric-only factor) share one and run once,
and any change that can move a number gives a new one.
"""
from __future__ import annotations

import hashlib
import json
import math

from . import code_version
from .worker import DEFAULT_SIMULATE


def canonical(value):
    """JSON-able form in which equal values are equal text (30 and 30.0 alike)."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()
    if isinstance(value, dict):
        return {str(k): canonical(v) for k, v in sorted(value.items(), key=lambda kv: str(kv[0]))}
    if isinstance(value, (list, tuple)):
        if all(type(v) is float for v in value):  # curves and tables: the bulk of a spec
            return [repr(v) if math.isfinite(v) else str(v) for v in value]
        return [canonical(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return repr(float(value)) if math.isfinite(value) else str(float(value))
    raise TypeError(f"run spec holds a {type(value).__name__}, which is not plain data")


def run_id(spec: dict, simulate: str | None = None) -> str:
    """Content hash of a run: spec, model code, Exudyn (and a non-default simulate)."""
    payload = {"spec": canonical(spec), "model": code_version.model_version(),
               "exudyn": code_version.exudyn_version()}
    if simulate and simulate != DEFAULT_SIMULATE:
        payload["simulate"] = simulate  # a test double's numbers never pose as the model's
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:20]
