"""suspension simulate: multibody runs of suspension templates in one scenario (paper section 2.4, 3)."""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import UsageError

HELP = "run suspension templates in a scenario (leyni, leyni_sharp, quarter_vehicle, static_sweep) and print the metrics"


def add_arguments(p) -> None:
    p.add_argument("suspensions", nargs="+", metavar="NAME_OR_PATH")
    p.add_argument("--scenario", required=True, help="scenario template: a name under templates/scenarios/ or a path")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override <suspension>.<key>, scenario.<key> or solver.<key> (repeatable)")
    p.add_argument("--out", metavar="DIR", help="write DIR/metrics.csv and DIR/timeseries.parquet")
    p.add_argument("--plot", action="store_true", help="also write Fig. 10 and Fig. 11 PNGs into --out DIR")


def _key(name: str) -> str:
    """How --set addresses a suspension: its name, or a path's file stem."""
    return Path(name).stem if name.endswith((".yaml", ".yml")) else name


def run(args) -> int:
    from ..config.scenarios import load_scenario
    from ..config.templates import load_suspension
    from ..config.runspec import apply_set, match_reference_of, resolve

    if args.plot and not args.out:
        raise UsageError("--plot: needs --out DIR (the figures are written there)")
    if args.out and Path(args.out).exists() and not Path(args.out).is_dir():
        raise UsageError(f"--out: {args.out} exists and is not a folder")
    keys = [_key(n) for n in args.suspensions]
    if len(set(keys)) != len(keys):
        raise UsageError(f"suspensions: each may be given once, got {' '.join(args.suspensions)}")
    per, scen_over, solver_over = apply_set(args.set, keys)
    scenario = load_scenario(args.scenario, scen_over)
    templates = [load_suspension(n, per[k] or None, override_prefix=f"{k}.") for n, k in zip(args.suspensions, keys)]
    reference = match_reference_of(templates)  # damper.match: wheel copies this one (else the shipped reference)
    specs = {t.name: resolve(t, scenario, solver_over, match_reference=reference) for t in templates}

    from ..multibody.integrate import SolverFailure
    from ..multibody.simulate import simulate

    results = {}
    for name, spec in specs.items():
        try:
            results[name] = simulate(spec)
        except SolverFailure as err:
            print(f"{name}: {err}", file=sys.stderr)
            return 1
    table = _table(results, specs, scenario.kind)
    if len(results) > 1 and scenario.kind != "static_sweep":
        _print_comparison(table)
    elif scenario.kind != "static_sweep":
        # One run: a metric per line, named for people (the CSV keeps the column names).
        from .. import names

        for col in table.columns[1:]:
            value = table[col].iloc[0]
            if value == value:  # NaN: the metric does not apply to this scenario
                print(f"{names.label(col):<45} {value:.4g}")
    else:
        with pd.option_context("display.max_columns", None, "display.width", 250,
                               "display.float_format", "{:.4g}".format):
            print(table.to_string(index=False))
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        table.to_csv(out / "metrics.csv", index=False, float_format="%.10g")
        if scenario.kind != "static_sweep":
            _timeseries(results).to_parquet(out / "timeseries.parquet", index=False)
        if args.plot and scenario.kind != "static_sweep":
            from ..figures.dynamics import dynamics_figures

            for path in dynamics_figures(results, specs, out):
                print(f"wrote {path}", file=sys.stderr)
    return 0


def _print_comparison(table: pd.DataFrame) -> None:
    """Two or more suspensions: the metrics side by side with Δ %, as ``suspension compare`` prints them."""
    from ..analysis.compare import compare
    from .compare import print_comparison

    runs = table.assign(point=0, run_id=table["suspension"], status="ok")
    print_comparison(compare(runs))


def _table(results: dict, specs: dict, kind: str) -> pd.DataFrame:
    if kind == "static_sweep":
        from .. import kinetostatics

        rows = []
        for name, res in results.items():
            p = specs[name]["params"]
            for row in res["sweep"]:
                ks = float(kinetostatics.solve(p, [row["wt_mm"]])["wheel_load_N"][0])
                rows.append({"suspension": name, **row, "kinetostatic_load_N": ks,
                             "load_error_pct": 100.0 * (ks - row["wheel_load_N"]) / row["wheel_load_N"]})
        return pd.DataFrame(rows)
    from ..study.wheel_columns import COLUMNS, of_spec

    rows = []
    for name, res in results.items():
        wheel = of_spec(specs[name])  # the rate, damping and modes at sag, as in a study's runs.parquet
        rows.append({"suspension": name, **{k: (v if v is not None else math.nan) for k, v in res["metrics"].items()},
                     **{c: wheel.get(c, math.nan) for c in COLUMNS}})
    return pd.DataFrame(rows)


def _timeseries(results: dict) -> pd.DataFrame:
    """Long form: suspension, t_s, signal, value."""
    parts = []
    for name, res in results.items():
        sig = res["signals"]
        t = np.asarray(sig["t_s"])
        for signal, values in sig.items():
            if signal == "t_s":
                continue
            parts.append(pd.DataFrame({"suspension": name, "t_s": t, "signal": signal,
                                       "value": np.asarray(values, dtype=float)}))
    return pd.concat(parts, ignore_index=True)
