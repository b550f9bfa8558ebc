"""Issue 27 items 6-7: each kind of damage is found by gc --check and healed (or named) by a plain run."""
from __future__ import annotations

import io
import os
import random
import sqlite3

import pytest
import test_runner_support as fake

from suspension import load_results
from suspension.cli import main
from suspension.study.run import runner

LEVELS = list(range(20, 70))
STUDY = f"""\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {LEVELS}
"""


def run(path, results):
    return runner.run(str(path), results_dir=results, _simulate=fake.TARGET, executor="serial",
                      stream=io.StringIO())


@pytest.fixture
def study(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text(STUDY)
    run(path, tmp_path / "res")
    return path


def check(path, tmp_path, capsys) -> list[str]:
    code = main(["gc", str(path), "--results", str(tmp_path / "res"), "--check"])
    out = capsys.readouterr().out.splitlines()
    assert code == (1 if len(out) > 1 else 0), out
    return out[:-1]


def sql(tmp_path, *statements):
    db = sqlite3.connect(tmp_path / "res" / "d" / "index.sqlite")
    with db:
        for s in statements:
            db.execute(s)
    db.close()


@pytest.mark.parametrize("offset", [4096, 20480, 61440])
def test_random_bytes_inside_the_index_move_it_aside_and_every_run_runs_again(tmp_path, study, capsys, offset):
    index = tmp_path / "res" / "d" / "index.sqlite"
    assert index.stat().st_size > offset + 2048, "the index is big enough to be hit there"
    with open(index, "r+b") as fh:
        fh.seek(offset)
        fh.write(random.Random(offset).randbytes(2048))
    lines = check(study, tmp_path, capsys)
    assert len(lines) == 1 and "unreadable run index" in lines[0] and "will run again" in lines[0]
    summary = run(study, tmp_path / "res")
    assert summary["runs_executed"] == len(LEVELS)
    assert [n for n in summary["quarantined"] if "index" in n][0].endswith("-> moved to quarantine/, will run again")
    assert len(load_results("d", tmp_path / "res")) == len(LEVELS)
    assert check(study, tmp_path, capsys) == []


def test_a_runs_table_of_another_schema_is_named_and_healed(tmp_path, study, capsys):
    sql(tmp_path, "DROP TABLE runs", "CREATE TABLE runs (a TEXT, b TEXT)")
    lines = check(study, tmp_path, capsys)
    assert len(lines) == 1 and "the runs table has other columns (a, b)" in lines[0]
    assert run(study, tmp_path / "res")["runs_executed"] == len(LEVELS)
    assert check(study, tmp_path, capsys) == []


def test_missing_curve_texts_are_computed_again_without_running_anything(tmp_path, study, capsys):
    before = load_results("d", tmp_path / "res")
    sql(tmp_path, "DELETE FROM curve_texts")
    lines = check(study, tmp_path, capsys)
    assert len(lines) == 1 and "stored curve(s) referred to by runs are missing" in lines[0]
    summary = run(study, tmp_path / "res")
    assert summary["runs_executed"] == 0
    assert any("the curve is computed again" in n for n in summary["quarantined"])
    after = load_results("d", tmp_path / "res")
    assert after["kin_max_error_pct"].equals(before["kin_max_error_pct"])
    assert check(study, tmp_path, capsys) == []


def test_junk_meta_values_are_reset_and_the_tables_rebuilt(tmp_path, study, capsys):
    sql(tmp_path, "UPDATE meta SET value = 'junk' WHERE key = 'generation'",
        "UPDATE meta SET value = '{not json' WHERE key = 'plan_inputs'")
    lines = check(study, tmp_path, capsys)
    assert len(lines) == 1 and "meta generation, plan_inputs: unreadable value" in lines[0]
    summary = run(study, tmp_path / "res")
    assert summary["runs_executed"] == 0 and len(load_results("d", tmp_path / "res")) == len(LEVELS)
    assert check(study, tmp_path, capsys) == []


@pytest.mark.parametrize("name", ["runs.parquet", "curves.parquet"])
def test_a_truncated_table_is_rebuilt_from_the_index(tmp_path, study, capsys, name):
    table = tmp_path / "res" / "d" / name
    table.write_bytes(table.read_bytes()[:100])
    lines = check(study, tmp_path, capsys)
    assert lines == [f"{table}: unreadable table (ArrowInvalid) (a run: removed, rebuilt from the index)"]
    summary = run(study, tmp_path / "res")
    assert summary["runs_executed"] == 0
    assert f"{table}: unreadable table (ArrowInvalid) -> removed, rebuilt from the index" in summary["quarantined"]
    assert len(load_results("d", tmp_path / "res")) == len(LEVELS)


def test_a_symlinked_table_is_removed_itself_never_read_through_and_rebuilt(tmp_path, study, capsys):
    table = tmp_path / "res" / "d" / "runs.parquet"
    foreign = tmp_path / "foreign.parquet"
    os.rename(table, foreign)
    os.symlink(foreign, table)
    before = foreign.read_bytes()
    lines = check(study, tmp_path, capsys)
    assert lines == [f"{table}: is a symlink (a run: removed, rebuilt from the index)"]
    assert run(study, tmp_path / "res")["runs_executed"] == 0
    assert not table.is_symlink() and table.is_file() and foreign.read_bytes() == before


def test_the_reader_refuses_a_symlinked_or_truncated_table_with_one_line(tmp_path, study):
    from suspension.core.errors import UsageError

    table = tmp_path / "res" / "d" / "runs.parquet"
    foreign = tmp_path / "foreign.parquet"
    foreign.write_bytes(table.read_bytes())
    table.write_bytes(table.read_bytes()[:100])
    with pytest.raises(UsageError, match="unreadable table .*`suspension run` rebuilds it"):
        load_results("d", tmp_path / "res")
    table.unlink()
    os.symlink(foreign, table)
    with pytest.raises(UsageError, match="is a symlink; not read through it"):
        load_results("d", tmp_path / "res")
