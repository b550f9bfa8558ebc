"""suspension: parametric kinetostatic and multibody studies of motorcycle rear suspensions.

The Python facade. Every name is imported when first used (module
``__getattr__``), so ``import suspension`` loads neither pandas nor Exudyn::

    import suspension as s
    run = s.simulate("eccentric", scenario="leyni", overrides={"scenario.speed_kmh": 60})
    run.metrics["wheel_acc_max_ms2"]
    r = s.run_study("leyni")                      # -> Results: .runs .curves .timeseries .manifest
    s.load_results("studies/leyni.yaml")          # the runs table, as s.load_results("leyni")

The implementation lives in :mod:`suspension.api`; each CLI command wraps one
of these functions.
"""
from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

#: Public name -> module that defines it (imported on first use).
_EXPORTS = {
    "simulate": "suspension.api.simulation", "Run": "suspension.api.runs",
    "animate": "suspension.api.simulation",
    "Runs": "suspension.api.runs",
    "load_template": "suspension.api.kinematics", "describe": "suspension.api.kinematics",
    "curves": "suspension.api.kinematics", "check": "suspension.api.kinematics",
    "fit": "suspension.api.kinematics", "Check": "suspension.api.kinematics",
    "run_study": "suspension.api.studies", "validate": "suspension.api.studies",
    "list_studies": "suspension.api.studies", "gc": "suspension.api.studies",
    "rerun": "suspension.api.studies", "report": "suspension.api.studies", "compare": "suspension.api.studies",
    "run_nightly": "suspension.api.nightly_gate", "accept_baselines": "suspension.api.nightly_gate",
    "Validation": "suspension.api.studies", "Night": "suspension.api.nightly_gate",
    "export_trial": "suspension.api.optimisation",
    "open_results": "suspension.study.store.results", "Results": "suspension.study.store.results",
    "load_results": "suspension.study.store.reading",
    "SuspensionError": "suspension.core.errors", "UsageError": "suspension.core.errors",
    "ConfigError": "suspension.core.errors", "InfeasibleError": "suspension.core.errors",
    "RunsFailedWarning": "suspension.core.errors",
    "SolverFailure": "suspension.multibody.integrate",
}

__all__ = sorted(_EXPORTS) + ["__version__"]

if TYPE_CHECKING:  # what type checkers and IDEs see; at run time __getattr__ imports lazily
    from suspension.api.kinematics import Check, check, curves, describe, fit, load_template
    from suspension.api.optimisation import export_trial
    from suspension.api.runs import Run, Runs
    from suspension.api.simulation import animate, simulate
    from suspension.api.nightly_gate import Night, accept_baselines, run_nightly
    from suspension.api.studies import Validation, compare, gc, list_studies, report, rerun, run_study, validate
    from suspension.study.store.results import Results, open_results
    from suspension.core.errors import ConfigError, InfeasibleError, RunsFailedWarning, SuspensionError, UsageError
    from suspension.study.store.reading import load_results
    from suspension.multibody.integrate import SolverFailure


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'suspension' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value  # later lookups skip __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
