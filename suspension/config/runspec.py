"""Run specs: everything one simulation needs, by value, as plain JSON-able data.

A run spec crosses process boundaries (study workers) and is hashed for run
ids, so it carries values, never file names to re-read: the suspension's flat
params, the damper curve's points, the tire's params, the scenario (with its
road and the static load resolved) and the solver settings with defaults.
Pure: no Exudyn here.
"""
from __future__ import annotations

import json
from typing import Any, Iterable, Mapping, TypedDict

from suspension.damper.curve_file import load_damper_curve
from suspension.config.scenarios import Scenario
from suspension.tire.file import load_tire
from suspension.config.templates import Template
from suspension.core.fields import raise_if, suggest
from suspension.config.solver import solver_settings
from suspension.core.yamlio import parse_value as yaml_value
from suspension.core.errors import ConfigError, Problem, UsageError
from suspension.kinetostatics import statics



class DamperCurve(TypedDict):
    """The damper's force against velocity, by value."""

    velocity_m_per_s: list[float]
    force_N: list[float]


class RunSpec(TypedDict):
    """One simulation's inputs, by value: what crosses into a worker and is hashed for the run_id."""

    suspension: str
    kind: str                   # reference | eccentric
    params: dict[str, Any]      # the template's flat dotted params
    damper_curve: DamperCurve
    damper_match_k: float       # the damper's scale from damper.match (1 for match: none)
    tire_name: str
    tire: dict[str, Any]
    scenario_name: str
    scenario: dict[str, Any]    # with kind, road and static_load_N resolved
    solver: dict[str, Any]      # every solver key, defaults filled


def resolve(template: Template, scenario: Scenario, solver: Mapping[str, Any] | None = None, *,
            match_reference: dict | None = None, memo: dict | None = None) -> RunSpec:
    """The run spec of one suspension template in one scenario (see module doc).

    ``match_reference`` is the flat params of the suspension whose wheel
    damping ``damper.match: wheel`` copies (a study's reference at the same
    point); None means the shipped ``reference`` template. The resolved
    factor is the spec's ``damper_match_k`` (1 for ``match: none``), a number
    the shock reads and the run_id hashes. InfeasibleError when either
    suspension has no sag. ``memo`` (a dict the caller keeps for one plan)
    remembers the damper curve and tire files by their arguments, so that a
    plan of many points reads and checks each once; the spec is the same with
    or without it.
    """
    memo = {} if memo is None else memo
    kit = resolve_kit(template, scenario.tire_overrides, solver, match_reference=match_reference, memo=memo)
    return in_scenario(kit, scenario)


def resolve_kit(template: Template, tire_overrides: dict[str, Any], solver: Mapping[str, Any] | None = None, *,
                match_reference: dict | None = None, memo: dict | None = None) -> dict:
    """The part of a run spec that no scenario key but the tire overrides changes: every entry
    but ``scenario_name`` and ``scenario`` (see :func:`resolve`, which is
    ``in_scenario(resolve_kit(...), scenario)``).

    A sweep over speeds and roads resolves it once per suspension and shares
    it (by reference) among its runs' specs.

    Parameters
    ----------
    template : Template
        The suspension, overrides applied.
    tire_overrides : mapping
        The scenario's ``tire.*`` keys without the prefix (``Scenario.tire_overrides``).
    solver, match_reference, memo
        As for :func:`resolve`.

    Returns
    -------
    dict
        ``suspension, kind, params, damper_curve, damper_match_k, tire_name, tire, solver``.
    """
    p = dict(template.params)
    match_k = damper_match_k(p, match_reference)
    memo = {} if memo is None else memo
    ckey = ("curve", p["damper.curve"], template.file)
    if ckey not in memo:
        memo[ckey] = load_damper_curve(p["damper.curve"], near=template.file)
    curve = memo[ckey]
    tkey = ("tire", p["tire"], repr(sorted(tire_overrides.items())), template.file)
    if tkey not in memo:
        memo[tkey] = load_tire(p["tire"], tire_overrides, near=template.file)
    tire_name, tire = memo[tkey]
    return {
        "suspension": template.name,
        "kind": template.kind,
        "params": p,
        "damper_curve": {"velocity_m_per_s": list(curve["velocity_m_per_s"]), "force_N": list(curve["force_N"])},
        "damper_match_k": match_k,
        "tire_name": tire_name,
        "tire": dict(tire),
        "solver": solver_settings(solver),
    }


#: The run spec's entries in the order :func:`resolve` has always written them (the stored form keeps it).
SPEC_ORDER = ("suspension", "kind", "params", "damper_curve", "damper_match_k", "tire_name", "tire",
              "scenario_name", "scenario", "solver")


