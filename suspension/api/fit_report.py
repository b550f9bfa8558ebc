"""What ``suspension fit`` reports: the fit against its start, key by key, and the WL/WT comparison."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from suspension.config.templates import Template
from suspension.kinetostatics.feasibility import Feasibility
from suspension.kinetostatics.fit import DEFAULT_OBJECTIVE, RELATIVE_SPAN, FitResult


@dataclass
class FitReport:
    """A fit written to a template, with the templates it joins.

    Attributes
    ----------
    result : FitResult
        What :func:`suspension.api.kinematics.fit` returned.
    reference, start, fitted : Template
        The curve matched, the start, and the written template read back (what a user gets).
    start_feasibility : Feasibility
        Whether the start moves over its whole travel (else the fit restored it first).
    """

    result: FitResult
    reference: Template
    start: Template
    fitted: Template
    start_feasibility: Feasibility

    def lines(self) -> list[str]:
        """The fit in words: objective, start, fitted error, cost, and each key's start, fitted value and bounds."""
        res, state = self.result, self.start_feasibility
        unit = "%" if res.objective == "max" else "%^2"
        lines = [f"fit {self.start.name} -> {self.reference.name}: objective {res.objective}, value "
                 f"{res.objective_value:.4g} {unit}",
                 f"  start: {'feasible' if state.feasible else 'infeasible (' + str(state.reason) + ')'}"
                 f"{', restored to the nearest working design first' if res.restored else ''}",
                 f"  fitted: max WL error {100 * res.max_rel:.2f} % at WT {res.at_wt_mm:.0f} mm, RMS "
                 f"{100 * res.rms_rel:.2f} % (1 mm grid, as `suspension curves`)",
                 f"  {res.iterations} iterations, {res.evaluations} kinetostatic solves, wall {res.wall_s:.1f} s"]
        width = max(len(k) for k in res.vary)
        lines.append(f"  {'key'.ljust(width)}  {'start':>10}  {'fitted':>10}  bounds")
        for key in res.vary:
            (lo, hi), value = res.bounds[key], self.fitted.params[key]
            # a variable on its bound says the box, not the mechanism, stopped the fit: --span-pct widens it
            at = "  (at bound)" if min(abs(value - lo), abs(value - hi)) < 1e-6 * max(1.0, abs(hi)) else ""
            lines.append(f"  {key.ljust(width)}  {self.start.params[key]:>10.4g}  {value:>10.4g}  "
                         f"[{lo:.4g}, {hi:.4g}]{at}")
        return lines

    def plot(self, path: str | Path) -> None:
        """Draw the Fig. 6-style WL/WT comparison: the reference, the fitted template and (if it moves) the start."""
        from suspension.figures.kinetostatics import curves_figure
        from suspension.kinetostatics import solve

        shown = [self.reference, self.fitted] + ([self.start] if self.start_feasibility.feasible else [])
        curves_figure(shown, [solve(t.params) for t in shown], str(path))


def fit_report(reference: str | Path = "reference", start: str | Path = "eccentric", *,
               out: str | Path, vary: Sequence[str] | None = None, objective: str = DEFAULT_OBJECTIVE,
               span: float = RELATIVE_SPAN, global_search: bool = False) -> FitReport:
    """Fit ``start`` to ``reference`` (:func:`suspension.api.kinematics.fit`), write it to ``out`` and read it back.

    Parameters are those of :func:`suspension.api.kinematics.fit`; ``out`` (a ``.yaml``
    file) is required: the report is on the written template.

    >>> from suspension.api.fit_report import fit_report
    >>> r = fit_report(vary=["geometry.FG_mm"], out="fitted.yaml")
    >>> round(r.fitted.params["geometry.FG_mm"], 3), r.lines()[1]   # the file rounds to 6 decimals
    (8.692, '  start: feasible')
    """
    from suspension.api.kinematics import fit, load_template
    from suspension.kinetostatics import check

    res = fit(reference, start, vary=vary, objective=objective, span=span, global_search=global_search, out=out)
    first = load_template(start)
    return FitReport(res, load_template(reference), first, load_template(out), check(first.params))
