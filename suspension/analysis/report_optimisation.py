"""The report's "Optimisation" section: history, hypervolume, front, best designs against the reference.

Reads the store only: ``runs.parquet`` (trials are the rows with ``trial >=
0``, the reference ``trial == -1``), ``optimization.json`` (objectives,
constraints, front, best designs, per-trial feasibility; written by the
optimisation loop), ``curves.parquet`` and ``timeseries.parquet``.

Hypervolume (2 objectives): the area the feasible front dominates up to a
fixed reference point, the worst feasible value of each objective over the
whole run (and the reference suspension's), so the curve over trials is
comparable from start to end; it is the convergence measure the report prints (its
change over the last 20 % of the trials; converged below 1 %).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suspension.core import names
from suspension.core.delta import delta_pct
from suspension.analysis import html as h
from suspension.core.out_files import write_figure

HISTORY = "optimization.json"


def delta_label(column: str) -> str:
    """The axis label of an objective taken as Δ % against the reference."""
    return f"{names.name(column)}, change vs reference [%]"


def axis_label(objective: dict) -> str:
    """A person's label for an objective: name and unit (or % for a Δ)."""
    col = objective["column"]
    if objective["delta"]:
        return delta_label(col)
    return names.label(col)


def read_history(results_dir) -> dict | None:
    path = Path(results_dir) / HISTORY
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def objective_values(runs: pd.DataFrame, history: dict) -> tuple[pd.DataFrame, pd.Series]:
    """Per trial (index) the objective values as the sampler saw them; and the reference's."""
    trials = runs[runs["trial"] >= 0].drop_duplicates("trial").set_index("trial").sort_index()
    ref_rows = runs[runs["trial"] < 0]
    ref = ref_rows.iloc[0] if len(ref_rows) else None
    out, ref_out = {}, {}
    for o in history["objectives"]:
        x = trials[o["column"]].astype(float)
        r = float(ref[o["column"]]) if ref is not None else math.nan
        out[o["name"]] = x.map(lambda v: delta_pct(v, r)) if o["delta"] else x
        ref_out[o["name"]] = 0.0 if o["delta"] else r
    return pd.DataFrame(out, index=trials.index), pd.Series(ref_out)


def _minimised(values: np.ndarray, directions: list[str]) -> np.ndarray:
    return values * np.array([1.0 if d == "min" else -1.0 for d in directions])


def hypervolume_2d(points: np.ndarray, ref: np.ndarray) -> float:
    """Area dominated by ``points`` (minimised, shape (n, 2)) inside the box up to ``ref``."""
    pts = points[np.all(points < ref, axis=1)]
    if len(pts) == 0:
        return 0.0
    pts = pts[np.lexsort((pts[:, 1], pts[:, 0]))]
    area, best_y = 0.0, ref[1]
    for x, y in pts:
        if y < best_y:
            area += (ref[0] - x) * (best_y - y)
            best_y = y
    return float(area)


def hypervolume_history(values: pd.DataFrame, feasible: pd.Series, directions: list[str],
                        ref_values: pd.Series) -> pd.Series:
    """Hypervolume of the feasible trials up to each trial number (2 objectives)."""
    ok = values[feasible.reindex(values.index, fill_value=False)].dropna()
    if ok.empty:
        return pd.Series(dtype=float)
    pts = _minimised(ok.to_numpy(float), directions)
    ref_pt = _minimised(ref_values.to_numpy(float)[None, :], directions)[0]
    worst = np.nanmax(np.vstack([pts, ref_pt[None, :]]), axis=0)
    span = np.nanmax(pts, axis=0) - np.nanmin(pts, axis=0)
    ref = worst + 0.05 * np.where(span > 0, span, 1.0)  # a margin so the worst design still counts
    hv, numbers = [], ok.index.to_numpy()
    for n in values.index:
        hv.append(hypervolume_2d(pts[numbers <= n], ref))
    return pd.Series(hv, index=values.index)


def _history_plot(values, feasible, hv, history, path) -> None:
    objs = history["objectives"]
    fig = Figure(figsize=(4.2 * (len(objs) + (1 if hv is not None else 0)), 3.6))
    n = len(objs) + (1 if hv is not None else 0)
    for i, o in enumerate(objs):
        ax = fig.add_subplot(1, n, i + 1)
        v = values[o["name"]]
        feas = feasible.reindex(v.index, fill_value=False)
        ax.scatter(v.index[~feas], v[~feas], s=5, color="0.7", label="infeasible")
        ax.scatter(v.index[feas], v[feas], s=5, color="tab:blue", label="feasible")
        best = v.where(feas)
        best = (best.cummin() if o["direction"] == "min" else best.cummax()).ffill()  # held over infeasible trials
        ax.plot(best.index, best, color="tab:red", label="best feasible so far")
        ax.set(xlabel=names.label("trial"), ylabel=axis_label(o))
        ax.legend(fontsize=7)
    if hv is not None:
        ax = fig.add_subplot(1, n, n)
        ax.plot(hv.index, hv / hv.iloc[-1] * 100 if len(hv) and hv.iloc[-1] > 0 else hv, color="tab:green")
        ax.set(xlabel=names.label("trial"), ylabel=names.label("hypervolume_pct_of_final"))
    fig.tight_layout()
    write_figure(fig, path, 90)


