"""``results/NAME/report/index.html``: the analyses that apply to a study's design.

Sections, in order, each present only when it applies:

Suspensions compared      two or more suspensions: per point, every metric with Δ %
                          against the reference, and Fig. 10/11 overlaid (report_compare)
Study (always)            description, design method and options, factors, responses
Anti-squat against the ride  when the anti-squat at sag varies (report_drive)
Runs by status (always)   counts per suspension and status; when any run is not ok,
                          the distinct error messages and the failure rates per factor level
Main effects (always)     per response: the ANOVA (type II, % contribution) first, then
                          least-squares main effects, one line per suspension (report_effects)
Interactions              full-factorial designs with two or more varying factors
Response surface          full-factorial and sampled designs (quadratic when the
                          design supports it, else linear), per suspension
Sensitivity               Sobol (saltelli design) or Morris (morris design)
Pareto front              two or more responses with a direction, over the rows meeting the
                          study's analysis.constraints, and the best row of each (report_pareto)
Kinetostatic curves       WL/WT per factor level, when curves.parquet exists
Time series (Fig. 10/11)  chosen runs, when timeseries.parquet exists
Tire contact              contact maps (ramp x speed), see analysis.contact_map
Ride comfort (random roads)  replicated studies with frame comfort metrics (report_comfort.py)
Optimisation              an optimize: study, instead of every section above but Study,
                          Mechanism and the status counts (report_optimisation.py)
Tolerances                a study with an uncertainty: block, instead of the sections after
                          the status counts (report_uncertainty.py)

A section that cannot be computed (an :class:`AnalysisError`: too few runs,
lost Sobol blocks, ...) shows the reason instead of numbers. A response that
is constant (or NaN) in every ok run is listed as "constant (value)" and not
analysed. Images are embedded as data URIs, so ``index.html`` alone is the
report (the PNGs are also left beside it). Labels come from :mod:`suspension.core.names`.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import pandas as pd

from suspension.core import names
from suspension.core.out_files import user_target, write_file
from suspension.study.store.reading import read_results, resolved_study, results_folder
from suspension.analysis import contact_map, html as h
from suspension.analysis import plots, report_effects, report_pareto
from suspension.analysis.effects import curve_effects, curve_spread, failure_rates
from suspension.analysis.linear_model import one_to_one
from suspension.analysis.columns import default_responses, factor_columns, is_numeric, varying
from suspension.analysis.report_comfort import comfort_section
from suspension.analysis.report_optimisation import optimisation_report
from suspension.analysis.report_uncertainty import uncertainty_section
from suspension.analysis.sensitivity import sensitivity
from suspension.analysis.surface import fit_surface
from suspension.analysis.table import OK, AnalysisError, dedupe_shared, describe_excluded, mask_foreign_factors, split_usable

BY = "suspension"
#: A curve gap below this share of the curves' range is round-off: the factor changes no curve.
NO_EFFECT = 1e-9
_SAMPLED = ("latin_hypercube", "sobol", "random")
#: Most curves drawn per factor: a sampled factor's thousands of values are cut into ranges.
CURVE_LEVELS = 8


class _Writer:
    """Holds the page, the output folder and the tables while sections are added."""

    def __init__(self, out: Path, runs: pd.DataFrame, manifest: dict, responses: list[str]):
        self.out, self.runs, self.responses = out, runs, responses
        self.study = resolved_study(manifest)
        self.design = self.study.get("design") or {}
        self.method = self.design.get("method", "full_factorial")
        self.runs = runs = mask_foreign_factors(runs)
        self.factors = varying(runs, [f for f in factor_columns(runs) if f != BY])
        self.page = h.Page(f"Study report: {out.parent.name}")
        self.constant = constant_responses(runs, responses)
        self.responses = [r for r in responses if r not in self.constant]

    def figure(self, parts: list, name: str, draw, *args, **kwargs) -> None:
        """Draw a PNG beside the page and embed it."""
        path = self.out / f"{h.slug(name)}.png"
        draw(*args, path, **kwargs)
        parts.append(h.image(path, name))

    def guarded(self, parts: list, what: str, fn) -> None:
        """Run one analysis; an AnalysisError becomes a visible note, not a crash."""
        try:
            fn()
        except AnalysisError as err:
            parts.append(h.para(f"{what}: not computed: {err}", "warn"))

    # ------------------------------------------------------------ sections
    def study_section(self) -> None:
        s = self.page.section("Study")
        s.append(h.para(self.study.get("description") or "(no description in manifest.json)"))
        specs = self.design.get("factors") or {f: "(from table)" for f in self.factors}
        if specs:
            # a list design's rows are the factor table's source, not a paragraph
            opts = {k: (f"{len(v)} given" if k == "rows" else v) for k, v in self.design.items() if k != "factors"}
            options = {"method": self.method, **opts}
            s.append(h.para("Design: " + ", ".join(f"{k} = {v}" for k, v in options.items())))
            s.append(h.table(pd.DataFrame({"factor": [names.label(f) for f in specs],
                                           "column": list(specs),
                                           "specification": [json.dumps(v) for v in specs.values()]})))
        else:
            s.append(h.para("Design: no factors; one run per suspension."))
        shown = ", ".join(names.label(r) for r in self.responses) or "none"
        s.append(h.para(f"{len(self.runs)} rows, {self.runs['point'].nunique()} design points; "
                        f"responses analysed: {shown}", "note"))
        report_pareto.limits_note(self, s)
        if self.constant:
            s.append(h.para("Not analysed, the same in every ok run: " + "; ".join(
                f"{names.label(r)}: constant ({v})" for r, v in self.constant.items()), "note"))

    def status_section(self) -> None:
        s = self.page.section("Runs by status")
        runs, shared = dedupe_shared(mask_foreign_factors(self.runs))
        counts = pd.crosstab(runs[BY], runs["status"], margins=True, margins_name="all")
        s.append(h.table(counts, "{:.0f}", index=True))
        s.append(h.para(f"Distinct simulations; {len(self.runs)} table rows, of which {shared} repeat a "
                        "run shared by several points.", "note"))
        bad = runs[runs["status"] != OK]
        if len(bad):
            errors = (bad.assign(error=bad["error"].fillna("").astype(str).str.slice(0, 160))
                      .groupby(["status", "error"]).size().rename("runs").reset_index()
                      .sort_values("runs", ascending=False).head(12))
            s.append(h.para("Most frequent errors:"))
            s.append(h.table(errors))
            s.append(self._failure_rates())

    def _failure_rates(self) -> str:
        if not self.factors:
            return ""
        fr = failure_rates(self.runs, self.factors, by=BY)
        cols = [c for c in fr.columns if c == "factor" or c == BY or c == "level" or c == "n"
                or c.startswith("frac_")]
        return h.para("Failure rates per factor level:") + h.table(fr[cols].assign(
            factor=fr["factor"].map(names.label)))

    def surface_section(self) -> None:
        if self.method not in ("full_factorial", *_SAMPLED) or not self.factors:
            return
        s = self.page.section("Response surface")
        for r in self.responses:
            for key, g in self.runs.groupby(BY, sort=True):
                self.guarded(s, f"surface of {r} ({key})",
                             lambda r=r, key=key, g=g: self._surface(s, r, key, g))

    def _surface(self, s: list, r: str, key, g: pd.DataFrame) -> None:
        try:
            surf = fit_surface(g, r, order=2)
        except AnalysisError:
            surf = fit_surface(g, r, order=1)
        s.append(h.heading(f"{names.label(r)} — {key}"))
        s.append(h.para(f"order {surf.order}: R² = {surf.r2:.4f}, LOO Q² = {surf.q2:.4f}; "
                        + describe_excluded(surf.attrs), "note"))
        s.append(h.table(surf.coefficients, index=True))
        s.append(h.para("Ranking by |standardised coefficient|: "
                        + ", ".join(surf.ranking["term"].head(6)), "note"))
        numeric = [f for f in surf.ranking["term"] if f in surf.coding and surf.coding[f][0] == "numeric"]
        if len(numeric) >= 2:
            used, _ = split_usable(g, [r, *surf.factors])
            self.figure(s, f"surface_{r}_{key}", plots.surface_contour, surf, numeric[0], numeric[1],
                        data=used)

    def sensitivity_section(self) -> None:
        method = {"saltelli": "sobol", "morris": "morris"}.get(self.method)
        if method is None:
            return
        s = self.page.section("Sensitivity")
        for r in self.responses:
            self.guarded(s, f"{method} of {r}", lambda r=r: self._sensitivity(s, r, method))

    def _sensitivity(self, s: list, r: str, method: str) -> None:
        s.append(h.heading(names.label(r)))
        res = sensitivity(self.runs, r, method, design=self.design or None, missing="drop")
        if not res.attrs["complete"]:
            s.append(h.para("Some runs were lost, so only the complete "
                            + ("trajectories" if method == "morris" else "base samples")
                            + " are analysed (wider intervals): "
                            + ", ".join(f"{k}: {v['blocks_used']} of {v['blocks_total']}"
                                        for k, v in res.attrs["groups"].items())
                            + ". Infeasible geometries stay lost; `suspension run` the study again "
                            "retries failed and timed-out runs.", "warn"))
        self.figure(s, f"{method}_{r}", plots.sensitivity_plot, res)
        if method == "sobol":
            s.append(h.para(sobol_note(res), "note"))
        skipped = ", ".join(map(str, res.attrs["skipped"]))
        s.append(h.para(describe_excluded(res.attrs)
                        + (f"; not analysed (the design's factors are not theirs): {skipped}"
                           if skipped else ""),
                        "note"))
        s.append(h.table(res.assign(factor=res["factor"].map(names.label))))

    def curves_section(self, curves: pd.DataFrame | None) -> None:
        if curves is None or curves.empty:
            return
        s = self.page.section("Kinetostatic curves")
        # Scenario factors (speed, road) cannot change a kinetostatic curve; a factor that moves with
        # another (the reference's two rates) draws the same curves again; one that changes no curve
        # (a damper, a mass) draws identical lines: those are named, not drawn.
        geometric = [f for f in self.factors if not f.startswith("scenario.")]
        together, no_effect = {}, []
        for i, f in enumerate(geometric):
            for k in geometric[:i]:
                if k not in together and one_to_one(self.runs[f].astype(str), self.runs[k].astype(str)):
                    together[f] = k
                    break
        for f in [g for g in geometric if g not in together] or [BY]:
            def one(f=f):
                ce = curve_effects(curves, f, "wheel_load_N", runs=self.runs, max_levels=CURVE_LEVELS)
                if f != BY and curve_spread(ce) < NO_EFFECT:
                    no_effect.append(names.name(f))
                    return
                also = [names.name(g) for g, k in together.items() if k == f]
                s.append(h.heading(f"Wheel load against wheel travel, by {names.name(f)}"
                                   + (f" (= {', '.join(also)}: they move together)" if also else "")))
                self.figure(s, f"curves_wheel_load_{f}", plots.curves_plot, ce)
                binned = (f"Mean curve of each of {ce.attrs['binned']} ranges of {names.name(f)} with about "
                          "equal run counts (its colour: the range's mean value); " if ce.attrs["binned"] else "")
                s.append(h.para(binned + describe_excluded(ce.attrs), "note"))
            self.guarded(s, f"WL/WT by {names.name(f)}", one)
        if no_effect:
            s.append(h.para("No effect on the wheel load curve (the same curve at every level, not drawn): "
                            + ", ".join(no_effect) + ".", "note"))

    def timeseries_section(self, ts: pd.DataFrame | None, chosen: dict | None) -> None:
        if ts is None or ts.empty:
            return
        s = self.page.section("Time series (Fig. 10/11)")
        if chosen is None:
            have = self.runs[self.runs["run_id"].isin(ts["run_id"].unique())].sort_values("point")
            first = have[have["point"] == have["point"].iloc[0]] if len(have) else have
            chosen = {row.run_id: f"{row.suspension} (point {row.point})" for row in first.itertuples()}
        signals = [sig for sig in ("wheel_y_mm", "wheel_ay_ms2") if sig in set(ts["signal"])]
        if not chosen or not signals:
            s.append(h.para("no stored wheel_y_mm / wheel_ay_ms2 signals for the chosen runs", "warn"))
            return
        self.figure(s, "timeseries", plots.timeseries_plot, ts, chosen, signals=signals)
        s.append(h.para("runs: " + ", ".join(f"{v} = {k}" for k, v in chosen.items()), "note"))


def stored_series(ts: pd.DataFrame):
    """``run_ids -> (signals, {})`` from a study's ``timeseries.parquet`` alone (no run specs)."""
    from suspension.study.run.series import long_to_signals

    def series(run_ids):
        have = set(ts["run_id"].unique())
        return {r: long_to_signals(ts[ts["run_id"] == r]) for r in run_ids if r in have}, {}
    return series


