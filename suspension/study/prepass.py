"""The runner's kinetostatic pre-pass: each geometry judged once, its curves stored with its runs.

A sweep over the scenario asks the same question of one geometry in every
run: :class:`Geometries` names each distinct suspension params by a short
digest while planning, so that pass 2 (:func:`judge`) finds the verdict of a
known geometry without the params (or a decoded spec).
"""
from __future__ import annotations

import hashlib

from ..value_keys import value_key
from . import curve_records, spec_codec
from .plan import PLAN_CACHE
from .store import Store


class Geometries:
    """A short name per distinct suspension params, remembered by value (a sweep repeats one).

    :attr:`new` says whether the last :meth:`key` named params not named
    before in this invocation: only then does the spooled row carry them
    (pass 2 judges each geometry on its first row). Bounded: after
    :data:`.plan.PLAN_CACHE` names it forgets, and params are spooled again.
    """

    def __init__(self):
        self._names: dict = {}
        self.new = False

    def key(self, params: dict) -> str:
        by_value = value_key(params)  # None for a -0.0 (equal to 0.0, yet another geometry's text)
        name = self._names.get(by_value) if by_value is not None else None
        self.new = name is None
        if name is None:
            name = hashlib.sha1(curve_records.geometry_key(params).encode()).hexdigest()
            if by_value is not None:
                if len(self._names) > PLAN_CACHE:
                    self._names.clear()
                self._names[by_value] = name
        return name


def fill_curve(store, run_id: str, row: dict, solved: dict) -> None:
    """Store the curves of a planned, stored run that lacks them; ``solved`` keeps each geometry's (bounded)."""
    params = curve_records.params_of(row)
    key = curve_records.geometry_key(params)
    if key not in solved:
        if len(solved) > PLAN_CACHE:
            solved.clear()
        solved[key] = curve_records.solve_curves(params)
    if solved[key] is not None:
        store.write_curves(run_id, solved[key])


def judge(row: dict, store: Store, judged: dict) -> str | None:
    """The kinetostatic pre-pass of a spooled row: why its geometry cannot move over its travel, or None.

    Judged on the curves' grid, so that a feasible run's curves are stored from
    the same solve instead of a second one after the runs; ``judged`` keeps
    each suspension's verdict for this invocation, because a sweep over speed
    or road asks the same question of one geometry many times. A row carries
    its params when its geometry is new (:class:`Geometries`); one whose
    verdict was forgotten since (``judged`` is bounded) has them from its spec.
    """
    key, run_id = row["geometry"], row["run_id"]
    if key not in judged:
        params = row["params"] if row["params"] is not None else \
            spec_codec.decode(spec_codec.wire(row["spec_blob"], store.part_text))["params"]
        judged[key] = curve_records.judged_curve(params)
    reason, curve = judged[key]
    if reason is None and curve is not None:
        store.write_curves(run_id, curve)
    return reason
