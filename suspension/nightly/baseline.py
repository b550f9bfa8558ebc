"""Accepted baselines: small, git-tracked summaries of a study's results.

``baselines/NAME/`` holds ``runs.csv`` (suspension, factor values, status and
metrics of every row: what a comparison needs, nothing a re-run could not
make again), ``effects.json`` (the factor effect sizes per response that the
ranking check compares) and ``manifest.json`` (where the numbers came from).
CSV and JSON keep the baseline small and its changes readable in a diff.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from suspension.analysis.columns import factor_columns
from suspension.core.folders import user_folder
from suspension.core.errors import UsageError
from suspension.signals.metrics import METRIC_NAMES

def metric_columns(df: pd.DataFrame) -> list[str]:
    return [m for m in METRIC_NAMES if m in df.columns]


def effect_sizes(df: pd.DataFrame) -> dict[str, dict[str, float]]:
    """Range of the plain level means of every factor, per metric: the factors' ranking.

    ``suspension`` counts as a factor like any other. Metrics that are NaN on
    every row, and designs with fewer than two factors, give no ranking.
    """
    from suspension.analysis import main_effects
    from suspension.analysis.table import AnalysisError

    # suspension ranks like any factor, but only when the study has more than one
    factors = [f for f in factor_columns(df) if f != "suspension" or df["suspension"].nunique() > 1]
    out: dict[str, dict[str, float]] = {}
    if len(factors) < 2:
        return out
    for metric in metric_columns(df):
        if df.loc[df["status"] == "ok", metric].isna().all():
            continue
        try:
            me = main_effects(df, metric, factors=factors)
        except AnalysisError:
            continue
        # Plain level means, as the accepted baselines' effects.json were made: a ranking check
        # compares like with like (least-squares means would need every baseline accepted again).
        sizes = me.groupby("factor")["raw_mean"].agg(lambda s: float(s.max() - s.min()))
        out[metric] = {f: float(v) for f, v in sizes.items() if not math.isnan(v)}
    return out


def effect_accuracies(df: pd.DataFrame) -> dict[str, float]:
    """Absolute accuracy of each metric in ``df`` (names.py), at its median magnitude over the ok rows.

    A relative accuracy (0.2 % of a force) is taken of the metric's typical
    value, not of an effect (a difference of means, often far smaller than
    the values it is a difference of). Metrics with no known accuracy are left out.
    """
    from suspension.core import names

    ok = df[df["status"] == "ok"]
    out = {}
    for metric in metric_columns(df):
        values = pd.to_numeric(ok[metric], errors="coerce").abs().dropna()
        acc = names.accuracy(metric, float(values.median()) if len(values) else None)
        if acc is not None and not math.isnan(acc):
            out[metric] = float(acc)
    return out


def accept(name: str, table: pd.DataFrame, manifest: dict, root: Path | None = None) -> Path:
    """Record the current table and its effects as the baseline of study ``name``.

    Written only inside ``<root>/<name>/`` (a valid study name, see
    :func:`suspension.core.safe_io.check_name`), never through a symlink, each file
    from an exclusive temporary; the three are published one after another
    once all are written, so a failure while writing leaves the old baseline.
    """
    from suspension.core.safe_io import SafeDir, check_name

    folder = SafeDir(user_folder("baselines", root) / check_name(name))
    cols = [*factor_columns(table), "status", *metric_columns(table)]
    parts = {
        "runs.csv": table[cols].to_csv(index=False, float_format="%.17g").encode(),
        "effects.json": json.dumps(effect_sizes(table), indent=1, sort_keys=True).encode(),
        "manifest.json": json.dumps(manifest, indent=1, sort_keys=True, default=str).encode(),
    }
    for part, data in parts.items():
        folder.write_bytes(part, data)
    return folder.base


def load(name: str, root: Path | None = None) -> tuple[pd.DataFrame, dict, dict] | None:
    """(table, effects, manifest) of the accepted baseline, or None when there is none."""
    folder = user_folder("baselines", root) / name
    if not (folder / "runs.csv").is_file():
        return None
    table = pd.read_csv(folder / "runs.csv")
    # A baseline without rows would compare as "every point added" and pass: it gates nothing.
    if table.empty or "status" not in table.columns:
        what = "no rows" if "status" in table.columns else "no status column"
        raise UsageError(f"{folder / 'runs.csv'}: baseline has {what}; accept it again "
                         f"(suspension nightly --accept {name})")
    for col in factor_columns(table)[1:]:  # categorical factor values come back as text
        if table[col].dtype == object:
            table[col] = table[col].where(table[col].notna(), np.nan)
    effects = json.loads((folder / "effects.json").read_text()) if (folder / "effects.json").is_file() else {}
    manifest = json.loads((folder / "manifest.json").read_text()) if (folder / "manifest.json").is_file() else {}
    return table, effects, manifest
