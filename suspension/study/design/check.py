"""A study file checked as a whole: its own problems and its design's, at once.

:func:`load` adds the design's problems (levels out of a key's range, bad
bounds, unequal zip lengths) to the file's own, so a user sees them all at
once; :mod:`.plan` then turns the points into runs.
"""
from __future__ import annotations

import re

from suspension.config.study.parse import Study, parse_study, raise_problems
from suspension.study.design import points as design
from suspension.study.design import factors
from suspension.study.run import kinetostatic_run
from suspension.study.design import replicates
from suspension.study.design import uncertainty

_FACTOR_IN_MESSAGE = re.compile(r"factor '([^']+)'")
_FACTOR_PREFIX = re.compile(r"^factor '[^']+':\s*")
_OPTION_IN_MESSAGE = re.compile(r"^\w+ design: (\w+) must")
#: Bad levels of one factor a message names (the rest are counted).
SHOWN_LEVELS = 5
#: Default bound of a study's rows (``execution.max_runs`` raises or lowers it).
MAX_RUNS = 1_000_000
#: Methods whose points come from a seeded sample, and those that need ``samples``.
SEEDED = design.SAMPLING_METHODS + getattr(design, "SALIB_METHODS", ())
WITH_SAMPLES = design.SAMPLING_METHODS + ("saltelli",)


def load(name_or_path: str) -> tuple[Study, list[dict]]:
    """Parse, check and expand a study: (study, design points). ConfigError lists all problems."""
    study = parse_study(name_or_path)
    if study.optimize is not None:
        from suspension.study.design import optimize_schema as schema

        schema.parse(study)  # its problems join the file's; trials are asked, not planned
        uncertainty.parse(study)  # refused beside optimize: (yet), and said so
        kinetostatic_run.check(study)
        raise_problems(study)
        return study, []
    points = _check_design(study)
    replicates.check(study)
    uncertainty.parse(study, study.execution.get("max_runs") or MAX_RUNS)
    kinetostatic_run.check(study)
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
    if _too_large(study, spec):
        return []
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
        bad = [t for t in (_level_problem(study, name, v) for v in levels) if t]
        if bad:  # every bad level in one pass, one line per factor (the first few named)
            more = f"; and {len(bad) - SHOWN_LEVELS} more bad levels" if len(bad) > SHOWN_LEVELS else ""
            study.problem("; ".join(dict.fromkeys(bad[:SHOWN_LEVELS])) + more, key)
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


def _too_large(study: Study, spec: dict) -> bool:
    """Problem (and True) when the design would make more than ``execution.max_runs`` rows.

    Counted from the design's arithmetic before any level is made or sample drawn.
    """
    limit = study.execution.get("max_runs") or MAX_RUNS
    given = spec.get("factors")
    factor_specs: dict = given if isinstance(given, dict) else {}
    for name, fspec in factor_specs.items():
        if factors.level_count(fspec) > limit:
            study.problem(f"has {factors.level_count(fspec)} levels; execution.max_runs is {limit}",
                          f"design.factors.{name}")
            return True
    reps = spec.get("replicates")
    reps = reps if isinstance(reps, int) and not isinstance(reps, bool) and reps >= 1 else 1
    points = design.size(spec)
    rows = points * reps * max(1, len(study.members))
    if rows > limit:
        reps_text = f"{reps} replicates x " if reps > 1 else ""
        study.problem(f"makes {rows} runs ({points} points x {reps_text}"
                      f"{max(1, len(study.members))} suspensions); execution.max_runs is {limit}", "design")
        return True
    return False


def _check(value, typ, **kw) -> str | None:
    from suspension.core.fields import Field

    return Field(typ, **kw).check(value)


def _levels(fspec, name: str) -> list:
    """Values to range-check: every grid level, or the two bounds of a sampled factor."""
    if isinstance(fspec, dict) and set(fspec) == {"low", "high"}:
        factors.factor_bounds(name, fspec)  # raises ValueError for non-numbers and low >= high
        return [fspec["low"], fspec["high"]]
    return factors.factor_levels(fspec, name)


def _level_problem(study: Study, name: str, value) -> str | None:
    head = name.partition(".")[0]
    if name.startswith(uncertainty.WIDTH_PREFIX):
        return uncertainty.width_levels_problem(name, value) or None
    if head not in study.members and head not in study.failed_kinds and head not in ("scenario", "solver"):
        return None  # the address itself is wrong, already reported
    return study.check_value(name, value) or None


def _check_level(study: Study, name: str, value, key: str) -> bool:
    text = _level_problem(study, name, value)
    if text:
        study.problem(text, key)
    return bool(text)
