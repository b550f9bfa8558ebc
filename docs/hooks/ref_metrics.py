"""The metric and column reference from :mod:`suspension.core.names`, and the exit codes.

Every quantity a figure, report or table shows is one entry of ``names``
(display name, unit, better direction, accuracy); the page prints those tables
as they are. The exit codes come from the CLI: 2 for every bad input (what
``suspension.cli.main`` returns for a ``SuspensionError``), 130 on Ctrl-C, and 1
for the commands whose ``run`` can return it, found in their source; a command
returning 1 without a meaning in :data:`EXIT_1` fails the build.
"""
from __future__ import annotations

import inspect
import re


def _accuracy(q) -> str:
    if q.accuracy is None:
        return "-"
    if q.accuracy_rel:
        return f"{q.accuracy * 100:g} % of the value"
    return f"{q.accuracy:g} {q.unit}".strip()


def _table(entries, with_merit: bool) -> str:
    head = ["column", "display name", "unit"] + (["better", "accuracy"] if with_merit else [])
    rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key, q in entries.items():
        cells = [f"`{key}`", q.name, q.unit or "-"] + ([q.better or "neither", _accuracy(q)] if with_merit else [])
        rows.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(rows) + "\n"


def results_section() -> str:
    from suspension.core.names import RESULTS

    return _table(RESULTS, True)


def signals_section() -> str:
    from suspension.core.names import SIGNALS

    return _table(SIGNALS, False)


def curves_section() -> str:
    from suspension.core.names import CURVES

    return _table(CURVES, False)


def factor_names_section() -> str:
    from suspension.core.names import KEYS, factor

    rows = ["| key | display name | unit |", "|---|---|---|"]
    rows += [f"| `{k}` | {name} | {factor('x.' + k).unit or '-'} |" for k, name in KEYS.items()]
    return "\n".join(rows) + "\n"


#: What exit code 1 means for each command that can return it.
EXIT_1 = {
    "run": "some rows are `failed` or `timeout` (fresh or cached): one line per status with its count and "
           "first error, then `suspension run NAME --retry failed,timeout` (`run_study` warns "
           "`RunsFailedWarning` with the same lines); `ok`, `infeasible` and `rejected` rows are a 0",
    "check": "the worst link safety factor is not above the template's `structure.safety_factor_min`",
    "simulate": "the solver failed (its message is printed)",
    "animate": "the solver failed (its message is printed)",
    "rerun": "the repeated run raised (its whole traceback is printed)",
    "gc": "`--check` found damaged or unreadable records",
    "nightly": "a regression against the accepted baselines",
    "claim": "`--check`: the page's block differs from the command's output",
}
_RETURNS_1 = re.compile(r"return 1\b|1 if .+ else 0|0 if .+ else 1")


def commands_returning_1() -> list[str]:
    """The commands whose ``run`` source can return 1."""
    from suspension.commands import COMMANDS

    return [name for name, module in COMMANDS.items() if _RETURNS_1.search(inspect.getsource(module))]


def exit_codes_section() -> str:
    ones = commands_returning_1()
    missing = [n for n in ones if n not in EXIT_1]
    if missing:
        raise KeyError(f"docs: exit code 1 of {', '.join(missing)} has no meaning in docs/hooks/ref_metrics.py")
    rows = ["| code | when |", "|---|---|", "| 0 | the command did what it was asked; for `run`, every row is `ok`, `infeasible` or `rejected`, "
            "fresh or cached |"]
    rows += [f"| 1 | `suspension {n}`: {EXIT_1[n]} |" for n in ones]
    rows += ["| 2 | bad input of any kind: one line per problem (file, line, key), nothing half-written; "
             "also an unreadable or full disk, and a run index another process keeps locked "
             "for more than 30 s (a damaged record is quarantined and run again, not an error) |",
             "| 130 | interrupted (Ctrl-C); what finished is stored |"]
    return "\n".join(rows) + "\n"


SECTIONS = {"metrics-results": results_section, "metrics-signals": signals_section, "metrics-curves": curves_section,
            "metrics-factors": factor_names_section, "exit-codes": exit_codes_section}
