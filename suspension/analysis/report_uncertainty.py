"""Report section "Tolerances" for a study with an ``uncertainty:`` block (a ``sample`` column).

Per design point (and suspension): the probability of breaking each limit
with its 95 % interval, the scatter of each response (nominal, mean, sd,
5/50/95th percentiles), the ECDFs with the limits drawn, which tolerance
drives the spread (:func:`.uncertainty.tolerance_contributions`) and, with
several points, each point against the first paired by draw. A tolerance
study's draws are not a design, so the design-of-experiments sections
(main effects, surfaces) are left out: :func:`uncertainty_section` returns
True when it applies, and the report stops after it.
"""
from __future__ import annotations

import math

import pandas as pd

from suspension.core import names
from suspension.analysis import html as h
from suspension.analysis.table import AnalysisError, describe_excluded
from suspension.analysis.uncertainty import SAMPLE, limits_of, paired_difference, tolerance_contributions, uncertainty_summary
from suspension.analysis.uncertainty_plots import contributions_plot, ecdf_plot, input_label

TITLE = "Tolerances"


def applies(runs: pd.DataFrame) -> bool:
    return SAMPLE in runs.columns


def point_labels(runs: pd.DataFrame, inputs: dict | None = None) -> dict:
    """``{(point, suspension): text}``: each group by the nominal values that differ between points.

    A width factor ``uncertainty.<key>`` reads ``FG ± 0.1 mm`` (``sd`` for a normal input, ``%``
    for a ``_pct`` one), from the study's ``inputs`` (their distributions).
    """
    nominal = runs[runs[SAMPLE] < 0]
    factors = [c for c in nominal.columns if ("." in c) and nominal[c].nunique(dropna=True) > 1]
    several = runs["suspension"].nunique() > 1
    out = {}
    for rec in nominal.sort_values(["point", "suspension"]).to_dict("records"):
        text = ", ".join(_factor_text(f, rec[f], inputs or {}) for f in factors) or f"point {rec['point']}"
        out[(rec["point"], rec["suspension"])] = text + (f" ({rec['suspension']})" if several else "")
    return out


def _factor_text(column: str, value, inputs: dict) -> str:
    key = column[len("uncertainty."):] if column.startswith("uncertainty.") else column
    name = names.name(key).replace(", eccentric", "").replace(", reference", "")
    unit = names.unit(key)
    if key != column:
        kind = next(iter(inputs.get(key) or {"uniform": 0}))
        sign = "sd " if kind.startswith("normal") else "± "
        unit = "%" if kind.endswith("_pct") else unit
        return f"{name} {sign}{value:g}" + (f" {unit}" if unit else "")
    return f"{name} {value:.4g}" + (f" {unit}" if unit else "")


def limit_text(limit) -> str:
    """A limit's breaking side for people: ``Max wheel-load error vs reference > 3.8 %``."""
    unit = names.unit(limit.response)
    side = ">" if limit.op == "<=" else "<"
    return f"{names.name(limit.response)} {side} {limit.bound:g}" + (f" {unit}" if unit and unit != "1" else "")


def _pct(p: float, lo: float, hi: float) -> str:
    if not math.isfinite(p):
        return "–"
    return f"{100 * p:.2f} % [{100 * lo:.2f}, {100 * hi:.2f}]"


def probability_table(summary: pd.DataFrame, labels: dict, limits: list) -> pd.DataFrame:
    """One row per group: P(break) [95 % interval] of each limit and of any, and the draws judged."""
    rows = []
    judged = summary.dropna(subset=["limit"])
    texts = {x.text: limit_text(x) for x in limits}
    for key, g in judged.groupby(["point", "suspension"], sort=True):
        row = {"design": labels.get(key, str(key))}
        for r in g.itertuples():
            name = "any limit broken" if r.response == "any limit" else texts.get(r.limit, r.limit)
            row[f"P({name})"] = _pct(r.p_break, r.p_break_low, r.p_break_high)
        row["draws judged"] = int(g["n_judged"].max())
        row["infeasible"] = int(g["n_infeasible"].max()) if "n_infeasible" in g else 0
        rows.append(row)
    return pd.DataFrame(rows)


def scatter_table(summary: pd.DataFrame, labels: dict) -> pd.DataFrame:
    s = summary[summary["response"] != "any limit"]
    return pd.DataFrame({"design": [labels.get((p, q), str(p)) for p, q in zip(s["point"], s["suspension"])],
                         "response": s["response"].map(names.label), "nominal": s["nominal"], "mean": s["mean"],
                         "sd": s["std"], "p5": s["p5"], "p50": s["p50"], "p95": s["p95"], "n ok": s["n"]})


