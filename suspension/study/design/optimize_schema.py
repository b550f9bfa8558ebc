"""The ``optimize:`` block of a study: variables, objectives, constraints, budget.

::

    optimize:
      variables: {eccentric.geometry.CH_mm: {low: 45, high: 70}}
      objectives: {wheel_acc_max_ms2: min, "delta_pct(wheel_rise_max_mm)": min}
      constraints: {kin_max_error_pct: "<= 3.8", sag_travel_pct: "30 .. 60",
                    shock_travel_max_mm: "<= damper.stroke_mm"}
      trials: 3000
      seed: 1
      sampler: nsga2            # nsga2 (default for several objectives) | tpe | random
      population: 50            # nsga2 only: one generation, also the batch
      batch: 16                 # tpe | random: trials asked before the next tell

Every variable addresses the same suspension (the *design member*); the
study's other suspensions run once, as the reference. A quantity is a result
column (a metric, ``kin_max_error_pct`` or a pre-pass column, see
:mod:`.prepass`) or ``delta_pct(COLUMN)``, its difference in % against the
reference suspension's row. A bound is a number or a key of the design
member's template (its value in the trial, so a variable may move it).
Every problem is added to the study with its key, as for ``design:``.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import re
from dataclasses import dataclass

from suspension.config.limits import FORMS, split_limit
from suspension.config.responses import known_responses
from suspension.core.fields import suggest
from suspension.config.study.sections import keyed_block, section_int
from suspension.study.design.constraints import COLUMNS as PREPASS_COLUMNS

if TYPE_CHECKING:
    from suspension.config.study.parse import Study

KEYS = ("variables", "objectives", "constraints", "trials", "seed", "sampler", "population", "batch")
SAMPLERS = ("nsga2", "tpe", "random")
#: Largest trial budget: 100 000 trials is ~a day of simulations on 2 cores; a typo beyond is refused.
MAX_TRIALS = 100_000
MAX_VARIABLES = 50
MAX_OBJECTIVES = 4
DEFAULT_POPULATION = 50
DEFAULT_BATCH = 16
_DELTA = re.compile(r"^delta_pct\((\w+)\)$")


@dataclass(frozen=True)
class Quantity:
    """A result column, or its Δ % against the reference (``delta``)."""

    column: str
    delta: bool = False

    @property
    def name(self) -> str:
        return f"delta_pct({self.column})" if self.delta else self.column


@dataclass(frozen=True)
class Constraint:
    """``quantity op bound``; ``bound`` is a float or a template key of the design member."""

    quantity: Quantity
    op: str                      # "<=" or ">="
    bound: float | str

    @property
    def text(self) -> str:
        return f"{self.quantity.name} {self.op} {self.bound:g}" if isinstance(self.bound, float) else \
            f"{self.quantity.name} {self.op} {self.bound}"


@dataclass(frozen=True)
class Optimization:
    member: str                                  # the suspension the variables address
    variables: dict                              # study key -> (low, high), file order
    objectives: tuple                            # ((Quantity, "min"|"max"), ...)
    constraints: tuple                           # (Constraint, ...), file order, between -> two
    trials: int
    seed: int
    sampler: str
    population: int
    batch: int

    def params_of(self, values: dict) -> dict:
        """A trial's variable values keyed by template key (without the member prefix)."""
        return {k.partition(".")[2]: v for k, v in values.items()}

    @property
    def references(self) -> bool:
        """Whether anything needs the reference suspension's dynamic row."""
        quantities = [q for q, _ in self.objectives] + [c.quantity for c in self.constraints]
        return any(q.delta for q in quantities)


def columns() -> list[str]:
    """Result columns an objective or constraint may name."""
    return [*known_responses(), *PREPASS_COLUMNS]


def parse(study: Study) -> Optimization | None:
    """The study's optimisation, problems added to ``study`` (None when it has none or is broken)."""
    value = study.optimize
    if value is None:
        return None
    before = len(study.problems)
    if study.design is not None:
        study.problem("a study has design: or optimize:, not both", "optimize")
    if keyed_block(study, value, "optimize", KEYS, "variables, objectives, trials, seed, ...") is None:
        return None
    member, variables = _variables(study, value.get("variables"))
    objectives = _objectives(study, value.get("objectives"))
    constraints = _constraints(study, value.get("constraints") or {}, member)
    trials = section_int(study, value, "trials", 1, MAX_TRIALS, "optimize", missing_at="optimize")
    seed = section_int(study, value, "seed", 0, 2**32 - 1, "optimize")
    default_sampler = "nsga2" if len(objectives) > 1 else "tpe"
    sampler = value.get("sampler", default_sampler)
    if sampler not in SAMPLERS:
        study.problem(f"must be one of {' | '.join(SAMPLERS)}, got {sampler!r}", "optimize.sampler")
    population = section_int(study, value, "population", 2, 10_000, "optimize", default=DEFAULT_POPULATION)
    batch = section_int(study, value, "batch", 1, 10_000, "optimize", default=DEFAULT_BATCH)
    if sampler == "nsga2" and "batch" in value:
        study.problem("not used by nsga2: a batch is one generation (population)", "optimize.batch")
    if sampler != "nsga2" and "population" in value:
        study.problem("only used by nsga2", "optimize.population")
    max_runs = study.execution.get("max_runs")
    if isinstance(trials, int) and isinstance(max_runs, int) and trials + len(study.members) - 1 > max_runs:
        study.problem(f"{trials} trials and {len(study.members) - 1} reference runs exceed execution.max_runs "
                      f"= {max_runs}", "optimize.trials")
    if len(study.problems) > before or member is None:
        return None
    return Optimization(member, variables, tuple(objectives), tuple(constraints), trials, seed, sampler,
                        population, population if sampler == "nsga2" else batch)


