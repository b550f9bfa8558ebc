"""Our tell uses Optuna's private ``_tell_with_warning``: the installed Optuna must have it, and it must
leave the study as Optuna's public ``Study.tell`` does."""
from __future__ import annotations

import inspect
import math

import optuna

from suspension.study.optimize import sampler


def test_the_installed_optuna_has_the_private_tell_with_the_parameters_we_pass():
    private = sampler.private_tell()
    assert private is not None, (f"optuna {optuna.__version__} has no optuna.study._tell._tell_with_warning: "
                                 "sampler._tell falls back to the public, slower Study.tell; adapt or drop it")
    params = inspect.signature(private).parameters
    assert {"study", "trial", "value_or_values", "state", "skip_if_finished"} <= set(params), params


def test_our_tell_leaves_the_study_the_public_tell_leaves():
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    studies = [optuna.create_study(directions=["minimize", "maximize"],
                                   sampler=optuna.samplers.RandomSampler(seed=3)) for _ in range(2)]
    for k in range(12):
        for ours, study in zip((True, False), studies):
            trial = study.ask()
            x = trial.suggest_float("x", -1.0, 1.0)
            if k == 4:  # a failed run
                if ours:
                    sampler.tell_failed(study, trial)
                else:
                    study.tell(trial, state=optuna.trial.TrialState.FAIL)
            else:
                values = [x * x, math.inf if k == 7 else -x]
                if ours:
                    sampler.tell(study, trial, values, [x - 0.5])
                else:
                    trial.set_constraint("c000", x - 0.5)
                    study.tell(trial, values)
    told = [[(t.state, t.values, t.params, t.constraints, t.system_attrs) for t in s.trials] for s in studies]
    assert told[0] == told[1]
    assert [t.number for t in studies[0].best_trials] == [t.number for t in studies[1].best_trials]
