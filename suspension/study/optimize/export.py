"""A trial as a template: ``extends:`` the study member's template, its ``set:`` and the trial's values.

The file loads with ``load_suspension`` like any template, so ``simulate``,
``curves`` and ``check`` take it; resolved with the study's scenario and
solver it gives the trial's run spec, hence its run_id (the suspension's name
is not part of a run_id). Floats are written with their full repr (not the
rounded one of ``config.writer``): a rounded value would be another design.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from pathlib import Path

from suspension.core.folders import shipped_names
from suspension.config.writer import emit, yaml_scalar
from suspension.core.yamlio import unflatten
from suspension.core.errors import UsageError
from suspension.core.out_files import check_target, write_file
from suspension.study.store.store import Store
from suspension.study.optimize import loop
from suspension.study.design import optimize_schema as schema

if TYPE_CHECKING:
    from suspension.config.study.parse import Study


def trial_template(study: Study, store: Store, number: int) -> tuple[str, str]:
    """(YAML text, run_id) of trial ``number`` of ``study`` stored in ``store``."""
    opt = schema.require(study)
    trials = {t["trial"]: t for t in loop.read_history(store).get("trials", [])}
    if number not in trials:
        have = f"0..{max(trials)}" if trials else "none stored"
        raise UsageError(f"--trial: {study.name} has no trial {number} (trials: {have})")
    run_id = trials[number]["run_id"]
    record = store.read(run_id)
    if record.get("spec") is None:
        raise UsageError(f"--trial: trial {number} has no run spec ({record['status']}: {record['error']})")
    params = record["spec"]["params"]
    member = study.members[opt.member]
    template = member.template
    base = template.name if template.name in shipped_names("suspensions") else str(Path(template.file).resolve())
    keys = list(member.overrides) + [v.partition(".")[2] for v in opt.variables
                                     if v.partition(".")[2] not in member.overrides]
    overrides = {k: params[k] for k in keys}
    lines = [f"# Trial {number} of study {study.name} (run_id {run_id}, status {record['status']}).",
             f"# {template.name} with the study's set: overrides and the trial's values; written by suspension export.",
             f"extends: {yaml_scalar(base)}"]
    emit(unflatten(overrides), lines, decimals=None)  # a rounded value would be another design
    lines.append("sources:")
    for k in keys:
        what = "optimisation trial" if f"{opt.member}.{k}" in opt.variables else "study set: override"
        lines.append(f"  {k}: {yaml_scalar(f'{what}, {study.name} trial {number}')}")
    return "\n".join(lines) + "\n", run_id


def export(study: Study, store: Store, number: int, out: str | Path) -> str:
    """Write trial ``number`` to ``out``; returns its run_id."""
    check_target(out)  # refused before the store is read: a device, FIFO, symlink, the store's own files
    text, run_id = trial_template(study, store, number)
    write_file(out, text.encode())  # a unique temporary, then os.replace
    return run_id
