"""Progress of an optimisation on stderr: trials done, feasible share, front size, ETA.

One line per batch (a batch is told at once, so nothing changes in between),
throttled to one every 10 s on long runs except the last, like a study's progress.
"""
from __future__ import annotations

import sys
import time

_EVERY_S = 10.0


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class TrialProgress:
    """Call :meth:`batch` after each told batch, :meth:`close` at the end."""

    def __init__(self, total: int, label: str, stream=None):
        self.total, self.label = total, label
        self.stream = stream if stream is not None else sys.stderr
        self.start = self._last = time.monotonic()
        self.simulated = 0
        self.text = ""

    def ran(self) -> None:
        """One multibody run finished (cached and rejected trials cost none)."""
        self.simulated += 1

    def batch(self, done: int, feasible: int, front: int) -> None:
        now = time.monotonic()
        elapsed = now - self.start
        eta = elapsed / done * (self.total - done) if done else float("nan")
        self.text = (f"{self.label}: {done}/{self.total} trials, {100.0 * feasible / done:.0f} % feasible, "
                     f"front {front}, {self.simulated} simulated, {_clock(elapsed)} elapsed, ETA {_clock(eta)}")
        if done == self.total or now - self._last >= _EVERY_S or done == 0:
            self._last = now
            print(self.text, file=self.stream, flush=True)

    def close(self) -> None:
        pass