def in_scenario(kit: dict, scenario: Scenario) -> RunSpec:
    """The run spec of a :func:`resolve_kit` in ``scenario``: the kit's entries (the same objects) and the scenario's.

    The scenario's ``static_load_N`` is the kit's rear static load (paper Eq. 2)
    unless the scenario sets its own.
    """
    scen = dict(scenario.params)
    if "static_load_N" not in scen:
        scen["static_load_N"] = statics.rear_static_load_N(kit["params"])  # paper Eq. 2
    entries = {**kit, "scenario_name": scenario.name, "scenario": scen}
    return {k: entries[k] for k in SPEC_ORDER}  # type: ignore[return-value]


#: Resolved k by (params, reference params): a study plans one suspension at many
#: speeds or road seeds, and each k costs two sag solves (loop closures for an eccentric).
_MATCH_K: dict[str, float] = {}
_MATCH_K_MAX = 1024


def damper_match_k(params: dict, match_reference: dict | None = None) -> float:
    """k of ``damper.match`` (kinetostatics.damper.match_k), the shipped reference standing in for None."""
    from suspension.kinetostatics.damper_match import match_k

    if params.get("damper.match", "none") != "wheel":
        return match_k(params, None)
    if match_reference is None:
        from suspension.config.templates import load_suspension

        match_reference = load_suspension("reference").params
    key = json.dumps([params, match_reference], sort_keys=True, default=str)
    if key not in _MATCH_K:
        if len(_MATCH_K) >= _MATCH_K_MAX:
            _MATCH_K.clear()
        _MATCH_K[key] = match_k(params, match_reference)
    return _MATCH_K[key]


def match_reference_of(templates: Iterable[Template]) -> dict | None:
    """The params ``damper.match: wheel`` copies among ``templates``: the first reference-kind one, else None."""
    for t in templates:
        if t.kind == "reference":
            return dict(t.params)
    return None


def parse_value(text: str, key: str | None = None) -> Any:
    """A --set value as a study file would read it (YAML 1.2 core): 95 -> int, 1e-4 -> float,
    true -> bool, [1, 2] -> list; ``yes``, ``0x10``, ``1:30`` are errors with a hint."""
    return yaml_value(text, "--set", key)


def apply_set(assignments: list[str], suspensions: list[str]) -> tuple[dict, dict, dict]:
    """Split ``KEY=VALUE`` assignments into (per-suspension, scenario, solver) overrides.

    Addressing as a study's factors: ``<suspension>.<key path>``,
    ``scenario.<key path>``, ``solver.<key>``. Suspension and scenario keys are
    checked when their templates load; solver keys here.
    """
    return split_overrides(parse_assignments(assignments), suspensions)


def parse_assignments(assignments: list[str] | None) -> dict[str, Any]:
    """``["KEY=VALUE", ...]`` (``--set``) as ``{KEY: value}``, each value read as YAML (:func:`parse_value`)."""
    values: dict[str, Any] = {}
    problems: list[Problem] = []
    for item in assignments or []:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise UsageError(f"--set: expected KEY=VALUE, got '{item}'")
        try:
            values[key] = parse_value(text, key)
        except ConfigError as err:
            problems += err.problems
    raise_if(problems)
    return values


def split_overrides(overrides: Mapping[str, Any] | None, suspensions: list[str],
                    where: str = "--set") -> tuple[dict, dict, dict]:
    """Split ``{address: value}`` into (per-suspension, scenario, solver) overrides.

    Parameters
    ----------
    overrides : mapping
        ``{"eccentric.spring.rate_N_per_mm": 95, "scenario.speed_kmh": 60, "solver.step_s": 5e-4}``.
    suspensions : list of str
        The names a ``<suspension>.`` address may start with.
    where : str
        What an error message names as the source (``--set``, ``overrides``).

    Returns
    -------
    tuple of dict
        ``({suspension: {key: value}}, {scenario key: value}, {solver key: value})``.
    """
    per_suspension: dict[str, dict] = {name: {} for name in suspensions}
    scenario: dict = {}
    solver: dict = {}
    problems = []
    targets = list(suspensions) + ["scenario", "solver"]
    for key, value in (overrides or {}).items():
        head, dot, rest = str(key).partition(".")
        if not dot or not rest:
            problems.append(Problem("must be <suspension>.<key>, scenario.<key> or solver.<key>", where, None, key))
            continue
        if head == "scenario":
            scenario[rest] = value
        elif head == "solver":
            solver[rest] = value
        elif head in per_suspension:
            per_suspension[head][rest] = value
        else:
            problems.append(Problem(f"unknown target '{head}' (expected one of {', '.join(targets)})"
                                    f"{suggest(head, targets)}", where, None, key))
    raise_if(problems)
    solver_settings(solver)  # report a bad solver key before any simulation runs
    return per_suspension, scenario, solver
