"""Study files: schema, loading and every problem with file, line and key.

A study names its suspensions (templates, optionally with ``set`` overrides),
one scenario, solver settings, a design, outputs, execution settings and tags::

    suspensions: [reference, eccentric]          # or {name: {template: T, set: {KEY: VALUE}}}
    scenario: leyni                              # or {template: T, set: {...}}
    design: {method: full_factorial, factors: {eccentric.spring.rate_N_per_mm: [80, 100]}}

A factor key addresses a value the way ``simulate --set`` does:
``<suspension>.<template key>`` (that suspension only), ``scenario.<key>``
(every run) or ``solver.<key>``. This module checks the file's shape and what
every factor and override addresses; the design itself (levels, ranges,
expansion) is checked by :mod:`suspension.study.design.check`, which adds its problems
to :attr:`Study.problems` so the user still sees them all at once.
"""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from suspension.core.errors import ConfigError, Problem
from suspension.config.responses import check_responses
from suspension.core.fields import Field, suggest, validate
from suspension.config.study.files import find_study, study_files  # noqa: F401 -- where studies are found, re-exported
from suspension.config.study.scenario import NOT_FACTORS, load_scenario_with, scenario_keys
from suspension.config.study.sections import keyed_block, parse_analysis, parse_nightly, parse_tags
from suspension.config.suspension_schema import SCHEMAS
from suspension.config.study.references import FILE_KEYS, referenced_files
from suspension.config.templates import Template, load_suspension
from suspension.core.folders import is_file
from suspension.core.yamlio import flatten, load_yaml, without_echoes

from suspension.config.study.keys import (DESIGN_KEYS, EXECUTION_SCHEMA, OUTPUTS_SCHEMA, RESERVED, TOP_KEYS,
                                            solver_key, solver_schema)

if TYPE_CHECKING:
    from suspension.config.scenarios import Scenario

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_-]*$")


@dataclass
class Member:
    """One suspension of a study: the name it has here and its resolved template."""

    name: str
    template: Template
    overrides: dict[str, Any]


@dataclass
class Study:
    """A parsed study. ``problems`` is empty when the file is valid so far."""

    name: str
    file: str
    sha256: str
    lines: dict[str, int]
    raw: dict
    description: str = ""
    members: dict[str, Member] = field(default_factory=dict)
    scenario_name: str = ""
    scenario_overrides: dict[str, Any] = field(default_factory=dict)
    scenario: Any = None
    solver: dict[str, Any] = field(default_factory=dict)
    design: dict | None = None
    optimize: dict | None = None
    uncertainty: dict | None = None  # its schema: suspension.study.design.uncertainty (design_check.load)
    outputs: dict = field(default_factory=lambda: {"timeseries": False})
    execution: dict = field(default_factory=dict)
    tags: list[str] = field(default_factory=list)
    nightly: dict = field(default_factory=dict)
    responses: list[str] = field(default_factory=list)
    analysis: dict = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)
    yaml_problems: list[Problem] = field(default_factory=list)
    #: The kind of each suspension whose ``set:`` had problems: its factors are still checked, in the same pass.
    failed_kinds: dict[str, str] = field(default_factory=dict)
    #: The scenario file read and checked once (see scenario_with).
    _scenario_overrider: Any = field(default=None, init=False, repr=False, compare=False)

    def problem(self, message: str, key: str) -> None:
        self.problems.append(Problem(message, self.file, line_of(key, self.lines), key))

    def field_of(self, factor: str) -> Field | None:
        """The schema Field a factor addresses (None for scenario keys: see check_value)."""
        head, _, rest = factor.partition(".")
        if head == "solver":
            return solver_schema().get(solver_key(rest))
        if head in self.members:
            return SCHEMAS[self.members[head].template.kind].get(rest)
        if head in self.failed_kinds:
            return SCHEMAS[self.failed_kinds[head]].get(rest)
        return None

    def check_value(self, factor: str, value: object) -> str | None:
        """Why ``value`` is not allowed for ``factor``, or None (the templates' own checks)."""
        fld = self.field_of(factor)
        if fld is not None:
            head, _, rest = factor.partition(".")
            text = fld.check(value)
            if text is None and rest in FILE_KEYS and head in self.members:
                member = self.members[head].template
                bad = referenced_files({rest: value}, member.file)
                text = "; ".join(str(p) if p.file else p.message for _, p in bad) or None
            return text
        head, _, rest = factor.partition(".")
        if head != "scenario":
            return None
        try:
            self.scenario_with({rest: value})
        except ConfigError as err:
            return "; ".join(p.message for p in err.problems)
        return None

    def scenario_with(self, overrides: dict) -> Scenario:
        """The study's scenario with ``overrides`` on top of its own (flat keys, no 'scenario.').

        The scenario file is read and checked once per study, then only the
        overridden keys and the cross-checks per call: a design point costs
        that, not a file parse (see ``config.scenarios.scenario_overrider``).
        """
        from suspension.config.scenarios import scenario_overrider

        if self._scenario_overrider is None:
            self._scenario_overrider = scenario_overrider(self.scenario_name, self.file)
        return self._scenario_overrider({**self.scenario_overrides, **overrides})


