"""The optimiser: an Optuna study driven by ask and tell (the only importer of optuna).

Optuna decides where to look (NSGA-II, TPE or random, seeded); we decide how
trials run (our executors) and where results live (our store). The study is
in memory and rebuilt on every invocation by asking again with the same seed
and telling the stored results (see :mod:`.loop`), so no Optuna database
exists beside ``runs.parquet``.

Constraint values are set on the trial with ``Trial.set_constraint`` before
``tell`` (Optuna 5; ``constraints_func`` is deprecated there), which is how
Optuna's constrained domination (NSGA-II), feasibility split (TPE) and
feasible Pareto front (``best_trials``) see them.
"""
from __future__ import annotations

import warnings

def create(opt):
    """An in-memory Optuna study for the :class:`.schema.Optimization` ``opt``."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        if opt.sampler == "nsga2":
            sampler = optuna.samplers.NSGAIISampler(population_size=opt.population, seed=opt.seed)
        elif opt.sampler == "tpe":
            sampler = optuna.samplers.TPESampler(seed=opt.seed)
        else:
            sampler = optuna.samplers.RandomSampler(seed=opt.seed)
    directions = ["minimize" if d == "min" else "maximize" for _, d in opt.objectives]
    return optuna.create_study(directions=directions, sampler=sampler)


def ask(study, opt) -> tuple:
    """One trial and its variable values (study keys, floats), in ``opt.variables`` order."""
    trial = study.ask()
    values = {name: trial.suggest_float(name, low, high) for name, (low, high) in opt.variables.items()}
    return trial, values


def tell(study, trial, objectives: list[float], constraints: list[float]) -> None:
    """Tell a finished trial as COMPLETE: its objective values (inf for unknown, see loop) and violations."""
    for i, c in enumerate(constraints):
        trial.set_constraint(f"c{i:03d}", float(c))  # zero-padded: Optuna orders them by key
    study.tell(trial, [float(v) for v in objectives])


def tell_failed(study, trial) -> None:
    """Tell a trial whose run failed or timed out (NSGA-II and TPE leave such trials out)."""
    import optuna

    study.tell(trial, state=optuna.trial.TrialState.FAIL)


def front_numbers(study) -> list[int]:
    """Trial numbers of the feasible Pareto front (Optuna's ``best_trials``)."""
    if not study.get_trials(deepcopy=False):  # ``study.trials`` deep-copies every trial: seconds at 3000
        return []
    if len(study.directions) == 1:
        try:
            return [study.best_trial.number]
        except ValueError:  # no feasible trial yet
            return []
    return sorted(t.number for t in study.best_trials)
