"""The report's "Anti-squat against the ride" section: what a chain-drive geometry costs on the road.

Present when the ok runs have an anti-squat at sag that varies (a geometry
study of the swing arm, its pivot or the countershaft). One panel per ride
response (the study's responses that are not the chain drive's own, else a
default set), the response against the anti-squat at sag, a point per run and
a colour per suspension; and a table per suspension and response of the
ranges and the least-squares slope per 10 %-points of anti-squat, so a reader
sees whether the anti-squat bought changes the ride.
"""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suspension.core import names
from suspension.kinetostatics.chain_drive import COLUMNS as DRIVE_COLUMNS
from suspension.analysis import html as h
from suspension.analysis.table import OK, dedupe_shared

X = "anti_squat_sag_pct"
BY = "suspension"
#: Most rows of the per-run table (a study of thousands of runs lists its extremes).
MAX_RUN_ROWS = 40
#: Ride responses shown when the study names none besides the chain drive's.
DEFAULT_RIDE = ("wheel_height_above_r0_max_mm", "wheel_acc_max_ms2", "tire_load_min_N")


def ride_responses(runs: pd.DataFrame, responses) -> list[str]:
    """The responses to plot against the anti-squat: the study's own, less the chain drive's, else the default."""
    own = [r for r in responses if r not in DRIVE_COLUMNS and r in runs.columns]
    return own or [r for r in DEFAULT_RIDE if r in runs.columns]


def drive_table(used: pd.DataFrame, ride: list[str]) -> pd.DataFrame:
    """Per suspension and ride response: ranges and the slope per 10 %-points of anti-squat at sag (with R²)."""
    rows = []
    for key, g in used.groupby(BY, sort=True):
        for r in ride:
            x, y = g[X].to_numpy(float), g[r].to_numpy(float)
            ok = np.isfinite(x) & np.isfinite(y)
            x, y = x[ok], y[ok]
            slope = r2 = np.nan
            if x.size >= 2 and np.ptp(x) > 0:
                slope, icept = np.polyfit(x, y, 1)
                resid = y - (slope * x + icept)
                total = float(np.sum((y - y.mean()) ** 2))
                r2 = 1.0 - float(np.sum(resid ** 2)) / total if total > 0 else np.nan
            rows.append({BY: key, "response": names.label(r), "runs": int(x.size),
                         "anti-squat at sag [%]": f"{x.min():.1f} .. {x.max():.1f}" if x.size else "",
                         "response range": f"{y.min():.4g} .. {y.max():.4g}" if y.size else "",
                         "change per 10 %-points": 10.0 * slope, "R²": r2})
    return pd.DataFrame(rows)


def drive_plot(used: pd.DataFrame, ride: list[str], path) -> str:
    """One panel per ride response against the anti-squat at sag, a colour per suspension."""
    n = len(ride)
    cols = min(n, 3)
    rows = -(-n // cols)
    fig = Figure(figsize=(4.4 * cols, 3.6 * rows + 0.4))
    for i, r in enumerate(ride):
        ax = fig.add_subplot(rows, cols, i + 1)
        for key, g in used.groupby(BY, sort=True):
            # thousands of runs (a sampled study): small faint points, so that their density shows
            ms, alpha = (5, 0.8) if len(used) <= 500 else (1.5, 0.25)
            ax.plot(g[X], g[r], "o", color=names.colour(key), label=str(key), ms=ms, alpha=alpha, mew=0)
        ax.axvline(100.0, color="0.6", lw=0.8, ls="--")
        ax.set(xlabel=names.label(X), ylabel=names.label(r))
        ax.grid(True, alpha=0.3)
        if i == 0:
            for handle in ax.legend(fontsize=8).legend_handles:  # a legend's point stays readable
                if handle is not None:
                    handle.set(alpha=1.0, markersize=5)
    import textwrap

    # wrapped to the figure's width (about 11 characters an inch at this size), never clipped
    fig.suptitle(textwrap.fill("Ride responses against the anti-squat at sag (dashed: 100 %)", int(11 * 4.4 * cols)),
                 fontsize=10.5)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return str(path)


def drive_section(w) -> None:
    """Add the section to the report writer ``w`` when the anti-squat at sag varies over the ok runs."""
    runs = w.runs
    if X not in runs.columns:
        return
    runs, _ = dedupe_shared(runs)
    used = runs[(runs["status"] == OK) & np.isfinite(runs[X].astype(float))]
    if used.empty or not np.ptp(used[X].astype(float).to_numpy()) > 0:
        return
    ride = ride_responses(runs, w.responses)
    if not ride:
        return
    s = w.page.section("Anti-squat against the ride")
    s.append(h.para("Anti-squat at the kinetostatic sag (Foale: 100 % when the chain pull balances the load "
                    "transfer under power; kinetostatics.chain_drive) against the multibody ride responses, "
                    "a point per ok run. Runs that differ only in what the multibody model cannot see (the "
                    "countershaft's place, the chain) share a ride and differ in anti-squat."))
    w.figure(s, "anti_squat_ride", drive_plot, used, ride)
    s.append(h.table(drive_table(used, ride)))
    cols = [c for c in ("point", BY, *DRIVE_COLUMNS, *ride) if c in used.columns]
    s.append(h.heading("Per run"))
    rows = used[cols].sort_values([BY, X])
    if len(rows) > MAX_RUN_ROWS:  # a sampled study's thousands of runs are the figure's, not a table's
        half = MAX_RUN_ROWS // 2
        s.append(h.para(f"{len(rows)} runs: the {half} of lowest and the {half} of highest anti-squat of each "
                        "suspension are listed; every run's values are in runs.parquet.", "note"))
        rows = pd.concat([g.iloc[list(range(min(half, len(g)))) + list(range(max(half, len(g) - half), len(g)))]
                          for _, g in rows.groupby(BY, sort=True)])
    s.append(h.table(rows.rename(columns=names.label)))
