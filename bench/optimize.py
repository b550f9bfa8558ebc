"""Benchmark of the optimiser's own cost per trial (issue 14): ask, plan, tell, bookkeeping.

Everything an optimisation does per trial except running it: Optuna's ask
(and the variables' suggest), planning the trial's row (run spec, run_id),
telling it with its objectives and constraint violations, and once per batch
the front and the history file. The "simulation" is an analytic stand-in on
the shipped eccentric_optimum's 8 variables, so only our and Optuna's
overhead is timed. Goal: <= 5 ms per trial for nsga2 and random at 3000
trials; TPE is reported (its cost grows with the history) at fewer trials.

    python bench/optimize.py [--trials 3000] [--tpe-trials 300]
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from suspension.study import design_check  # noqa: E402
from suspension.study.optimize import loop, sampler, schema  # noqa: E402
from suspension.study.optimize.front import Front  # noqa: E402
from suspension.study.store import Store  # noqa: E402

GOAL_MS = 5.0


def _stand_in(values: dict, opt) -> tuple[list[float], list[float]]:
    """Two smooth objectives and one constraint of the normalised variables (ZDT1-like)."""
    x = [(values[k] - lo) / (hi - lo) for k, (lo, hi) in opt.variables.items()]
    g = 1.0 + 9.0 * sum(x[1:]) / (len(x) - 1)
    objectives = [x[0], g * (1.0 - math.sqrt(x[0] / g))]
    return objectives, [x[0] - 0.8] + [-1.0] * (len(opt.constraints) - 1)


def per_trial_ms(study, sampler_name: str, trials: int) -> float:
    opt = replace(schema.parse(study), sampler=sampler_name, trials=trials)
    if sampler_name != "nsga2":
        opt = replace(opt, batch=schema.DEFAULT_BATCH)
    design = replace(study, members={opt.member: study.members[opt.member]})
    with tempfile.TemporaryDirectory() as tmp:
        store = Store(Path(tmp) / "bench")
        store.root.mkdir(parents=True)
        optuna_study = sampler.create(opt)
        running = Front([d for _, d in opt.objectives])
        trials_log: list[dict] = []
        t0 = time.perf_counter()
        done = 0
        while done < trials:
            asked = [sampler.ask(optuna_study, opt) for _ in range(min(opt.batch, trials - done))]
            for k, (trial, values) in enumerate(asked):
                row = loop.trial_row(design, values, done + k, None)
                objectives, violations = _stand_in(values, opt)
                sampler.tell(optuna_study, trial, objectives, violations)
                if all(v <= 0 for v in violations):
                    running.add(row["trial"], objectives)
                trials_log.append({"trial": row["trial"], "run_id": row["run_id"], "status": "ok",
                                   "feasible": all(v <= 0 for v in violations)})
            done += len(asked)
            loop.write_history(store, opt, [], trials_log, running.numbers, [])
        sampler.front_numbers(optuna_study)  # the final front, once, as the loop does
        return (time.perf_counter() - t0) / trials * 1e3


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--trials", type=int, default=3000)
    parser.add_argument("--tpe-trials", type=int, default=300)
    args, _ = parser.parse_known_args()
    study, _ = design_check.load("eccentric_optimum")
    for name, n, gated in (("nsga2", args.trials, True), ("random", args.trials, True),
                           ("tpe", args.tpe_trials, False)):
        ms = per_trial_ms(study, name, n)
        verdict = (("PASS" if ms <= GOAL_MS else "FAIL") + f" (goal <= {GOAL_MS:g} ms)") if gated else "reported"
        print(f"  optimiser cost per trial, {name:6s} {n:5d} trials: {ms:6.2f} ms  {verdict}")


if __name__ == "__main__":
    main()
