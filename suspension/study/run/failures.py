"""Which rows make a study fail, and the lines that say so.

One contract for the CLI, make, Python and the nightly: a study whose runs
``failed`` or hit their ``timeout`` did not answer, whether those rows were
run now or are cached from before; ``infeasible`` (a geometry that cannot
assemble) and ``rejected`` (outside an optimisation's limits) are answers.
``suspension run`` prints :func:`failure_lines` and exits 1, ``run_study``
warns with them (:class:`suspension.core.errors.RunsFailedWarning`), and the
nightly counts them as a regression.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

#: The statuses that make a study fail: its runs could not give an answer. ``infeasible``
#: (a geometry that cannot assemble) and ``rejected`` (outside the optimiser's limits) are answers.
FAILED_STATUSES = ("failed", "timeout")


def failure_lines(runs: "pd.DataFrame | None", study: str, results: str | Path | None = None) -> list[str]:
    r"""One line per failed status (runs, the first error), then the command that retries them; [] if none.

    Counts distinct runs (rows that share a run_id are one run). What ``suspension
    run`` prints before exiting 1, and the text of :class:`RunsFailedWarning`.

    >>> import pandas as pd
    >>> runs = pd.DataFrame({"run_id": ["a", "b", "b"], "status": ["ok", "timeout", "timeout"],
    ...                      "error": ["", "timeout after 0.001 s", "timeout after 0.001 s"]})
    >>> print("\n".join(failure_lines(runs, "leyni")))
    leyni: 1 run timeout (first: timeout after 0.001 s)
    run them again: suspension run leyni --retry failed,timeout
    """
    import shlex

    if runs is None or "status" not in runs:
        return []
    bad = runs[runs["status"].isin(FAILED_STATUSES)].drop_duplicates("run_id")
    if bad.empty:
        return []
    name = Path(study).stem if study.endswith((".yaml", ".yml")) else study
    lines = []
    for status in FAILED_STATUSES:
        rows = bad[bad["status"] == status]
        if len(rows):
            first = str(rows["error"].iloc[0]) if "error" in rows else ""
            first = first.splitlines()[0][:200] if first.strip() else "no error recorded"
            lines.append(f"{name}: {len(rows)} run{'s' if len(rows) > 1 else ''} {status} (first: {first})")
    where = f" --results {shlex.quote(str(results))}" if results is not None else ""
    lines.append(f"run them again: suspension run {shlex.quote(study)}{where} --retry failed,timeout")
    return lines
