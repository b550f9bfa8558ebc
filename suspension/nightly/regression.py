"""Compare a study's current table with its accepted baseline.

Design points are matched by their factor values and suspension, not by
run_id: a run_id changes with the model code, which is exactly what a nightly
check must see through. Float factor values are matched at 12 significant
digits so that a value re-read from CSV still matches.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd

from suspension.config.tolerances import Tolerance


@dataclass(frozen=True)
class Finding:
    """One change between baseline and current, and whether it is a regression."""

    kind: str          # metric | status | ranking | point
    where: str         # the design point ("suspension=eccentric, scenario.speed_kmh=45") or response
    what: str          # metric name, "status", or "factor A vs factor B"
    old: str
    new: str
    regression: bool
    tolerance: str = ""


def _key_value(value) -> str:
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.12g}"
    return str(value)


def point_keys(df: pd.DataFrame, factors: list[str]) -> pd.Series:
    cols = list(dict.fromkeys(["suspension", *factors]))
    return df[cols].apply(lambda row: ", ".join(f"{c}={_key_value(row[c])}" for c in cols), axis=1)


def _fmt(value) -> str:
    return "NaN" if isinstance(value, float) and math.isnan(value) else f"{value:.6g}"


def compare_tables(baseline: pd.DataFrame, current: pd.DataFrame, factors: list[str],
                   tolerances: dict[str, Tolerance]) -> list[Finding]:
    """Metric and status changes of every matched point; added and removed points."""
    old = baseline.assign(_key=point_keys(baseline, factors)).set_index("_key")
    new = current.assign(_key=point_keys(current, factors)).set_index("_key")
    found: list[Finding] = []
    for key in old.index.difference(new.index):
        found.append(Finding("point", key, "design point", "present", "absent", False))
    for key in new.index.difference(old.index):
        found.append(Finding("point", key, "design point", "absent", "present", False))
    for key in old.index.intersection(new.index):
        o, n = old.loc[key], new.loc[key]
        if o["status"] != n["status"]:
            found.append(Finding("status", key, "status", o["status"], n["status"],
                                 regression=o["status"] == "ok"))
            continue
        if n["status"] != "ok":
            continue
        for metric, tol in tolerances.items():
            if metric not in old.columns or metric not in new.columns:
                continue
            a, b = float(o[metric]), float(n[metric])
            if not tol.allows(a, b):
                found.append(Finding("metric", key, metric, _fmt(a), _fmt(b), True, tol.text()))
    return found


def compare_rankings(old_effects: dict[str, dict[str, float]], new_effects: dict[str, dict[str, float]],
                     tolerances: dict[str, Tolerance],
                     accuracies: dict[str, float] | None = None) -> list[Finding]:
    """Pairs of factors whose order by effect swapped, per response.

    Two effects closer than the response's accuracy (``accuracies``: absolute,
    in the response's unit, from :func:`suspension.core.names.accuracy`; see
    :func:`.baseline.effect_accuracies`) are tied: the solver cannot tell them
    apart, so a swap of tied effects, before or after, is no regression. A
    swap counts only where the two current effects differ by more than that
    and by more than the response's tolerance (relative to the larger effect,
    or absolute), so that near-equal effects trading places through noise are
    not a regression either.
    """
    found = []
    accuracies = accuracies or {}
    for response, new in new_effects.items():
        old = old_effects.get(response)
        if not old:
            continue
        tol = tolerances.get(response, Tolerance(relative=0.005))
        tie = accuracies.get(response, 0.0)
        names = [f for f in new if f in old]
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                before, after = old[a] - old[b], new[a] - new[b]
                if before * after >= 0 or abs(before) <= tie or abs(after) <= tie:
                    continue
                big = max(abs(new[a]), abs(new[b]))
                margin = tol.absolute if tol.absolute is not None else (tol.relative or 0.0) * big
                if abs(after) > margin:
                    first, second = (a, b) if before > 0 else (b, a)
                    found.append(Finding("ranking", response, f"{first} vs {second}",
                                         f"{first} > {second} ({_fmt(old[first])} > {_fmt(old[second])})",
                                         f"{second} > {first} ({_fmt(new[second])} > {_fmt(new[first])})",
                                         True, tol.text()))
    return found
