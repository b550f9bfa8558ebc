"""Limits a design must meet before its rows compete: ``{column: "<= 3.8"}``.

A study's ``analysis: {constraints: ...}`` (the grammar of ``optimize.constraints``,
:mod:`suspension.config.limits`, with number bounds) keeps rows that break a
limit off the Pareto front and out of the best rows; the report says how many
rows each limit removed (a row breaking two limits counts under each). An ok
row without a value in a limited column cannot be shown to meet it and is
removed too, counted as ``missing``.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import pandas as pd

from suspension.config.limits import FORMS, number, split_limit
from suspension.analysis.table import AnalysisError, require


@dataclass(frozen=True)
class Limit:
    """``column op bound``, op ``"<="`` or ``">="``."""

    column: str
    op: str
    bound: float

    @property
    def text(self) -> str:
        return f"{self.column} {self.op} {self.bound:g}"

    def met(self, values: pd.Series) -> pd.Series:
        """True where ``values`` meet the limit (False where NaN)."""
        return values <= self.bound if self.op == "<=" else values >= self.bound


def parse_limits(constraints: Mapping[str, str] | None) -> list[Limit]:
    """Limits of a ``{column: "<= X" | ">= X" | "LOW .. HIGH"}`` mapping (X a number).

    Raises
    ------
    AnalysisError
        A text not in the grammar, a bound that is not a number, LOW >= HIGH.
    """
    if constraints is None:
        return []
    if not isinstance(constraints, Mapping):
        raise AnalysisError(f"constraints: must be a mapping of column -> {FORMS}, got {constraints!r}")
    out = []
    for column, text in constraints.items():
        split = split_limit(text)
        if split is None:
            raise AnalysisError(f"constraints: {column}: must be {FORMS} (X a number), got {text!r}")
        pairs, between = split
        maybe = [number(b) for _, b in pairs]
        bounds = [b for b in maybe if b is not None]
        if len(bounds) < len(maybe):
            raise AnalysisError(f"constraints: {column}: the bound must be a number, got {text!r}")
        if between and not bounds[0] < bounds[1]:
            raise AnalysisError(f"constraints: {column}: needs LOW < HIGH, got {text!r}")
        out += [Limit(str(column), op, float(b)) for (op, _), b in zip(pairs, bounds)]
    return out


def apply_limits(used: pd.DataFrame, limits: Mapping[str, str] | Sequence[Limit]
                 ) -> tuple[pd.DataFrame, dict[str, int], list[str]]:
    """The rows of ``used`` meeting every limit, the rows each limit removed, the limits' texts.

    Parameters
    ----------
    used : DataFrame
        Usable rows (status ok), e.g. from :func:`.table.split_usable`.
    limits : mapping or list of Limit
        ``{column: "<= X"}`` or :func:`parse_limits`' result.

    Returns
    -------
    kept : DataFrame
    removed : dict
        ``{"breaks kin_max_error_pct <= 3.8": rows, "missing kin_max_error_pct (limit)": rows}``,
        only the nonzero counts.
    applied : list of str
    """
    limits = parse_limits(limits) if isinstance(limits, Mapping) else list(limits)
    require(used, [lim.column for lim in limits])
    keep = pd.Series(True, index=used.index)
    removed: dict[str, int] = {}
    missing: dict[str, pd.Series] = {}
    for lim in limits:
        values = pd.to_numeric(used[lim.column], errors="coerce")
        missing[lim.column] = values.isna()
        broken = ~lim.met(values) & values.notna()
        if broken.any():
            removed[f"breaks {lim.text}"] = int(broken.sum())
        keep &= ~broken & values.notna()
    for column, lost in missing.items():
        if lost.any():
            removed[f"missing {column} (limit)"] = int(lost.sum())
    return used[keep], removed, [lim.text for lim in limits]
