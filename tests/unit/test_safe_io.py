"""safe_io: writes stay below their folder, follow no symlink, never use a fixed temp name."""
from __future__ import annotations

import os

import pytest

from suspension.core.errors import UsageError
from suspension.core.safe_io import SafeDir, check_name


@pytest.mark.parametrize("name", ["..", ".", "", ".hidden", "-x", "a/b", "a b", "é", "x" * 121])
def test_bad_names_are_refused_in_one_line(name):
    with pytest.raises(UsageError) as err:
        check_name(name)
    assert "\n" not in str(err.value) and "[A-Za-z0-9][A-Za-z0-9_.-]*" in str(err.value)


@pytest.mark.parametrize("name", ["leyni", "a.b", "A_1-2", "9", "x..y"])
def test_good_names_pass(name):
    assert check_name(name) == name


def test_a_symlink_at_the_target_is_refused_never_written_through_nor_replaced(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    out = SafeDir(tmp_path / "s")
    out.write_text("a.txt", "first")
    os.symlink(victim, tmp_path / "s" / "b.txt")
    with pytest.raises(UsageError, match="b.txt: is a symlink; only a regular file is ever replaced"):
        out.write_text("b.txt", "new")
    assert victim.read_text() == "precious" and (tmp_path / "s" / "b.txt").is_symlink()
    assert sorted(p.name for p in (tmp_path / "s").iterdir()) == ["a.txt", "b.txt"], "no temporary is left"


def test_a_symlinked_folder_below_the_base_is_refused(tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "s").mkdir()
    os.symlink(elsewhere, tmp_path / "s" / "sub")
    out = SafeDir(tmp_path / "s")
    with pytest.raises(UsageError, match="sub is a symlink"):
        out.write_text("sub/x.txt", "no")
    with pytest.raises(UsageError, match="symlink"):
        out.listdir("sub")
    assert not list(elsewhere.iterdir())


def test_the_base_may_sit_below_symlinked_parents_but_may_not_be_one(tmp_path):
    real = tmp_path / "disk"
    real.mkdir()
    os.symlink(real, tmp_path / "results")
    SafeDir(tmp_path / "results" / "study").write_text("f.txt", "ok")
    assert (real / "study" / "f.txt").read_text() == "ok"
    os.symlink(real / "study", tmp_path / "linked")
    with pytest.raises(UsageError, match="is a symlink"):
        SafeDir(tmp_path / "linked").write_text("g.txt", "no")


def test_unlink_removes_a_symlink_itself_and_move_aside_keeps_the_bytes(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    out = SafeDir(tmp_path / "s")
    out.write_text("d/a.txt", "bad")
    os.symlink(victim, tmp_path / "s" / "d" / "link.txt")
    assert out.unlink("d/link.txt") == 0 and victim.read_text() == "precious"
    moved = out.move_aside("d/a.txt")
    assert moved.startswith("quarantine/") and (tmp_path / "s" / moved).read_text() == "bad"
    with pytest.raises(ValueError):
        out.write_text("../escape.txt", "no")


def test_the_working_folder_itself_can_be_the_base(tmp_path, monkeypatch):
    # commands that rewrite a file beside the user (claim's docs page under ".") go through SafeDir too
    monkeypatch.chdir(tmp_path)
    SafeDir(".").write_text("README.md", "new")
    SafeDir("sub/..").write_text("other.md", "x")
    assert (tmp_path / "README.md").read_text() == "new" and (tmp_path / "other.md").read_text() == "x"
