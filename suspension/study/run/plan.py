"""From a checked study to its runs: one row per (point, [replicate,] suspension).

Each row carries the resolved run spec (everything by value, see
``config.runspec.resolve``) and its run_id (:mod:`.identity`); a row whose
outcome is known without simulating (infeasible geometry, unresolvable
scenario) carries its status instead of a spec.
"""
from __future__ import annotations

from typing import Iterator

import json
from dataclasses import replace

from suspension.config.study.parse import Study
from suspension.config.suspension_schema import cross_checks
from suspension.core.errors import ConfigError, InfeasibleError
from suspension.study.design import replicates
from suspension.study.design import uncertainty_plan
from suspension.core.value_keys import SCALAR_TYPES
from suspension.study.store.identity import canonical, entry_texts, run_id, scalar_text


def _split(study: Study, point: dict) -> tuple[dict, dict, dict]:
    """A point's overrides per suspension, for the scenario and for the solver."""
    members: dict[str, dict] = {n: {} for n in study.members}
    scenario, solver = {}, {}
    for name, value in point.items():
        head, _, rest = name.partition(".")
        fld = study.field_of(name)
        if fld is not None and fld.type is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if head == "scenario":
            scenario[rest] = value
        elif head == "solver":
            solver[rest] = value
        else:
            members[head][rest] = value
    return members, scenario, solver


def _key(d: dict) -> tuple:
    """Overrides as a key in which equal values are equal (30 and 30.0 alike, as in the run_id)."""
    if not d:
        return ()
    return tuple(sorted((k, scalar_text(v) if type(v) in SCALAR_TYPES else json.dumps(canonical(v)))
                        for k, v in d.items()))


#: Resolved scenarios and specs remembered while planning: enough for every
#: suspension and scenario of one point and its neighbours, never the whole plan.
PLAN_CACHE = 256


def plan(study: Study, points: list[dict], simulate: str | None = None) -> list[dict]:
    """:func:`iter_plan` as a list (small designs and tests)."""
    return list(iter_plan(study, points, simulate))


def iter_plan(study: Study, points: list[dict], simulate: str | None = None,
              memo: dict | None = None) -> Iterator[dict]:
    """One row per (point, [replicate,] suspension), in point-major order, one at a time.

    A generator, so that a study of a million runs is planned without holding
    a million specs: the caches of resolved scenarios and specs are bounded
    (:data:`PLAN_CACHE`), and equal rows in a row (the reference at every
    level of an eccentric-only factor) still share one resolution.

    Row keys: ``point, suspension, factors, run_id, spec`` (None when it could
    not be resolved), ``params`` (for the feasibility pre-pass), and
    ``status``/``error`` when the row's outcome is known without simulating
    (``infeasible`` for a combination the geometry checks reject, ``failed``
    for a scenario or spec that cannot be resolved); ``replicate, road_seed``
    in a replicated design (see :func:`.replicates.planned`); ``kit``: the
    spec's entries that rows of one suspension share (``config.runspec.resolve_kit``,
    the same objects as in ``spec``; None when unresolved). ``memo``: the
    damper curves and tires read so far (``config.runspec.resolve``), for a
    caller that plans one point at a time (an optimisation's trials).
    """
    scenarios: dict = {}
    resolved: dict = {}
    kits: dict = {}
    memo = {} if memo is None else memo
    # damper.match: wheel copies the wheel damping of the study's reference at the same point.
    ref_name = next((n for n, m in study.members.items() if m.template.kind == "reference"), None)
    drawn = study.uncertainty is not None
    entries = uncertainty_plan.planned(study, points) if drawn else replicates.planned(study, points)
    for index, point, road_over, extra in entries:
        members, scen_over, solver_over = _split(study, point)
        scen_over.update(road_over)
        scen_key = _key(scen_over)
        for cache in (scenarios, resolved, kits):
            if len(cache) > PLAN_CACHE:
                cache.clear()
        if scen_key not in scenarios:
            try:
                scen = study.scenario_with(scen_over) if scen_over else study.scenario
                scenarios[scen_key] = (scen, "", None if scen is None else repr(sorted(scen.tire_overrides.items())))
            except ConfigError as err:
                scenarios[scen_key] = (None, str(err).replace("\n", "; "), None)
        scenario, scen_error, tires = scenarios[scen_key]
        solver = {**study.solver, **solver_over}
        ref_params = None if ref_name is None else {**study.members[ref_name].template.params, **members[ref_name]}
        for name, member in study.members.items():
            # The suspension's part of the key: what its kit (config.runspec.resolve_kit) is made of.
            own: tuple = (name, _key(members[name]), _key(solver))
            if members[name].get("damper.match", member.template.params.get("damper.match")) == "wheel" and ref_name:
                own += (_key(members[ref_name]),)
            key = own + (scen_key,)
            if key not in resolved:
                resolved[key] = _resolve(member, members[name], scenario, scen_error, solver, simulate, ref_params,
                                         _Kits(kits, own + (tires,), memo))
            row = dict(resolved[key])
            row.update(point=index, suspension=name, factors=point, **extra)
            yield uncertainty_plan.finish(row) if drawn else row