def _front_plot(values, feasible, front, ref_values, history, path) -> None:
    o1, o2 = history["objectives"][:2]
    fig = Figure(figsize=(6.4, 4.8))
    ax = fig.add_subplot(1, 1, 1)
    feas = feasible.reindex(values.index, fill_value=False)
    x, y = values[o1["name"]], values[o2["name"]]
    ax.scatter(x[~feas], y[~feas], s=6, color="0.8", label="infeasible trials")
    ax.scatter(x[feas], y[feas], s=6, color="tab:blue", alpha=0.5, label="feasible trials")
    f = values.loc[front].sort_values(o1["name"])
    # On top and larger: a front of near-equal designs is one dot in a corner of the cloud.
    ax.plot(f[o1["name"]], f[o2["name"]], "o-", color="tab:red", ms=6, zorder=3, label="Pareto front")
    ax.plot([ref_values[o1["name"]]], [ref_values[o2["name"]]], "*", color="k", ms=14, label="reference")
    ax.set(xlabel=axis_label(o1), ylabel=axis_label(o2))
    ax.legend(fontsize=8)
    fig.tight_layout()
    write_figure(fig, path, 90)


def _best_plot(curves, ts, chosen: dict, path) -> bool:
    """WL/WT curves and the Leyni wheel height and acceleration of ``chosen`` (run_id -> label)."""
    panels = []
    if curves is not None and not curves.empty:
        panels.append("curve")
    signals = [s for s in ("wheel_y_mm", "wheel_ay_ms2") if ts is not None and s in set(ts["signal"])]
    panels += signals
    if not panels:
        return False
    fig = Figure(figsize=(4.6 * len(panels), 3.8))
    window = _first_bump(ts, next(iter(chosen))) if signals else None
    for i, panel in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), i + 1)
        for k, (run_id, label) in enumerate(chosen.items()):
            # Dashes of their own: best designs near one another would hide under the last one drawn.
            style = dict(color="k", lw=2) if label == "reference" else dict(lw=1.4, ls=("-", "--", ":", "-.")[k % 4])
            if panel == "curve":
                c = curves[(curves["run_id"] == run_id) & (curves["quantity"] == "wheel_load_N")]
                c = c.drop_duplicates("wt_mm")
                ax.plot(c["wt_mm"], c["value"], label=label, **style)
                ax.set(xlabel=names.label("wt_mm"), ylabel=names.label("wheel_load_N"))
            else:
                s = ts[(ts["run_id"] == run_id) & (ts["signal"] == panel)]
                if window is not None:
                    s = s[(s["t_s"] >= window[0]) & (s["t_s"] <= window[1])]
                ax.plot(s["t_s"], s["value"], label=label, **style)
                ax.set(xlabel="time [s]" + (" (the first bump)" if window is not None else ""),
                       ylabel=names.label(panel))
        ax.legend(fontsize=7)
    fig.tight_layout()
    write_figure(fig, path, 90)
    return True


def _first_bump(ts, run_id: str):
    """(t0, t1) around the first bump of ``run_id``'s wheel acceleration, or None (the whole run)."""
    s = ts[(ts["run_id"] == run_id) & (ts["signal"] == "wheel_ay_ms2")]
    if s.empty:
        return None
    a = s["value"].abs().to_numpy()
    t = s["t_s"].to_numpy()
    hit = np.flatnonzero(a > 0.2 * a.max())
    return None if hit.size == 0 else (float(t[hit[0]]) - 0.05, float(t[hit[0]]) + 0.2)


def _study_section(w, history: dict) -> None:
    """What was optimised: description, sampler and budget, the variables with their bounds, the goals."""
    s = w.page.section("Study")
    s.append(h.para(w.study.get("description") or "(no description in manifest.json)"))
    s.append(h.para(f"Optimisation of {history['member']} with {history['sampler']} (seed {history['seed']}), "
                    f"{history['trials_planned']} trials in batches of {history['batch']}."))
    s.append(h.table(pd.DataFrame({"variable": [names.label(v) for v in history["variables"]],
                                   "column": list(history["variables"]),
                                   "low": [lo for lo, _ in history["variables"].values()],
                                   "high": [hi for _, hi in history["variables"].values()]})))
    s.append(h.para("Objectives: " + ", ".join(f"{o['direction']}imise {axis_label(o)}"
                                               for o in history["objectives"])
                    + ". Constraints: " + (", ".join(history["constraints"]) or "none") + "."))


