"""Every command's --help renders as text for people, and help costs no heavy import.

A ``%`` in a help text is an argparse format: unescaped, it printed a dict of
the parser's internals into ``suspension --help``. ``--help`` and ``--version``
must answer in a fraction of a second, so the parser is built without numpy,
pandas, scipy, Exudyn or matplotlib (each command imports them when it runs).
"""
from __future__ import annotations

import subprocess
import sys

import pytest

from suspension.cli import main
from suspension.commands import COMMANDS

HEAVY = ("numpy", "pandas", "scipy", "exudyn", "matplotlib", "yaml", "optuna", "distributed")


def _help(capsys, argv) -> str:
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 0
    return capsys.readouterr().out


@pytest.mark.parametrize("command", [None, *COMMANDS])
def test_every_help_renders_without_argparse_internals(capsys, command):
    text = _help(capsys, ["--help"] if command is None else [command, "--help"])
    assert "usage: suspension" in text
    for leak in ("{'", "%(", "option_strings"):
        assert leak not in text, f"{command or 'suspension'} --help shows {leak!r}:\n{text}"


def test_the_top_help_lists_every_command_and_the_exit_codes(capsys):
    text = _help(capsys, ["--help"])
    for command in COMMANDS:
        assert command in text
    assert "Δ %" in text  # the escaped percent sign comes out as one
    for code in ("0 ", "1 ", "2 ", "130"):
        assert f"\n  {code}" in text


def test_simulate_defaults_to_leyni_and_lists_every_shipped_scenario(capsys):
    from suspension.api.choices import scenario_names
    from suspension.core.folders import shipped

    text = " ".join(_help(capsys, ["simulate", "--help"]).split())
    names = scenario_names()
    assert names == sorted(p.stem for p in shipped("templates", "scenarios").glob("*.yaml"))
    assert {"leyni", "random_road_a", "static_sweep"} <= set(names)
    for name in names:
        assert name in text
    args = __import__("suspension.cli", fromlist=["_build_parser"])._build_parser().parse_args(["simulate", "eccentric"])
    assert args.scenario == "leyni"


def test_fit_choices_are_the_fits_own():
    from suspension.commands import fit as command
    from suspension.kinetostatics import fit

    assert (command.OBJECTIVES, command.DEFAULT_OBJECTIVE, command.RELATIVE_SPAN) == \
        (fit.OBJECTIVES, fit.DEFAULT_OBJECTIVE, fit.RELATIVE_SPAN)


@pytest.mark.parametrize("argv", [["--help"], ["--version"], ["run", "--help"], ["simulate", "--help"]])
def test_help_and_version_import_nothing_heavy(argv):
    code = ("import sys\nfrom suspension.cli import main\ntry:\n    main(%r)\nexcept SystemExit:\n    pass\n"
            "print('HEAVY:' + ','.join(sorted(m for m in %r if m in sys.modules)))" % (argv, HEAVY))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    last = out.stdout.strip().splitlines()[-1]
    assert last == "HEAVY:", f"{argv} imported {last[6:]}"
