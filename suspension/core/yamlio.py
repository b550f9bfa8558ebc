"""Safe YAML reading that remembers where every key stands.

PyYAML's loaders forget line numbers and silently keep the last of two equal
keys. We compose the node tree with the safe loader and build plain Python
values ourselves, so that we can (a) refuse any tag that is not a plain YAML
type -- nothing is ever constructed from a tag -- (b) refuse duplicate keys and
(c) return, beside the data, the line of every key path for error messages.

Every input is bounded before it is held: the file's size (:data:`MAX_FILE_BYTES`,
from ``stat`` before reading), its nesting depth (:data:`MAX_DEPTH`, checked while
composing, so that no recursion runs deep) and aliases, which are refused (an
alias bomb expands a kilobyte into gigabytes; our files never need one).

Scalars follow the YAML 1.2 core schema (``1e-12`` and ``1.0e6`` are numbers;
only ``true``/``false`` are booleans). YAML 1.1 forms that PyYAML would read
differently from what a 1.2 reader (or a person) expects -- hex, octal and
sexagesimal integers, ``yes``/``no``/``on``/``off``, digits with ``_`` -- are
errors with a hint, never silently strings.
"""
from __future__ import annotations

import copy
import re
from pathlib import Path
from typing import Any

import yaml

from suspension.core.errors import ConfigError, Problem

_PLAIN_TAGS = {
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
}
_MAP_TAG = "tag:yaml.org,2002:map"
_SEQ_TAG = "tag:yaml.org,2002:seq"


#: Largest YAML file we read (bytes): a study of 100 000 listed rows fits in ~8 MB.
MAX_FILE_BYTES = 16 * 1024 * 1024
#: Deepest nesting of mappings and lists; our files use at most ~5 levels.
MAX_DEPTH = 32
#: Longest integer literal: beyond int64 no key of ours makes sense, and Python refuses >4300 digits.
MAX_INT_DIGITS = 18

_INT = re.compile(r"^[-+]?[0-9]+$")
_FLOAT = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$")
_BOOL = re.compile(r"^(true|True|TRUE|false|False|FALSE)$")
_NULL = re.compile(r"^(~|null|Null|NULL|)$")
#: YAML 1.1 spellings that are refused, each with what to write instead.
_YAML11 = (
    (re.compile(r"^[-+]?0[xX][0-9a-fA-F_]+$"), "hexadecimal integers are not read; write the number in decimal"),
    (re.compile(r"^[-+]?0[oO]?[0-7_]+$"), "octal integers are not read; write the number in decimal without a leading 0"),
    (re.compile(r"^[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+(\.[0-9_]*)?$"),
     "sexagesimal numbers (1:30 = 90) are not read; write the number, or quote it if it is text"),
    (re.compile(r"^(yes|Yes|YES|no|No|NO|on|On|ON|off|Off|OFF|y|Y|n|N)$"),
     "is not a boolean here; write true or false (or quote it if it is text)"),
    (re.compile(r"^[-+]?[0-9][0-9_]*_[0-9_]*(\.[0-9_]*)?([eE][-+]?[0-9]+)?$"),
     "digit separators '_' are not read; write the number without them"),
)


class _TooDeep(Exception):
    pass


class _AliasRefused(Exception):
    pass


class _Loader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 core scalars, no aliases and bounded depth."""

    yaml_implicit_resolvers: dict = {}

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            raise _AliasRefused(self.peek_event().start_mark.line + 1)
        depth = getattr(self, "_depth", 0)
        if depth >= MAX_DEPTH:
            raise _TooDeep(self.peek_event().start_mark.line + 1)
        self._depth = depth + 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth = depth


for _tag, _regex, _first in (
        ("tag:yaml.org,2002:bool", _BOOL, "tTfF"),
        ("tag:yaml.org,2002:int", _INT, "-+0123456789"),
        ("tag:yaml.org,2002:float", _FLOAT, "-+0123456789."),
        ("tag:yaml.org,2002:null", _NULL, ["~", "n", "N", ""])):
    _Loader.add_implicit_resolver(_tag, _regex, list(_first))


class Located(dict):
    """A parsed document: the data plus ``lines`` (key path -> 1-based line)."""

    lines: dict[str, int]
    file: str


def _line(node: yaml.Node) -> int:
    return node.start_mark.line + 1


def _scalar(node, path, problems, loader, file):
    """A scalar's value, with YAML 1.1 look-alikes and huge integers refused."""
    where = (file, _line(node), path or None)
    if node.tag == "tag:yaml.org,2002:str":
        if node.style is None:  # unquoted: a person may have meant a number or a boolean
            for regex, hint in _YAML11:
                if regex.match(node.value):
                    problems.append(Problem(f"{node.value!r}: {hint}", *where))
                    return None
        return node.value
    if node.tag == "tag:yaml.org,2002:int":
        text = node.value.strip()
        if not _INT.match(text):
            problems.append(Problem(f"{text[:40]!r} is not a decimal integer", *where))
            return None
        if node.style is None and re.match(r"^[-+]?0[0-9]", text):  # 017: 17 in YAML 1.2, 15 in YAML 1.1
            problems.append(Problem(f"{text!r}: {_YAML11[1][1]}", *where))
            return None
        if len(text.lstrip("+-")) > MAX_INT_DIGITS:
            problems.append(Problem(f"integer with {len(text.lstrip('+-'))} digits; at most {MAX_INT_DIGITS}",
                                    *where))
            return None
        return int(text)
    try:
        return loader.construct_object(node)
    except (ValueError, KeyError, yaml.YAMLError) as err:
        problems.append(Problem(f"cannot read {node.value[:40]!r} as {node.tag.rsplit(':', 1)[-1]}: "
                                f"{str(err).splitlines()[0]}", *where))
        return None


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
            key = key_node.value if key_node.tag in _PLAIN_TAGS else None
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
    return _scalar(node, path, problems, loader, file)


