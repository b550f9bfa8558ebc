"""From a study file to its runs: validated design, run specs and run_ids.

:func:`load` adds the design's problems (levels out of a key's range, bad
bounds, unequal zip lengths) to the file's own, so a user sees them all at
once. :func:`plan` turns each (design point, suspension) into a row carrying
the resolved run spec (everything by value, see ``runspec.resolve``) and its
run_id: a hash of the spec, the model code version and the Exudyn version.
Equal simulations (the reference at two levels of an eccentric-only factor)
get equal run_ids and are computed once.
"""
from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import replace

from ..config.studies import Study, parse_study, raise_problems
from ..config.suspension_schema import cross_checks
from ..errors import ConfigError, InfeasibleError
from . import code_version, design, replicates
from .worker import DEFAULT_SIMULATE

_FACTOR_IN_MESSAGE = re.compile(r"factor '([^']+)'")
_FACTOR_PREFIX = re.compile(r"^factor '[^']+':\s*")
_OPTION_IN_MESSAGE = re.compile(r"^\w+ design: (\w+) must")
#: Methods whose points come from a seeded sample, and those that need ``samples``.
SEEDED = design.SAMPLING_METHODS + getattr(design, "SALIB_METHODS", ())
WITH_SAMPLES = design.SAMPLING_METHODS + ("saltelli",)


def load(name_or_path: str) -> tuple[Study, list[dict]]:
    """Parse, check and expand a study: (study, design points). ConfigError lists all problems."""
    study = parse_study(name_or_path)
    points = _check_design(study)
    replicates.check(study)
    raise_problems(study)
    return study, points


def _check_design(study: Study) -> list[dict]:
    spec = study.design
    if spec is None:
        return [{}]
    before = len(study.problems)
    method = spec.get("method", "full_factorial")
    text = _check(method, str, choices=design.METHODS)
    if text:
        study.problem(text, "design.method")
        return []
    for key, low, methods in (("seed", 0, SEEDED), ("samples", 1, WITH_SAMPLES)):
        if key in spec:
            text = _check(spec[key], int, low=low)
            if text:
                study.problem(text, f"design.{key}")
            elif method not in methods:
                study.problem(f"only used by {' | '.join(methods)}", f"design.{key}")
        elif method in methods:
            study.problem(f"missing key (required by {method})", f"design.{key}")
    if method == "list":
        if "factors" in spec:
            study.problem("not used by the list method: give the points as rows", "design.factors")
        if not isinstance(spec.get("rows"), list) or not spec["rows"]:
            study.problem("must be a non-empty list of points (required by the list method)", "design.rows")
        else:
            for i, row in enumerate(spec["rows"]):
                for name, value in (row.items() if isinstance(row, dict) else ()):
                    _check_level(study, name, value, f"design.rows[{i}].{name}")
    elif "rows" in spec:
        study.problem("only used by the list method", "design.rows")
    for name, fspec in (spec.get("factors") or {}).items() if isinstance(spec.get("factors"), dict) else ():
        key = f"design.factors.{name}"
        try:
            levels = _levels(fspec, name)
        except ValueError as err:
            study.problem(_FACTOR_PREFIX.sub("", str(err)), key)
            continue
        for value in levels:
            if _check_level(study, name, value, key):
                break  # one bad level per factor is enough to point at the line
    if len(study.problems) > before:
        return []
    try:
        return design.expand(spec)
    except ValueError as err:
        text = str(err)
        factor, option = _FACTOR_IN_MESSAGE.search(text), _OPTION_IN_MESSAGE.match(text)
        key = (f"design.factors.{factor.group(1)}" if factor else
               f"design.{option.group(1)}" if option else "design")
        study.problem(_FACTOR_PREFIX.sub("", text), key)
        return []


def _check(value, typ, **kw) -> str | None:
    from ..config.schema import Field

    return Field(typ, **kw).check(value)


def _levels(fspec, name: str) -> list:
    """Values to range-check: every grid level, or the two bounds of a sampled factor."""
    if isinstance(fspec, dict) and set(fspec) == {"low", "high"}:
        design._bounds(name, fspec)  # raises ValueError for non-numbers and low >= high
        return [fspec["low"], fspec["high"]]
    return design.factor_levels(fspec, name)


