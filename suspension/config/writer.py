"""Write a complete suspension template (flat params and their sources) as YAML.

The output has every key of the template's schema that has a value, nested
in the schema's order, and a ``sources:`` block with one source per key, so
that it loads with ``load_suspension`` exactly like a shipped template.
Floats are written with the shortest repr that round-trips after rounding to
``DECIMALS`` places: 1e-6 mm moves no wheel-load curve measurably.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

from suspension.config.suspension_schema import SCHEMAS
from suspension.core.yamlio import unflatten

DECIMALS = 6
_TOP_LEVEL_FIRST = ("kind", "description")
_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_./-]*")
_YAML_WORDS = {"true", "false", "yes", "no", "on", "off", "null", "y", "n"}


def yaml_scalar(value: object, decimals: int | None = DECIMALS) -> str:
    """One YAML scalar; floats rounded to ``decimals`` places (None: their full repr)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value if decimals is None else round(value, decimals))
    text = str(value)
    if _PLAIN.fullmatch(text) and text.lower() not in _YAML_WORDS:
        return text
    # JSON strings are valid double-quoted YAML: safe for any text, no tags.
    return json.dumps(text, ensure_ascii=False)


def emit(node: dict, lines: list[str], indent: int = 0, decimals: int | None = DECIMALS) -> None:
    """Append the nested mapping ``node`` to ``lines`` as block-style YAML."""
    pad = " " * indent
    for key, value in node.items():
        if isinstance(value, dict):
            lines.append(f"{pad}{key}:")
            emit(value, lines, indent + 2, decimals)
        else:
            lines.append(f"{pad}{key}: {yaml_scalar(value, decimals)}")


def ordered_keys(params: dict) -> list[str]:
    """Keys of ``params`` in schema order (kind and description first), unknown keys last."""
    schema = SCHEMAS.get(str(params.get("kind")), {})
    known = [k for k in _TOP_LEVEL_FIRST if k in params]
    known += [k for k in schema if k in params and k not in known]
    return known + [k for k in params if k not in known]


def template_yaml(params: dict, sources: dict, *, header: str = "", default_source: str = "schema default") -> str:
    """YAML text of a complete template: values, then one source per key."""
    keys = ordered_keys(params)
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    emit(unflatten({k: params[k] for k in keys}), lines)
    lines.append("sources:")
    for key in keys:
        if key in _TOP_LEVEL_FIRST:
            continue
        lines.append(f"  {key}: {yaml_scalar(str(sources.get(key, default_source)))}")
    return "\n".join(lines) + "\n"


def write_template(path: str | Path, params: dict, sources: dict, *, header: str = "") -> Path:
    """Write :func:`template_yaml` to ``path`` (parents created); returns the path."""
    from suspension.core.out_files import write_file

    return write_file(path, template_yaml(params, sources, header=header).encode("utf-8"))
