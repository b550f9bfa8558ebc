"""Bounded inputs: every way in that used to end in a traceback, a hang or a MemoryError is one line, exit 2."""
from __future__ import annotations

import errno
import os
import sqlite3
from pathlib import Path

import pytest

from suspension.cli import main
from suspension.core import yamlio
from suspension.core.errors import ConfigError


def _one_line_exit_2(argv, capsys, *expected):
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, lines
    for text in expected:
        assert text in lines[0], lines[0]
    return lines[0]


# --- the YAML reader ----------------------------------------------------------
def test_yaml_12_core_numbers():
    doc = yamlio.parse_yaml("a: 1.0e6\nb: 1e-12\nc: -2E+3\nd: .5\ne: 7\nf: true\ng: '0x10'\nh: .inf\n", "f.yaml")
    assert doc["a"] == 1.0e6 and isinstance(doc["a"], float)
    assert doc["b"] == 1e-12 and doc["c"] == -2000.0 and doc["d"] == 0.5
    assert doc["e"] == 7 and isinstance(doc["e"], int) and doc["f"] is True
    assert doc["g"] == "0x10"  # quoted: text, as written
    assert doc["h"] == float("inf")


@pytest.mark.parametrize("text, hint", [
    ("0x1F", "hexadecimal"), ("0o17", "octal"), ("017", "octal"), ("1:30", "sexagesimal"),
    ("yes", "true or false"), ("off", "true or false"), ("1_000", "separators"),
])
def test_yaml_11_forms_are_errors_with_a_hint(text, hint):
    with pytest.raises(ConfigError) as err:
        yamlio.parse_yaml(f"a: 1\nkey: {text}\n", "f.yaml")
    (problem,) = err.value.problems
    assert problem.line == 2 and problem.key == "key" and hint in problem.message


def test_aliases_depth_and_huge_integers_are_refused_before_building():
    with pytest.raises(ConfigError, match="aliases"):
        yamlio.parse_yaml("a: &x [1, 2]\nb: *x\n", "f.yaml")
    with pytest.raises(ConfigError, match="nested deeper than"):
        yamlio.parse_yaml("a: " + "[" * 5000 + "]" * 5000, "f.yaml")  # not a RecursionError
    with pytest.raises(ConfigError, match="integer with 5000 digits"):
        yamlio.parse_yaml("a: " + "9" * 5000, "f.yaml")


def test_file_size_is_checked_before_reading(tmp_path, monkeypatch):
    path = tmp_path / "big.yaml"
    path.write_text("a: 1\n" * 10)
    monkeypatch.setattr(yamlio, "MAX_FILE_BYTES", 20)
    monkeypatch.setattr(Path, "read_bytes", lambda self: pytest.fail("read before the size check"))
    with pytest.raises(ConfigError, match="at most 20 are read"):
        yamlio.load_yaml(path)


@pytest.mark.parametrize("data, text", [(b"\x00\x01\x02PK binary", "binary file"),
                                        (b"suspensions: [caf\xe9]\n", "not UTF-8")])
def test_binary_and_non_utf8_files(tmp_path, capsys, data, text):
    path = tmp_path / "bad.yaml"
    path.write_bytes(data)
    _one_line_exit_2(["validate", str(path)], capsys, str(path), text)


# --- the command line -----------------------------------------------------------
def test_over_long_study_name(capsys):
    _one_line_exit_2(["validate", "x" * 5000], capsys, "no such study")


def test_results_that_is_a_file(tmp_path, capsys):
    (tmp_path / "file").write_text("")
    _one_line_exit_2(["run", "leyni", "--results", str(tmp_path / "file"), "--executor", "serial"], capsys,
                     "--results", "not a folder")


def _fake_model(monkeypatch):
    """The serial executor runs in this process: a stand-in simulate keeps these tests fast."""
    monkeypatch.setattr("suspension.study.run.worker.load_callable",
                        lambda target: lambda spec: {"metrics": {"sag_mm": 1.0}, "static": {}})
    monkeypatch.setattr("suspension.study.run.worker_prepass.run", lambda spec: {"reason": None, "curve": None, "wheel": {}})


def test_read_only_results_folder(tmp_path, capsys, monkeypatch):
    # Tests may run as root, which ignores chmod: the refusal a read-only folder gives is injected.
    real_mkdir = Path.mkdir

    def mkdir(self, *a, **k):
        if str(self).startswith(str(tmp_path)):
            raise PermissionError(errno.EROFS, os.strerror(errno.EROFS), str(self))
        return real_mkdir(self, *a, **k)

    monkeypatch.setattr(Path, "mkdir", mkdir)
    _one_line_exit_2(["run", "leyni", "--results", str(tmp_path / "ro"), "--executor", "serial"], capsys,
                     "Read-only file system", str(tmp_path / "ro"))


@pytest.mark.parametrize("error, says", [
    (OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), "runs.parquet"), "No space left on device"),
    (sqlite3.OperationalError("database or disk is full"), "results store: database or disk is full"),
])
def test_disk_full_while_storing_a_run(tmp_path, capsys, monkeypatch, error, says):
    """A full disk shows as an OSError (files) or as SQLite's own error (the run index)."""
    _fake_model(monkeypatch)

    def full(self, items):
        raise error

    monkeypatch.setattr("suspension.study.store.store.Store.write_many", full)
    _one_line_exit_2(["run", "leyni", "--results", str(tmp_path / "results"), "--executor", "serial"], capsys,
                     says)


def test_simulate_out_that_is_a_file(tmp_path, capsys):
    (tmp_path / "out").write_text("keep me")
    _one_line_exit_2(["simulate", "eccentric", "--scenario", "leyni", "--out", str(tmp_path / "out")], capsys, "--out", "not a folder")
    assert (tmp_path / "out").read_text() == "keep me"


def test_scheduler_that_is_not_an_address(capsys):
    _one_line_exit_2(["run", "leyni", "--scheduler", "notaurl"], capsys, "--scheduler", "tcp://HOST:PORT")


def test_load_factor_bounded(capsys):
    _one_line_exit_2(["check", "eccentric", "--load-factor", "1e308"], capsys, "--load-factor", "<= 1000")


def test_workers_argument_bounded(capsys):
    _one_line_exit_2(["run", "leyni", "--workers", "9" * 5000], capsys, "--workers", "from 1 to 1024")


@pytest.mark.parametrize("setting, text", [
    ("scenario.road.count=1000000000", "road.count: must be <= 1000"),
    ("scenario.road.spacing_m=1e9", "course of"),
    ("scenario.speed_kmh=yes", "true or false"),
    ("eccentric.kind=reference", "kind: cannot be overridden"),
    ("eccentric.tire=/etc/passwd", "tire"),
])
def test_simulate_set_is_bounded(capsys, setting, text):
    _one_line_exit_2(["simulate", "eccentric", "--scenario", "leyni", "--set", setting], capsys, text)


def test_bounded_roads_in_numbers():
    from suspension.road.profile import MAX_COURSE_M, course_length_m

    base = {"kind": "bumps", "height_mm": 30, "ramp_up_mm": 50, "top_mm": 100, "ramp_down_mm": 50,
            "spacing_m": 6, "count": 4, "run_in_m": 10, "run_out_m": 10}
    assert course_length_m(base) == pytest.approx(10 + 3 * 6 + 0.2 + 10)
    with pytest.raises(ConfigError, match="course of"):
        course_length_m({**base, "spacing_m": MAX_COURSE_M / 3 * 1.01})