def _check_level(study: Study, name: str, value, key: str) -> bool:
    head = name.partition(".")[0]
    if head not in study.members and head not in ("scenario", "solver"):
        return False  # the address itself is wrong, already reported
    text = study.check_value(name, value)
    if text:
        study.problem(text, key)
    return bool(text)


# --- run specs and ids ------------------------------------------------------
def canonical(value):
    """JSON-able form in which equal values are equal text (30 and 30.0 alike)."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()
    if isinstance(value, dict):
        return {str(k): canonical(v) for k, v in sorted(value.items(), key=lambda kv: str(kv[0]))}
    if isinstance(value, (list, tuple)):
        if all(type(v) is float for v in value):  # curves and tables: the bulk of a spec
            return [repr(v) if math.isfinite(v) else str(v) for v in value]
        return [canonical(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return repr(float(value)) if math.isfinite(value) else str(float(value))
    raise TypeError(f"run spec holds a {type(value).__name__}, which is not plain data")


def run_id(spec: dict, simulate: str | None = None) -> str:
    """Content hash of a run: spec, model code, Exudyn (and a non-default simulate)."""
    payload = {"spec": canonical(spec), "model": code_version.model_version(),
               "exudyn": code_version.exudyn_version()}
    if simulate and simulate != DEFAULT_SIMULATE:
        payload["simulate"] = simulate  # a test double's numbers never pose as the model's
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:20]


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
    return tuple(sorted((k, json.dumps(canonical(v))) for k, v in d.items()))


def plan(study: Study, points: list[dict], simulate: str | None = None) -> list[dict]:
    """One row per (point, [replicate,] suspension), in point-major order.

    Row keys: ``point, suspension, factors, run_id, spec`` (None when it could
    not be resolved), ``params`` (for the feasibility pre-pass), and
    ``status``/``error`` when the row's outcome is known without simulating
    (``infeasible`` for a combination the geometry checks reject, ``failed``
    for a scenario or spec that cannot be resolved); ``replicate, road_seed``
    in a replicated design (see :func:`.replicates.planned`).
    """
    from ..config.studies import load_scenario_with
    from ..config.runspec import resolve

    scenarios: dict = {}
    resolved: dict = {}
    rows = []
    for index, point, road_over, extra in replicates.planned(study, points):
        members, scen_over, solver_over = _split(study, point)
        scen_over.update(road_over)
        scen_key = _key(scen_over)
        if scen_key not in scenarios:
            try:
                scenarios[scen_key] = (load_scenario_with(study.scenario_name,
                                                          {**study.scenario_overrides, **scen_over},
                                                          study.file) if scen_over else study.scenario, "")
            except ConfigError as err:
                scenarios[scen_key] = (None, str(err).replace("\n", "; "))
        scenario, scen_error = scenarios[scen_key]
        solver = {**study.solver, **solver_over}
        for name, member in study.members.items():
            key = (name, _key(members[name]), scen_key, _key(solver))
            if key not in resolved:
                resolved[key] = _resolve(member, members[name], scenario, scen_error, solver, resolve, simulate)
            row = dict(resolved[key])
            row.update(point=index, suspension=name, factors=point, **extra)
            rows.append(row)
    return rows


def _resolve(member, overrides, scenario, scen_error, solver, resolve, simulate) -> dict:
    params = {**member.template.params, **overrides}
    status, error, spec = None, "", None
    clash = cross_checks(params)
    if scen_error:
        status, error = "failed", scen_error
    else:
        try:
            spec = resolve(replace(member.template, params=params), scenario, solver or None)
        except InfeasibleError as err:
            status, error = "infeasible", err.reason
        except ConfigError as err:
            status, error = "failed", str(err).replace("\n", "; ")
    if clash and status is None:
        status, error = "infeasible", "; ".join(f"{k} {m}" for k, m in clash)
    # Unresolvable rows still get a stable id, from what would have defined them.
    identity = spec if spec is not None else {"template": member.template.name, "params": params,
                                              "scenario": getattr(scenario, "params", None), "solver": solver}
    return {"run_id": run_id(identity, simulate), "spec": spec, "params": params,
            "status": status, "error": error}
