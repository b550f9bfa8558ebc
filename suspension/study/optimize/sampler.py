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
from typing import TYPE_CHECKING, Any, Callable, Literal, Mapping, Sequence

if TYPE_CHECKING:
    import optuna

    from suspension.study.design.optimize_schema import Optimization


def create(opt: Optimization) -> optuna.Study:
    """An in-memory Optuna study for the :class:`.schema.Optimization` ``opt``."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        if opt.sampler == "nsga2":
            space = {name: optuna.distributions.FloatDistribution(low, high)
                     for name, (low, high) in sorted(opt.variables.items())}
            sampler: optuna.samplers.BaseSampler = _nsga2_class()(space, population_size=opt.population, seed=opt.seed)
        elif opt.sampler == "tpe":
            sampler = optuna.samplers.TPESampler(seed=opt.seed)
        else:
            sampler = optuna.samplers.RandomSampler(seed=opt.seed)
    directions: list[Literal["minimize", "maximize"]] = [
        "minimize" if d == "min" else "maximize" for _, d in opt.objectives]
    return optuna.create_study(directions=directions, sampler=sampler)


def _nsga2_class() -> Callable[..., optuna.samplers.NSGAIISampler]:
    """NSGA-II with two lookups of Optuna's done once instead of on every ask (same trials, same children).

    - ``get_parent_population`` scans every trial of the study for the cached
      parent ids on each call, so its cost grows with the study and becomes
      the largest part of Optuna's at a few thousand trials. A generation's population never changes once
      chosen (its ids are kept in the study too), so the list is kept here.
    - ``infer_relative_search_space`` recomputes and deep-copies the
      intersection of every trial's distributions on every ask. Every trial of
      ours suggests the same floats, so it is the variables' distributions,
      sorted by name as Optuna's intersection is.

    A test asks both this and the stock sampler for several generations and
    compares every value.
    """
    import optuna

    class CachedParentsNSGAII(optuna.samplers.NSGAIISampler):
        def __init__(self, space: Mapping[str, Any], **kwargs: Any) -> None:
            super().__init__(**kwargs)
            self._space = dict(space)
            self._parents: dict = {}

        def infer_relative_search_space(self, study: optuna.Study, trial: Any) -> dict[str, Any]:
            return dict(self._space)

        def get_parent_population(self, study: optuna.Study, generation: int) -> list[Any]:
            key = (id(study), generation)
            if key in self._parents:
                return self._parents[key]
            self._parents = {k: v for k, v in self._parents.items() if k[1] >= generation - 1}
            population = super().get_parent_population(study, generation)
            # Optuna's first call returns the selection's order, every later one the stored ids
            # found by a scan of the study's trials, i.e. in trial order: so do we.
            self._parents[key] = sorted(population, key=lambda t: t.number)
            return population

    return CachedParentsNSGAII


def ask(study: optuna.Study, opt: Optimization) -> tuple[optuna.Trial, dict[str, float]]:
    """One trial and its variable values (study keys, floats), in ``opt.variables`` order."""
    trial = study.ask()
    values = {name: trial.suggest_float(name, low, high) for name, (low, high) in opt.variables.items()}
    return trial, values


def tell(study: optuna.Study, trial: optuna.Trial, objectives: Sequence[float], constraints: Sequence[float]) -> None:
    """Tell a finished trial as COMPLETE: its objective values (inf for unknown, see loop) and violations."""
    for i, c in enumerate(constraints):
        trial.set_constraint(f"c{i:03d}", float(c))  # zero-padded: Optuna orders them by key
    _tell(study, trial, [float(v) for v in objectives], None)


def tell_failed(study: optuna.Study, trial: optuna.Trial) -> None:
    """Tell a trial whose run failed or timed out (NSGA-II and TPE leave such trials out)."""
    import optuna

    _tell(study, trial, None, optuna.trial.TrialState.FAIL)


def _tell(study: optuna.Study, trial: optuna.Trial, values: list[float] | None,
          state: optuna.trial.TrialState | None) -> None:
    """``study.tell(trial, values, state)`` without the deep copy of the told trial it returns.

    The one place that calls into Optuna's private API. ``Study.tell`` is
    Optuna's ``_tell_with_warning`` (sampler's after_trial, state and values
    stored) followed by ``copy.deepcopy`` of the finished FrozenTrial for the
    caller, which we never read; that copy was the largest single item of our
    tell. No public call tells without it, so the private function is used
    while it exists, else the public one. tests/unit/test_optuna_tell.py fails
    when the installed Optuna lacks it or changed its parameters (so a new
    Optuna is noticed, not silently slower), and checks that both tells leave
    the same study behind.
    """
    private = private_tell()
    if private is None:  # a later Optuna moved it: the public call, with its copy
        study.tell(trial, values, state=state)
        return
    private(study=study, trial=trial, value_or_values=values, state=state, skip_if_finished=False)


def private_tell() -> Any:
    """Optuna's ``_tell_with_warning`` when the installed Optuna has it, else None."""
    try:
        from optuna.study._tell import _tell_with_warning
    except ImportError:
        return None
    return _tell_with_warning