def constant_responses(runs: pd.DataFrame, responses) -> dict:
    """``{response: shown value}`` of responses with one value (or none) over the ok runs."""
    ok = runs[runs["status"].astype(str) == OK]
    out = {}
    for r in responses:
        values = ok[r].dropna().unique() if r in ok.columns else []
        if len(values) == 0:
            out[r] = "NaN"
        elif len(values) == 1:
            out[r] = f"{values[0]:.4g}" if is_numeric(ok[r]) else str(values[0])
    return out


def sobol_note(res: pd.DataFrame) -> str:
    """Whether S1 > ST anywhere, and whether their 95 % intervals explain it."""
    over = res[res["S1"] > res["ST"]]
    if over.empty:
        return "S1 ≤ ST for every factor, as it must be (bars: 95 % confidence intervals)."
    beyond = over[over["S1"] - over["S1_conf"] > over["ST"] + over["ST_conf"]]
    several = BY in over.columns and res[BY].nunique() > 1
    who = "; ".join(names.name(f) + (f" ({k})" if several else "")
                    for f, k in zip(over["factor"], over[BY] if BY in over.columns else over["factor"]))
    if beyond.empty:
        return (f"S1 > ST for {who}, but within their 95 % confidence intervals: sampling error, "
                "consistent with S1 = ST (no interactions); more samples narrow the intervals.")
    return (f"S1 > ST beyond the 95 % confidence intervals for {who}: the estimate has not "
            "converged; raise design.samples.")