def line_of(key: str, lines: dict[str, int]) -> int | None:
    """Line of ``key``, else of its nearest parent in the file."""
    while key:
        if key in lines:
            return lines[key]
        key = re.sub(r"(\.[^.]*|\[\d+\])$", "", key) if ("." in key or "[" in key) else ""
    return None


def parse_study(name_or_path: str) -> Study:
    """Read and check a study file; problems are collected in ``Study.problems``.

    Raises ConfigError only when the file cannot be read as YAML at all.
    """
    path = find_study(name_or_path)
    yaml_problems: list[Problem] = []
    doc = load_yaml(path, yaml_problems)  # first: it bounds the file's size before anything reads it whole
    try:
        data = path.read_bytes()
    except OSError as err:
        raise ConfigError([Problem(f"cannot read file: {err.strerror}", str(path))]) from None
    study = Study(name=path.stem, file=str(path), sha256=hashlib.sha256(data).hexdigest(),
                  lines=dict(doc.lines), raw=dict(doc))
    study.problems += yaml_problems  # reported with everything below, in one pass
    study.yaml_problems = list(yaml_problems)
    for key in doc:
        if key not in TOP_KEYS:
            study.problem(f"unknown key{suggest(key, list(TOP_KEYS))}", key)
    if not isinstance(doc.get("description", ""), str):
        study.problem("must be free text", "description")
    description = doc.get("description")
    study.description = description if isinstance(description, str) else ""
    _suspensions(study, doc.get("suspensions"), path)
    _scenario(study, doc.get("scenario"))
    study.solver = _flat_block(study, doc, "solver", None)
    study.outputs = _flat_block(study, doc, "outputs", OUTPUTS_SCHEMA)
    study.execution = _flat_block(study, doc, "execution", EXECUTION_SCHEMA)
    parse_tags(study, doc.get("tags", []))
    parse_nightly(study, doc.get("nightly"))
    study.responses = check_responses(study, doc.get("responses"))
    parse_analysis(study, doc.get("analysis"))
    _design(study, doc.get("design"))
    study.optimize = doc.get("optimize")  # its schema: suspension.study.design.optimize_schema (design_check.load)
    study.uncertainty = doc.get("uncertainty")  # its schema: suspension.study.design.uncertainty (design_check.load)
    return study


# --- sections ---------------------------------------------------------------
def _template_path(template: str, study_file: Path) -> str:
    """A template given as a path relative to the study file's folder, or a name."""
    beside = study_file.parent / template
    return str(beside) if Path(template).suffix and not Path(template).is_absolute() and is_file(beside) else template


