"""The command-line reference, written from the argparse parsers the CLI itself builds.

Each command module of :data:`suspension.commands.COMMANDS` adds its own
arguments (``add_arguments``); this module lets it add them to a fresh parser
and tabulates what argparse then holds, so the page is the parser.
"""
from __future__ import annotations

import argparse


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _parser(name: str, module) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=f"suspension {name}", description=module.HELP)
    module.add_arguments(p)
    return p


def _argument(action: argparse.Action) -> str:
    if not action.option_strings:
        return f"`{action.metavar or action.dest}`"
    names = ", ".join(f"`{o}`" for o in action.option_strings)
    if action.nargs == 0:
        return names
    meta = action.metavar or (action.dest.upper() if not action.choices else "{" + ",".join(map(str, action.choices)) + "}")
    return f"{names} `{' '.join(meta) if isinstance(meta, tuple) else meta}`"


def _default(action: argparse.Action) -> str:
    if action.nargs == 0 or action.default in (None, argparse.SUPPRESS, "") or action.default == []:
        return "-"
    return f"`{action.default}`"


def command_section(name: str, module) -> str:
    p = _parser(name, module)
    usage = p.format_usage().replace("usage: ", "").strip()
    rows = ["| argument | choices | default | meaning |", "|---|---|---|---|"]
    for action in p._actions:  # argparse keeps its actions only here
        if isinstance(action, argparse._HelpAction):
            continue
        choices = ", ".join(f"`{c}`" for c in action.choices) if action.choices else "-"
        rows.append(f"| {_argument(action)} | {choices} | {_cell(_default(action))} | {_cell(action.help or '')} |")
    return f"## `suspension {name}`\n\n{_cell(module.HELP)}.\n\n```text\n{usage}\n```\n\n" + "\n".join(rows) + "\n"


def cli_section() -> str:
    from suspension.cli import DESCRIPTION
    from suspension.commands import COMMANDS

    overview = ["| command | what it does |", "|---|---|"]
    overview += [f"| [`{n}`](#suspension-{n}) | {_cell(m.HELP)} |" for n, m in COMMANDS.items()]
    parts = [DESCRIPTION.strip().replace("\n", " "), "",
             "`suspension --version` prints the package, Exudyn and Python versions; "
             "`suspension COMMAND --help` prints a command's options.", "", "\n".join(overview), ""]
    parts += [command_section(n, m) for n, m in COMMANDS.items()]
    return "\n".join(parts)


SECTIONS = {"cli": cli_section}
