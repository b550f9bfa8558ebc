"""Small things a user meets first: --help, --version, check's exit code, describe kinds, nightly folders."""
from __future__ import annotations

import datetime as dt

import pytest

from suspension import __version__
from suspension.cli import main
from suspension.nightly import summary


def test_version_names_the_package_and_exudyn(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"suspension {__version__} (exudyn ")


def test_help_says_what_the_tool_is_and_lists_every_command(capsys):
    from suspension.commands import COMMANDS

    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    assert "motorcycle rear suspensions" in out and "one error policy" not in out
    assert all(f"    {name} " in out for name in COMMANDS)


def test_check_exits_1_below_the_required_safety_factor(capsys):
    # x2 the spring's load takes the eccentric plate from 5.46 to ~2.7, below the template's 3.
    assert main(["check", "eccentric", "--load-factor", "2"]) == 1
    assert "FAILS the required > 3" in capsys.readouterr().out
    assert main(["check", "eccentric"]) == 0


@pytest.mark.parametrize("args, title, row", [
    (["eccentric"], "eccentric (eccentric) from", "geometry.FG_mm"),
    (["--kind", "scenario", "leyni"], "leyni (leyni) from", "road.height_mm"),
    (["--kind", "tire", "rear_190_55_17"], "rear_190_55_17 (tire) from", "vertical.stiffness_N_per_m"),
])
def test_describe_shows_each_kind_of_template(capsys, args, title, row):
    assert main(["describe", *args]) == 0
    out = capsys.readouterr().out
    assert out.startswith(title) and f"\n{row} " in out


def test_describe_of_a_missing_scenario_is_one_line_exit_2(capsys):
    assert main(["describe", "--kind", "scenario", "no_such_scenario"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_two_nights_on_one_day_keep_both_summaries_and_latest_is_the_second(tmp_path):
    first = summary.write_night([], tmp_path, dt.datetime(2026, 12, 16, 2, 30, 0), "a..b")
    second = summary.write_night([], tmp_path, dt.datetime(2026, 12, 16, 14, 5, 9), "a..c")
    assert first == tmp_path / "2026-12-16" / "023000" / "summary.md"
    assert second == tmp_path / "2026-12-16" / "140509" / "summary.md"
    assert first.read_text() != second.read_text()
    assert (tmp_path / "latest" / "summary.md").read_text() == second.read_text()
    assert (tmp_path / "latest" / "run.txt").read_text().strip() == "2026-12-16/140509"
    same_second = summary.write_night([], tmp_path, dt.datetime(2026, 12, 16, 14, 5, 9), "a..c")
    assert same_second.parent.name == "140509-2"
    assert not list(tmp_path.rglob("*.tmp"))
