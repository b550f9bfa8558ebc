"""Issue 27 items 3-5, 12, 13: every writer around the store refuses what is not a regular file of its own.

No test here writes to a real device: the devices are made with ``os.mknod``
inside ``tmp_path`` (skipped without the privilege), the rest are FIFOs,
symlinks and the store's own files.
"""
from __future__ import annotations

import hashlib
import io
import os
import stat
import subprocess
import sys

import pytest
import test_optimize_support as zdt
import test_runner_support as fake

from suspension.cli import main
from suspension.api.studies import execute
from suspension.study.optimize.export import export

STUDY = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [30, 40]
outputs: {timeseries: true}
"""
OPT = """\
suspensions: {base: {template: reference}, cand: {template: reference}}
scenario: leyni
optimize:
  variables:
    cand.masses.wheel_inertia_kg_m2: {low: 0.5, high: 1.5}
  objectives: {wheel_acc_max_ms2: min}
  trials: 3
  seed: 3
  sampler: random
"""


def one_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err and "\n" not in err and "Traceback" not in err, err
    return err


def digest(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture
def study(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(STUDY)
    execute(str(path), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
               stream=io.StringIO())
    return path


def specials(tmp_path):
    """A FIFO, a symlink to a precious file and (with the privilege) a character device, all inside tmp_path."""
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    os.mkfifo(tmp_path / "fifo")
    os.symlink(victim, tmp_path / "link.yaml")
    made = {"fifo": stat.S_ISFIFO, "link.yaml": stat.S_ISLNK}
    try:
        os.mknod(tmp_path / "null", stat.S_IFCHR | 0o666, os.makedev(1, 3))  # the numbers of /dev/null, in tmp
        made["null"] = stat.S_ISCHR
    except PermissionError:
        pass
    return victim, made


def test_export_refuses_devices_fifos_symlinks_the_index_and_an_empty_name(tmp_path, capsys):
    path = tmp_path / "z.yaml"
    path.write_text(OPT)
    execute(str(path), results_dir=tmp_path / "res", _simulate=zdt.TARGET, executor="serial",
               stream=io.StringIO())
    index = tmp_path / "res" / "z" / "index.sqlite"
    before = digest(index)
    victim, made = specials(tmp_path)
    targets = [str(tmp_path / name) for name in made] + [str(index), str(tmp_path / "res" / "z" / "trial.yaml")]
    for out in targets:
        assert main(["export", str(path), "--trial", "1", "--out", out, "--results", str(tmp_path / "res")]) == 2
        line = one_line(capsys)
        assert out in line and (".tmp" not in line), line
    for name, kind in made.items():
        assert kind(os.lstat(tmp_path / name).st_mode), f"{name} is what it was"
    assert victim.read_text() == "precious" and digest(index) == before
    assert not (tmp_path / "res" / "z" / "trial.yaml").exists()
    assert main(["export", str(path), "--trial", "1", "--out", "", "--results", str(tmp_path / "res")]) == 2
    assert one_line(capsys) == "--out: empty path; give a file name"
    assert main(["export", str(path), "--trial", "1", "--out", str(tmp_path / "t.yaml"),
                 "--results", str(tmp_path / "res")]) == 0
    assert (tmp_path / "t.yaml").read_text().startswith("# Trial 1 of study z")
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")) == []


def test_a_refused_target_is_refused_before_the_store_is_read(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(Exception, match="is not a regular file"):
        export(None, None, 0, tmp_path / "fifo")  # no study, no store: the target alone is judged


def test_claim_refuses_a_name_that_is_a_path_a_study_of_another_shape_and_a_binary_readme(
        tmp_path, study, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "README.md").write_text("intro\n<!-- paper_claim -->\n<!-- paper_claim -->\n")
    (tmp_path / "outside").mkdir()
    base = ["claim", "--results", str(tmp_path / "res"), "--page", "README.md"]
    assert main([*base, "../../outside/x"]) == 2
    assert "claim: NAME '../../outside/x': must match" in one_line(capsys)
    assert not list((tmp_path / "outside").iterdir()) and not (tmp_path / "x.csv").exists()
    assert main([*base, "s"]) == 2
    line = one_line(capsys)
    assert "not a paper_claim study" in line and "scenario.road.ramp_mm" in line
    (tmp_path / "bin.md").write_bytes(os.urandom(64) + b"\xff\xfe")
    assert main([*base, "s", "--page", "bin.md"]) == 2
    assert "claim: --page bin.md: not UTF-8 text" in one_line(capsys)
    real = tmp_path / "real.md"
    real.write_text("intro\n<!-- paper_claim -->\n<!-- paper_claim -->\n")
    os.symlink(real, tmp_path / "linked.md")
    assert main([*base, "s", "--page", "linked.md"]) == 2
    assert "linked.md: is a symlink" in one_line(capsys)
    assert (tmp_path / "linked.md").is_symlink() and real.read_text().count("paper_claim") == 2


def test_report_refuses_a_symlinked_report_folder_and_a_symlinked_results_folder(tmp_path, study, capsys):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    folder = tmp_path / "res" / "s"
    os.symlink(elsewhere, folder / "report")
    assert main(["report", "s", "--results", str(tmp_path / "res")]) == 2
    assert "report is a symlink" in one_line(capsys)
    os.unlink(folder / "report")
    os.rename(folder, tmp_path / "real_s")
    os.symlink(tmp_path / "real_s", folder)
    assert main(["report", "s", "--results", str(tmp_path / "res")]) == 2
    assert "s is a symlink" in one_line(capsys)
    assert not list(elsewhere.iterdir()) and not (tmp_path / "real_s" / "report").exists()


def test_rerun_refuses_an_existing_file_as_out_and_a_symlinked_rerun_folder(tmp_path, study, capsys):
    from suspension import load_results

    run_id = load_results("s", tmp_path / "res")["run_id"][0]
    (tmp_path / "file.txt").write_text("mine")
    assert main(["rerun", "s", run_id[:8], "--out", str(tmp_path / "file.txt"),
                 "--results", str(tmp_path / "res")]) == 2
    assert "exists and is not a folder" in one_line(capsys)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    os.symlink(elsewhere, tmp_path / "res" / "s" / "rerun")
    assert main(["rerun", "s", run_id[:8], "--results", str(tmp_path / "res")]) == 2
    assert "rerun is a symlink" in one_line(capsys)
    assert (tmp_path / "file.txt").read_text() == "mine" and not list(elsewhere.iterdir())


def test_temporaries_of_a_dead_writer_are_listed_by_gc_check_and_removed_by_the_next_run(tmp_path, study, capsys):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True).stdout.strip()
    folder = tmp_path / "res" / "s"
    stale = [folder / f".timeseries.parquet.{dead}.0123456789ab.tmp",
             folder / "timeseries" / f".x.parquet.{dead}.ba9876543210.tmp"]
    for path in stale:
        path.write_bytes(b"\0" * 4096)
    live = folder / f".runs.parquet.{os.getpid()}.aaaaaaaaaaaa.tmp"  # a writer still at work keeps its file
    live.write_bytes(b"x")
    assert main(["gc", str(study), "--results", str(tmp_path / "res"), "--check"]) == 1
    out = capsys.readouterr().out
    assert "2 temporary file(s) (8 kB) left by a process that died" in out
    assert all(p.exists() for p in stale), "check changes nothing"
    summary = execute(str(study), results_dir=tmp_path / "res", _simulate=fake.TARGET, executor="serial",
                         stream=io.StringIO())
    assert f"{folder}: 2 temporary file(s) (8 kB) left by a process that died -> removed" in summary["quarantined"]
    assert not any(p.exists() for p in stale) and live.exists()
    stale[0].write_bytes(b"\0")
    assert main(["gc", str(study), "--results", str(tmp_path / "res")]) == 0
    assert "1 temporary file(s)" in capsys.readouterr().out and not stale[0].exists()


def test_a_results_folder_given_with_a_tilde_is_the_same_for_the_writer_and_the_reader(tmp_path, monkeypatch):
    from suspension import load_results

    home, work = tmp_path / "home", tmp_path / "work"
    home.mkdir()
    work.mkdir()
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.chdir(work)
    path = tmp_path / "s.yaml"
    path.write_text(STUDY)
    for given, env in (("~/sres", None), (None, "~")):
        if env:
            monkeypatch.setenv("SUSPENSION_RESULTS", env)
        summary = execute(str(path), results_dir=given, _simulate=fake.TARGET, executor="serial",
                             stream=io.StringIO())
        root = home / "sres" if given else home
        assert summary["table"] == str(root / "s" / "runs.parquet") and len(load_results("s", given)) == 2
        again = execute(str(path), results_dir=given, _simulate=fake.TARGET, executor="serial",
                           stream=io.StringIO())
        assert again["runs_executed"] == 0
    assert not (work / "~").exists()


@pytest.mark.parametrize("argv", [["curves", "eccentric", "--out", "{out}.csv"],
                                  ["curves", "eccentric", "--plot", "{out}.png"],
                                  ["check", "eccentric", "--out", "{out}.csv"],
                                  ["animate", "eccentric", "--out", "{out}.gif"]])
def test_every_out_of_the_commands_refuses_a_fifo_and_a_symlink(tmp_path, capsys, argv):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    for kind in ("fifo", "link"):
        out = tmp_path / kind
        suffix = argv[-1].rpartition(".")[2]
        target = out.with_name(f"{kind}.{suffix}")
        if kind == "fifo":
            os.mkfifo(target)
        else:
            os.symlink(victim, target)
        code = main([a.replace("{out}", str(out)) for a in argv])
        assert code == 2, capsys.readouterr()
        line = capsys.readouterr().err.strip().splitlines()[-1]
        assert str(target) in line and ("symlink" in line or "regular file" in line), line
        assert stat.S_ISFIFO(os.lstat(target).st_mode) if kind == "fifo" else target.is_symlink()
    assert victim.read_text() == "precious"
