"""The ``suspension`` command line: every subcommand parsed and its errors reported one way.

Bad input of any kind is a :class:`~suspension.core.errors.SuspensionError`: we
print its lines (one per problem) and exit 2. A traceback is shown only with
``SUSPENSION_DEBUG=1``, because users fix inputs, not code.
"""
from __future__ import annotations

import argparse
import os
import sqlite3
import sys

from suspension.core.errors import SuspensionError, UsageError


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and a SuspensionError (exit 2)."""

    def error(self, message):
        raise UsageError(f"{self.prog}: {message}")


DESCRIPTION = """\
Parametric studies of motorcycle rear suspensions: the reference (dual-rate spring,
shock on the swing arm) and the eccentric-link suspension, from kinetostatics to
Exudyn multibody runs on the Leyni bench, with tidy result tables.
"""

EPILOG = """\
examples:
  suspension curves reference eccentric --plot c.png    wheel load, lever ratio, mechanism
  suspension simulate reference eccentric --out out --plot   (on the Leyni bench)
  suspension animate eccentric --scenario leyni --out e.gif
  suspension run leyni                                  a study; results in results/leyni/
  suspension report leyni                               results/leyni/report/index.html

exit codes:
  0    done; for run, every row is ok, infeasible or rejected (fresh or cached)
  1    run: some rows failed or timed out (it prints the --retry command that runs them again);
       simulate, animate, rerun: the run failed; check, claim --check, gc --check, nightly: a
       check found a problem (a safety factor, a stale claim block in the docs, damage, a regression)
  2    bad input, reported one line per problem (file, line, key)
  130  interrupted (Ctrl-C); what finished is stored
SUSPENSION_DEBUG=1 shows the traceback. 'suspension COMMAND --help' for a command's options.
"""


def _version() -> str:
    from importlib import metadata

    from suspension import __version__

    try:  # the installed Exudyn, without importing it (that takes a second)
        exudyn = metadata.version("exudyn")
    except metadata.PackageNotFoundError:
        exudyn = "not installed"
    return f"suspension {__version__} (exudyn {exudyn}, python {sys.version.split()[0]})"


def _build_parser() -> argparse.ArgumentParser:
    from suspension.commands import COMMANDS

    parser = _Parser(prog="suspension", description=DESCRIPTION, epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser, metavar="COMMAND",
                               title="commands")
    for name, module in COMMANDS.items():
        # argparse %-formats a help text (not a description): a "Δ %" must reach it as "%%".
        module.add_arguments(sub.add_parser(name, help=module.HELP.replace("%", "%%"), description=module.HELP))
    return parser


def os_error_line(err: OSError) -> str:
    """One line for a failed read or write: the file (shortened) and the system's reason."""
    name = str(err.filename) if err.filename is not None else ""
    name = name if len(name) <= 120 else name[:60] + "..." + name[-40:]
    reason = err.strerror or type(err).__name__
    return f"{name}: {reason}" if name else f"cannot read or write a file: {reason}"


def main(argv: list[str] | None = None) -> int:
    try:
        args = _build_parser().parse_args(argv)
        from suspension.commands import COMMANDS

        return int(COMMANDS[args.command].run(args) or 0)
    except SuspensionError as err:
        if os.environ.get("SUSPENSION_DEBUG") == "1":
            raise
        print(str(err), file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into head & co.
        return 0
    except OSError as err:  # a read-only or full disk, a name too long: the environment, not our code
        if os.environ.get("SUSPENSION_DEBUG") == "1":
            raise
        print(os_error_line(err), file=sys.stderr)
        return 2
    except sqlite3.Error as err:  # the run index on a full or read-only disk says so in SQLite's words
        if os.environ.get("SUSPENSION_DEBUG") == "1":
            raise
        print(f"results store: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
