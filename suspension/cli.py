"""The ``suspension`` command: one parser, one error policy.

Bad input of any kind is a :class:`~suspension.errors.SuspensionError`: we
print its lines (one per problem) and exit 2. A traceback is shown only with
``SUSPENSION_DEBUG=1``, because users fix inputs, not code.
"""
from __future__ import annotations

import argparse
import os
import sys

from .errors import SuspensionError, UsageError


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and a SuspensionError (exit 2)."""

    def error(self, message):
        raise UsageError(f"{self.prog}: {message}")


def _build_parser() -> argparse.ArgumentParser:
    from .commands import COMMANDS

    parser = _Parser(prog="suspension", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, module in COMMANDS.items():
        module.add_arguments(sub.add_parser(name, help=module.HELP, description=module.HELP))
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        args = _build_parser().parse_args(argv)
        from .commands import COMMANDS

        return int(COMMANDS[args.command].run(args) or 0)
    except SuspensionError as err:
        if os.environ.get("SUSPENSION_DEBUG") == "1":
            raise
        print(str(err), file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into head & co.
        return 0
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
