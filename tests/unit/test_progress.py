"""Progress lines: the first finished run is reported at once (an ETA within seconds), then throttled."""
from __future__ import annotations

import io

from suspension.study.progress import Progress


def test_first_run_then_every_ten_percent():
    out = io.StringIO()
    progress = Progress(100, "s", out)
    progress.update("ok")
    assert out.getvalue().splitlines() == [out.getvalue().splitlines()[0]]
    first = out.getvalue().splitlines()[0]
    assert first.startswith("s: 1/100 runs, 0 failed") and "ETA ?" not in first
    for _ in range(8):
        progress.update("ok")
    assert len(out.getvalue().splitlines()) == 1, "throttled until 10 %"
    progress.update("failed")
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and lines[1].startswith("s: 10/100 runs, 1 failed")
