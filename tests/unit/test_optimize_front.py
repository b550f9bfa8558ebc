"""The running front (progress, history per batch) is Optuna's feasible front, and Δ % is one formula."""
from __future__ import annotations

import math

import numpy as np
import optuna

from suspension.study.design.constraints import delta_pct, violation
from suspension.study.optimize.front import Front
from suspension.study.design.optimize_schema import Constraint, Quantity


def test_running_front_equals_optunas_best_trials():
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    rng = np.random.default_rng(4)
    study = optuna.create_study(directions=["minimize", "maximize"])
    front = Front(["min", "max"])
    for n in range(300):
        t = study.ask()
        x = [float(v) for v in np.round(rng.random(2), 2)]  # rounded: ties and duplicates happen
        c = float(rng.random() - 0.3)
        t.set_constraint("c", c)
        study.tell(t, x)
        if c <= 0:
            front.add(n, x)
    assert front.numbers == sorted(t.number for t in study.best_trials)


def test_delta_pct_and_relative_violations():
    assert delta_pct(93.0, 100.0) == -7.0 and math.isnan(delta_pct(1.0, 0.0))
    le = Constraint(Quantity("kin_max_error_pct"), "<=", 4.0)
    ge = Constraint(Quantity("tire_load_min_N"), ">=", 270.0)
    assert violation(le, {"kin_max_error_pct": 5.0}, {}, {}) == 0.25
    assert violation(ge, {"tire_load_min_N": 297.0}, {}, {}) == -0.1
    assert violation(ge, {}, {}, {}) == 0.0, "an unknown quantity is not counted"
    rel = Constraint(Quantity("wheel_acc_max_ms2", delta=True), "<=", -5.0)
    assert math.isclose(violation(rel, {"wheel_acc_max_ms2": 93.0}, {"wheel_acc_max_ms2": 100.0}, {}), -0.4)
    stroke = Constraint(Quantity("shock_travel_max_mm"), "<=", "damper.stroke_mm")
    assert violation(stroke, {"shock_travel_max_mm": 78.0 * 1.5}, {}, {"damper.stroke_mm": 78.0}) == 0.5


def test_the_faster_nsga2_asks_what_optunas_stock_nsga2_asks():
    """Parents looked up once per generation, a fixed search space and our tell change no asked value."""
    from types import SimpleNamespace

    from suspension.study.optimize import sampler

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    opt = SimpleNamespace(sampler="nsga2", population=8, seed=5, objectives=[(None, "min"), (None, "max")],
                          variables={"m.b_mm": (0.0, 2.0), "m.a_mm": (-1.0, 1.0), "m.c_deg": (10.0, 20.0)})
    ours = sampler.create(opt)
    stock = optuna.create_study(directions=["minimize", "maximize"],
                                sampler=optuna.samplers.NSGAIISampler(population_size=8, seed=5))
    asked = {id(ours): [], id(stock): []}
    for _ in range(6):  # six generations: parents chosen five times
        for study in (ours, stock):
            batch = [sampler.ask(study, opt) for _ in range(8)]
            for k, (trial, values) in enumerate(batch):
                x = list(values.values())
                objectives = [x[1] ** 2 + x[2], -abs(x[0] - 1.0)]
                if study is ours:  # our tell (no copy of the told trial), failures and infinities too
                    if k == 3:
                        sampler.tell_failed(study, trial)
                    else:
                        sampler.tell(study, trial, objectives if k != 5 else [math.inf, -math.inf], [x[0] - 1.5])
                elif k == 3:
                    study.tell(trial, state=optuna.trial.TrialState.FAIL)
                else:
                    trial.set_constraint("c000", x[0] - 1.5)  # some infeasible: constrained domination too
                    study.tell(trial, objectives if k != 5 else [math.inf, -math.inf])
                asked[id(study)].append(x)
    assert asked[id(ours)] == asked[id(stock)]
    told = [[(t.state, t.values, t.constraints) for t in study.trials] for study in (ours, stock)]
    assert told[0] == told[1]
    assert type(ours.sampler).__name__ != type(stock.sampler).__name__


def test_history_written_batch_by_batch_is_the_json_of_the_whole_document():
    """Trials encoded once (write_history's ``encoded``) give the bytes of json.dumps of the document."""
    import json
    from types import SimpleNamespace

    from suspension.study.optimize import loop

    written = {}
    store = SimpleNamespace(dir=SimpleNamespace(write_bytes=lambda name, data: written.update({name: data})))
    opt = SimpleNamespace(member="m", sampler="nsga2", seed=1, batch=2, trials=5, variables={"a.x_mm": (0.0, 1.0)},
                          objectives=[], constraints=[])
    trials = [{"trial": i, "run_id": f"r{i}", "status": "ok", "feasible": bool(i % 2)} for i in range(5)]
    encoded: list = []
    for done in (0, 2, 5):  # no trials yet, a batch, the rest
        loop.write_history(store, opt, [{"run_id": "ref"}], trials[:done], [1], [3], encoded)
        doc = json.loads(written[loop.HISTORY])
        assert doc["trials"] == trials[:done] and doc["front"] == [1] and doc["reference_run_ids"] == ["ref"]
        assert written[loop.HISTORY] == json.dumps(doc).encode()
