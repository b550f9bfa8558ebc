"""Replicates with common random numbers: the same road in replicate k at every point."""
from __future__ import annotations

import numpy as np

from .design import _is_int, _plain


def road_seed(base_seed: int, replicate_k: int) -> int:
    """Road seed of replicate ``k``, derived from ``base_seed`` and ``k`` only.

    It is the first 32-bit word of ``SeedSequence(base_seed, spawn_key=(k,))``,
    i.e. of ``SeedSequence(base_seed).spawn(...)[k]``: statistically
    independent streams per replicate, and a value small enough for any
    consumer's RNG (collisions between replicates are ~2**-32 unlikely).
    """
    seq = np.random.SeedSequence(base_seed, spawn_key=(replicate_k,))
    return int(seq.generate_state(1, dtype=np.uint32)[0])


def replicate(points: list[dict], replicates: int, base_seed: int) -> list[tuple[dict, int, int]]:
    """Repeat every point ``replicates`` times with common random numbers.

    Parameters
    ----------
    points : list of dict
        Design points from :func:`expand`.
    replicates : int
        Runs per point (>= 1).
    base_seed : int
        Non-negative study seed.

    Returns
    -------
    list of (point, replicate_k, road_seed)
        Point-major order (all replicates of point 0 first). Replicate ``k``
        gets the same :func:`road_seed` at every point, so points differ only
        by their factors, never by the road they drive.
    """
    replicates, base_seed = _plain(replicates), _plain(base_seed)
    if not _is_int(replicates) or replicates < 1:
        raise ValueError(f"replicates must be an integer >= 1, got {replicates!r}")
    if not _is_int(base_seed) or base_seed < 0:
        raise ValueError(f"base seed must be an integer >= 0, got {base_seed!r}")
    seeds = [road_seed(int(base_seed), k) for k in range(replicates)]
    return [(dict(p), k, seeds[k]) for p in points for k in range(replicates)]
