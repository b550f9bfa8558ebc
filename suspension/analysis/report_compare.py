"""The report's first section when a study has several suspensions: how they compare.

Per chosen design point (up to four): a table of every metric for each
suspension with Δ % against the reference (better values marked, "≈" within
the metric's accuracy), one plain sentence, and the paper's Fig. 10/11 with
the runs overlaid. Over all points: the spread of Δ % per metric.

Signals come through ``series``, a callable ``run_ids -> (signals, specs)``
the caller provides (the command reads the stored series or repeats the runs,
see :mod:`suspension.study.run.series`); without it only stored series are drawn.
"""
from __future__ import annotations

import pandas as pd

from suspension.analysis import html as h
from suspension.analysis.side_by_side import (BY, compare, conditions_text, default_points, delta_overview, describe_point,
                      point_table)
from suspension.analysis.table import AnalysisError

#: Per-point tables and figures are drawn for at most this many points.
MAX_POINTS = 4


def _check_points(cmp: pd.DataFrame, points) -> list:
    if points is None:
        return default_points(cmp, MAX_POINTS)
    points = list(points)
    if len(points) > MAX_POINTS:
        raise AnalysisError(f"--point: at most {MAX_POINTS} points, got {len(points)}")
    known = set(cmp["point"].unique())
    bad = [p for p in points if p not in known]
    if bad:
        raise AnalysisError(f"--point {', '.join(map(str, bad))}: no compared point with that number "
                            f"(points with an ok row of every suspension: {len(known)})")
    return points


def comparison_section(w, series=None, points=None, reference: str | None = None) -> None:
    """Add the comparison section to the report writer ``w`` (first, before the study section)."""
    s = w.page.section("Suspensions compared")
    try:
        cmp = compare(w.runs, reference=reference)
    except AnalysisError as err:
        s.append(h.para(f"comparison: not computed: {err}", "warn"))
        return
    if cmp.empty:
        s.append(h.para("comparison: no design point has an ok run of the reference and another "
                        "suspension", "warn"))
        return
    ref = cmp.attrs["reference"]
    s.append(h.para(f"Δ % = 100 (x − x_{ref}) / x_{ref} at the same design point. ✓ marks the better "
                    "value by the metric's direction (column \"better is\"); ≈: the difference is "
                    "below the metric's accuracy (the solver's step-convergence error), so neither "
                    "is better.", "note"))
    chosen = _check_points(cmp, points)
    n_points = cmp["point"].nunique()
    if n_points > len(chosen):
        s.append(h.heading("Δ % over all compared points"))
        s.append(h.table(delta_overview(cmp), "{:+.2f}"))
        s.append(h.para(f"{n_points} points compared; below, {len(chosen)} of them in detail "
                        f"(points {', '.join(map(str, chosen))}; choose with --point).", "note"))
    for p in chosen:
        sub = cmp[cmp["point"] == p]
        s.append(h.heading(f"Point {p}{conditions_text(sub.iloc[0], cmp.attrs['factors'])}"))
        for line in describe_point(cmp, p):
            s.append(h.para(line))
        s.append(h.table(point_table(cmp, p)))
        _figure(w, s, p, ref, series, conditions_text(sub.iloc[0], cmp.attrs["factors"]))
    if cmp.attrs["excluded"]:
        s.append(h.para("; ".join(f"{k}: {v}" for k, v in cmp.attrs["excluded"].items()), "warn"))


def _figure(w, s: list, point, ref: str, series, conditions: str = "") -> None:
    from suspension.figures.dynamics import overlay_figure

    rows = w.runs[(w.runs["point"] == point) & (w.runs["status"].astype(str) == "ok")]
    if "replicate" in rows.columns and rows["replicate"].notna().any():
        # One road for every suspension (common random numbers), and one repeat per
        # suspension instead of one per replicate: the figure shows a run, not a mean.
        rows = rows[rows["replicate"] == rows["replicate"].min()]
        conditions = f"{conditions[:-1]}, replicate road {int(rows['replicate'].iloc[0])})" \
            if conditions else f" (replicate road {int(rows['replicate'].iloc[0])})"
    ids = dict(zip(rows["run_id"], rows[BY].astype(str)))
    if series is None:
        s.append(h.para("no time series: the study stores none and this report was not asked to "
                        "repeat runs", "note"))
        return
    try:
        signals, specs = series(list(ids))
    except Exception as err:  # noqa: BLE001 -- a run that cannot be repeated costs its figure only
        s.append(h.para(f"point {point}: the runs could not be repeated for Fig. 10/11 "
                        f"({type(err).__name__}: {err}); `suspension rerun` shows the whole story", "warn"))
        return
    have = [r for r in ids if r in signals and "wheel_y_mm" in signals[r]]
    if not have:
        s.append(h.para(f"point {point}: no wheel signals to draw", "note"))
        return
    # Without the run's spec (stored series only) the road and R0 lines are left out.
    spec = specs.get(have[0]) or {}
    scenario = spec.get("scenario")
    r0_mm = 1000.0 * spec["tire"]["radius_m"] if "tire" in spec else None
    # Reference first, so the other suspensions are drawn on top of it.
    have.sort(key=lambda r: ids[r] != ref)
    lines = {ids[r]: (ids[r], signals[r]) for r in have}
    # The base scenario's name would be wrong where a factor overrides its road or speed.
    where = conditions or (f", {spec.get('scenario_name', 'scenario')} at {scenario['speed_kmh']:g} km/h"
                           if scenario else "")
    title = f"Point {point}: wheel-centre height (Fig. 10) and acceleration (Fig. 11){where}"
    path = w.out / f"compare_point_{point}.png"
    drawn = tuple(k for k in ("wheel_y_mm", "wheel_ay_ms2") if all(k in signals[r] for r in have))
    overlay_figure(lines, scenario, r0_mm, path, title, signals=drawn)
    s.append(h.image(path, title))
