"""What ``suspension curves`` shows: the curve table, a summary per suspension, and the figures.

:func:`suspension.api.kinematics.curves` returns the table alone; the report adds
what an engineer reads first (sag, lever ratio, chain drive, the wheel-referenced
numbers, the wheel-load error against the first suspension) and draws the curves.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Sequence

from suspension.config.templates import Template
from suspension.kinetostatics import KinematicSolution

if TYPE_CHECKING:
    import numpy as np
    import pandas as pd


@dataclass
class CurveReport:
    """The curves of several templates over their travel, and their summary lines.

    Attributes
    ----------
    templates : list of Template
    solutions : list of KinematicSolution
        Each template's kinetostatic solution on the report's WT grid.
    table : pandas.DataFrame
        One row per (suspension, WT), as :func:`suspension.api.kinematics.curves`.
    lines : list of str
        Per suspension its static numbers and chain drive, its wheel-referenced numbers at sag,
        and for each after the first its wheel-load error against the first.
    """

    templates: list[Template]
    solutions: list[KinematicSolution]
    table: "pd.DataFrame"
    lines: list[str]

    def write(self, path: str | Path) -> Path:
        """Write :attr:`table` to ``FILE.csv`` (full precision) or ``FILE.parquet``; the path written."""
        from suspension.core.out_files import write_file

        if str(path).endswith(".csv"):
            return write_file(path, self.table.to_csv(index=False, float_format="%.17g").encode())
        return write_file(path, self.table.to_parquet(index=False))

    def plot(self, path: str | Path) -> tuple[Path, Path]:
        """Draw the curves and each mechanism at several WT into ``FILE.png``, each linkage at full
        extension, sag and full bump into ``FILE_mechanism.png``; the two paths."""
        from suspension.api.curve_table import chain_at_sag, drive_curves_of
        from suspension.figures.kinetostatics import curves_figure
        from suspension.figures.mechanism import mechanism_figure
        from suspension.tire.file import load_tire

        curves_figure(self.templates, self.solutions, str(path),
                      drives=[drive_curves_of(t, s) for t, s in zip(self.templates, self.solutions)],
                      chains=[chain_at_sag(t) for t in self.templates])
        first = Path(path)
        mechanism = first.with_name(f"{first.stem}_mechanism.png")
        radius = {t.name: 1000.0 * load_tire(t.params["tire"], near=t.file)[1]["radius_m"] for t in self.templates}
        mechanism_figure(self.templates, str(mechanism), radius_mm=radius)
        return first, mechanism


def curve_report(templates: Sequence[str | Path | Template], step_mm: float = 1.0) -> CurveReport:
    """The curves of ``templates`` on a ``step_mm`` WT grid, with their summary lines (``suspension curves``).

    Parameters
    ----------
    templates : sequence of str, Path or Template
        Suspension templates by name or file, or already loaded; the first is the
        one the others' wheel-load error is measured against.
    step_mm : float, default 1
        WT step [mm].

    Returns
    -------
    CurveReport

    >>> from suspension.api.curve_report import curve_report
    >>> r = curve_report(["reference", "eccentric"], step_mm=5)
    >>> r.lines[-1].startswith("eccentric vs reference: max wheel-load error")
    True
    """
    import pandas as pd

    from suspension import kinetostatics
    from suspension.api.curve_table import curve_frame, drive_line, summary, wheel_line, wheel_numbers
    from suspension.api.kinematics import load_template
    from suspension.config.runspec import match_reference_of
    from suspension.kinetostatics.curve_error import wheel_load_error

    loaded = [t if isinstance(t, Template) else load_template(t) for t in templates]
    frames, sols = [], []
    for t in loaded:
        frame, sol = curve_frame(t, step_mm)
        frames.append(frame)
        sols.append(sol)
    lines = []
    for t, sol in zip(loaded, sols):
        s = summary(t, sol)
        lines.append(f"{t.name}: static rear load {s['rear_static_load_N']:.0f} N, suspension share "
                     f"{s['suspension_static_load_N']:.0f} N, kinetostatic sag {s['sag_mm']:.1f} mm "
                     f"({s['sag_pct']:.0f} % of travel), lever ratio at sag {s['lever_ratio_at_sag']:.3f}; "
                     f"{drive_line(s)}")
    reference = match_reference_of(loaded)
    lines += [wheel_line(t, wheel_numbers(t, reference)) for t in loaded]
    for t, sol in zip(loaded[1:], sols[1:]):
        common = _common_grid(loaded[0], t, step_mm)
        # the curves solved above, where the common grid is theirs (equal travels); else solved on it
        first = kinetostatics.on_grid(sols[0], common) or kinetostatics.solve(loaded[0].params, common)
        err = wheel_load_error(first, kinetostatics.on_grid(sol, common) or kinetostatics.solve(t.params, common))
        lines.append(f"{t.name} vs {loaded[0].name}: max wheel-load error {100 * err['max_rel']:.2f} % "
                     f"at WT {err['at_wt_mm']:.0f} mm, RMS {100 * err['rms_rel']:.2f} %")
    return CurveReport(loaded, sols, pd.concat(frames, ignore_index=True), lines)


def _common_grid(a: Template, b: Template, step_mm: float) -> "np.ndarray":
    """The WT grid both templates travel: from 0 to the shorter travel, about ``step_mm`` apart."""
    import numpy as np

    travel = min(a.params["travel.wheel_travel_mm"], b.params["travel.wheel_travel_mm"])
    n = int(round(travel / step_mm))
    return np.linspace(0.0, travel, max(n, 1) + 1)
