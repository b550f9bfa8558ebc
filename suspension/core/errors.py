"""One exception family for everything a user can get wrong.

The CLI catches :class:`SuspensionError`, prints ``str(err)`` (one line per
problem) and exits with status 2; the traceback only appears with
``SUSPENSION_DEBUG=1``.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One problem in one input: where it is and what is wrong."""

    message: str
    file: str | None = None
    line: int | None = None
    key: str | None = None

    def __str__(self) -> str:
        where = ""
        if self.file is not None:
            where = f"{self.file}:{self.line}: " if self.line is not None else f"{self.file}: "
        key = f"{self.key}: " if self.key else ""
        return f"{where}{key}{self.message}"


class SuspensionError(Exception):
    """Base of every error the CLI reports as bad input (exit code 2)."""

    def __init__(self, problems: list[Problem] | str):
        if isinstance(problems, str):
            problems = [Problem(problems)]
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class ConfigError(SuspensionError):
    """A template, scenario or study file is malformed or out of range."""


class UsageError(SuspensionError):
    """A command-line argument is wrong (unknown name, bad value)."""


class InfeasibleError(SuspensionError):
    """A valid geometry that cannot assemble or move over its travel."""

    def __init__(self, reason: str, wt_mm: float | None = None):
        self.reason = reason
        self.wt_mm = wt_mm
        at = f" at WT {wt_mm:.1f} mm" if wt_mm is not None else ""
        super().__init__(f"infeasible{at}: {reason}")


class RunsFailedWarning(UserWarning):
    """Some runs of a study failed or timed out (their rows are stored with that status).

    The message is the lines ``suspension run`` prints before it exits 1: one
    per status with its count and first error, then the command that runs
    them again.
    """
