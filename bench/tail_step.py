"""The ring-down tail's step (solver.tail_step_s) against the obstacle step and a run finer everywhere.

For each scenario, speed and suspension: every metric of the default run and of
the same run with the tail at the obstacle step (``tail_step_s = bump_step_s``,
the plan before the tail had a step of its own), each as its error against a run
with every step divided by 8 and sampled 8x as fast. Prints the steps, the worst
peak error, the worst lift-off edge and the worst metric of each, and at the end
the worst DLC / RMS error over all cases (docs/explanations/performance.md, config/solver.py).

    python bench/tail_step.py [--speeds 20 45 70] [--scenarios leyni leyni_sharp quarter_vehicle]
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

RUN_SUMMED = ("tire_load_dlc", "wheel_acc_rms_ms2", "frame_acc_wk_rms_ms2")


def _errors_pct(run: dict, ref: dict) -> dict:
    out = {}
    for name, x in run["metrics"].items():
        y = ref["metrics"][name]
        if isinstance(x, float) and math.isfinite(x) and math.isfinite(y) and abs(y) > 1e-6:
            out[name] = 100.0 * (x - y) / abs(y)
    return out


def main(argv=None) -> int:
    from suspension.config.runspec import resolve
    from suspension.config.study.scenario import load_scenario_with
    from suspension.config.templates import load_suspension
    from suspension.multibody.accuracy import finer, metric_errors
    from suspension.multibody.simulate import simulate

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=float, nargs="+", default=[20.0, 45.0, 70.0])
    ap.add_argument("--scenarios", nargs="+", default=["leyni", "leyni_sharp", "quarter_vehicle"])
    args = ap.parse_args(argv)
    worst = {"tail": 0.0, "fine tail": 0.0}
    print(f"{'scenario':<16}{'km/h':>5} {'suspension':<10} {'tail':<9}{'steps':>6}{'peak %':>8}{'edge ms':>8}"
          f"{'DLC/RMS %':>10}  worst metric")
    for scenario in args.scenarios:
        for kmh in args.speeds:
            for name in ("reference", "eccentric"):
                spec = resolve(load_suspension(name), load_scenario_with(scenario, {"speed_kmh": kmh}, "--speeds"))
                solver = spec["solver"]
                ref = simulate({**spec, "solver": {**finer(solver, 8.0), "sample_hz": 8.0 * solver["sample_hz"]}})
                runs = {"tail": simulate(spec),
                        "fine tail": simulate({**spec, "solver": {**solver, "tail_step_s": solver["bump_step_s"]}})}
                for label, run in runs.items():
                    err, peaks = _errors_pct(run, ref), metric_errors(run, ref)
                    summed = max((abs(err[m]) for m in RUN_SUMMED if m in err), default=0.0)
                    worst[label] = max(worst[label], summed)
                    top = max(err, key=lambda m: abs(err[m]))
                    print(f"{scenario:<16}{kmh:>5.0f} {name:<10} {label:<9}{run['checks']['steps']:>6}"
                          f"{100 * peaks['worst_peak_rel']:>8.3f}{1000 * peaks['liftoff_edge_s']:>8.3f}"
                          f"{summed:>10.3f}  {top} {err[top]:+.3f} %", flush=True)
    print(f"worst DLC / RMS error against the run 8x finer: {worst['tail']:.3f} % with the tail step, "
          f"{worst['fine tail']:.3f} % with the tail at the obstacle step")
    return 0


if __name__ == "__main__":
    sys.exit(main())
