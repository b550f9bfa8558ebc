"""Kinetostatic-only runs: a study with ``outputs: {multibody: false}`` never starts Exudyn.

Every response the kinetostatics gives is known without a multibody run:
the wheel-load curve and ``kin_max_error_pct`` (stored and computed by the
driver's pre-pass, as for every study), the wheel-referenced columns at sag
(``sag_kin_mm``, ``wheel_rate_sag_N_per_mm``, ...; the driver's
:mod:`.wheel_columns`) and, from this module's run on the workers,
``safety_factor_worst`` (the weakest link's safety factor over the travel,
:func:`suspension.kinetostatics.structure.worst_safety_factor`). The multibody
metrics are NaN. A draw costs a worker a fraction of a multibody run (``bench/tolerance.py``
measures it); the driver's pre-pass and wheel columns are the same either way.

Identity: the workers run :func:`simulate` under the target name
``suspension.study.run.kinetostatic_run:simulate_v<digest>``, where the digest
hashes the source of every project module this one reaches (the worker's
model hash covers the multibody code only). The target is part of every
run_id (``identity.run_id``), so an edit of the structural code gives new
run_ids, and a kinetostatic row can never pose as a multibody one. A
worker whose code has another digest has no such attribute: its runs fail
with that error instead of storing numbers under the wrong id.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import functools
import hashlib

from suspension.study.store import code_version

if TYPE_CHECKING:
    from suspension.config.study.parse import Study

MODULE = f"{code_version.PACKAGE}.study.run.kinetostatic_run"
_PREFIX = "simulate_v"


@functools.lru_cache(maxsize=1)
def code_digest() -> str:
    """Digest of the source files reachable from this module (path and bytes)."""
    h = hashlib.sha256()
    for path in code_version.reachable(roots=(MODULE,)):
        h.update(path.relative_to(code_version.PACKAGE_DIR).as_posix().encode() + b"\0")
        h.update(path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def target(study: Study) -> str | None:
    """The simulate target of a kinetostatic-only study (None: the multibody model)."""
    if study.outputs.get("multibody", True):
        return None
    return f"{MODULE}:{_PREFIX}{code_digest()}"


def simulate(spec: dict) -> dict:
    """The worker's part of a kinetostatic-only run: metrics ``safety_factor_worst`` and ``sag_travel_pct``.

    ``sag_travel_pct`` is the static sag in % of the wheel travel, as in an
    optimisation's pre-pass (``optimize.prepass``).

    The geometry was judged movable over its travel by the driver's pre-pass;
    one that is not raises InfeasibleError here (an ``infeasible`` row).
    """
    from suspension import kinetostatics
    from suspension.kinetostatics.structure import worst_safety_factor

    params = spec["params"]
    sag_pct = 100.0 * kinetostatics.sag_mm(params) / float(params["travel.wheel_travel_mm"])
    return {"metrics": {"safety_factor_worst": worst_safety_factor(params), "sag_travel_pct": sag_pct}}


def __getattr__(name: str):
    """``simulate_v<digest>`` of this code is :func:`simulate`; another digest is another code's."""
    if name.startswith(_PREFIX) and name == _PREFIX + code_digest():
        return simulate
    raise AttributeError(f"module {__name__!r} has no attribute {name!r} (a kinetostatic run of other code: "
                         f"this worker's is {_PREFIX}{code_digest()})")
