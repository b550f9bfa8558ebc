"""A study's planned table columns, kept while nothing they were made from changed.

Planning resolves every row's spec and hashes it (milliseconds a row), so re-planning a finished 100 000-row study would take
minutes just to find that every run is cached. The plan's columns (run_id,
point, suspension, replicate, factors) are therefore stored beside the index
(``plan.parquet``) with a fingerprint of everything the plan was made from:

- the study file (path and bytes), the simulate target, package and Exudyn versions;
- every line of the package's source (any code change plans afresh);
- every file that planning opened (recorded while it runs, see :class:`Recorder`,
  so a template, tire or curve file referenced by any path is covered) and the
  listing of each such file's folder and of the template folders (a new file
  that would shadow a resolved name changes the listing);
- the ``SUSPENSION_*`` environment and the working directory.

A re-run whose fingerprint matches reads the columns instead of planning.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import hashlib
import json
import os
import sys
import threading
from pathlib import Path

from suspension.study.store import code_version

if TYPE_CHECKING:
    from suspension.config.study.parse import Study
    from suspension.study.store.store import Store
    from suspension.study.store.tables import PlanColumns

PLAN_FILE = "plan.parquet"

_recording: list[tuple[int, set]] = []
_hooked = False


def _audit(event: str, args) -> None:
    # Only the planning thread's reads: a Dask cluster or a progress thread in the
    # same process opens files of its own, which are no input of the plan.
    if event == "open" and _recording and _recording[-1][0] == threading.get_ident():
        path, mode = args[0], args[1]
        if isinstance(path, (str, bytes, os.PathLike)) and (mode is None or "r" in str(mode)):
            _recording[-1][1].add(os.path.abspath(os.fsdecode(path)))


class Recorder:
    """``with Recorder() as files:`` collects the path of every file opened for reading in the block.

    Uses an audit hook (PEP 578), installed once per process, inactive outside a block.
    """

    def __enter__(self) -> set:
        global _hooked
        if not _hooked:
            sys.addaudithook(_audit)
            _hooked = True
        _recording.append((threading.get_ident(), set()))
        return _recording[-1][1]

    def __exit__(self, *exc) -> None:
        _recording.pop()


def _source_digest() -> str:
    h = hashlib.sha256()
    for path in sorted(code_version.PACKAGE_DIR.rglob("*.py")):
        h.update(str(path.relative_to(code_version.PACKAGE_DIR)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def fingerprint(study: Study, files: list[str], simulate: str | None) -> str:
    """Digest of everything a plan depends on (see module doc); ``files`` as recorded."""
    from suspension.core import folders

    h = hashlib.sha256()
    h.update(json.dumps([os.path.abspath(study.file), study.sha256, simulate, code_version.versions(),
                         _source_digest(), os.getcwd(),
                         sorted((k, v) for k, v in os.environ.items() if k.startswith("SUSPENSION_"))],
                        sort_keys=True, default=str).encode())
    templates = folders.shipped("templates")
    listed = {templates} | {p for p in templates.iterdir() if p.is_dir()}
    listed |= {Path(f).absolute() for f in folders.study_folders()}
    for name in sorted(set(files)):
        path = Path(name)
        listed.add(path.parent)
        try:
            h.update(f"{name}\0".encode() + hashlib.sha256(path.read_bytes()).digest())
        except OSError:
            h.update(f"{name}\0missing".encode())
    for folder in sorted(listed):
        try:
            h.update(f"{folder}\0{sorted(os.listdir(folder))}".encode())
        except OSError:
            h.update(f"{folder}\0missing".encode())
    return h.hexdigest()


def is_input(path: str) -> bool:
    """Whether a recorded path counts as a plan input (not Python's own imports, not the store)."""
    # /proc and /sys are read for memory figures; their content changes by itself.
    return (not path.endswith((".py", ".pyc", ".so")) and "__pycache__" not in path
            and not path.startswith(("/proc/", "/sys/", "/dev/")) and os.path.isfile(path))


def load(store: Store, study: Study, simulate: str | None) -> tuple[PlanColumns | None, str | None]:
    """The stored plan columns if their fingerprint still holds, else None; (columns, fingerprint)."""
    from suspension.study.store.tables import PlanColumns

    try:
        files = json.loads(store.index.get_meta("plan_inputs") or "null")
        stored_fp = store.index.get_meta("plan_fingerprint")
        if files is None or stored_fp is None or store.dir.read_bytes(PLAN_FILE) is None:
            return None, None
        if fingerprint(study, files, simulate) != stored_fp:
            return None, None
        import pandas as pd
        import pyarrow as pa

        frame = pd.read_parquet(pa.BufferReader(store.dir.read_bytes(PLAN_FILE)))
    except (OSError, ValueError):
        return None, None
    factors = json.loads(store.index.get_meta("plan_factors") or "[]")
    plan = PlanColumns(factors)
    for k in plan.cols:
        plan.cols[k] = frame[k].tolist()
    for c in ("replicate", "road_seed", "sample"):
        if c in frame.columns:
            plan.replicated[c] = frame[c].tolist()
    for f in factors:
        plan.values[f] = [None if v is None or (isinstance(v, float) and v != v and frame[f].dtype == object)
                          else v for v in frame[f].tolist()]
    return plan, stored_fp


def save(store: Store, study: Study, simulate: str | None, plan: PlanColumns, files: set) -> str | None:
    """Store the plan's columns and fingerprint; the fingerprint (None if the columns cannot be stored)."""
    inputs = sorted(p for p in files if is_input(p) and not p.startswith(str(store.root.absolute())))
    fp = fingerprint(study, inputs, simulate)
    try:
        frame = plan.frame(plan.factors)
        with store.dir.open_write(PLAN_FILE) as fh:
            frame.to_parquet(fh, index=False)
    except (ValueError, TypeError, OverflowError):  # e.g. a factor column of mixed types: plan afresh next time
        return fp
    store.index.set_metas({"plan_inputs": json.dumps(inputs), "plan_factors": json.dumps(plan.factors),
                           "plan_fingerprint": fp})  # not stored while locked: planned afresh next time
    return fp
