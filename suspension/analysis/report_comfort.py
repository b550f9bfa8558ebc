"""Report section "Ride comfort (random roads)" for replicated random-road studies.

Applies when the table has replicates (``replicate`` column) and the ride
metric of a free frame (``frame_acc_wk_rms_ms2``) has values. For every
design point (e.g. ISO 8608 class × speed) it shows both suspensions' mean
± 95 % CI over the replicate roads and the paired Δ % of each suspension
against the reference with its CI (:func:`.replicates.replicate_summary`),
a figure of those Δ %, and the replicate-mean acceleration spectra when
``spectra.parquet`` exists. Kept out of report.py, which only calls
:func:`comfort_section`.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suspension.core import names
from suspension.analysis import html as h
from suspension.analysis.replicate_stats import REFERENCE, replicate_summary
from suspension.analysis.spectra_plots import mean_spectra, spectra_plot
from suspension.analysis.table import AnalysisError, describe_excluded
from suspension.core.out_files import write_figure

#: Responses of the section (display names and units from suspension.core.names).
COMFORT_RESPONSES = ("frame_acc_wk_rms_ms2", "frame_vdv_ms175", "tire_load_dlc", "shock_travel_max_mm")
#: Short table headings of the design-point factors (the axes use names.label).
_FACTOR_NAMES = {"scenario.road.class": "class", "scenario.speed_kmh": "speed [km/h]"}
TITLE = "Ride comfort (random roads)"


def applies(runs: pd.DataFrame) -> bool:
    """True for a replicated table with the free frame's ride metric."""
    return ("replicate" in runs.columns and "frame_acc_wk_rms_ms2" in runs.columns
            and runs["frame_acc_wk_rms_ms2"].notna().any())


def _pm(mean: float, lo: float, hi: float, sig: int = 3) -> str:
    """``mean ± half width``, both to the decimal place of the mean's ``sig``-th digit."""
    if not math.isfinite(mean):
        return "–"
    decimals = max(0, sig - 1 - math.floor(math.log10(abs(mean)))) if mean else sig - 1
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return f"{mean:.{decimals}f}"
    return f"{mean:.{decimals}f} ± {(hi - lo) / 2:.{decimals}f}"


def _pct(mean: float, lo: float, hi: float) -> str:
    """A Δ % and its interval to 0.1 %."""
    if not math.isfinite(mean):
        return "–"
    return f"{mean:+.1f} ± {(hi - lo) / 2:.1f}" if math.isfinite(lo) and math.isfinite(hi) else f"{mean:+.1f}"


def _point_factors(summary: pd.DataFrame) -> list[str]:
    return [c for c in summary.columns if "." in c and summary[c].nunique() > 1]


def comfort_table(summary: pd.DataFrame, reference: str = REFERENCE) -> pd.DataFrame:
    """One row per design point: each suspension's mean ± CI half width, paired and unpaired Δ %."""
    factors = _point_factors(summary)
    # With more than one suspension against the reference (e.g. the eccentric as shipped and with its
    # damping matched at the wheel) each Δ column names its suspension; with one, the short heading.
    others = sorted(set(summary["suspension"].astype(str)) - {reference})
    rows = []
    for _, g in summary.groupby(factors or ["point"], sort=True):
        first = g.iloc[0]
        row = {_FACTOR_NAMES.get(f, f): first[f] for f in factors}
        for r in g.sort_values("suspension", key=lambda s: s != reference).itertuples():
            row[f"{r.suspension} mean ± CI"] = _pm(r.mean, r.ci_low, r.ci_high)
            row[f"{r.suspension} n (failed)"] = f"{r.n} ({r.n_failed})"
            if r.suspension != reference:
                who = f"{r.suspension} " if len(others) > 1 else ""
                row[f"{who}Δ % paired ± CI"] = _pct(r.delta_pct, r.delta_ci_low_pct, r.delta_ci_high_pct)
                half = r.delta_unpaired_half_pct
                row[f"{who}Δ % unpaired ± CI"] = _pct(r.delta_unpaired_pct, r.delta_unpaired_pct - half,
                                                     r.delta_unpaired_pct + half)
                row[f"{who}pairs (lost)"] = f"{r.n_pairs} ({r.pairs_lost})"
        rows.append(row)
    return pd.DataFrame(rows)


