"""Design-of-experiments analysis of a study's result tables (reads the store only).

Tables in, tables out; every result says what it left out (``attrs["excluded"]``,
see :mod:`suspension.analysis.table`). Figures are in :mod:`.plots` and the HTML
report in :mod:`.report`, imported on demand so that the analyses need no matplotlib.

>>> from suspension.analysis import anova, main_effects, pareto
>>> me = main_effects(runs, "wheel_acc_max_ms2", by="suspension")   # least-squares means, raw_mean too
>>> table = anova(runs, "wheel_acc_max_ms2", by="suspension")      # % contribution, F, p
>>> front = pareto(runs, {"wheel_acc_rms_ms2": "min", "tire_load_min_N": "max"})
"""
from __future__ import annotations

from suspension.analysis.variance import anova
from suspension.analysis.effects import curve_effects, failure_rates, interactions, main_effects
from suspension.analysis.columns import factor_columns, response_columns
from suspension.analysis.pareto import pareto
from suspension.analysis.replicate_stats import replicate_summary
from suspension.analysis.sensitivity import sensitivity
from suspension.analysis.surface import Surface, fit_surface
from suspension.analysis.table import AnalysisError
from suspension.analysis.uncertainty import paired_difference, tolerance_contributions, uncertainty_summary

__all__ = ["AnalysisError", "Surface", "anova", "curve_effects", "factor_columns",
           "failure_rates", "fit_surface", "interactions", "main_effects", "paired_difference", "pareto",
           "replicate_summary", "response_columns", "sensitivity", "tolerance_contributions", "uncertainty_summary"]
