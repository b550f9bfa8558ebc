"""One module per subcommand, each with HELP, add_arguments(parser) and run(args)."""
from __future__ import annotations

from suspension.commands import (animate, check, claim, compare, curves, describe, export, fit, gc, nightly, report, rerun, run,
               simulate, validate)
from suspension.commands import list as list_

COMMANDS = {
    "curves": curves, "describe": describe, "fit": fit, "check": check,            # kinetostatics
    "simulate": simulate, "animate": animate,                                      # multibody
    "run": run, "validate": validate, "list": list_, "rerun": rerun, "gc": gc,     # studies
    "export": export,                                                              # optimisation
    "report": report, "compare": compare, "claim": claim, "nightly": nightly,      # analysis, gate
}
