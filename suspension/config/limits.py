"""The grammar of a limit on a result column: ``"<= X"``, ``">= X"`` or ``"LOW .. HIGH"``.

One grammar for ``optimize.constraints`` (where X may also be a template key)
and ``analysis.constraints`` (numbers only), so a limit reads the same in both.
"""
from __future__ import annotations

import re

_BOUND = re.compile(r"^\s*(<=|>=)\s*(\S+)\s*$")
_BETWEEN = re.compile(r"^\s*(\S+)\s*\.\.\s*(\S+)\s*$")
#: How the accepted forms are named in messages.
FORMS = '"<= X", ">= X" or "LOW .. HIGH"'


def split_limit(text: object) -> tuple[list[tuple[str, str]], bool] | None:
    """``([(op, bound text), ...], between)`` of a limit, or None when it is not one of the forms.

    ``"30 .. 60"`` gives ``([(">=", "30"), ("<=", "60")], True)``; a bare
    number or a boolean is not a limit (which way would it go?).
    """
    spec = str(text) if isinstance(text, str) else ""
    bound, between = _BOUND.match(spec), _BETWEEN.match(spec)
    if bound is not None:
        return [(bound.group(1), bound.group(2))], False
    if between is not None:
        return [(">=", between.group(1)), ("<=", between.group(2))], True
    return None


def number(text: str) -> float | None:
    """``float(text)`` when it is a finite number, else None."""
    try:
        value = float(text)
    except ValueError:
        return None
    return value if value == value and abs(value) != float("inf") else None
