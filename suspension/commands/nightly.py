"""suspension nightly: run tagged studies incrementally and gate them against baselines."""
from __future__ import annotations

import argparse
import sys

from suspension.commands.run import positive_int

HELP = "run every tagged study incrementally and compare it with its accepted baseline (exit 1 on regression)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--tag", default="nightly", help="run the studies carrying this tag (default: nightly)")
    p.add_argument("--results", metavar="DIR", help="results folder (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--accept", nargs="*", metavar="STUDY",
                   help="record the current results as baseline (every tagged study when none is named)")
    p.add_argument("--baselines", metavar="DIR", help="baselines folder (default: baselines/, tracked in git)")
    p.add_argument("--executor", choices=("serial", "process", "dask"))
    p.add_argument("--workers", type=positive_int)
    p.add_argument("--scheduler", metavar="ADDR", help="Dask scheduler address, e.g. tcp://HOST:8786")


def run(args: argparse.Namespace) -> int:
    from suspension.api.nightly_gate import accept_baselines, run_nightly

    if args.accept is not None:
        for line in accept_baselines(args.accept or None, args.tag, args.results, args.baselines, args.executor,
                                     args.workers, args.scheduler):
            print(line)
        return 0
    night = run_nightly(args.tag, args.results, args.baselines, args.executor, args.workers, args.scheduler)
    results, path = night.studies, night.summary
    for r in results:
        state = "REGRESSED" if r.regressed else ("no baseline" if not r.has_baseline and not r.error else "ok")
        print(f"{r.name}: {state}; {r.executed} runs executed, {r.reused} reused"
              + (f"; {r.error}" if r.error else "")
              + "".join(f"\n  {line}" for line in r.failures)
              + "".join(f"\n  {f.what} at {f.where}: {f.old} -> {f.new}" for f in r.findings if f.regression))
    print(f"summary: {path}", file=sys.stderr)
    return 1 if night.regressed else 0
