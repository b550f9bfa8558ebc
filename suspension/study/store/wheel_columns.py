"""Wheel-referenced result columns of every row: rate, damping, modes and unsprung mass at sag; chain drive.

``kinetostatics.wheel_referenced.wheel_quantities`` of a run spec (its params,
the damper curve, the resolved ``damper_match_k`` and the tire's vertical
stiffness). Each run's worker computes them in its pre-pass (:mod:`.worker_prepass`),
once per distinct suspension in its process, and they are kept in the run's
record under ``"wheel"``: a re-run reads them back with the record and
computes nothing (the driver computes them only for a row decided without a
run, and for a record that came back without them). They exist for every row
whose spec resolved and that is not infeasible (also failed or timed-out runs);
a row without a static sag gets NaN. The chain drive's columns
(``kinetostatics.chain_drive.COLUMNS``: anti-squat, chain growth,
progression) are computed and kept the same way.
"""
from __future__ import annotations

import json
import math
from typing import Any, Mapping

from suspension.kinetostatics.chain_drive import drive_quantities
from suspension.kinetostatics.wheel_referenced import COLUMNS, wheel_quantities


def of_spec(spec: Mapping[str, Any]) -> dict:
    """:data:`COLUMNS` and the chain drive's of one run spec; {} when its loop does not close.

    Without a sag the wheel columns and the anti-squat at sag are missing (NaN
    in the tables) and the rest of the chain drive's columns are kept.
    """
    try:
        wheel = wheel_quantities(spec["params"], spec["damper_curve"], spec["tire"]["vertical.stiffness_N_per_m"],
                                 spec.get("damper_match_k", 1.0))
    except Exception:  # noqa: BLE001 -- an extra output: a row without a sag or a closing loop has NaN
        wheel = {}
    try:
        drive = drive_quantities(spec["params"], spec["tire"], wheel.get("sag_kin_mm", math.nan))
    except Exception:  # noqa: BLE001 -- as above: a loop that does not close, or a chain that cannot run
        drive = {}
    return {**wheel, **{k: v for k, v in drive.items() if math.isfinite(v)}}


class Cache:
    """:func:`of_spec` once per distinct (params, damper curve, k, tire rate) within one invocation."""

    def __init__(self):
        self._done: dict[Any, dict] = {}

    def of(self, spec: Mapping[str, Any] | None) -> dict:
        if spec is None:
            return {}
        curve = spec["damper_curve"]
        try:
            # By value, built in C (far cheaper than the JSON text of the params, which every run paid).
            # Equal keys may conflate 1 with 1.0 or -0.0 with 0.0: the same wheel numbers.
            key: Any = (tuple(spec["params"].items()), tuple(curve["velocity_m_per_s"]), tuple(curve["force_N"]),
                           spec.get("damper_match_k", 1.0), spec["tire"].get("vertical.stiffness_N_per_m"))
            hash(key)
        except TypeError:  # an unhashable value somewhere: the JSON text, as before
            key = json.dumps([spec["params"], curve, spec.get("damper_match_k", 1.0),
                              spec["tire"].get("vertical.stiffness_N_per_m")], sort_keys=True, default=str)
        if key not in self._done:
            if len(self._done) > 4096:  # bounded: an optimisation has a new suspension in every trial
                self._done.clear()
            self._done[key] = of_spec(spec)
        return self._done[key]
