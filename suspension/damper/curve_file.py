"""Damper force-velocity curves: CSV loading and validation.

A curve file has two columns ``velocity_m_per_s,force_N`` (lines starting with
'#' are comments): velocity > 0 is compression (bump), force > 0 pushes the
eyes apart, so bump and rebound are the two branches of one table through the
origin. Between points the force is linear; beyond the table the last slope
continues. Its hinge-sum form, evaluated alike in numpy and in the compiled
Exudyn shock, is ``kinetostatics.shock_force.hinge_coefficients``.
"""
from __future__ import annotations

import csv
import functools
import math
from pathlib import Path

import numpy as np

from suspension.core.errors import ConfigError, Problem
from suspension.config.templates import find
from suspension.core.yamlio import read_text

COLUMNS = ("velocity_m_per_s", "force_N")


def load_damper_curve(name_or_path: str, *, near: str | None = None) -> dict:
    """{"velocity_m_per_s": [...], "force_N": [...], "file": path}; ConfigError on any problem.

    Parsed curves are kept by path and content: a study resolves the same
    curve for every run it plans, and an edited file is parsed again.
    """
    path = find(name_or_path, "curves", near=near, suffix=".csv")
    file = str(path)
    text = read_text(Path(path))
    curve = _parsed(file, text)
    return {"velocity_m_per_s": list(curve["velocity_m_per_s"]), "force_N": list(curve["force_N"]), "file": file}


@functools.lru_cache(maxsize=64)
def _parsed(file: str, text: str) -> dict:
    rows = [(n, line) for n, line in enumerate(text.splitlines(), 1) if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise ConfigError([Problem("no data", file)])
    header_line, header = rows[0]
    names = [c.strip() for c in next(csv.reader([header]))]
    if tuple(names) != COLUMNS:
        raise ConfigError([Problem(f"header must be '{','.join(COLUMNS)}', got '{header.strip()}'", file, header_line)])
    problems, v, f = [], [], []
    for n, line in rows[1:]:
        cells = next(csv.reader([line]))
        try:
            vals = [float(c) for c in cells]
        except ValueError:
            problems.append(Problem(f"not two numbers: '{line.strip()}'", file, n))
            continue
        if len(vals) != 2 or not all(math.isfinite(x) for x in vals):
            problems.append(Problem(f"not two finite numbers: '{line.strip()}'", file, n))
            continue
        v.append(vals[0])
        f.append(vals[1])
    problems += _check(v, f, file, [n for n, _ in rows[1:]])
    if problems:
        raise ConfigError(problems)
    return {"velocity_m_per_s": v, "force_N": f, "file": file}


def _check(v, f, file, lines, key=None):
    problems = []
    if len(v) < 2:
        return [Problem("needs at least two points", file, key=key)]
    for i in range(1, len(v)):
        if not v[i] > v[i - 1]:
            problems.append(Problem("velocities must increase strictly", file, lines[i], key))
    if problems:
        return problems
    if not v[0] < 0.0 < v[-1]:
        problems.append(Problem("must span rebound (v < 0) and bump (v > 0)", file, key=key))
    f0 = float(np.interp(0.0, v, f))
    if abs(f0) > 1e-9:
        problems.append(Problem(f"force at zero velocity must be 0 (the gas force is in the template), got {f0:g}",
                                file, key=key))
    # A damper dissipates: force has the sign of the velocity on both branches.
    for i, (vi, fi) in enumerate(zip(v, f)):
        if vi * fi < 0.0:
            problems.append(Problem(f"force {fi:g} N opposes velocity {vi:g} m/s (a damper must dissipate)",
                                    file, lines[i], key))
    return problems
