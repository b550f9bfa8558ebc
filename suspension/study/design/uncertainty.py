"""A study's ``uncertainty:`` block: manufacturing scatter around every design point.

::

    uncertainty:
      samples: 256          # per design point
      seed: 1
      method: sobol         # scrambled Sobol (scipy.stats.qmc) | random
      inputs:               # scatter around the point's value, in the key's unit or in %
        eccentric.geometry.FG_mm: {normal: 0.05}           # standard deviation
        eccentric.geometry.CH_mm: {uniform: 0.1}           # +- half-width
        eccentric.spring.rate_N_per_mm: {normal_pct: 2}    # standard deviation in % of the value
      limits:
        kin_max_error_pct: "<= 3.8"
        safety_factor_worst: ">= 3"

Every design point (or the template's nominal point, without ``design:``)
gets the same ``samples`` draws: draw k is one vector of standard deviates
``z_k`` (one per input), the same at every point, and moves an input to
``nominal + width z`` (absolute widths) or ``nominal (1 + width/100 z)``
(``_pct`` widths). That is common random numbers: two points differ in
draw k only by their design, so their paired difference is free of the
scatter's noise (:func:`suspension.analysis.uncertainty.paired_difference`).

A design factor ``uncertainty.<input key>`` sweeps that input's width (its
levels replace the width given under ``inputs``), e.g. the FG tolerance.

Draws come from ``design.unit_sample`` (scrambled Sobol or numpy's PCG64)
and are prefixes of one sequence: raising ``samples`` keeps draws 0..n-1 and
adds new ones, and since the drawn values are in each run's spec (hence its
run_id), a re-run executes only the new draws. Adding or removing an input
changes every draw (Sobol's scrambling depends on the dimension).

Problems are added to the study with their key (file and line), like the
design's; the draws and the rows are made by :mod:`.uncertainty_plan`.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import math
import re
from dataclasses import dataclass

from suspension.core.fields import suggest
from suspension.config.study.sections import keyed_block, section_int

if TYPE_CHECKING:
    from suspension.config.study.parse import Study

KEYS = ("samples", "seed", "method", "inputs", "limits")
METHODS = ("sobol", "random")
#: Distribution -> (shape, width is a % of the nominal value).
DISTRIBUTIONS = {"normal": ("normal", False), "normal_pct": ("normal", True),
                 "uniform": ("uniform", False), "uniform_pct": ("uniform", True)}
#: Bounds checked before anything is drawn (the rows are bounded by execution.max_runs too).
MAX_SAMPLES = 1_000_000
MAX_INPUTS = 64
MAX_LIMITS = 32
#: A design factor that sweeps an input's width: ``uncertainty.<input key>``.
WIDTH_PREFIX = "uncertainty."
_LIMIT = re.compile(r"^\s*(<=|>=)\s*([-+0-9.eE]+)\s*$")


@dataclass(frozen=True)
class Input:
    """One scattered key: ``shape`` (normal | uniform), ``width`` (sd or half-width), ``relative`` (%)."""

    key: str
    distribution: str
    width: float

    @property
    def shape(self) -> str:
        return DISTRIBUTIONS[self.distribution][0]

    @property
    def relative(self) -> bool:
        return DISTRIBUTIONS[self.distribution][1]


@dataclass(frozen=True)
class Limit:
    """``response op bound``: the sample breaks it when the inequality does not hold."""

    response: str
    op: str
    bound: float

    @property
    def text(self) -> str:
        return f"{self.response} {self.op} {self.bound:g}"


@dataclass(frozen=True)
class Uncertainty:
    """A parsed ``uncertainty:`` block: draws per point, seed, method, inputs and limits in file order."""

    samples: int
    seed: int
    method: str
    inputs: tuple
    limits: tuple


def parse(study: Study, max_runs: int | None = None) -> Uncertainty | None:
    """The study's uncertainty block, its problems added to ``study`` (None when absent or broken).

    ``max_runs``: the study's bound on rows (``design_check`` passes it), checked before anything is drawn.
    """
    value = getattr(study, "uncertainty", None)
    if value is None:
        return None
    before = len(study.problems)
    if keyed_block(study, value, "uncertainty", KEYS, "samples, seed, method, inputs, limits") is None:
        return None
    # A missing or bad count is reported and taken as its lowest value, so that the rest still checks.
    samples = section_int(study, value, "samples", 1, MAX_SAMPLES, "uncertainty") or 1
    seed = section_int(study, value, "seed", 0, 2**32 - 1, "uncertainty") or 0
    method = value.get("method", "sobol")
    if method not in METHODS:
        study.problem(f"must be one of {' | '.join(METHODS)}, got {method!r}", "uncertainty.method")
    inputs = _inputs(study, value.get("inputs"))
    limits = _limits(study, value.get("limits"))
    _conflicts(study)
    if max_runs is not None:
        _size(study, samples, max_runs)
    if len(study.problems) > before:
        return None
    return Uncertainty(samples, seed, method, tuple(inputs), tuple(limits))


def require(study: Study) -> Uncertainty:
    """The uncertainty of a study that ``design_check.load`` accepted."""
    out = parse(study)
    if out is None:
        raise ValueError(f"{study.name}: no valid uncertainty block")  # a caller's bug: load() checks first
    return out


def _inputs(study, value) -> list[Input]:
    where = "uncertainty.inputs"
    if not isinstance(value, dict) or not value:
        study.problem("must be a non-empty mapping of <suspension>.<key> -> {normal: SD} | {uniform: HALF_WIDTH}"
                      " (or normal_pct, uniform_pct)", where)
        return []
    if len(value) > MAX_INPUTS:
        study.problem(f"at most {MAX_INPUTS} inputs, got {len(value)}", where)
        return []
    out = []
    for name, spec in value.items():
        key = f"{where}.{name}"
        if not _numeric_key(study, str(name), key):
            continue
        if not isinstance(spec, dict) or len(spec) != 1:
            study.problem(f"must be one distribution and its width, e.g. {{normal: 0.05}}; "
                          f"distributions: {', '.join(DISTRIBUTIONS)}", key)
            continue
        (dist, width), = spec.items()
        if dist not in DISTRIBUTIONS:
            study.problem(f"unknown distribution '{dist}'{suggest(str(dist), list(DISTRIBUTIONS))} "
                          f"(distributions: {', '.join(DISTRIBUTIONS)})", f"{key}.{dist}")
            continue
        text = width_problem(width)
        if text:
            study.problem(text, f"{key}.{dist}")
            continue
        out.append(Input(str(name), str(dist), float(width)))
    return out


def width_problem(width: object) -> str | None:
    """Why ``width`` cannot be a distribution's width (standard deviation or half-width), or None."""
    if isinstance(width, bool) or not isinstance(width, (int, float)) or not math.isfinite(width):
        return f"the width must be a finite number, got {width!r}"
    if width < 0:
        return f"the width must be >= 0 (a standard deviation or half-width), got {width:g}"
    return None


