"""Finding, loading and validating templates (suspensions, scenarios, tires, curves).

A template is referred to by name (its file stem among the shipped
``templates/<kind>/``, package data: see :mod:`suspension.core.folders`) or by
path. A template copied anywhere still works: the names it uses (``extends``,
curves, tires) always resolve to the shipped files first, then beside the file.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from suspension.core.folders import find_template
from suspension.core.errors import ConfigError, Problem
from suspension.core.fields import raise_if, suggest, validate
from suspension.config.suspension_schema import SCHEMAS, cross_checks
from suspension.core.yamlio import flatten, load_yaml

@dataclass
class Template:
    """A resolved template: flat dotted params, their sources, and where it came from."""

    name: str
    kind: str
    params: dict[str, Any]
    sources: dict[str, str] = field(default_factory=dict)
    file: str = ""
    lines: dict[str, int] = field(default_factory=dict)


def _merged_params(path: Path, seen: tuple = ()) -> tuple[dict, dict, dict, dict]:
    """Flat params, sources and lines of a file with its ``extends`` chain applied."""
    doc = load_yaml(path)
    sources = doc.pop("sources", None) or {}
    if not isinstance(sources, dict):
        raise ConfigError([Problem("must be a mapping of key to source", str(path), doc.lines.get("sources"), "sources")])
    flat = flatten(doc)
    lines = dict(doc.lines)
    base_name = flat.pop("extends", None)
    if base_name is None:
        return flat, {k: str(v) for k, v in flatten(sources).items()}, lines, {k: str(path) for k in flat}
    if not isinstance(base_name, str):
        raise ConfigError([Problem("must be a template name", str(path), lines.get("extends"), "extends")])
    try:
        base_path = find_template(base_name, "suspensions", near=path)
    except ConfigError as err:
        raise ConfigError([Problem(p.message, str(path), lines.get("extends"), "extends")
                           for p in err.problems]) from None
    if base_path.resolve() in seen:
        raise ConfigError([Problem(f"template '{base_name}' extends itself", str(path), lines.get("extends"), "extends")])
    bflat, bsrc, blines, bfiles = _merged_params(base_path, seen + (base_path.resolve(),))
    bflat.update(flat)
    bsrc.update({k: str(v) for k, v in flatten(sources).items()})
    blines = {k: v for k, v in blines.items() if k not in flat}
    bfiles.update({k: str(path) for k in flat})
    return bflat, bsrc, {**blines, **lines}, bfiles


def load_suspension(name_or_path: str, overrides: dict[str, Any] | None = None, *,
                    override_where: str = "--set", override_lines: dict | None = None,
                    override_prefix: str = "") -> Template:
    """Load, inherit, override and validate a suspension template.

    ``overrides`` are flat dotted keys (a study's ``set``, a factor, ``--set``);
    their problems are reported at ``override_where`` (a file or '--set'), their
    keys with ``override_prefix`` in front (``eccentric.`` for ``--set eccentric.X``).
    """
    path = find_template(name_or_path, "suspensions")
    flat, sources, lines, files = _merged_params(path, (path.resolve(),))
    kind = flat.get("kind")
    if not isinstance(kind, str) or kind not in SCHEMAS:
        raise ConfigError([Problem(f"must be one of {', '.join(SCHEMAS)}; got {kind!r}", str(path),
                                   lines.get("kind"), "kind")])
    schema = SCHEMAS[kind]
    problems = []
    # Each key is reported in the file that set it (a template may extend another).
    for file in dict.fromkeys(files.values()):
        part = {k: v for k, v in flat.items() if files.get(k) == file}
        _, found = validate(part, {k: f for k, f in schema.items()}, file=file, lines=lines)
        problems += [p for p in found if p.message != "missing key"]
    values, found = validate(flat, schema, file=str(path), lines=lines)
    problems += [p for p in found if p.message == "missing key"]
    if overrides:  # checked with the template's own keys: every problem in one pass
        values, found = apply_overrides(values, overrides, schema, override_where, override_lines or {},
                                        override_prefix)
        problems += found
    raise_if(problems)
    raise_if([Problem(msg, override_where if overrides and key in overrides else str(path),
                      (override_lines or {}).get(key) if overrides and key in overrides else lines.get(key), key)
              for key, msg in cross_checks(values)])
    return Template(name=path.stem, kind=kind, params=values, sources=sources, file=str(path), lines=lines)


def apply_overrides(values: Mapping[str, Any], overrides: Mapping[str, Any], schema: Mapping[str, Any], where: str,
                    lines: Mapping[str, int] | None = None, prefix: str = "",
                    passthrough: tuple = ()) -> tuple[dict[str, Any], list[Problem]]:
    """(values with overrides, problems): each override checked against ``schema``.

    Keys starting with one of ``passthrough`` are taken unchecked (a scenario's
    road section, which the road builder checks as a whole).
    """
    out, lines = dict(values), lines or {}
    problems = []
    for key, value in overrides.items():
        if key == "kind":  # another kind is another template: its schema, its model
            problems.append(Problem("cannot be overridden: use a template of the kind you want", where,
                                    lines.get(key), prefix + key))
            continue
        if passthrough and key.startswith(passthrough):
            out[key] = value
            continue
        if key not in schema:
            # The names a suggestion may come from, only when one is needed (a scenario sweep calls this per point).
            known = list(schema) + [k for k in values if k.startswith(passthrough)] if passthrough else list(schema)
            problems.append(Problem(f"unknown parameter{suggest(key, known)}", where, lines.get(key),
                                    prefix + key))
            continue
        text = schema[key].check(value)
        if text:
            problems.append(Problem(text, where, lines.get(key), prefix + key))
        out[key] = value
    return out, problems