class _Kits:
    """The suspension kits of one plan (``config.runspec.resolve_kit``), each resolved and encoded once.

    A sweep over scenario keys changes only a spec's ``scenario``: its kit
    (params, damper curve, tire, solver: the costly part to resolve and encode) is
    shared, by reference, by every spec of that suspension and tire, and its
    entries' run_id texts are computed once (``identity.entry_texts``). Keyed
    by the suspension's own key (name, overrides, solver, and the reference's
    overrides for ``damper.match: wheel``) and the scenario's tire overrides,
    which is everything ``resolve_kit`` reads.
    """

    def __init__(self, cache: dict, key: tuple, memo: dict):
        self.cache, self.key, self.memo = cache, key, memo

    def get(self, member, overrides, scenario, solver, match_reference):
        """(kit, its texts, params, clashes, None, "") or (None, None, params, clashes, status, error)
        when it cannot be resolved; ``params``: the member's with ``overrides``, ``clashes``: their cross-checks."""
        from suspension.config.runspec import resolve_kit

        hit = self.cache.get(self.key)
        if hit is None:
            params = {**member.template.params, **overrides}
            clash = cross_checks(params)
            try:
                kit = resolve_kit(replace(member.template, params=params), scenario.tire_overrides, solver or None,
                                  match_reference=match_reference, memo=self.memo)
                hit = (kit, entry_texts(kit), params, clash, None, "")
            except InfeasibleError as err:
                hit = (None, None, params, clash, "infeasible", err.reason)
            except ConfigError as err:
                hit = (None, None, params, clash, "failed", str(err).replace("\n", "; "))
            self.cache[self.key] = hit
        return hit


def _resolve(member, overrides, scenario, scen_error, solver, simulate, match_reference, kits: _Kits) -> dict:
    from suspension.config.runspec import in_scenario

    spec, kit, known = None, None, None
    if scen_error:
        params = {**member.template.params, **overrides}
        clash = cross_checks(params)
        status, error = "failed", scen_error
    else:
        kit, known, params, clash, status, error = kits.get(member, overrides, scenario, solver, match_reference)
        if kit is not None:
            spec = in_scenario(kit, scenario)
    if clash and status is None:
        status, error = "infeasible", "; ".join(f"{k} {m}" for k, m in clash)
    # Unresolvable rows still get a stable id, from what would have defined them.
    identity = spec if spec is not None else {"template": member.template.name, "params": params,
                                              "scenario": getattr(scenario, "params", None), "solver": solver}
    return {"run_id": run_id(identity, simulate, known), "spec": spec, "params": params,
            "status": status, "error": error, "kit": kit}