def _suspensions(study: Study, value, path: Path) -> None:
    if value is None:
        study.problem("missing key", "suspensions")
        return
    entries: dict[str, tuple[Any, dict, str]] = {}
    if isinstance(value, list):
        for i, item in enumerate(value):
            if not isinstance(item, str) or not item:
                study.problem(f"item {i} must be a template name, got {item!r}", "suspensions")
                continue
            name = Path(item).stem
            if name in entries:
                study.problem(f"suspension '{name}' is listed twice", "suspensions")
            entries[name] = (item, {}, "suspensions")
    elif isinstance(value, dict):
        for name, spec in value.items():
            key = f"suspensions.{name}"
            if isinstance(spec, str) or spec is None:
                entries[name] = (spec or name, {}, key)
                continue
            if not isinstance(spec, dict):
                study.problem("must be a template name or {template: NAME, set: {KEY: VALUE}}", key)
                continue
            for sub in spec:
                if sub not in ("template", "set"):
                    study.problem(f"unknown key{suggest(sub, ['template', 'set'])}", f"{key}.{sub}")
            overrides = spec.get("set") or {}
            if not isinstance(overrides, dict):
                study.problem("must be a mapping of template keys to values", f"{key}.set")
                overrides = {}
            template = spec.get("template", name)
            if not isinstance(template, str):
                study.problem("must be a template name", f"{key}.template")
                continue
            entries[name] = (template, flatten(overrides), key)
    else:
        study.problem("must be a list of template names or a mapping name -> {template, set}", "suspensions")
        return
    if not entries:
        study.problem("must name at least one suspension", "suspensions")
    for name, (template, overrides, key) in entries.items():
        if not _NAME.match(name) or name in RESERVED:
            study.problem(f"'{name}' cannot name a suspension (letters, digits, _ and -; "
                          f"not {' or '.join(RESERVED)})", key)
            continue
        set_key = f"{key}.set"
        lines = {k: line_of(f"{set_key}.{k}", study.lines) for k in overrides}
        try:
            t = load_suspension(_template_path(template, path), overrides, override_where=study.file,
                                override_lines=lines)
        except ConfigError as err:
            _relocate(study, err, f"{set_key}.", key if key != "suspensions" else "suspensions",
                      template_key=f"{key}.template" if isinstance(value, dict) else key)
            if overrides:  # the template itself may be fine: its kind lets the factors be checked now
                try:
                    study.failed_kinds[name] = load_suspension(_template_path(template, path)).kind
                except ConfigError:
                    pass
            continue
        study.members[name] = Member(name, t, overrides)
        for ref_key, message in referenced_files(t.params, t.file):
            where = f"{set_key}.{ref_key}" if ref_key in overrides else None
            if where:
                study.problem(message.message, where)
            else:
                study.problems.append(Problem(message.message, message.file or t.file,
                                              message.line or t.lines.get(ref_key), message.key or ref_key))


def _relocate(study: Study, err: ConfigError, prefix: str, fallback: str, template_key: str) -> None:
    """Problems raised for our overrides (or a missing template) placed in the study file."""
    for p in err.problems:
        if p.file == study.file or p.file == "--set":
            key = p.key or ""
            if prefix.startswith("scenario.") and key.startswith("scenario."):
                key = key[len("scenario."):]  # the scenario loader names its keys scenario.<key>
            study.problem(p.message, prefix + key if key else fallback)
        elif p.file is None:
            study.problem(p.message, template_key)
        else:
            study.problems.append(p)  # the template's own problem: its file and line


def _scenario(study: Study, value) -> None:
    if value is None:
        study.problem("missing key (a scenario template, e.g. leyni)", "scenario")
        return
    overrides: dict = {}
    if isinstance(value, dict):
        for sub in value:
            if sub not in ("template", "set"):
                study.problem(f"unknown key{suggest(sub, ['template', 'set'])}", f"scenario.{sub}")
        name, overrides = value.get("template"), value.get("set") or {}
        if not isinstance(overrides, dict):
            study.problem("must be a mapping of scenario keys to values", "scenario.set")
            overrides = {}
        overrides = flatten(overrides)
        key = "scenario.template"
    else:
        name, key = value, "scenario"
    if not isinstance(name, str) or not name:
        study.problem("must be a scenario template name", key)
        return
    study.scenario_name, study.scenario_overrides = name, overrides
    try:
        study.scenario = load_scenario_with(name, overrides, study.file)
    except ConfigError as err:
        _relocate(study, err, "scenario.set.", "scenario", key)


