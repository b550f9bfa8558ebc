"""Benchmark of the multibody bench (issue 4, item 9).

For each suspension: median wall time (and CPU time) of one ``leyni`` run at the
default solver settings over several repetitions, and its worst per-bump peak
errors against the same run with every time step 10x finer, side by side with
the goals (<= 0.25 s, <= 1 % on force/acceleration peaks, <= 0.2 mm on
displacements).

    python bench/multibody.py [--repeat N] [SUSPENSION ...]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from suspension.config.scenarios import load_scenario  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.multibody.accuracy import finer, peak_errors  # noqa: E402
from suspension.multibody.integrate import event_windows_s  # noqa: E402
from suspension.multibody.simulate import simulate  # noqa: E402
from suspension.config.runspec import resolve  # noqa: E402

GOAL_S, GOAL_REL, GOAL_MM = 0.25, 0.01, 0.2
#: Peaks are compared over each bump and everything up to the next one.
COMPARE_TAIL_S = 0.3


def measure(name: str, repeat: int = 7) -> dict:
    scenario = load_scenario("leyni")
    spec = resolve(load_suspension(name), scenario)
    simulate(spec)  # warm-up: imports, road table cache
    walls, cpus = [], []
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        result = simulate(spec)
        walls.append(time.perf_counter() - w0)
        cpus.append(time.process_time() - c0)
    ref = simulate({**spec, "solver": finer(spec["solver"])})
    windows = event_windows_s(spec["scenario"], spec["tire"], {**spec["solver"], "event_tail_s": COMPARE_TAIL_S},
                              spec["scenario"]["duration_s"])
    err = peak_errors(result, ref, windows)
    return {"suspension": name, "wall_s": statistics.median(walls), "cpu_s": statistics.median(cpus),
            "steps": result["checks"]["steps"], **err,
            "wheel_rise_max_mm": result["metrics"]["wheel_rise_max_mm"],
            "wheel_acc_max_ms2": result["metrics"]["wheel_acc_max_ms2"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("suspensions", nargs="*", default=["reference", "eccentric"])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args(argv)
    rows = [measure(n, args.repeat) for n in args.suspensions]
    print(f"leyni run, default solver, median of {args.repeat}; errors: worst per-bump peak vs 10x finer step")
    print(f"{'suspension':<12}{'wall s':>8}{'cpu s':>8}{'steps':>7}{'Fz %':>8}{'acc %':>8}{'Fx %':>8}"
          f"{'y mm':>8}{'shock mm':>9}  {'rise mm':>8}{'acc max':>9}  goal")
    ok = True
    for r in rows:
        good = (r["wall_s"] <= GOAL_S and r["worst_force_acc_rel"] <= GOAL_REL and r["worst_disp_mm"] <= GOAL_MM)
        ok &= good
        print(f"{r['suspension']:<12}{r['wall_s']:>8.3f}{r['cpu_s']:>8.3f}{r['steps']:>7d}"
              f"{100 * r['tire_fz_N_rel']:>8.3f}{100 * r['wheel_ay_ms2_rel']:>8.3f}{100 * r['tire_fx_N_rel']:>8.3f}"
              f"{r['wheel_y_mm_mm']:>8.3f}{r['shock_length_mm_mm']:>9.3f}  {r['wheel_rise_max_mm']:>8.2f}"
              f"{r['wheel_acc_max_ms2']:>9.1f}  {'met' if good else 'MISSED'}")
    print(f"goal: <= {GOAL_S} s, <= {100 * GOAL_REL:g} % on Fz and acceleration peaks, <= {GOAL_MM} mm on displacements")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