def _numeric_key(study, name: str, key: str) -> bool:
    """Problem (False) unless ``name`` addresses a number-valued key of a suspension or the scenario."""
    head, _, rest = name.partition(".")
    if head in study.members:
        fld = study.field_of(name)
        if fld is None:
            from suspension.config.suspension_schema import SCHEMAS

            schema = SCHEMAS[study.members[head].template.kind]
            study.problem(f"unknown parameter{suggest(rest, list(schema))}", key)
            return False
        if fld.type is not float:
            study.problem("must be a number-valued key (scatter moves numbers)", key)
            return False
        return True
    if head == "scenario" and study.scenario is not None:
        params = study.scenario.params
        if rest not in params:
            study.problem(f"unknown parameter{suggest(rest, list(params))}", key)
            return False
        nominal = params[rest]
        if isinstance(nominal, bool) or not isinstance(nominal, (int, float)):
            study.problem("must be a number-valued key (scatter moves numbers)", key)
            return False
        return True
    if head == "scenario" or _failed_member(study, head):
        return False  # the scenario or the template had problems, reported where they are
    targets = [*study.members, "scenario"]
    study.problem(f"must be <suspension>.<key> or scenario.<key>{suggest(head, targets)} "
                  f"(suspensions: {', '.join(study.members) or 'none'})", key)
    return False


