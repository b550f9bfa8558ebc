"""Progress on stderr: of a study's runs (:class:`Progress`) and of an optimisation's trials (:class:`TrialProgress`).

A study shows a bar on a terminal, plain lines in a log.

Both show finished/total, failures and an ETA. Plain lines are throttled (every
10 % or 10 s, whichever comes first) so that a nightly log stays readable; the
first finished run and the :data:`EARLY_LINE_AT`-th always get one, so that a log shows
an ETA within seconds. From the second finished run on, the ETA is the pace since the
first one: the workers' start (before any run can finish) is not a run's cost.
"""
from __future__ import annotations

import sys
import time

_PLAIN_EVERY_S = 10.0
#: A plain line at this many finished runs too: the first pace without the workers' start.
EARLY_LINE_AT = 10


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class Progress:
    """Call :meth:`update` once per finished run, :meth:`close` at the end."""

    def __init__(self, total: int, label: str, stream=None):
        self.total, self.label = total, label
        self.stream = stream if stream is not None else sys.stderr
        self.done = self.failed = 0
        self.start = time.monotonic()
        self._first: float | None = None  # when the first run finished
        self._last_line = self.start
        self._last_pct = 0
        self._bar = None
        if total and getattr(self.stream, "isatty", lambda: False)():
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc=label, file=self.stream, unit="run", dynamic_ncols=True)

    def update(self, status: str) -> None:
        self.done += 1
        if status not in ("ok", "infeasible"):
            self.failed += 1
        if self._bar is not None:
            self._bar.set_postfix_str(f"{self.failed} failed", refresh=False)
            self._bar.update(1)
            return
        now = time.monotonic()
        if self._first is None:
            self._first = now
        pct = 100 * self.done // self.total
        if (self.done in (1, EARLY_LINE_AT, self.total) or pct >= self._last_pct + 10
                or now - self._last_line >= _PLAIN_EVERY_S):
            self._last_line, self._last_pct = now, pct - pct % 10  # the next line at the next 10 % mark
            print(self.line(), file=self.stream, flush=True)

    def line(self) -> str:
        now = time.monotonic()
        elapsed = now - self.start
        left = self.total - self.done
        if self.done >= 2 and self._first is not None and now > self._first:
            eta = (now - self._first) / (self.done - 1) * left
        else:
            eta = elapsed / self.done * left if self.done else float("nan")
        eta_text = _clock(eta) if self.done else "?"
        return (f"{self.label}: {self.done}/{self.total} runs, {self.failed} failed, "
                f"{_clock(elapsed)} elapsed, ETA {eta_text}")

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None


class TrialProgress:
    """An optimisation's trials done, feasible share, front size and ETA: :meth:`batch` after each told batch.

    One line per batch (a batch is told at once, so nothing changes in between),
    throttled like a study's plain lines except the first and the last.
    """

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
        if done == self.total or now - self._last >= _PLAIN_EVERY_S or done == 0:
            self._last = now
            print(self.text, file=self.stream, flush=True)

    def close(self) -> None:
        pass
