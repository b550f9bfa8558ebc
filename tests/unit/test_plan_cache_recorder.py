"""The plan cache's input recorder sees the planning thread's reads, and only those."""
from __future__ import annotations

import threading

from suspension.study.store.plan_cache import Recorder


def test_reads_of_other_threads_are_not_plan_inputs(tmp_path):
    # A Dask cluster left running in the process (its threads read files of their own)
    # made every later plan look changed, so the cached plan was never reused.
    mine, theirs = tmp_path / "mine.yaml", tmp_path / "theirs.log"
    mine.write_text("a: 1\n")
    theirs.write_text("x\n")
    with Recorder() as files:
        t = threading.Thread(target=theirs.read_text)
        t.start()
        t.join()
        mine.read_text()
    assert str(mine) in files and str(theirs) not in files


def test_kernel_files_are_never_plan_inputs(tmp_path):
    # /proc/PID/statm, read for a memory figure while planning, changes by itself and
    # made the stored plan look stale after a Dask test had run in the same process.
    from suspension.study.store.plan_cache import is_input

    (tmp_path / "t.yaml").write_text("a: 1\n")
    assert is_input(str(tmp_path / "t.yaml"))
    assert not is_input("/proc/self/statm") and not is_input(str(tmp_path / "m.py"))
