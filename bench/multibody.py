"""Benchmark of the multibody bench (issue 4 item 9, issue 10 item 2).

For each suspension: median CPU time (and wall time) of one ``leyni`` run at the
default solver settings, its metric errors against the accuracy reference (obstacle
step 1e-4 s, output at 10 kHz: peak load, acceleration, height and rise), the same
for ``leyni_sharp`` with each lift-off edge (``leyni`` keeps tire contact, so only
the sharp bench can check lift-off), the step error of the run-summed metrics
(acceleration RMS, DLC) against a run 8x finer everywhere, and, with ``--against DIR`` (a source tree of
another commit, e.g. ``git archive PARENT | tar -x -C DIR``), the CPU-time ratio to
that tree measured in the same invocation: child processes alternate between the
two trees so both see the same machine load. The goals are judged on CPU time, the
process's own: on a shared machine wall time measures the other jobs too.

    python bench/multibody.py [--repeat N] [--against DIR] [SUSPENSION ...]
    SUSPENSION_BENCH_AGAINST=DIR python bench/run.py multibody
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

GOAL_S, GOAL_PEAK, GOAL_LIFTOFF_S, GOAL_RATIO = 0.1, 0.003, 2e-4, 1.15
#: Metrics summed over the whole run, whose step error the "rms %" column shows (no goal: reported).
SUMMED_METRICS = ("wheel_acc_rms_ms2", "tire_load_dlc")
ROUNDS = 3

# Child: time `repeat` default leyni runs of each suspension with the code of one tree.
_CHILD = r"""
import json, sys, time
tree, names, repeat = sys.argv[1], sys.argv[2].split(","), int(sys.argv[3])
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]  # not the installed tree
sys.path.insert(0, tree)
from suspension.config.scenarios import load_scenario
from suspension.config.templates import load_suspension
from suspension.multibody.simulate import simulate
try:
    from suspension.config.runspec import resolve
except ImportError:  # a tree from before the move of runspec into config
    from suspension.runspec import resolve
import suspension
assert suspension.__file__.startswith(tree), suspension.__file__
try:  # a tree from before the compiled tire law has none
    from suspension.tire.law import compiled_tire
except ImportError:
    compiled_tire = None
out = {"compiled_tire": compiled_tire is not None}
for name in names:
    spec = resolve(load_suspension(name), load_scenario("leyni"))
    simulate(spec)  # warm-up: imports, road table cache
    walls, cpus = [], []
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        simulate(spec)
        walls.append(time.perf_counter() - w0)
        cpus.append(time.process_time() - c0)
    out[name] = {"wall": walls, "cpu": cpus}