def _flat_block(study: Study, doc: dict, section: str, schema: dict | None) -> dict:
    value = doc.get(section)
    if value is None:
        return validate({}, schema or {})[0]
    if not isinstance(value, dict):
        study.problem("must be a mapping of keys to values", section)
        return validate({}, schema or {})[0]
    flat = flatten(value)
    if schema is None:  # solver: keys and ranges belong to config.solver
        schema = solver_schema()
    lines = {k: line_of(f"{section}.{k}", study.lines) for k in flat}
    out, problems = validate(flat, schema, file=study.file, lines=lines, prefix=f"{section}.")
    study.problems += problems
    return out


def _design(study: Study, value) -> None:
    """Shape of ``design`` and what each factor addresses; levels are spec.py's job."""
    if value is None:
        return
    if keyed_block(study, value, "design", DESIGN_KEYS, "method, factors, ...") is None:
        return
    factors = value.get("factors")
    if factors is not None and not isinstance(factors, dict):
        study.problem("must be a mapping of factor -> levels", "design.factors")
        factors = None
    for name in factors or {}:
        _check_target(study, name, f"design.factors.{name}")
    rows = value.get("rows")
    if isinstance(rows, list):
        for i, row in enumerate(rows):
            if not isinstance(row, dict):
                study.problem("must be a mapping of factor -> value", f"design.rows[{i}]")
                continue
            for name in row:
                _check_target(study, name, f"design.rows[{i}].{name}")
    study.design = dict(value)


def _check_target(study: Study, name: str, key: str) -> None:
    """Problem unless the factor ``name`` addresses a key of what it names."""
    head, dot, rest = name.partition(".")
    targets = [*study.members, *RESERVED]
    if head == "uncertainty" and rest:
        return  # an uncertainty input's width, checked with the uncertainty block (study.uncertainty)
    if not dot or not rest:
        study.problem("must be <suspension>.<key path>, scenario.<key path> or solver.<key>", key)
    elif head == "solver":
        known = list(solver_schema())
        if rest not in known:
            study.problem(f"unknown solver setting{suggest(rest, known)}", key)
    elif head == "scenario":
        known = scenario_keys(study)
        if study.scenario is not None and rest not in known:
            study.problem(f"unknown parameter{suggest(rest, known)}", key)
    elif head in study.members or head in study.failed_kinds:
        kind = study.members[head].template.kind if head in study.members else study.failed_kinds[head]
        schema = SCHEMAS[kind]
        if rest in NOT_FACTORS:
            study.problem(f"'{rest}' cannot be a factor", key)
        elif rest not in schema:
            study.problem(f"unknown parameter{suggest(rest, list(schema))}", key)
    elif head not in targets and not _member_failed(study, head):
        study.problem(f"unknown suspension '{head}'{suggest(head, targets)}", key)


def _member_failed(study: Study, head: str) -> bool:
    """A suspension named in the study whose template had problems (already reported)."""
    value = study.raw.get("suspensions")
    if isinstance(value, list):
        names = [Path(v).stem for v in value if isinstance(v, str)]
    else:
        names = list(value) if isinstance(value, dict) else []
    return head in names


def raise_problems(study: Study) -> None:
    if study.problems:
        study.problems = without_echoes(study.problems, study.yaml_problems)
        order = {p: i for i, p in enumerate(study.problems)}
        raise ConfigError(sorted(dict.fromkeys(study.problems),
                                 key=lambda p: (p.file != study.file, p.file or "", p.line or 0, order[p])))
