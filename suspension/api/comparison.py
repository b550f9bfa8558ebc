"""The side-by-side comparison as text: what ``suspension compare`` (and ``simulate`` of several) prints.

:func:`suspension.api.studies.compare` returns the long table; here it becomes
lines for a terminal and a CSV file.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Sequence

if TYPE_CHECKING:
    import pandas as pd

#: Design points shown in detail when none are asked for (an overview first when there are more).
SHOWN_POINTS = 4


def comparison_lines(cmp: "pd.DataFrame", points: Sequence[int] | None = None) -> list[str]:
    """The comparison for a terminal: an overview when there are many points, then a table and a sentence per point.

    Parameters
    ----------
    cmp : pandas.DataFrame
        A comparison (:func:`suspension.api.studies.compare`).
    points : sequence of int, optional
        Design points to show; default every point, or an overview and 4 points when there are more.

    Returns
    -------
    list of str
        Text blocks, each printed as one line (a table's block spans several).

    Raises
    ------
    UsageError
        A point the comparison does not hold.

    >>> import suspension as s
    >>> from suspension.api.comparison import comparison_lines
    >>> comparison_lines(s.compare("leyni"))[0]
    'Point 0'
    """
    import pandas as pd

    from suspension.analysis.side_by_side import (conditions_text, default_points, delta_overview, describe_point,
                                                  point_table)
    from suspension.core.errors import UsageError

    bad = [p for p in points or [] if p not in set(cmp["point"])]
    if bad:
        raise UsageError(f"--point {', '.join(map(str, bad))}: no compared point with that number "
                         f"(0 to {int(cmp['point'].max())})")
    chosen = list(points) if points else default_points(cmp, SHOWN_POINTS)
    lines = []
    with pd.option_context("display.max_columns", None, "display.width", 200,
                           "display.max_colwidth", 60, "display.float_format", "{:+.2f}".format):
        if cmp["point"].nunique() > len(chosen):
            lines += ["Δ % over all compared points", delta_overview(cmp).to_string(index=False), ""]
        for p in chosen:
            sub = cmp[cmp["point"] == p]
            lines.append(f"Point {p}{conditions_text(sub.iloc[0], cmp.attrs['factors'])}")
            lines.append(point_table(cmp, p).to_string(index=False))
            lines += describe_point(cmp, p)
            lines.append("")
    lines.append(f"Δ % = 100 (x - x_ref) / x_ref against {cmp.attrs['reference']} at the same point; "
                 "✓ better by the metric's direction; ≈ within the metric's accuracy")
    return lines


def write_comparison(cmp: "pd.DataFrame", path: str | Path) -> Path:
    """Write the long comparison table (every point and metric) to a CSV file; the path written.

    Through :func:`suspension.core.out_files.write_file`: no symlink, device or store file is replaced.
    """
    from suspension.core.out_files import write_file

    return write_file(path, cmp.to_csv(index=False, float_format="%.10g").encode())
