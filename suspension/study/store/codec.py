"""A run spec as bytes: what the run index stores and what a worker is sent.

Two forms, both JSON of the planned spec (plain data: no tuples, arrays or
non-text keys, so the decoded spec equals the planned one):

- sent to a worker: the spec's JSON text (:func:`wire`), decoded by the worker
  (:func:`decode`), never by the driver;
- stored in the index: :func:`split`, ``b"P"``, a JSON header naming the
  *parts* (the entries of :data:`SHARED` of :data:`PART_CHARS` or more) by the
  digest of their text, a newline, and the JSON object of the other entries. The index keeps each part's text once (a sweep shares one
  suspension's params, ~2 kB, across all its runs), so a run's record is
  ~0.6 kB instead of ~1.5 kB compressed; encoding costs a lookup of texts
  remembered by value instead of JSON and zlib of the whole spec.

Index records written before parts existed are zlib-compressed JSON (first
byte ``x``); :func:`decode` reads them too.
"""
from __future__ import annotations

from typing import Any, Callable

import hashlib
import json
import zlib

from suspension.core.value_keys import value_key

#: Entries stored as parts when their JSON text is at least PART_CHARS long: the
#: suspension and its equipment, which a sweep over the scenario or the solver
#: repeats in every run (the scenario, which differs, stays in the record).
SHARED, PART_CHARS = frozenset({"params", "damper_curve", "tire", "solver"}), 160
_TEXTS: dict = {}


def json_default(value: Any) -> Any:
    """Arrays (anything with ``tolist``) as lists; anything else is not plain data."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"not JSON-serialisable: {type(value).__name__}")


#: json.dumps(value, default=json_default, allow_nan=True), built once instead of per call.
_ENCODER = json.JSONEncoder(default=json_default, allow_nan=True)


def dumps(value: Any) -> str:
    return _ENCODER.encode(value)


def _text(value, shared: bool) -> tuple[str, str | None]:
    """(JSON text, digest if a part) of one spec entry, remembered by value."""
    key = value_key(value)
    if key is not None:
        key = (shared, key)
    hit = _TEXTS.get(key) if key is not None else None
    if hit is None:
        text = dumps(value)
        hit = (text, hashlib.sha256(text.encode()).hexdigest()[:32] if shared and len(text) >= PART_CHARS else None)
        if key is not None:
            if len(_TEXTS) > 1024:
                _TEXTS.clear()
            _TEXTS[key] = hit
    return hit


_NAMES: dict = {}


def _name(name) -> str:
    text = _NAMES.get(name)
    if text is None:
        text = _NAMES[name] = json.dumps(name) + ":"
    return text


def entry_texts(entries: dict) -> dict:
    """``{name: (value, (text, digest))}`` of spec entries, for :func:`split`'s ``known``."""
    return {name: (value, _text(value, name in SHARED)) for name, value in entries.items()}


def split(spec: dict, known: dict | None = None) -> tuple[bytes, dict[str, str]]:
    """The stored form of a spec and its parts ``{digest: text}``.

    ``known``: :func:`entry_texts` of entries many specs share (a plan's
    suspension kit), used for an entry only when the spec holds that very
    object (``is``); the result is the same with or without it.
    """
    inline, refs, parts = [], {}, {}
    known = known or {}
    for name, value in spec.items():
        hit = known.get(name)
        if hit is not None and hit[0] is value:
            text, digest = hit[1]
        elif type(value) is dict and name not in SHARED:
            text, digest = dumps(value), None  # the scenario: new in every run, not worth remembering
        else:
            text, digest = _text(value, name in SHARED)
        if digest is None:
            inline.append(_name(name) + text)
        else:
            refs[name] = digest
            parts[digest] = text
    return ("P" + json.dumps(refs) + "\n{" + ",".join(inline) + "}").encode(), parts


def part_digests(blob: bytes) -> dict[str, str]:
    """``{entry: digest}`` of the parts a stored spec refers to ({} for the older, whole form)."""
    if not blob.startswith(b"P"):
        return {}
    return json.loads(blob[1:blob.index(b"\n")])


def wire(blob: bytes, part_text: Callable[[str], str], memo: dict | None = None) -> bytes:
    """The spec's JSON text from its stored form; ``part_text(digest)`` gives a part's text (KeyError if lost).

    ``memo``: a dict the caller keeps while wiring many specs (bounded here):
    the joined text of the parts, by the stored header that names them by
    digest (a sweep's specs share one), so each set is looked up and joined once.
    """
    if not blob.startswith(b"P"):
        return json.dumps(decode(blob)).encode()
    cut = blob.index(b"\n")
    header = blob[1:cut]
    joined = memo.get(header) if memo is not None else None
    if joined is None:
        joined = ",".join(_name(name) + part_text(digest) for name, digest in json.loads(header).items()).encode()
        if memo is not None:
            if len(memo) > 256:
                memo.clear()
            memo[header] = joined
    inline = blob[cut + 1:]
    if inline == b"{}":
        return b"{" + joined + b"}"
    if not joined:
        return inline
    return inline[:-1] + b"," + joined + b"}"


def decode(blob: bytes) -> dict:
    """A spec from its JSON text (:func:`wire`) or from the older stored form (zlib)."""
    if blob.startswith(b"{"):
        return json.loads(blob)
    return json.loads(zlib.decompress(blob))


def encode(spec: dict) -> bytes:
    """The spec's JSON text, as a worker is sent it (entries' texts remembered, see :func:`split`)."""
    return ("{" + ",".join(_name(name) + _text(value, False)[0] for name, value in spec.items()) + "}").encode()