def uncertainty_section(w) -> bool:
    """Add the section to report writer ``w`` when its table is a tolerance study's; whether it was."""
    runs = w.runs
    if not applies(runs):
        return False
    s = w.page.section(TITLE)
    block = w.study.get("uncertainty") or {}
    try:
        limits = limits_of(block.get("limits"))
    except AnalysisError as err:
        s.append(h.para(f"limits: not read: {err}", "warn"))
        limits = []
    absent = [x.text for x in limits if x.response not in runs.columns]
    if absent:
        s.append(h.para("Limits on responses the table does not have, not judged: " + "; ".join(absent), "warn"))
    limits = [x for x in limits if x.response in runs.columns]
    responses = list(dict.fromkeys([x.response for x in limits] + [r for r in w.responses if r in runs.columns]))
    inputs = list(block.get("inputs") or {})
    n = int((runs[SAMPLE] >= 0).groupby([runs["point"], runs["suspension"]]).sum().max())
    s.append(h.para(
        f"{n} draws per design point ({block.get('method', 'sobol')}, seed {block.get('seed', '?')}), draw k "
        "the same deviates at every point (common random numbers), around the nominal design (sample −1, "
        "shown as o). Tolerances: " + "; ".join(f"{input_label(k)}: {_dist(v)}" for k, v in
                                               (block.get("inputs") or {}).items()) + ". "
        "P(broken): share of the draws that break the limit, with its exact (Clopper-Pearson) 95 % interval; "
        "a draw whose geometry cannot be assembled or move over its travel counts as broken.", "note"))
    if not responses:
        s.append(h.para("No limits and no responses to show.", "warn"))
        return True
    labels = point_labels(runs, block.get("inputs") or {})
    try:
        summary = uncertainty_summary(runs, responses=responses, limits=limits)
    except AnalysisError as err:
        s.append(h.para(f"summary: not computed: {err}", "warn"))
        return True
    if limits:
        s.append(h.heading("Probability of breaking a limit"))
        s.append(h.table(probability_table(summary, labels, limits)))
        s.append(h.para(resolution_note(n), "note"))
    s.append(h.heading("Scatter of the responses"))
    w.figure(s, "tolerance_ecdf", ecdf_plot, runs, responses, limits, labels)
    s.append(h.table(scatter_table(summary, labels)))
    s.append(h.para(describe_excluded(summary.attrs), "note"))
    _contributions(w, s, runs, responses, inputs, labels)
    _paired(s, runs, responses, labels)
    return True


def resolution_note(n: int, confidence: float = 0.95) -> str:
    """What ``n`` draws can show: the upper bound when none breaks, and the draws that would show 1 %."""
    if n < 1:
        return ""
    alpha = (1 - confidence) / 2
    upper = 1 - alpha ** (1 / n)
    needed = math.ceil(math.log(alpha) / math.log(0.99))
    return (f"With {n} draws and none broken, the probability is below {100 * upper:.2f} % (95 %); showing "
            f"it below 1 % takes at least {needed} draws without a break (uncertainty.samples).")


def _dist(spec) -> str:
    if isinstance(spec, dict) and len(spec) == 1:
        (kind, width), = spec.items()
        return {"normal": f"normal, sd {width:g}", "normal_pct": f"normal, sd {width:g} %",
                "uniform": f"uniform ± {width:g}", "uniform_pct": f"uniform ± {width:g} %"}.get(kind, str(spec))
    return str(spec)


def _contributions(w, s: list, runs, responses, inputs, labels) -> None:
    s.append(h.heading("Which tolerance matters"))
    s.append(h.para("Figure: the first-order index of each tolerance, the share of the response's variance "
                    "it explains alone (the draws binned by the input; bootstrap 95 % intervals; about "
                    "(bins − 1)/draws for a tolerance without effect). Table: also the standardised regression "
                    "coefficient (SRC) of a linear fit in the drawn inputs, whose square is the same share "
                    "when the response is linear (then the SRC² add up to the fit's R²). A low R² means the "
                    "response is not linear over the scatter (a maximum such as the wheel-load error bends "
                    "at its fitted minimum): trust the first-order index then.", "note"))
    contrib = {}
    for r in responses:
        try:
            c = tolerance_contributions(runs, r, inputs=[i for i in inputs if i in runs.columns] or None)
        except AnalysisError as err:
            s.append(h.para(f"{names.name(r)}: not computed: {err}", "warn"))
            continue
        if len(c):
            contrib[r] = c
    if not contrib:
        return
    w.figure(s, "tolerance_contributions", contributions_plot, contrib, labels)
    first = next(iter(labels))
    rows = [{"response": names.label(r), "design": labels[first], "input": input_label(x.input),
             "first-order index [95 %]": f"{x.s1:.3f} [{x.s1_low:.3f}, {x.s1_high:.3f}]",
             "SRC [95 % interval]": f"{x.src:+.3f} [{x.src_low:+.3f}, {x.src_high:+.3f}]",
             "linear fit R²": f"{x.r2:.3f}"}
            for r, c in contrib.items()
            for x in c[(c["point"] == first[0]) & (c["suspension"] == first[1])].itertuples()]
    s.append(h.table(pd.DataFrame(rows)))


def _paired(s: list, runs, responses, labels) -> None:
    keys = list(labels)
    if len(keys) < 2:
        return
    base = keys[0]
    rows = []
    for key in keys[1:]:
        if key[1] != base[1]:
            continue
        for r in responses:
            try:
                d = paired_difference(runs, r, key[0], base[0], suspension=key[1])
            except AnalysisError:
                continue
            rows.append({"design": labels[key], "response": names.label(r),
                         "paired Δ mean [95 % interval]": f"{d['mean_diff']:+.4g} [{d['ci_low']:+.4g}, "
                                                          f"{d['ci_high']:+.4g}]",
                         "unpaired Δ ± half width": f"{d['unpaired_diff']:+.4g} ± {d['unpaired_half']:.3g}",
                         "pairs (lost)": f"{d['n_pairs']} ({d['pairs_lost']})"})
    if rows:
        s.append(h.heading(f"Against {labels[base]}, draw by draw"))
        s.append(h.para("Mean of the per-draw differences (this design minus the first) with its Student-t "
                        "interval: draw k moved both designs alike, so the difference is free of most of the "
                        "scatter; the unpaired interval (Welch) shows what the pairing gains.", "note"))
        s.append(h.table(pd.DataFrame(rows)))
