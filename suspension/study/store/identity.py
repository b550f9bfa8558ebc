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
from typing import Any, Mapping

from suspension.core.value_keys import SCALAR_TYPES, is_negative_zero, negative_zero, value_key
from suspension.study.store import code_version

#: The production simulate; tests pass another importable target (see runner.run). A run_id
#: names any other target, so a test's rows can never pose as the model's.
DEFAULT_SIMULATE = "suspension.multibody.simulate:simulate"


#: Canonical texts of float lists already seen: every spec of a plan repeats the same damper curve.
_FLOAT_LISTS: dict = {}
_FLAT_DICTS: dict = {}


def canonical(value: Any) -> Any:
    """JSON-able form in which equal values are equal text (30 and 30.0 alike)."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()
    if isinstance(value, dict):
        if all(isinstance(v, (str, int, float, bool)) or v is None for v in value.values()) \
                and not negative_zero(tuple(value.values())):  # -0.0 == 0.0 as a key, yet another text
            # Flat tables (tire, scenario, params) repeat from spec to spec: remember their form,
            # keyed with each value's type so that 1, 1.0 and True stay apart.
            key = tuple((str(k), type(v), v) for k, v in value.items())
            hit = _FLAT_DICTS.get(key)
            if hit is None:
                if len(_FLAT_DICTS) > 4096:
                    _FLAT_DICTS.clear()
                hit = _FLAT_DICTS[key] = {str(k): canonical(v) for k, v in
                                          sorted(value.items(), key=lambda kv: str(kv[0]))}
            return dict(hit)
        return {str(k): canonical(v) for k, v in sorted(value.items(), key=lambda kv: str(kv[0]))}
    if isinstance(value, (list, tuple)):
        if all(type(v) is float for v in value) and not negative_zero(value):  # curves: the bulk of a spec
            key = tuple(value)
            hit = _FLOAT_LISTS.get(key)
            if hit is None:
                if len(_FLOAT_LISTS) > 1024:
                    _FLOAT_LISTS.clear()
                hit = _FLOAT_LISTS[key] = [repr(v) if math.isfinite(v) else str(v) for v in value]
            return list(hit)
        return [canonical(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return repr(float(value)) if math.isfinite(value) else str(float(value))
    raise TypeError(f"run spec holds a {type(value).__name__}, which is not plain data")


_HEADS: dict = {}


def run_id(spec: Mapping[str, Any], simulate: str | None = None, known: dict | None = None) -> str:
    """Content hash of a run: spec, model code, Exudyn (and a non-default simulate).

    The hashed text is ``json.dumps({"exudyn", "model", ["simulate",] "spec":
    canonical(spec without "suspension")}, sort_keys=True, separators=(",", ":"))``, built from the
    JSON of each top-level spec entry, remembered by value (:func:`_entry_text`):
    the entries a plan repeats (damper curve, tire, params) are encoded once.

    ``known``: :func:`entry_texts` of entries shared by many specs (a plan's
    suspension kit, ``config.runspec.resolve_kit``); an entry's text is taken
    from it only when the spec holds that very object (``is``), so a spec
    with another value for the entry is encoded afresh. The id is the same
    with or without it.
    """
    payload = {"exudyn": code_version.exudyn_version(), "model": code_version.model_version()}
    if simulate and simulate != DEFAULT_SIMULATE:
        payload["simulate"] = simulate  # a test double's numbers never pose as the model's
    key = tuple(payload.values())
    head = _HEADS.get(key)
    if head is None:
        if len(_HEADS) > 64:
            _HEADS.clear()
        head = _HEADS[key] = ",".join(f"{json.dumps(k)}:{json.dumps(payload[k], sort_keys=True, separators=(',', ':'))}"
                                      for k in sorted(payload))
    # The suspension's name is a label: the same template saved under another name (an exported
    # optimisation trial, a copied template) is the same simulation and keeps its run_id.
    known = known or {}
    texts = []
    for k, name in _key_order(tuple(spec)):
        if k == "suspension":
            continue
        v = spec[k]
        hit = known.get(k)
        texts.append(name + (hit[1] if hit is not None and hit[0] is v else _entry_text(v)))
    body = ",".join(texts)
    text = "{" + head + ',"spec":{' + body + "}}"
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def entry_texts(entries: dict) -> dict:
    """``{name: (value, text)}`` of spec entries, for :func:`run_id`'s ``known``: encoded once, used by reference."""
    return {k: (v, _entry_text(v)) for k, v in entries.items()}


