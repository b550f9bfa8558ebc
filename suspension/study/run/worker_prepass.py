"""The study pre-pass where the runs run: each task's geometry judged on its worker, before its simulation.

A study's kinetostatic pre-pass (can the geometry move over its travel, its
stored curves, its wheel-referenced columns) used to be a serial loop in the
driver: every geometry on one core, before the first run finished. Here it
is part of the task (``task["prepass"]``, :func:`.worker.execute`), so it runs
in parallel wherever the executor puts the run, and the progress and its ETA
count it. The verdict and the curve are :func:`.curve_records.judged_curve`'s
and the wheel columns :func:`.wheel_columns.of_spec`'s, as the driver
computed them: rows keep their statuses, reasons and numbers.

Each worker process remembers its answers by value (a sweep over speed or
road sends one geometry many times), bounded, and the kinetostatics below
remembers its coarse scan and sag (``kinetostatics.eccentric``,
``kinetostatics.sag_and_rate``), so the run that follows its check starts from
the check's solve instead of its own.
"""
from __future__ import annotations

from typing import Any, Mapping, cast

from suspension.core.value_keys import Memo
from suspension.study.store import curve_records
from suspension.study.store import wheel_columns

#: Geometries remembered per worker process.
MAX_GEOMETRIES = 4096

_judged = Memo(MAX_GEOMETRIES)
_wheel = wheel_columns.Cache()


def _judged_text(params: dict) -> tuple[str | None, list | None]:
    reason, curve = curve_records.judged_curve(params)
    return reason, None if curve is None else list(curve_records.stored_text(curve))


def judged(params: dict) -> tuple[str | None, list | None]:
    """The verdict and the stored curve ``[text, digest]`` of ``params``, remembered by value in this process.

    :func:`.curve_records.judged_curve`, its curve in the text the store keeps
    (:func:`.curve_records.stored_text`): made once per geometry here, in
    parallel, instead of once per run in the driver.
    """
    return _judged.get(params, lambda: _judged_text(params))


def run(spec: Mapping[str, Any]) -> dict[str, Any]:
    """The pre-pass of one run spec: ``reason`` (why it cannot move, or None), ``curve`` and ``wheel``.

    ``curve`` is ``[JSON text, digest]`` of the stored form (None when
    infeasible or not finite) and ``wheel`` the row's wheel-referenced columns
    ({} when infeasible).
    """
    reason, curve = judged(spec["params"])
    if reason is not None:
        return {"reason": reason, "curve": None, "wheel": {}}
    return {"reason": None, "curve": curve, "wheel": _wheel.of(cast(dict, spec))}
