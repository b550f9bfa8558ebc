"""Long rows of ``curves.parquet``: re-exported from the study layer, which writes them.

The record builder lives in :mod:`suspension.study.curves` because the store
calls it and the study layer never imports the analysis; the analysis keeps
this name so that ``suspension.analysis.curves_records`` stays where it was.
"""
from __future__ import annotations

from ..study.curve_records import COLUMNS, QUANTITIES, curves_records

__all__ = ["COLUMNS", "QUANTITIES", "curves_records"]
