"""Safe YAML reading that remembers where every key stands.

PyYAML's loaders forget line numbers and silently keep the last of two equal
keys. We compose the node tree with the safe loader and build plain Python
values ourselves, so that we can (a) refuse any tag that is not a plain YAML
type -- nothing is ever constructed from a tag -- (b) refuse duplicate keys and
(c) return, beside the data, the line of every key path for error messages.
"""
from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

from ..errors import ConfigError, Problem

_PLAIN_TAGS = {
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
}
_MAP_TAG = "tag:yaml.org,2002:map"
_SEQ_TAG = "tag:yaml.org,2002:seq"


class Located(dict):
    """A parsed document: the data plus ``lines`` (key path -> 1-based line)."""


def _line(node: yaml.Node) -> int:
    return node.start_mark.line + 1


def _build(node, path, lines, problems, loader, file):
    if node.tag not in _PLAIN_TAGS | {_MAP_TAG, _SEQ_TAG}:
        problems.append(Problem(f"tag {node.tag!r} is not allowed (plain YAML values only)",
                                file, _line(node), path or None))
        return None
    if isinstance(node, yaml.MappingNode):
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode) or key_node.tag == _MAP_TAG:
                problems.append(Problem("keys must be plain names", file, _line(key_node), path or None))
                continue
            key = str(loader.construct_object(key_node)) if key_node.tag in _PLAIN_TAGS else None
            if key is None:
                problems.append(Problem(f"tag {key_node.tag!r} is not allowed", file, _line(key_node), path or None))
                continue
            sub = f"{path}.{key}" if path else key
            if key in out:
                problems.append(Problem(f"duplicate key (first on line {lines[sub]})",
                                        file, _line(key_node), sub))
                continue
            lines[sub] = _line(key_node)
            out[key] = _build(value_node, sub, lines, problems, loader, file)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(item, f"{path}[{i}]", lines, problems, loader, file)
                for i, item in enumerate(node.value)]
    return loader.construct_object(node)


def parse_yaml(text: str, file: str) -> Located:
    """Parse ``text``; raise :class:`ConfigError` listing every problem found."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        line = mark.line + 1 if mark is not None else None
        raise ConfigError([Problem(f"YAML syntax error: {err.problem or err.context}", file, line)]) from None
    except yaml.YAMLError as err:
        raise ConfigError([Problem(f"YAML error: {err}", file)]) from None
    if root is None:
        raise ConfigError([Problem("file is empty", file)])
    if not isinstance(root, yaml.MappingNode):
        raise ConfigError([Problem("top level must be a mapping of keys to values", file, _line(root))])
    lines: dict[str, int] = {}
    problems: list[Problem] = []
    data = _build(root, "", lines, problems, yaml.SafeLoader(""), file)
    if problems:
        raise ConfigError(problems)
    doc = Located(data)
    doc.lines = lines
    doc.file = file
    return doc


_PARSED: dict[tuple, Located] = {}
_PARSED_MAX = 256


def load_yaml(path: str | Path) -> Located:
    """Read and parse a YAML file (see :func:`parse_yaml`).

    A study resolves the same templates once per design point and level, so
    parsed files are kept, keyed by path and content (reading is cheap, parsing
    is not; an edited file is parsed again however quickly it was edited), and
    each caller gets its own deep copy.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ConfigError([Problem(f"cannot read file: {err.strerror}", str(path))]) from None
    key = (str(path), text)
    if key not in _PARSED:
        if len(_PARSED) >= _PARSED_MAX:
            _PARSED.clear()
        _PARSED[key] = parse_yaml(text, str(path))
    cached = _PARSED[key]
    doc = Located(copy.deepcopy(dict(cached)))
    doc.lines, doc.file = dict(cached.lines), str(path)
    return doc


def flatten(data: dict, prefix: str = "") -> dict[str, Any]:
    """Nested mapping -> {"a.b.c": leaf}; lists are leaves."""
    out: dict[str, Any] = {}
    for key, value in data.items():
        sub = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, dict):
            out.update(flatten(value, sub))
        else:
            out[sub] = value
    return out


def unflatten(flat: dict[str, Any]) -> dict:
    """Inverse of :func:`flatten`."""
    out: dict = {}
    for path, value in flat.items():
        node = out
        *parents, leaf = path.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    return out
