"""The feasible Pareto front, kept as trials are told (for progress and history after each batch).

Optuna's ``best_trials`` deep-copies every trial on each call (about 2 s at
3000 trials), too slow once per batch; the final front is still Optuna's
(:func:`.sampler.front_numbers`), and both follow the same definition:
a feasible trial no other feasible trial dominates (no worse in every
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
        return sorted(self._members)