_TEXTS: dict = {}


def _freeze(value):
    """A hashable, type-tagged copy of plain data (1, 1.0 and True stay apart), or None if not plain."""
    if isinstance(value, dict):
        items: list[tuple] = []
        for k, v in value.items():
            t = type(v)
            if t in SCALAR_TYPES:
                if is_negative_zero(v):
                    return None  # equal to 0.0 as a key, yet another text: never remembered
                items.append((k, t, v))
            else:
                f = _freeze(v)
                if f is None:
                    return None
                items.append((k, f))
        return ("d", tuple(items))
    if isinstance(value, (list, tuple)):
        types = {type(v) for v in value}
        if types <= SCALAR_TYPES:
            if negative_zero(value):
                return None
            return ("l", tuple(types), tuple((type(v), v) for v in value) if len(types) > 1 else tuple(value))
        frozen = tuple(_freeze(v) for v in value)
        return None if any(i is None for i in frozen) else ("n", frozen)
    if type(value) in SCALAR_TYPES and not is_negative_zero(value):
        return (type(value), value)
    return None


_str_text = json.encoder.encode_basestring_ascii  # what json.dumps does with a str (ensure_ascii), in C


def scalar_text(v: Any) -> str:
    """``json.dumps(canonical(v))`` of one scalar, without building the canonical form."""
    t = type(v)
    if t is float:
        return '"' + repr(v) + '"'  # repr is str for every float, inf and nan included
    if t is str:
        return _str_text(v)
    if t is bool:
        return "true" if v else "false"
    if v is None:
        return "null"
    x = float(v)
    return '"' + repr(x) + '"'


#: A table's keys (as a tuple, in the table's order) -> its keys in text order with their
#: ``"key":`` prefixes: a spec's ten names, and the same ~60 params in every trial of an optimisation.
_KEY_ORDERS: dict = {}


def _key_order(keys: tuple) -> list:
    hit = _KEY_ORDERS.get(keys)
    if hit is None:
        if len(_KEY_ORDERS) > 256:
            _KEY_ORDERS.clear()
        hit = _KEY_ORDERS[keys] = [(k, json.dumps(str(k)) + ":") for k in sorted(keys, key=str)]
    return hit


_STR = frozenset({str})
#: A flat table up to this many entries is written afresh (cheap at that size), never remembered: a
#: sweep's scenario is new in every run, and a key for the cache cost as much as the text.
_SMALL_FLAT = 32


def _entry_text(value) -> str:
    # Remembered by a typed key of the value (value_keys.value_key, built mostly in C: a sweep
    # repeats the suspension's params, tire, damper curve and solver in every run), else by
    # its frozen form; a value with neither (or with a -0.0) is written afresh.
    flat = type(value) is dict and SCALAR_TYPES.issuperset(map(type, value.values())) \
        and _STR.issuperset(map(type, value))
    if flat and len(value) <= _SMALL_FLAT:
        return _flat_text(value)
    fast = value_key(value)
    key = ("fast", fast) if fast is not None else _freeze(value)
    if key is not None:
        hit = _TEXTS.get(key)
        if hit is not None:
            return hit
    text = _flat_text(value) if flat else _ENCODER.encode(canonical(value))
    if key is not None:
        if len(_TEXTS) > 4096:
            _TEXTS.clear()
        _TEXTS[key] = text
    return text


#: json.dumps(..., sort_keys=True, separators=(",", ":")), built once instead of per call.
_ENCODER = json.JSONEncoder(sort_keys=True, separators=(",", ":"))


def _flat_text(value: dict) -> str:
    """The canonical text of a flat table of scalars with text keys, written directly in one pass.

    Its key order and key texts are remembered (sorting and encoding them was
    half the cost). Text keys only: canonical() merges keys whose str() is
    equal (1 and "1"), this would not.
    """
    return "{" + ",".join([prefix + scalar_text(value[k]) for k, prefix in _key_order(tuple(value))]) + "}"