def parse_yaml(text: str, file: str, problems: list | None = None) -> Located:
    """Parse ``text``; raise :class:`ConfigError` listing every problem found.

    With a ``problems`` list, problems of single values (tags, duplicate keys,
    YAML 1.1 scalars) are appended to it instead and their values are None, so
    that the caller can report them with its own checks in one pass. A file
    that cannot be parsed at all still raises.
    """
    collect = problems
    loader = None
    try:
        loader = _Loader(text)  # its reader already refuses control characters
        root = loader.get_single_node()
    except _AliasRefused as err:
        raise ConfigError([Problem("YAML aliases (*name) are not allowed: write the values out", file,
                                   err.args[0])]) from None
    except _TooDeep as err:
        raise ConfigError([Problem(f"nested deeper than {MAX_DEPTH} levels", file, err.args[0])]) from None
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        line = mark.line + 1 if mark is not None else None
        raise ConfigError([Problem(f"YAML syntax error: {err.problem or err.context}", file, line)]) from None
    except yaml.YAMLError as err:
        raise ConfigError([Problem(f"YAML error: {' '.join(str(err).split())}", file)]) from None
    finally:
        if loader is not None:
            loader.dispose()
    if root is None:
        raise ConfigError([Problem("file is empty", file)])
    if not isinstance(root, yaml.MappingNode):
        raise ConfigError([Problem("top level must be a mapping of keys to values", file, _line(root))])
    lines: dict[str, int] = {}
    found: list[Problem] = []
    data = _build(root, "", lines, found, _Loader(""), file)
    if found and collect is None:
        raise ConfigError(found)
    if collect is not None:
        collect += found
    doc = Located(data)
    doc.lines = lines
    doc.file = file
    return doc


def parse_value(text: str, where: str = "--set", key: str | None = None) -> Any:
    """One value (a ``--set`` value) read by the rules of a file: ``95``, ``1e-4``, ``true``, ``[1, 2]``.

    Text that is not one YAML value stays text; YAML 1.1 look-alikes, huge
    integers and tags are a ConfigError at ``where``.
    """
    if len(text) > MAX_SET_CHARS:
        raise ConfigError([Problem(f"value of {len(text)} characters; at most {MAX_SET_CHARS}", where, None, key)])
    loader = None
    try:
        loader = _Loader(text)
        node = loader.get_single_node()
    except (_AliasRefused, _TooDeep, yaml.YAMLError):
        return text
    finally:
        if loader is not None:
            loader.dispose()
    if node is None:
        return None
    problems: list[Problem] = []
    value = _build(node, key or "", {}, problems, _Loader(""), where)
    if problems:
        raise ConfigError([Problem(p.message, where, None, key) for p in problems])
    return value


#: Longest ``--set`` value read.
MAX_SET_CHARS = 10_000

_PARSED: dict[tuple, tuple[Located, list]] = {}
_PARSED_MAX = 256


def load_yaml(path: str | Path, problems: list | None = None) -> Located:
    """Read and parse a YAML file (see :func:`parse_yaml`, also for ``problems``).

    A study resolves the same templates once per design point and level, so
    parsed files are kept, keyed by path and content (reading is cheap, parsing
    is not; an edited file is parsed again however quickly it was edited), and
    each caller gets its own deep copy.
    """
    path = Path(path)
    text = read_text(path)
    key = (str(path), text)
    if key not in _PARSED:
        if len(_PARSED) >= _PARSED_MAX:
            _PARSED.clear()
        found: list = []
        _PARSED[key] = (parse_yaml(text, str(path), found), found)
    cached, found = _PARSED[key]
    if found:
        if problems is None:
            raise ConfigError(found)
        problems += found
    doc = Located(copy.deepcopy(dict(cached)))
    doc.lines, doc.file = dict(cached.lines), str(path)
    return doc


def read_text(path: Path) -> str:
    """The UTF-8 text of an input file, its size checked (``stat``) before it is read."""
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise ConfigError([Problem(f"file has {size} bytes; at most {MAX_FILE_BYTES} are read", str(path))])
        if not path.is_file():
            raise ConfigError([Problem("is not a regular file", str(path))])
        data = path.read_bytes()
    except OSError as err:
        raise ConfigError([Problem(f"cannot read file: {err.strerror}", str(path))]) from None
    return decode(data, str(path))


def decode(data: bytes, file: str) -> str:
    """UTF-8 text of a YAML file; ConfigError for binary or other encodings."""
    if b"\0" in data:
        raise ConfigError([Problem("is a binary file, not YAML text", file)])
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[:err.start].count(b"\n") + 1
        raise ConfigError([Problem(f"is not UTF-8 text (byte {data[err.start]:#04x})", file, line)]) from None


def without_echoes(problems: list[Problem], refused: list[Problem]) -> list[Problem]:
    """``problems`` less the later checks' echoes of a value the reader refused.

    A refused value is None to the checks after it: keep the reader's message,
    not a second one for the same key or the list holding it. A duplicate key
    keeps its first value, so the checks of that value stay.
    """
    keys = [p.key for p in refused if p.key and not p.message.startswith("duplicate key")]
    return [p for p in problems if p in refused or not p.key
            or not any(k == p.key or k.startswith((f"{p.key}.", f"{p.key}[")) for k in keys)]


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