def optimisation_report(w, results_dir, curves, ts) -> bool:
    """The report of an optimisation on the writer ``w`` (``analysis.report``); False for any other study.

    Study and Mechanism as for every study, the trials by status with the
    constraints that rejected them (a table per distinct error or per factor
    level would have a row per trial), then :func:`optimisation_section`.
    """
    from suspension.analysis.report_mechanism import mechanism_section

    runs = w.runs
    history = read_history(results_dir)
    if history is None or "trial" not in runs.columns:
        return False
    _study_section(w, history)
    mechanism_section(w)
    s = w.page.section("Trials by status")
    s.append(h.table(pd.crosstab(runs["suspension"], runs["status"], margins=True, margins_name="all"),
                     "{:.0f}", index=True))
    broken = runs.loc[runs["status"].isin(["rejected", "failed", "timeout"]), ["status", "error"]]
    reasons = broken.assign(reason=broken["error"].astype(str).str.split("; ")).explode("reason")
    reasons["reason"] = reasons["reason"].str.split(" ").str[0].where(reasons["status"] == "rejected",
                                                                      reasons["reason"].str.slice(0, 80))
    if len(reasons):
        s.append(h.para("Why trials were not simulated or failed (a rejected trial may break several "
                        "constraints):"))
        s.append(h.table(reasons.groupby(["status", "reason"]).size().rename("trials").reset_index()
                         .sort_values("trials", ascending=False).head(12)))
    return optimisation_section(w.page, w.out, results_dir, runs, curves, ts)


def optimisation_section(page, out: Path, results_dir, runs: pd.DataFrame, curves, ts) -> bool:
    """Add the section when ``results_dir`` holds an optimisation; returns whether it did."""
    history = read_history(results_dir)
    if history is None or "trial" not in runs.columns:
        return False
    s = page.section("Optimisation")
    values, ref_values = objective_values(runs, history)
    feasible = pd.Series({t["trial"]: bool(t["feasible"]) for t in history["trials"]}, dtype=bool)
    front, best = history.get("front", []), history.get("best", [])
    done = len(values)
    # NSGA-II asks a good design again and again: the front counts trials, say how many designs they are.
    by_trial = {t["trial"]: t["run_id"] for t in history["trials"]}
    designs = len({by_trial.get(n, n) for n in front})
    s.append(h.para(f"{done} of {history['trials_planned']} trials ({history['sampler']}, seed {history['seed']}, "
                    f"batches of {history['batch']}) of {history['member']}; {int(feasible.sum())} feasible "
                    f"({100.0 * feasible.mean() if len(feasible) else 0:.0f} %), front of {len(front)} trials "
                    f"({designs} distinct design{'s' if designs != 1 else ''}). "
                    f"Constraints: {', '.join(history['constraints']) or 'none'}."))
    directions = [o["direction"] for o in history["objectives"]]
    hv = hypervolume_history(values, feasible, directions, ref_values) if len(directions) == 2 else None
    if hv is not None and len(hv) >= 5 and hv.iloc[-1] > 0:
        tail = hv.iloc[int(0.8 * len(hv))]
        s.append(h.para(f"Hypervolume changed {100.0 * (hv.iloc[-1] - tail) / hv.iloc[-1]:.2f} % over the last "
                        f"20 % of the trials (reference point: the worst feasible values, plus 5 % of the range)."))
    _history_plot(values, feasible, hv, history, out / "optimisation_history.png")
    s.append(h.image(out / "optimisation_history.png", "objectives and hypervolume over the trials"))
    if len(directions) >= 2 and front:
        _front_plot(values, feasible, front, ref_values, history, out / "optimisation_front.png")
        s.append(h.image(out / "optimisation_front.png", "Pareto front with the reference"))
    trials = runs[runs["trial"] >= 0].drop_duplicates("trial").set_index("trial")
    if best:
        cols = list(history["variables"]) + [o["column"] for o in history["objectives"]]
        ref = runs[runs["trial"] < 0]
        shown = [c for c in dict.fromkeys(cols) if c in trials.columns]
        table = trials.loc[best, shown].copy()
        table.index = [f"trial {n}" for n in best]
        if len(ref):
            table.loc["reference"] = ref.iloc[0].reindex(shown)
        for o in history["objectives"]:
            ref_value = float(ref.iloc[0][o["column"]]) if len(ref) else math.nan
            table[f"{names.name(o['column'])}, Δ % vs reference"] = [
                delta_pct(float(x), ref_value) for x in table[o["column"]]]
        table.columns = [names.label(c) if c in shown else c for c in table.columns]
        table.index.name = "design"
        s.append(h.para("Best designs (best in each objective, then the knee of the front); "
                        "`suspension export NAME --trial N --out my.yaml` writes one as a template:", "note"))
        s.append(h.table(table.T, "{:.5g}", index=True))  # one column per design: long labels fit
        chosen = {r: "reference" for r in ref["run_id"].head(1)}
        chosen.update({trials.loc[n, "run_id"]: f"trial {n}" for n in best})
        if _best_plot(curves, ts, chosen, out / "optimisation_best.png"):
            s.append(h.image(out / "optimisation_best.png", "best designs against the reference"))
    return True
