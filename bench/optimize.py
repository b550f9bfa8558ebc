"""Benchmark of the optimiser's own cost per trial (issue 14): everything but evaluating the design.

The real optimisation loop (``suspension.study.optimize.loop`` through
``runner.run``, serial executor, a fresh results folder) on the shipped
eccentric_optimum's 8 variables and constraints, with the two evaluations
replaced by analytic stand-ins: the pre-pass (kinetostatics, structural
check, wheel columns: ~0.1-0.4 s on a worker) and the multibody run (~0.3 s).
What is timed is all the rest: Optuna's ask, suggest and tell, planning each
trial (run spec, run_id), the records committed to the run index, the
constraint verdicts, the running front, the history file per batch, the
final front and the tables. CPU time of this process (``time.process_time``:
the machine is shared, wall time would time the neighbours), per trial, the
median of ``--repeat`` runs. Goal: <= 5 ms for nsga2 and random at 3000
trials; TPE is reported (its cost grows with the history) at fewer trials.

    python bench/optimize.py [--trials 3000] [--tpe-trials 300] [--repeat 3]
"""
from __future__ import annotations

import argparse
import io
import math
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

GOAL_MS = 5.0
#: The stand-in simulate, importable by the serial executor (this file, as module ``optimize``).
TARGET = "optimize:stand_in"
#: Where eccentric_optimum's variables are, to put the stand-ins' numbers on them.
_BOX: dict = {}


def _x(params: dict) -> list[float]:
    return [min(max((params[k.partition(".")[2]] - lo) / (hi - lo), 0.0), 1.0) for k, (lo, hi) in _BOX.items()]


def stand_in(spec: dict) -> dict:
    """Multibody stand-in: ZDT1 on the normalised variables, tire load and shock travel inside their bounds."""
    x = _x(spec["params"])
    g = 1.0 + 9.0 * sum(x[1:]) / (len(x) - 1)
    return {"metrics": {"wheel_acc_max_ms2": 100.0 + 50.0 * x[0], "wheel_height_above_r0_max_mm": 30.0 + 10.0 * g * (
        1.0 - math.sqrt(x[0] / g)), "tire_load_min_N": 300.0 - 50.0 * x[1], "shock_travel_max_mm": 40.0},
        "signals": {}, "static": {}}


def prepass_stand_in(spec: dict) -> dict:
    """Pre-pass stand-in: a fixed curve, a wheel-load error that rejects about a fifth of the box."""
    x = _x(spec["params"])
    wt = [2.0 * i for i in range(86)]
    curve = {"wt_mm": wt, "lever_ratio": [2.0] * 86, "wheel_load_N": [1000.0 + 10 * w for w in wt],
             "wheel_rate_N_per_mm": [10.0] * 86}
    return {"metrics": {"kin_max_error_pct": 3.0 + 4.0 * max(x[2] - 0.6, 0.0) * 2.5, "safety_factor_worst": 4.0,
                        "sag_travel_pct": 45.0}, "signals": curve, "static": {}}


def per_trial_ms(sampler_name: str, trials: int) -> tuple[float, float]:
    """(CPU ms per trial of everything but the stand-ins, of it in Optuna's ask/suggest/tell)."""
    import suspension.study.optimize.sampler as optuna_side
    from suspension.api.studies import execute
    from suspension.study.optimize import screen as prepass
    from suspension.core.folders import shipped

    with tempfile.TemporaryDirectory() as tmp:
        text = shipped("studies", "eccentric_optimum.yaml").read_text()
        # Whatever count the shipped study has (6000 since its hypervolume needed them): the goal is per trial
        # at ``trials``, and the optimiser's cost grows with the history.
        text, count = re.subn(r"(?m)^  trials: \d+$", f"  trials: {trials}", text)
        assert count == 1, "eccentric_optimum.yaml has no 'trials:' line under optimize"
        text = text.replace("sampler: nsga2", f"sampler: {sampler_name}")
        # In this process: under a timeout the serial executor runs each task in a child process.
        text = text.replace("execution: {timeout_s: 120}", "")
        if sampler_name != "nsga2":
            text = text.replace("  population: 50\n", "")
        path = Path(tmp) / "bench_opt.yaml"
        path.write_text(text)
        spent = {"optuna": 0.0}
        originals = {n: getattr(optuna_side, n) for n in ("ask", "tell", "tell_failed")}

        def timed(fn):
            def wrapper(*a, **k):
                t = time.process_time()
                try:
                    return fn(*a, **k)
                finally:
                    spent["optuna"] += time.process_time() - t
            return wrapper

        real_task = prepass.task
        try:
            for name, fn in originals.items():
                setattr(optuna_side, name, timed(fn))
            prepass.task = prepass_stand_in
            t0 = time.process_time()
            execute(str(path), results_dir=Path(tmp) / "res", executor="serial", _simulate=TARGET,
                       stream=io.StringIO())
            total = time.process_time() - t0
        finally:
            prepass.task = real_task
            for name, fn in originals.items():
                setattr(optuna_side, name, fn)
    return total / trials * 1e3, spent["optuna"] / trials * 1e3


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--trials", type=int, default=3000)
    parser.add_argument("--tpe-trials", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--samplers", default="nsga2,random,tpe", help="comma-separated subset")
    args, _ = parser.parse_known_args()
    # Imported before timing: a process's imports are not a cost per trial.
    import optuna  # noqa: F401
    import pyarrow.parquet  # noqa: F401

    from suspension.study.design import check as design_check
    from suspension.study.optimize import loop
    from suspension.study.design import optimize_schema as schema  # noqa: F401

    study, _ = design_check.load("eccentric_optimum")
    _BOX.update(schema.parse(study).variables)
    sys.modules.setdefault("optimize", sys.modules[__name__])  # the stand-in's target, run as a script too
    for name, n, gated in (("nsga2", args.trials, True), ("random", args.trials, True),
                           ("tpe", args.tpe_trials, False)):
        if name not in args.samplers.split(","):
            continue
        runs = [per_trial_ms(name, n) for _ in range(args.repeat if gated else 1)]
        ms = statistics.median(r[0] for r in runs)
        optuna_ms = statistics.median(r[1] for r in runs)
        verdict = (("PASS" if ms <= GOAL_MS else "FAIL") + f" (goal <= {GOAL_MS:g} ms)") if gated else "reported"
        print(f"  optimiser cost per trial, {name:6s} {n:5d} trials: {ms:6.2f} ms CPU "
              f"(Optuna ask/tell {optuna_ms:.2f} ms), median of {len(runs)}  {verdict}", flush=True)


if __name__ == "__main__":
    main()
