"""The feasible Pareto front, kept as trials are told (progress, history after each batch, the end).

Optuna's ``best_trials`` deep-copies every trial on each call (a cost that grows
with the study, even once at the end), so the front is kept here
as trials are told, by Optuna's definition (a test holds the two equal): a
feasible trial no other feasible trial dominates (no worse in every
objective, better in one); equal values are both kept.
"""
from __future__ import annotations


class Front:
    """Add feasible trials with :meth:`add`; :attr:`numbers` are the current front's trials."""

    def __init__(self, directions: list[str]):
        self._signs = [1.0 if d == "min" else -1.0 for d in directions]
        self._members: dict[int, tuple[float, ...]] = {}

    def add(self, number: int, values: list[float]) -> None:
        v = tuple(s * x for s, x in zip(self._signs, values))
        for w in self._members.values():
            if all(a <= b for a, b in zip(w, v)) and w != v:
                return  # dominated
        self._members = {n: w for n, w in self._members.items()
                         if not (all(a <= b for a, b in zip(v, w)) and v != w)}
        self._members[number] = v

    @property
    def numbers(self) -> list[int]:
        """The front's trial numbers; with one objective only the first best (Optuna's ``best_trial``)."""
        out = sorted(self._members)
        return out[:1] if len(self._signs) == 1 else out

    def minimised(self, number: int) -> tuple[float, ...]:
        """A member's objective values, signed so that smaller is better in each."""
        return self._members[number]
