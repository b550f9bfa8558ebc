"""Progress lines: the first finished run is reported at once (an ETA within seconds), then throttled."""
from __future__ import annotations

import io

from suspension.study.run import progress as progress_module
from suspension.study.run.progress import Progress


def test_first_run_the_early_line_then_every_ten_percent():
    out = io.StringIO()
    progress = Progress(200, "s", out)
    progress.update("ok")
    lines = out.getvalue().splitlines()
    assert len(lines) == 1 and lines[0].startswith("s: 1/200 runs, 0 failed") and "ETA ?" not in lines[0]
    for _ in range(progress_module.EARLY_LINE_AT - 1):
        progress.update("ok")
    assert out.getvalue().splitlines()[-1].startswith(f"s: {progress_module.EARLY_LINE_AT}/200 runs")
    assert len(out.getvalue().splitlines()) == 2
    for _ in range(9):
        progress.update("ok")
    assert len(out.getvalue().splitlines()) == 2, "throttled until 10 %"
    progress.update("failed")
    lines = out.getvalue().splitlines()
    assert len(lines) == 3 and lines[2].startswith("s: 20/200 runs, 1 failed")


def test_eta_is_the_pace_since_the_first_run(monkeypatch):
    clock = [100.0]
    monkeypatch.setattr(progress_module.time, "monotonic", lambda: clock[0])
    out = io.StringIO()
    progress = Progress(21, "s", out)
    clock[0] += 5.0  # the workers' start, then the first run
    progress.update("ok")
    assert out.getvalue().splitlines()[0].endswith("ETA 0:01:40")  # 5 s a run so far: 20 x 5 s
    for _ in range(9):
        clock[0] += 0.5  # then one run every 0.5 s
        progress.update("ok")
    assert out.getvalue().splitlines()[-1].endswith("ETA 0:00:06"), "11 runs left at 0.5 s: 5.5 s"