def write_report(results_dir, responses=None, *, objectives: dict | None = None,
                 timeseries_runs: dict | None = None, series=None, points=None,
                 reference: str | None = None, progress=None) -> str:
    """Write ``results_dir/report/index.html`` (one file, images embedded); return its path.

    Parameters
    ----------
    results_dir : path
        A results folder (``runs.parquet``, ``manifest.json``, optional
        ``curves.parquet`` and ``timeseries.parquet``).
    responses : list of str, optional
        Responses to analyse; default the study's ``responses:`` (from the
        manifest), else :func:`~suspension.analysis.columns.default_responses`.
    objectives : dict, optional
        Pareto objectives ``{response: "min"|"max"}``; default the first two
        responses with a direction in :mod:`suspension.core.names` (see
        :func:`~suspension.analysis.report_pareto.default_objectives`).
    timeseries_runs : dict, optional
        ``run_id -> label`` for Fig. 10/11 of a one-suspension study; default
        the lowest point with stored series.
    series : callable, optional
        ``run_ids -> (signals, specs)`` for the comparison's Fig. 10/11
        (:func:`suspension.study.run.series.run_signals`); None: no such figures.
    points : list of int, optional
        Design points shown in detail in the comparison (at most 4).
    reference : str, optional
        The suspension others are compared with (default ``reference``).
    progress : file, optional
        Where a line per section goes as it is drawn (a large study's report takes
        tens of seconds); None: silent.
    """
    from suspension.analysis.report_compare import comparison_section
    from suspension.analysis.report_drive import drive_section
    from suspension.analysis.report_mechanism import mechanism_section

    runs, manifest, curves, ts = read_results(results_dir)
    results_dir = results_folder(results_dir)
    declared = (manifest.get("resolved_study") or {}).get("responses") or []
    responses = list(responses) if responses else (list(declared) or default_responses(runs))
    unknown = [r for r in responses if r not in runs.columns]
    if unknown:
        raise AnalysisError(f"unknown response(s) {', '.join(unknown)}; the table has "
                            f"{', '.join(c for c in runs.columns if is_numeric(runs[c]))}")
    out = Path(results_dir) / "report"
    folder, rel = user_target(out / "index.html", "report")  # below the store: no symlink on the way
    report_dir = rel.rpartition("/")[0]
    for old in folder.listdir(report_dir):  # stale figures of a previous report would mislead
        if old.endswith(".png"):
            folder.unlink(f"{report_dir}/{old}" if report_dir else old)
    w = _Writer(out, runs, manifest, responses)
    step = _Steps(Path(results_dir).name, progress)
    step("the study's trials" if "trial" in runs.columns else f"{len(runs)} rows read")
    if optimisation_report(w, results_dir, curves, ts):  # an optimiser's trials are not a design: no DoE sections
        return _publish(out, w.page)
    several = BY in runs.columns and runs[BY].nunique() > 1
    if series is None and ts is not None:
        series = stored_series(ts)
    if several:
        step("suspensions compared")
        comparison_section(w, series, points, reference)
    step("study, mechanism, statuses")
    w.study_section()
    mechanism_section(w)
    drive_section(w)
    w.status_section()
    if uncertainty_section(w):  # a tolerance study's draws are not a design: no DoE sections
        return _publish(out, w.page)
    step("analysis of variance and main effects")
    report_effects.main_effects_section(w)
    step("interactions")
    report_effects.interactions_section(w)
    step("response surfaces and sensitivity")
    w.surface_section()
    w.sensitivity_section()
    step("Pareto front")
    report_pareto.pareto_section(w, objectives)
    step("kinetostatic curves and time series")
    w.curves_section(curves)
    if not several:
        w.timeseries_section(ts, timeseries_runs)
    contact_map.add_section(w.page, out, runs)
    comfort_section(w, results_dir)  # replicated random-road studies only
    return _publish(out, w.page)


class _Steps:
    """``report NAME: <section> (<elapsed> s)`` lines on a stream, one as each section starts."""

    def __init__(self, name: str, stream) -> None:
        self.name, self.stream, self.t0 = name, stream, time.monotonic()

    def __call__(self, what: str) -> None:
        if self.stream is not None:
            print(f"report {self.name}: {what} ({time.monotonic() - self.t0:.0f} s)", file=self.stream, flush=True)


def _publish(out: Path, page) -> str:
    """Write ``out/index.html`` from a unique temporary, published with ``os.replace`` (:mod:`suspension.core.out_files`)."""
    return str(write_file(out / "index.html", page.render().encode("utf-8"), "report"))
