"""The facade's optimisation functions: a stored trial as a template (``suspension export``)."""
from __future__ import annotations

from pathlib import Path


def export_trial(study: str | Path, trial: int, out: str | Path, results: str | Path | None = None) -> str:
    """Write trial ``trial`` of an optimisation study as a suspension template; return its run_id.

    The file ``extends:`` the study member's template with the study's ``set:``
    overrides and the trial's values at full precision, so ``simulate``,
    ``curves`` and ``check`` take it, and simulated in the study's scenario it
    has the trial's run_id (a run_id does not hash the suspension's name).

    Parameters
    ----------
    study : str or path
        An optimisation study (``optimize:`` block), by name or file.
    trial : int
        The trial number (the ``trial`` column of ``runs.parquet``).
    out : str or path
        Template file to write (YAML; not a symlink).
    results : str or path, optional
        Results folder (default ``$SUSPENSION_RESULTS``, else ``./results``).

    Returns
    -------
    str
        The trial's run_id.

    >>> import suspension as s
    >>> s.export_trial("leyni", 0, "trial.yaml")
    Traceback (most recent call last):
    ...
    suspension.core.errors.UsageError: leyni: not an optimisation study (it has no optimize: block)
    """
    from suspension.core.errors import UsageError
    from suspension.core.folders import user_folder
    from suspension.core.safe_io import check_name
    from suspension.study.design import check as design_check
    from suspension.study.optimize.export import export
    from suspension.study.store.store import Store

    spec, _ = design_check.load(str(study))
    if spec.optimize is None:
        raise UsageError(f"{spec.name}: not an optimisation study (it has no optimize: block)")
    store = Store(user_folder("results", results) / check_name(spec.name))
    return export(spec, store, int(trial), out)
