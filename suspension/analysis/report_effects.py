"""The report's multi-factor sections: ANOVA first, then adjusted main effects and interactions.

Each response opens with its analysis of variance (type II, % contribution,
per suspension), the table a DoE reader looks at first; the main-effect
figure and table below it show least-squares (adjusted) level means, with the
plain level means beside them (``raw_mean``) and a warning where the two
differ, which is where raw means would mislead (an unbalanced design).
"""
from __future__ import annotations

import numpy as np

from suspension.core import names
from suspension.analysis import html as h
from suspension.analysis import plots
from suspension.analysis.effects import interactions, level_label, main_effects
from suspension.analysis.linear_model import SHARED
from suspension.analysis.table import describe_excluded
from suspension.analysis.variance import anova

BY = "suspension"


def term_label(term: str) -> str:
    """``"Spring rate, eccentric × Bench speed"`` for ``"a x b"``; Residual and shared as they are."""
    if term in ("Residual", SHARED):
        return term
    return " × ".join(" = ".join(names.name(f) for f in t.split(" = ")) for t in term.split(" x "))


def r2_text(r2: dict) -> str:
    """``"R² 0.987 (eccentric), 0.951 (reference)"`` of a ``{group: R²}`` record."""
    parts = [f"{v:.3f}" + ("" if k == "all" else f" ({k})") for k, v in r2.items() if not np.isnan(v)]
    return "R² " + ", ".join(parts) if parts else "R² undefined (constant response)"


def anova_block(w, s: list, response: str) -> None:
    """The ANOVA table of one response (per suspension) and what it says."""
    a = anova(w.runs, response, w.factors, by=BY)
    shown = a.assign(term=a["term"].map(term_label))
    shown = shown[[BY, "term", "contribution_pct", "sum_sq", "df", "F", "p"]].rename(
        columns={"contribution_pct": "contribution [%]", "sum_sq": "sum of squares"})
    s.append(h.para("Analysis of variance (type II sums of squares; F and p against the residual "
                    "where one is left):"))
    s.append(h.table(shown))
    pairs = [k for k, v in a.attrs["interactions"].items() if v]
    s.append(h.para(f"Model: every factor as categorical levels{', with two-way terms' if pairs else ''}; "
                    + r2_text(a.attrs["r2"]) + "; " + describe_excluded(a.attrs), "note"))
    if (a["term"] == SHARED).any():
        s.append(h.para(f"'{SHARED}': the design is unbalanced, so part of the variation cannot be "
                        "credited to one factor; the adjusted main effects below separate them.", "note"))


def main_effects_section(w) -> None:
    """ANOVA, then the adjusted main effects of every response."""
    if not w.factors:
        return  # one point per suspension: the comparison section says it all
    s = w.page.section("Main effects")
    for r in w.responses:
        s.append(h.heading(names.label(r)))
        w.guarded(s, f"analysis of variance of {r}", lambda r=r: anova_block(w, s, r))

        def one(r=r):
            me = main_effects(w.runs, r, w.factors or None, by=BY)
            w.figure(s, f"main_effects_{r}", plots.main_effects_plot, me)
            s.append(h.para("Least-squares means of an additive model (each level averaged over the "
                            "other factors' levels with equal weight); " + r2_text(me.attrs["r2"]) + "; "
                            + describe_excluded(me.attrs), "note"))
            gap = (me["mean"] - me["raw_mean"]).abs()
            scale = float(me["raw_mean"].abs().max() or 1.0)
            if (gap > 1e-9 * scale).any():
                worst = me.loc[gap.idxmax()]
                s.append(h.para(
                    "Unbalanced: the plain level means (raw_mean) differ from the adjusted ones by up to "
                    f"{gap.max():.4g} ({names.name(worst['factor'])} = {level_label(worst['level'])}); "
                    "raw means mix in the other factors' levels unevenly, compare the adjusted ones.",
                    "warn"))
            s.append(h.table(me.assign(level=me["level"].map(level_label),
                                       factor=me["factor"].map(names.label))))
        w.guarded(s, f"main effects of {r}", one)


def interactions_section(w) -> None:
    """Adjusted two-way cell means of every response, for grids of two or more factors."""
    if w.method != "full_factorial" or len(w.factors) < 2:
        return
    s = w.page.section("Interactions")
    for r in w.responses:
        s.append(h.heading(names.label(r)))

        def one(r=r):
            it = interactions(w.runs, r, w.factors, by=BY)
            w.figure(s, f"interactions_{r}", plots.interaction_plot, it)
            fits = "; ".join(f"{term_label(pair)}: {r2_text(v)}" for pair, v in it.attrs["r2"].items())
            s.append(h.para("Least-squares cell means (additive model plus the pair's two-way term), "
                            "whose two-way terms the ANOVA of the main-effects section tests; "
                            + fits + "; " + describe_excluded(it.attrs), "note"))
        w.guarded(s, f"interactions of {r}", one)

