"""Maintenance of a study's store: delete what the design no longer has (``gc``), list unreadable records (``check``).

Kept apart from :mod:`.runner`, which is the run loop only.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from pathlib import Path

from suspension.core.folders import user_folder
from suspension.core.safe_io import check_name
from suspension.study.design import check as design_check
from suspension.study.run import plan as plans
from suspension.study.store.store import Store

if TYPE_CHECKING:
    from suspension.config.study.parse import Study


def gc(study_ref: str | Path | tuple[Study, list[dict]], *, results_dir: str | Path | None = None, _simulate: str | None = None) -> dict:
    """Delete the stored runs of a study that its current design does not have (``_simulate``: see :func:`.runner.run`)."""
    study, points = design_check.load(str(study_ref)) if isinstance(study_ref, (str, Path)) else study_ref
    store = Store(user_folder("results", results_dir) / check_name(study.name))
    with store.lock():
        if study.optimize is not None:
            from suspension.study.optimize import loop

            keep = loop.kept_run_ids(study, store, _simulate)  # every trial of the stored history
        else:
            keep = {r["run_id"] for r in plans.iter_plan(study, points, _simulate)}
        deleted, freed = store.gc(keep)
        kept = len(keep & store.stored_ids())
    return {"study": study.name, "deleted": deleted, "bytes": freed, "kept": kept, "notes": list(store.notes)}


def check(study_ref: str | Path, *, results_dir: str | Path | None = None) -> list[str]:
    """Unreadable records of a study's store, one line each (nothing is changed)."""
    name = Path(study_ref).stem if str(study_ref).endswith(".yaml") else str(study_ref)
    store = Store(user_folder("results", results_dir) / check_name(name))
    with store.lock():
        return store.check()