def require(study: Study) -> Optimization:
    """The optimisation of a study that ``design_check.load`` accepted (its problems were raised there)."""
    opt = parse(study)
    if opt is None:
        raise ValueError(f"{study.name}: not a valid optimisation study")  # a caller's bug: load() checks first
    return opt


def _variables(study, value) -> tuple[str | None, dict]:
    if not isinstance(value, dict) or not value:
        study.problem("must be a non-empty mapping of <suspension>.<key> -> {low, high}", "optimize.variables")
        return None, {}
    if len(value) > MAX_VARIABLES:
        study.problem(f"at most {MAX_VARIABLES} variables, got {len(value)}", "optimize.variables")
        return None, {}
    members, out = set(), {}
    for name, bounds in value.items():
        key = f"optimize.variables.{name}"
        head, _, rest = name.partition(".")
        if head not in study.members:
            if head in _named_suspensions(study):
                continue  # its template has problems, reported where they are
            known = list(study.members)
            study.problem(f"must address one of the study's suspensions ({', '.join(known)})"
                          f"{suggest(head, known)}", key)
            continue
        fld = study.field_of(name)
        if fld is None:
            study.problem(f"unknown parameter{suggest(rest, _float_keys(study, head))}", key)
            continue
        if fld.type is not float:
            study.problem("must be a number-valued key (an optimisation varies numbers)", key)
            continue
        if not isinstance(bounds, dict) or set(bounds) != {"low", "high"}:
            study.problem("must be {low: NUMBER, high: NUMBER}", key)
            continue
        low, high = bounds["low"], bounds["high"]
        if any(isinstance(b, bool) or not isinstance(b, (int, float)) for b in (low, high)) or not low < high:
            study.problem(f"needs numbers with low < high, got low {low!r}, high {high!r}", key)
            continue
        bad = [text for text in (study.check_value(name, b) for b in (low, high)) if text]
        if bad:
            study.problem(bad[0], key)
            continue
        members.add(head)
        out[name] = (float(low), float(high))
    if len(members) > 1:
        study.problem(f"every variable must address the same suspension, got {', '.join(sorted(members))}",
                      "optimize.variables")
        return None, out
    if len(study.members) < 2 and members:
        study.problem("needs a second suspension to compare with (e.g. suspensions: [reference, eccentric])",
                      "suspensions")
    return (members.pop() if members else None), out


def _named_suspensions(study) -> list[str]:
    from pathlib import Path

    value = study.raw.get("suspensions")
    return [Path(v).stem for v in value if isinstance(v, str)] if isinstance(value, list) else list(value or {})


def _float_keys(study, head: str) -> list[str]:
    from suspension.config.suspension_schema import SCHEMAS

    return [k for k, f in SCHEMAS[study.members[head].template.kind].items() if f.type is float]


def quantity(text: object, study: Study, key: str) -> Quantity | None:
    """Parse ``COLUMN`` or ``delta_pct(COLUMN)``; problem and None when unknown."""
    if not isinstance(text, str):
        study.problem("must be a result column name or delta_pct(COLUMN)", key)
        return None
    m = _DELTA.match(text)
    column = m.group(1) if m else text
    known = columns()
    if column not in known:
        study.problem(f"unknown result column '{column}'{suggest(column, known)}", key)
        return None
    if m and column == "kin_max_error_pct":
        study.problem("delta_pct is not defined for kin_max_error_pct (the reference's own error is 0)", key)
        return None
    return Quantity(column, bool(m))


def _objectives(study, value) -> list:
    if not isinstance(value, dict) or not value:
        study.problem("must be a non-empty mapping of column -> min | max", "optimize.objectives")
        return []
    if len(value) > MAX_OBJECTIVES:
        study.problem(f"at most {MAX_OBJECTIVES} objectives, got {len(value)}", "optimize.objectives")
        return []
    out = []
    for name, direction in value.items():
        key = f"optimize.objectives.{name}"
        q = quantity(name, study, key)
        if direction not in ("min", "max"):
            study.problem(f"must be min or max, got {direction!r}", key)
        elif q is not None:
            out.append((q, direction))
    return out


def _constraints(study, value, member: str | None) -> list:
    if not isinstance(value, dict):
        study.problem('must be a mapping of column -> "<= X", ">= X" or "LOW .. HIGH"', "optimize.constraints")
        return []
    out = []
    for name, text in value.items():
        key = f"optimize.constraints.{name}"
        q = quantity(name, study, key)
        split = split_limit(text)
        if split is None:
            study.problem(f"must be {FORMS} (X a number or a template key), got {text!r}", key)
            continue
        pairs, between = split
        limits = [_limit(study, b, member, key) for _, b in pairs]
        if any(lim is None for lim in limits) or q is None:
            continue
        if between and all(isinstance(lim, float) for lim in limits) and not limits[0] < limits[1]:
            study.problem(f"needs LOW < HIGH, got {text!r}", key)
            continue
        out += [Constraint(q, op, lim) for (op, _), lim in zip(pairs, limits)]
    return out


def _limit(study, text: str, member: str | None, key: str):
    try:
        return float(text)
    except ValueError:
        pass
    if member is None:
        return None  # the variables are broken; already reported
    fld = study.field_of(f"{member}.{text}")
    if fld is None or fld.type is not float:
        study.problem(f"bound '{text}' is neither a number nor a number-valued key of {member}"
                      f"{suggest(text, _float_keys(study, member))}", key)
        return None
    return text
