"""Finished runs kept while another process holds the index's write lock: ``results/NAME/pending/*.json``.

A lock is not damage, and the runs that finished under it are not lost: the
store keeps their records in memory and commits them as soon as the lock
clears; if it is still held when the run ends (after
:data:`.index.LOCK_WAIT_S`), the records, curves and spec parts are written
here, one JSON file per run of the driver, and the next ``suspension run``
(or ``gc``) of the study commits them before it plans anything, then deletes
the file. JSON, not pickle: a results folder may be shared, and reading it
must never run code.
"""
from __future__ import annotations

from typing import Any

import base64
import json
import os
import secrets
import time

from suspension.study.store import index as run_index

FOLDER = "pending"
#: Largest spool file read back (a spool holds records without their series: ~1-3 kB each).
MAX_BYTES = 512 * 1024 * 1024


def dump(items: list, curves: list, parts: dict) -> bytes:
    """The spool file's bytes: ``(record, spec, blob)`` items, ``(run_id, digest, text)`` curves, parts."""
    records = []
    for record, spec, blob in items:
        records.append({"record": record, "spec": spec,
                        "blob": base64.b64encode(blob).decode("ascii") if blob is not None else None})
    return json.dumps({"records": records, "curves": [list(c) for c in curves], "parts": parts}).encode()


def load(data: bytes) -> tuple[list, list, dict]:
    """``(items, curves, parts)`` of a spool file; ValueError if it is not one."""
    if len(data) > MAX_BYTES:
        raise ValueError(f"larger than {MAX_BYTES} bytes")
    doc = json.loads(data)
    if not isinstance(doc, dict) or not isinstance(doc.get("records"), list):
        raise ValueError("not a spool of records")
    items = []
    for entry in doc["records"]:
        record = entry["record"]
        if not isinstance(record, dict) or not isinstance(record.get("run_id"), str) \
                or record.get("status") not in run_index.STATUSES:
            raise ValueError("a record without run_id or status")
        blob = base64.b64decode(entry["blob"]) if entry.get("blob") is not None else None
        items.append((record, entry.get("spec"), blob))
    curves = [tuple(str(x) for x in c) for c in doc.get("curves") or []]
    if any(len(c) != 3 for c in curves):
        raise ValueError("a curve entry is not (run_id, digest, text)")
    parts = {str(k): str(v) for k, v in (doc.get("parts") or {}).items()}
    return items, curves, parts


def name() -> str:
    """A spool file name unique to this driver and moment."""
    return f"{FOLDER}/{time.strftime('%Y%m%dT%H%M%S')}-{os.getpid()}-{secrets.token_hex(3)}.json"


def take(store: Any, committed: list | None = None) -> list[str]:
    """Commit the spool files in ``store``'s ``pending/`` and delete them; one line per file.

    ``committed``: the records stored are appended to it (the runner counts
    them). A file that does not read as a spool is moved to ``quarantine/``.
    """
    lines = []
    for file in sorted(store.dir.listdir(FOLDER)):
        if not file.endswith(".json") or file.startswith("."):
            continue
        rel = f"{FOLDER}/{file}"
        try:
            items, curves, parts = load(store.dir.read_bytes(rel) or b"")
        except (ValueError, KeyError, TypeError) as err:
            store.dir.move_aside(rel, "quarantine")
            lines.append(f"{store.root / rel}: unreadable kept runs ({str(err)[:60]}) -> moved to quarantine/")
            continue
        store.index.wait(run_index.LOCK_WAIT_S)
        store.index.put_many(items, curves, parts)
        store.dir.unlink(rel)
        if committed is not None:
            committed += [record for record, *_ in items]
        lines.append(f"{store.root / rel}: {len(items)} run(s) kept while the index was locked -> stored")
    return lines
