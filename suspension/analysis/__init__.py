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

from .variance import anova
from .effects import curve_effects, failure_rates, interactions, main_effects
from .factors import factor_columns, response_columns
from .pareto import pareto
from .replicates import replicate_summary
from .sensitivity import sensitivity
from .surface import Surface, fit_surface
from .table import AnalysisError
from .uncertainty import paired_difference, tolerance_contributions, uncertainty_summary

__all__ = ["AnalysisError", "Surface", "anova", "curve_effects", "factor_columns",
           "failure_rates", "fit_surface", "interactions", "main_effects", "paired_difference", "pareto",
           "replicate_summary", "response_columns", "sensitivity", "tolerance_contributions", "uncertainty_summary"]