def _failed_member(study, head: str) -> bool:
    value = study.raw.get("suspensions")
    names = [str(v).rsplit("/", 1)[-1].rsplit(".", 1)[0] for v in value] if isinstance(value, list) \
        else list(value) if isinstance(value, dict) else []
    return head in names


def _limits(study, value) -> list[Limit]:
    if value is None:
        return []
    where = "uncertainty.limits"
    if not isinstance(value, dict):
        study.problem('must be a mapping of response -> "<= X" or ">= X"', where)
        return []
    if len(value) > MAX_LIMITS:
        study.problem(f"at most {MAX_LIMITS} limits, got {len(value)}", where)
        return []
    from suspension.config.responses import known_responses
    from suspension.study.design.constraints import COLUMNS as PREPASS_COLUMNS

    known = [*known_responses(), *PREPASS_COLUMNS]
    out = []
    for name, text in value.items():
        key = f"{where}.{name}"
        if name not in known:
            study.problem(f"unknown response '{name}'{suggest(str(name), known)}", key)
            continue
        limit = parse_limit(str(name), text)
        if limit is None:
            study.problem(f'must be "<= NUMBER" or ">= NUMBER", got {text!r}', key)
            continue
        out.append(limit)
    return out


def parse_limit(response: str, text: object) -> Limit | None:
    """``"<= 3.8"`` or ``">= 3"`` as a :class:`Limit` on ``response``; None when malformed."""
    m = _LIMIT.match(text) if isinstance(text, str) else None
    bound = _float(m.group(2)) if m else None
    return None if m is None or bound is None else Limit(response, m.group(1), bound)


def _float(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _conflicts(study) -> None:
    """What the uncertainty block cannot be combined with (yet), and width factors of unknown inputs."""
    design = study.design or {}
    if "replicates" in design:
        study.problem("design.replicates and uncertainty: not both (each sample would need its own roads)",
                      "uncertainty")
    if getattr(study, "optimize", None) is not None:
        study.problem("an optimize: study cannot have an uncertainty block (yet): evaluate the chosen "
                      "designs in a study with design: rows", "uncertainty")
    inputs = (study.uncertainty or {}).get("inputs") if isinstance(study.uncertainty, dict) else None
    inputs = inputs if isinstance(inputs, dict) else {}
    given_factors, given_rows = design.get("factors"), design.get("rows")
    factors: dict = given_factors if isinstance(given_factors, dict) else {}
    rows: list = given_rows if isinstance(given_rows, list) else []
    keyed = [(f, f"design.factors.{f}") for f in factors] + \
        [(f, f"design.rows[{i}].{f}") for i, r in enumerate(rows) if isinstance(r, dict) for f in r]
    for name, key in keyed:
        if isinstance(name, str) and name.startswith(WIDTH_PREFIX):
            target = name[len(WIDTH_PREFIX):]
            if target not in inputs:
                study.problem(f"sweeps the width of '{target}', which is not an uncertainty input"
                              f"{suggest(target, list(inputs))}", key)


def _size(study, samples: int, limit: int) -> None:
    """Problem when the draws make more rows than ``limit`` (``execution.max_runs``), counted before any is drawn."""
    from suspension.study.design.points import size

    points, members = size(study.design), max(1, len(study.members))
    rows = points * (samples + 1) * members
    if rows > limit:
        study.problem(f"makes {rows} runs ({points} points x {samples + 1} samples, the nominal one included, x "
                      f"{members} suspensions); execution.max_runs is {limit}", "uncertainty.samples")


def width_levels_problem(name: str, value: object) -> str | None:
    """Why ``value`` cannot be a level of the width factor ``name`` (design_check calls this), or None."""
    return width_problem(value) if name.startswith(WIDTH_PREFIX) else None
