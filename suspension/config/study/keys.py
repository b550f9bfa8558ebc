"""The keys a study file may have, and the schemas of its flat sections (outputs, execution, solver).

What :mod:`.parse` checks a study against, in one place that the reference
pages (``docs/hooks/ref_keys.py``) and the command line's bounds read too.
"""
from __future__ import annotations

from suspension.core.fields import Field

TOP_KEYS = ("description", "suspensions", "scenario", "solver", "design", "outputs", "execution", "tags",
            "nightly", "responses", "optimize", "analysis", "uncertainty")
#: Sensitivity-design options (study/design/salib.py) and replicates (study/design/replicates.py) included.
DESIGN_KEYS = ("method", "seed", "samples", "factors", "rows", "calc_second_order", "trajectories", "levels",
               "replicates")
RESERVED = ("scenario", "solver")

#: Most workers a study may ask for (local executors also cap at the CPUs).
MAX_WORKERS = 1024
OUTPUTS_SCHEMA = {"timeseries": Field(bool, required=False, default=False, doc="store the signals of every run"),
                  "spectra": Field(bool, required=False, default=False,
                                   doc="store the frame and wheel acceleration PSDs of every run"),
                  "multibody": Field(bool, required=False, default=True,
                                     doc="false: kinetostatic responses only, no Exudyn run (study.kinetostatic_run)")}
EXECUTION_SCHEMA = {
    "workers": Field(int, low=1, high=MAX_WORKERS, required=False,
                     doc="worker processes (default and cap: the number of CPUs, see --oversubscribe)"),
    "max_runs": Field(int, low=1, high=10**9, required=False,
                      doc="refuse a design with more rows than this (default 1 000 000)"),
    "timeout_s": Field(float, "s", low=0.0, low_open=True, required=False, doc="wall-time limit of one run"),
    "executor": Field(str, choices=("serial", "process", "dask"), required=False, doc="default executor"),
}


def solver_schema() -> dict[str, Field]:
    """Solver keys without their ``solver.`` prefix (from :data:`.solver.SOLVER_SCHEMA`)."""
    from suspension.config.solver import SOLVER_SCHEMA

    return {solver_key(k): f for k, f in SOLVER_SCHEMA.items()}


def solver_key(key: str) -> str:
    """A solver key without its ``solver.`` prefix."""
    return key[len("solver."):] if key.startswith("solver.") else key
