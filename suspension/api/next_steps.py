"""What ``suspension run`` prints after a study that answered: the headline Δ % and where to look next."""
from __future__ import annotations

from pathlib import Path

from suspension.study.store.results import Results

#: The paper's two headline quantities (§3): the peak wheel-centre acceleration and height above R0.
HEADLINE = ("wheel_acc_max_ms2", "wheel_height_above_r0_max_mm")


def _lower_first(text: str) -> str:
    return text[:1].lower() + text[1:]


def next_steps(study: str, results: Results) -> list[str]:
    """What ``suspension run`` prints after a study: the headline Δ % (one point, two suspensions), the report.

    The headline is printed only for a study with a single design point holding an
    ok run of the reference and of another suspension: with more points one Δ would
    hide the others (the report and ``compare`` show them all).
    """
    import math

    from suspension.core import names
    from suspension.analysis.side_by_side import compare as compare_runs

    lines = []
    runs = results.points  # every (point, suspension) row: compare matches the reference's row at each point
    if runs is not None and "point" in runs and runs["point"].nunique() == 1 and runs["suspension"].nunique() > 1:
        cmp = compare_runs(runs, metrics=[m for m in HEADLINE if m in runs])
        for other, rows in (cmp.groupby("suspension", sort=False) if not cmp.empty else ()):
            parts = [f"{_lower_first(names.name(r.metric))} {r.delta_pct:+.1f} %" for r in rows.itertuples()
                     if math.isfinite(r.delta_pct)]
            if parts:
                lines.append(f"{other} vs {cmp.attrs['reference']}: " + ", ".join(parts))
    name = Path(study).stem if study.endswith((".yaml", ".yml")) else study
    lines.append(f"next: suspension report {name}   (the HTML page of this study; "
                 f"tables in {Path(results.summary['table']).parent}/)")
    return lines
