"""suspension curves: kinetostatic curves of suspension templates (paper section 2.1)."""
from __future__ import annotations

import sys
from pathlib import Path

from suspension.core.errors import UsageError

HELP = ("kinetostatic curves (positions, lever ratio, wheel load, wheel rate) of suspension templates, "
        "and their wheel-referenced rate, damping, frequencies and unsprung mass at sag")


def add_arguments(p) -> None:
    p.add_argument("suspensions", nargs="+", metavar="NAME_OR_PATH")
    p.add_argument("--out", help="write the table to FILE.csv or FILE.parquet instead of printing it")
    p.add_argument("--step-mm", type=float, default=1.0, help="WT step (default 1 mm)")
    p.add_argument("--plot", help="write the WL/WT comparison and the mechanism at several WT to FILE.png, "
                   "and each linkage at full extension, sag and full bump to FILE_mechanism.png")


def run(args) -> int:
    import pandas as pd

    from suspension.config.templates import load_suspension
    from suspension.api.curve_table import curve_frame, drive_line, summary, wheel_line, wheel_numbers
    from suspension.kinetostatics.curve_error import wheel_load_error

    if not args.step_mm > 0:
        raise UsageError(f"--step-mm: must be > 0, got {args.step_mm:g}")
    if args.out and Path(args.out).suffix not in (".csv", ".parquet"):
        raise UsageError(f"--out: must end in .csv or .parquet, got {args.out}")
    if args.plot and Path(args.plot).suffix != ".png":
        raise UsageError(f"--plot: must end in .png, got {args.plot}")
    templates = [load_suspension(name) for name in args.suspensions]
    frames, sols = [], []
    for t in templates:
        frame, sol = curve_frame(t, args.step_mm)
        frames.append(frame)
        sols.append(sol)
    table = pd.concat(frames, ignore_index=True)
    lines = []
    for t, sol in zip(templates, sols):
        s = summary(t, sol)
        lines.append(f"{t.name}: static rear load {s['rear_static_load_N']:.0f} N, suspension share "
                     f"{s['suspension_static_load_N']:.0f} N, kinetostatic sag {s['sag_mm']:.1f} mm ({s['sag_pct']:.0f} % of "
                     f"travel), lever ratio at sag {s['lever_ratio_at_sag']:.3f}; {drive_line(s)}")
    from suspension.config.runspec import match_reference_of

    reference = match_reference_of(templates)
    lines += [wheel_line(t, wheel_numbers(t, reference)) for t in templates]
    for t, sol in zip(templates[1:], sols[1:]):
        common = _common_grid(templates[0], t, args.step_mm)
        if common is None:
            continue
        from suspension import kinetostatics

        err = wheel_load_error(kinetostatics.solve(templates[0].params, common),
                               kinetostatics.solve(t.params, common))
        lines.append(f"{t.name} vs {templates[0].name}: max wheel-load error {100 * err['max_rel']:.2f} % "
                     f"at WT {err['at_wt_mm']:.0f} mm, RMS {100 * err['rms_rel']:.2f} %")
    if args.out:
        from suspension.core.out_files import write_file

        if args.out.endswith(".csv"):
            write_file(args.out, table.to_csv(index=False, float_format="%.17g").encode())
        else:
            write_file(args.out, table.to_parquet(index=False))
    else:
        with pd.option_context("display.max_rows", None, "display.max_columns", None, "display.width", 200):
            print(table.to_string(index=False))
    if args.plot:
        from suspension.figures.kinetostatics import curves_figure

        from suspension.api.curve_table import chain_at_sag, drive_curves_of

        curves_figure(templates, sols, args.plot, drives=[drive_curves_of(t, s) for t, s in zip(templates, sols)],
                      chains=[chain_at_sag(t) for t in templates])
        _mechanism_figure(templates, args.plot)
    print("\n".join(lines), file=sys.stderr)
    return 0


def _mechanism_figure(templates, plot_path: str) -> None:
    """FILE_mechanism.png beside FILE.png: each linkage at full extension, sag and full bump."""
    from suspension.config.scenarios import load_tire
    from suspension.figures.mechanism import mechanism_figure

    path = Path(plot_path)
    out = path.with_name(f"{path.stem}_mechanism.png")
    radius = {t.name: 1000.0 * load_tire(t.params["tire"], near=t.file)[1]["radius_m"] for t in templates}
    mechanism_figure(templates, str(out), radius_mm=radius)
    print(f"wrote {out}", file=sys.stderr)


def _common_grid(a, b, step_mm):
    import numpy as np

    travel = min(a.params["travel.wheel_travel_mm"], b.params["travel.wheel_travel_mm"])
    n = int(round(travel / step_mm))
    return np.linspace(0.0, travel, max(n, 1) + 1)
