"""One night: run every tagged study incrementally, compare with its baseline.

A study that fails to run is itself a regression and never stops the others.
"""
from __future__ import annotations

import datetime as dt
import io
import os
from dataclasses import dataclass, field
from pathlib import Path

from suspension.core.errors import SuspensionError, UsageError
from suspension.nightly import baseline
from suspension.nightly.regression import Finding, compare_rankings, compare_tables
from suspension.config.tolerances import gate
from suspension.study.store import code_version
from suspension.study.run.failures import failure_lines


@dataclass
class StudyNight:
    """What one study did tonight and what changed against its baseline."""

    name: str
    executed: int = 0
    reused: int = 0
    findings: list[Finding] = field(default_factory=list)
    error: str = ""
    failures: list[str] = field(default_factory=list)  # failed or timed-out runs (study.failures)
    has_baseline: bool = False
    baseline_commit: str | None = None

    @property
    def regressed(self) -> bool:
        return bool(self.error) or bool(self.failures) or any(f.regression for f in self.findings)


def tagged_studies(tag: str, only: list[str] | None = None) -> list[Path]:
    """Study files (``./studies``, then the shipped ones) carrying ``tag`` (or exactly ``only``, when given).

    ``only`` names studies (not paths) looked up where ``run`` looks them up,
    and each must carry ``tag``: a baseline is recorded only for a study the
    nightly gate runs (UsageError otherwise).
    """
    from suspension.core import folders
    from suspension.config.study.parse import find_study, parse_study, study_files
    from suspension.core.safe_io import check_name

    if only:
        found = []
        for name in only:
            if name.endswith(".yaml") or "/" in name or os.sep in name:
                raise UsageError(f"--accept {name}: give a study name, not a path (studies are looked up "
                                 f"in {', '.join(str(f) for f in folders.study_folders())})")
            path = find_study(check_name(name))
            if tag not in parse_study(str(path)).tags:
                raise UsageError(f"--accept {name}: {path} is not tagged '{tag}'; only tagged studies have "
                                 "baselines (add it to tags: or pass --tag)")
            found.append(path)
        return found
    found = []
    for path in study_files().values():
        try:
            if tag in parse_study(str(path)).tags:
                found.append(path)
        except SuspensionError:
            found.append(path)  # a broken study file is reported when it runs, not skipped
    return found


def run_study(path: Path, *, results_dir, executor, workers, scheduler, _simulate=None):
    """Run one study incrementally; return (summary, table, manifest, study).

    ``_simulate`` is the runner's test hook (see ``runner.run``); None = the model.
    """
    from suspension.study.store.reading import read_results
    from suspension.study.design import check as design_check
    from suspension.study.run import runner

    study, points = design_check.load(str(path))
    if study.optimize is not None:  # its trials are asked afresh: no fixed design points to compare
        raise UsageError(f"{path}: an optimisation has no fixed design points to compare night to night; "
                         "drop it from the nightly (tag it off) and run it with `suspension run`")
    quiet = io.StringIO()  # per-run progress would drown the night's summary
    summary = runner.run((study, points), executor=executor, workers=workers, scheduler=scheduler,
                         results_dir=results_dir, stream=quiet, _simulate=_simulate)
    table, manifest, _, _ = read_results(study.name, results_dir)
    return summary, table, manifest, study


def night(paths: list[Path], *, results_dir=None, executor=None, workers=None, scheduler=None,
          baselines_root=None, _simulate=None) -> list[StudyNight]:
    """Run and compare every study; exceptions become that study's error."""
    out = []
    for path in paths:
        s = StudyNight(name=path.stem)
        try:
            summary, table, _, study = run_study(path, results_dir=results_dir, executor=executor,
                                                 workers=workers, scheduler=scheduler, _simulate=_simulate)
            s.executed, s.reused = summary["runs_executed"], summary["runs_cached"]
            s.failures = failure_lines(table, str(path))
            base = baseline.load(study.name, baselines_root)
            if base is not None:
                s.has_baseline = True
                old, old_effects, old_manifest = base
                s.baseline_commit = old_manifest.get("git_commit")
                tolerances, problems = gate(study.nightly, baseline.metric_columns(table))
                if problems:
                    raise UsageError("; ".join(f"{k}: {m}" for k, m in problems))
                factors = baseline.factor_columns(table)  # suspension first, then the study's factors
                s.findings = compare_tables(old, table, factors, tolerances)
                s.findings += compare_rankings(old_effects, baseline.effect_sizes(table), tolerances,
                                               baseline.effect_accuracies(table))
        except KeyboardInterrupt:
            raise
        except Exception as err:  # noqa: BLE001 -- any failure of one study is that study's regression
            s.error = f"{type(err).__name__}: {err}".splitlines()[0] if not isinstance(err, SuspensionError) \
                else str(err).replace("\n", "; ")
        out.append(s)
    return out


def accept(paths: list[Path], *, results_dir=None, executor=None, workers=None, scheduler=None,
           baselines_root=None, _simulate=None) -> list[str]:
    """Run each study (incrementally) and record its table as the baseline."""
    lines = []
    for path in paths:
        summary, table, manifest, study = run_study(path, results_dir=results_dir, executor=executor,
                                                    workers=workers, scheduler=scheduler, _simulate=_simulate)
        folder = baseline.accept(study.name, table, manifest, baselines_root)
        lines.append(f"{study.name}: baseline of {len(table)} rows written to {folder}")
    return lines


def commit_range(results: list[StudyNight]) -> str:
    """``<baseline commit>..<HEAD>`` for the summary, as far as git can tell."""
    head = (code_version.git_commit() or "")[:12]
    bases = {r.baseline_commit[:12] for r in results if r.baseline_commit}
    base = ", ".join(sorted(bases)) if bases else "no baseline"
    return f"{base}..{head or 'unknown'}"


def now() -> dt.datetime:
    """The night's local time stamp (its summary folder is ``DATE/HHMMSS``)."""
    return dt.datetime.now()
