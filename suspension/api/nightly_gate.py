"""The nightly gate from Python: run the tagged studies against their baselines, accept new ones.

What ``suspension nightly`` does, returning data instead of printing.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from suspension.nightly.night import StudyNight


@dataclass
class Night:
    """One nightly: each tagged study's outcome, and the summary page written."""

    studies: "list[StudyNight]"
    summary: Path

    @property
    def regressed(self) -> bool:
        return any(s.regressed for s in self.studies)


def run_nightly(tag: str = "nightly", results: str | Path | None = None, baselines: str | Path | None = None,
            executor: str | None = None, workers: int | None = None, scheduler: str | None = None) -> Night:
    """Run every study tagged ``tag`` incrementally and compare it with its accepted baseline.

    (``suspension nightly``; not called ``nightly``, which is the name of the subpackage
    :mod:`suspension.nightly`.) Writes the night's summary under ``results/nightly/DATE/HHMMSS/`` and ``latest/``.

    >>> import suspension as s
    >>> night = s.run_nightly(tag="paper", executor="serial")   # leyni, already stored
    >>> [(n.name, n.executed, n.regressed) for n in night.studies]
    [('leyni', 0, False)]
    """
    from suspension.core.errors import UsageError
    from suspension.core.folders import user_folder
    from suspension.nightly import night as nights
    from suspension.nightly import summary

    if workers is not None and workers < 1:
        raise UsageError(f"--workers: must be >= 1, got {workers}")
    paths = nights.tagged_studies(tag)
    if not paths:
        raise UsageError(f"no study in ./studies or the shipped studies carries the tag '{tag}'")
    found = nights.night(paths, results_dir=results, executor=executor, workers=workers, scheduler=scheduler,
                         baselines_root=baselines)
    path = summary.write_night(found, user_folder("results", results) / "nightly", nights.now(),
                               nights.commit_range(found))
    return Night(found, Path(path))


def accept_baselines(studies: list[str] | None = None, tag: str = "nightly", results: str | Path | None = None,
                     baselines: str | Path | None = None, executor: str | None = None,
                     workers: int | None = None, scheduler: str | None = None) -> list[str]:
    """Record the current results of the tagged (or the named) studies as their baselines; one line each.

    >>> import suspension as s
    >>> s.accept_baselines(["leyni"], executor="serial")[0].startswith("leyni: baseline of 2 rows")
    True
    """
    from suspension.core.errors import UsageError
    from suspension.nightly import night as nights

    if workers is not None and workers < 1:
        raise UsageError(f"--workers: must be >= 1, got {workers}")
    return nights.accept(nights.tagged_studies(tag, studies or None), results_dir=results, executor=executor,
                         workers=workers, scheduler=scheduler, baselines_root=baselines)