print(json.dumps(out))
"""


def _time_tree(tree: Path, names, repeat: int) -> dict:
    r = subprocess.run([sys.executable, "-c", _CHILD, str(tree.resolve()), ",".join(names), str(repeat)],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def timings(names, repeat: int, against: Path | None) -> dict:
    """{tree: {name: {"wall": [...], "cpu": [...]}}} over ROUNDS alternating rounds."""
    trees = {"this": ROOT, **({"against": against} if against else {})}
    acc: dict = {k: {n: {"wall": [], "cpu": []} for n in names} for k in trees}
    for _ in range(ROUNDS):
        for key, tree in trees.items():
            timed = _time_tree(tree, names, repeat)
            acc[key]["compiled_tire"] = timed.pop("compiled_tire")
            for n, t in timed.items():
                acc[key][n]["wall"] += t["wall"]
                acc[key][n]["cpu"] += t["cpu"]
    return acc


def accuracy(name: str, scenario: str = "leyni") -> dict:
    from suspension.config.scenarios import load_scenario
    from suspension.config.templates import load_suspension
    from suspension.multibody.accuracy import finer, metric_errors, reference_solver
    from suspension.multibody.simulate import simulate
    from suspension.config.runspec import resolve

    spec = resolve(load_suspension(name), load_scenario(scenario))
    result = simulate(spec)
    ref = simulate({**spec, "solver": reference_solver(spec["solver"])})
    # Run-summed metrics see every step, not only the obstacles': against a run 8x finer everywhere.
    fine = simulate({**spec, "solver": {**finer(spec["solver"], 8.0), "sample_hz": 8.0 * spec["solver"]["sample_hz"]}})
    summed_rel = max(abs(result["metrics"][m] / fine["metrics"][m] - 1.0) for m in SUMMED_METRICS)
    return {**metric_errors(result, ref), "steps": result["checks"]["steps"], "summed_rel": summed_rel,
            "wheel_rise_max_mm": result["metrics"]["wheel_rise_max_mm"],
            "wheel_acc_max_ms2": result["metrics"]["wheel_acc_max_ms2"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("suspensions", nargs="*", default=["reference", "eccentric"])
    ap.add_argument("--repeat", type=int, default=5, help="runs per round (3 rounds)")
    ap.add_argument("--against", type=Path, default=os.environ.get("SUSPENSION_BENCH_AGAINST") or None,
                    help="source tree of another commit to compare the time with "
                         "(default $SUSPENSION_BENCH_AGAINST, which `bench/run.py multibody` passes through)")
    args = ap.parse_args(argv)
    t = timings(args.suspensions, args.repeat, args.against)
    print(f"leyni run, default solver, median of {ROUNDS} x {args.repeat} (ratio: CPU time against --against); "
          f"errors: metrics vs obstacle step 1e-4 s at 10 kHz, on leyni and on leyni_sharp (lift-off edges)")
    laws = {key: "compiled" if tree_t["compiled_tire"] else "Python" for key, tree_t in t.items()}
    print("tire law: " + ", ".join(f"{key} tree {law}" for key, law in laws.items())
          + ("  (this tree's extension is missing: `make install` builds it)" if laws["this"] == "Python" else ""))
    print(f"{'suspension':<12}{'cpu s':>8}{'wall s':>8}{'ratio':>7}{'steps':>7}{'Fz %':>7}{'acc %':>7}"
          f"{'y %':>7}{'rise %':>7}{'sharp %':>8}{'liftoff ms':>11}{'rms %':>7}  {'rise mm':>8}{'acc max':>9}  goal")
    ok = True
    for name in args.suspensions:
        wall = statistics.median(t["this"][name]["wall"])
        cpu = statistics.median(t["this"][name]["cpu"])
        ratio = cpu / statistics.median(t["against"][name]["cpu"]) if args.against else float("nan")
        e, sharp = accuracy(name), accuracy(name, "leyni_sharp")
        # leyni_sharp must lift off (leyni_sharp's 50 mm ramps throw the wheel), or its edges check nothing
        good = (cpu <= GOAL_S and e["worst_peak_rel"] <= GOAL_PEAK and sharp["worst_peak_rel"] <= GOAL_PEAK
                and sharp["liftoff_count"] > 0 and sharp["liftoff_edge_s"] <= GOAL_LIFTOFF_S
                and not ratio > GOAL_RATIO)
        ok &= good
        print(f"{name:<12}{cpu:>8.3f}{wall:>8.3f}{ratio:>7.2f}{e['steps']:>7d}{100 * e['tire_load_max_N_rel']:>7.3f}"
              f"{100 * e['wheel_acc_max_ms2_rel']:>7.3f}{100 * e['wheel_height_max_mm_rel']:>7.3f}"
              f"{100 * e['wheel_rise_max_mm_rel']:>7.3f}{100 * sharp['worst_peak_rel']:>8.3f}"
              f"{1000 * sharp['liftoff_edge_s']:>11.4f}{100 * max(e['summed_rel'], sharp['summed_rel']):>7.3f}  "
              f"{e['wheel_rise_max_mm']:>8.2f}{e['wheel_acc_max_ms2']:>9.1f}  {'met' if good else 'MISSED'}")
    print(f"goal: <= {GOAL_S} s CPU a run, <= {GOAL_RATIO} x the --against tree, peaks within {100 * GOAL_PEAK:g} % "
          f"(leyni and leyni_sharp), leyni_sharp's lift-off edges within {1000 * GOAL_LIFTOFF_S:g} ms; "
          f"rms %: worst of {', '.join(SUMMED_METRICS)} on both benches against a run 8x finer everywhere "
          f"(reported, no goal)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