def delta_plot(summaries: dict, path, reference: str = REFERENCE) -> str:
    """Paired Δ % ± CI per response (one panel each) against speed, a line per road class."""
    fig = Figure(figsize=(4.4 * len(summaries), 4.0))
    for i, (response, s) in enumerate(summaries.items()):
        ax = fig.add_subplot(1, len(summaries), i + 1)
        d = s[s["suspension"] != reference]
        x_col = "scenario.speed_kmh" if "scenario.speed_kmh" in d.columns else "point"
        others = sorted(set(d["suspension"].astype(str)))
        lines = []  # (suspension, class, rows): one line per suspension and road class
        for k, susp in enumerate(others):
            ds = d[d["suspension"].astype(str) == susp]
            groups = ds.groupby("scenario.road.class") if "scenario.road.class" in ds.columns else [("", ds)]
            lines += [(k, susp, cls, g) for cls, g in groups]
        classes = sorted({cls for _, _, cls, _ in lines})  # one colour per class, whichever suspension has it
        for j, (k, susp, cls, g) in enumerate(lines):
            g = g.sort_values(x_col)
            x = g[x_col].to_numpy(dtype=float) + (j - (len(lines) - 1) / 2) * 1.2   # side by side, not on top
            err = np.vstack([g["delta_pct"] - g["delta_ci_low_pct"], g["delta_ci_high_pct"] - g["delta_pct"]])
            label = " ".join(p for p in (susp if len(others) > 1 else "", f"class {cls}" if cls != "" else "") if p)
            # the same colour per class, one marker and line style per suspension
            ax.errorbar(x, g["delta_pct"], yerr=err, marker="os^"[k % 3], ms=4, capsize=3, lw=1,
                        ls=("-", "--", ":")[k % 3], color=f"C{classes.index(cls)}",
                        label=label or None)
        ax.axhline(0.0, color="0.4", lw=0.8)
        ax.set_title(names.name(response), fontsize=9)
        ax.set_xlabel(names.label(x_col), fontsize=8)
        if i == 0:
            ax.set_ylabel(names.label("delta_paired_pct"), fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    handles, labels = fig.axes[0].get_legend_handles_labels() if fig.axes else ([], [])
    if labels:  # under the panels, not over the data
        fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), fontsize=7, frameon=False)
    fig.suptitle(f"Each suspension against the {reference} on the same roads (negative: lower)", fontsize=10)
    rows = -(-len(labels) // 6) if labels else 0
    fig.tight_layout(rect=(0.0, 0.06 * rows, 1.0, 1.0))
    write_figure(fig, path, 90)
    return str(path)


def comfort_section(w, results_dir) -> None:
    """Add the section to a report writer ``w`` (its page, runs and ``figure``) when it applies."""
    runs = w.runs
    if not applies(runs):
        return
    s = w.page.section(TITLE)
    s.append(h.para(
        "Each design point is run on the same replicate roads for every suspension (common random "
        "numbers). Mean ± CI: Student-t 95 % interval of the mean over the replicates. Paired Δ %: "
        "100 (x − x_ref)/x_ref per road, averaged, with its Student-t 95 % interval; the unpaired "
        "interval (Welch, difference of the means over the reference mean) shows what pairing gains. "
        "n (failed): replicates with a value and without one; a pair with a lost run is not used."))
    summaries = {}
    for response in COMFORT_RESPONSES:
        name = names.name(response)
        if response not in runs.columns or not runs[response].notna().any():
            continue
        try:
            summary = replicate_summary(runs, response)
        except AnalysisError as err:
            s.append(h.para(f"{name}: not computed: {err}", "warn"))
            continue
        summaries[response] = summary
        s.append(h.heading(names.label(response)))
        s.append(h.table(comfort_table(summary)))
        s.append(h.para(describe_excluded(summary.attrs), "note"))
    if summaries:
        w.figure(s, "comfort_delta_pct", delta_plot, summaries)
    _spectra(w, s, Path(results_dir))


def _spectra(w, s: list, results_dir: Path) -> None:
    path = results_dir / "spectra.parquet"
    if not path.is_file():
        s.append(h.para("No spectra stored (outputs: {spectra: true} stores them).", "note"))
        return
    runs = w.runs
    keys = ["suspension", *[k for k in ("scenario.road.class", "scenario.speed_kmh") if k in runs.columns]]
    try:
        mean = mean_spectra(pd.read_parquet(path), runs, keys)
    except AnalysisError as err:
        s.append(h.para(f"spectra: not computed: {err}", "warn"))
        return
    s.append("<h3>Acceleration spectra</h3>")
    s.append(h.para("Welch PSDs (Hann, 4.1 s segments), averaged over the replicate roads; ▼ marks the "
                    "body peak (frame, 0.5-4 Hz) and the wheel hop (wheel, 6-30 Hz). Dashed: the ISO 2631-1 "
                    "Wk gain that turns the frame's acceleration into the comfort measures above.", "note"))
    column = "scenario.speed_kmh"
    if column not in keys:  # no speed factor: one column of panels
        mean = mean.assign(**{column: "-"})
    groups = mean.groupby("scenario.road.class") if "scenario.road.class" in keys else [("", mean)]
    for cls, g in groups:
        title = f"ISO 8608 class {cls}" if cls != "" else "random road"
        w.figure(s, f"spectra_class_{cls}", spectra_plot, g, column=column, title=title)
