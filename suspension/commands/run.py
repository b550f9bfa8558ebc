"""suspension run: execute a study, skipping every run already stored."""
from __future__ import annotations

import argparse
import sys
import warnings

from suspension.api.choices import max_workers
from suspension.core.errors import RunsFailedWarning, UsageError

HELP = "run a study (a path or a name under studies/): only the runs not yet stored, in parallel"


def positive_int(text: str) -> int:
    """``--workers``: an integer from 1 to the studies' limit (argparse calls it on the text)."""
    limit = max_workers()
    shown = text if len(text) <= 20 else text[:17] + "..."
    try:
        value = int(text) if len(text) <= 12 else None
    except ValueError:
        value = None
    if value is None or not 1 <= value <= limit:
        raise UsageError(f"--workers: must be an integer from 1 to {limit}, got '{shown}'")
    return value


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("study", metavar="STUDY", help="studies/NAME.yaml, any path, or NAME")
    p.add_argument("--workers", type=positive_int, help="worker processes (default: execution.workers, else CPUs)")
    p.add_argument("--executor", choices=("serial", "process", "dask"),
                   help="where runs execute (default: execution.executor, else process)")
    p.add_argument("--scheduler", metavar="ADDR", help="an existing Dask scheduler, tcp://HOST:PORT (implies dask)")
    p.add_argument("--results", metavar="DIR", help="put NAME/ under DIR (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--force", action="store_true", help="run every run again, stored or not")
    p.add_argument("--oversubscribe", action="store_true",
                   help="start as many local workers as asked for, even more than the CPUs")
    p.add_argument("--retry", metavar="STATUSES", default="",
                   help="run stored rows with these statuses again, e.g. failed,timeout (a timeout row also "
                        "runs again by itself when timeout_s was raised)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.next_steps import next_steps
    from suspension.api.studies import run_study

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RunsFailedWarning)  # printed below as lines, not as a warning
        results = run_study(args.study, executor=args.executor, workers=args.workers, scheduler=args.scheduler,
                            results=args.results, force=args.force, retry=args.retry,
                            oversubscribe=args.oversubscribe)
    print(results.summary["line"], file=sys.stderr)
    for line in results.summary["failures"]:
        print(line, file=sys.stderr)
    if results.summary["failures"]:
        return 1
    for line in next_steps(args.study, results):
        print(line, file=sys.stderr)
    return 0
