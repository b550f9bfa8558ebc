"""Replicates with common random numbers: the same road in replicate k at every point."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from suspension.study.design.factors import is_int, plain

if TYPE_CHECKING:
    from suspension.config.study.parse import Study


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
    replicates, base_seed = plain(replicates), plain(base_seed)
    if not is_int(replicates) or replicates < 1:
        raise ValueError(f"replicates must be an integer >= 1, got {replicates!r}")
    if not is_int(base_seed) or base_seed < 0:
        raise ValueError(f"base seed must be an integer >= 0, got {base_seed!r}")
    seeds = [road_seed(int(base_seed), k) for k in range(replicates)]
    return [(dict(p), k, seeds[k]) for p in points for k in range(replicates)]


# --- replicated studies -----------------------------------------------------
#: Road kinds drawn from a seed: the only ones a replicate can change.
RANDOM_ROADS = ("iso8608",)
SEED_FACTOR = "scenario.road.seed"


def count(study: Study) -> int | None:
    """``design.replicates`` of a study, or None when the design has none."""
    return (study.design or {}).get("replicates")


def check(study: Study) -> None:
    """Add the problems of ``design.replicates`` to ``study.problems``.

    A replicate differs from another only by its road seed, so a study on a
    deterministic road (bumps, step, sine) would repeat identical runs: that
    is an input error, not N copies. A factor on the road seed would fight the
    replicates for it, so it is one too.
    """
    from suspension.core.fields import Field

    n = count(study)
    if n is None:
        return
    text = Field(int, low=1).check(n)
    if text:
        study.problem(text, "design.replicates")
        return
    if study.scenario is not None:
        kind = study.scenario.road.get("kind")
        if kind not in RANDOM_ROADS:
            study.problem(f"needs a random road (road.kind: {' | '.join(RANDOM_ROADS)}), but scenario "
                          f"'{study.scenario.name}' drives a {kind!r} road: every replicate would be the "
                          "same run", "design.replicates")
    design = study.design or {}  # not None: it has replicates
    rows = design.get("rows")
    rows = rows if isinstance(rows, list) else []
    keys = [f"design.factors.{SEED_FACTOR}"] if SEED_FACTOR in (design.get("factors") or {}) else []
    keys += [f"design.rows[{i}].{SEED_FACTOR}" for i, r in enumerate(rows) if isinstance(r, dict) and SEED_FACTOR in r]
    for key in keys:
        study.problem("the road seed is set by design.replicates (common random numbers); "
                      "drop this factor or the replicates", key)


def planned(study: Study, points: list[dict]) -> list[tuple[int, dict, dict, dict]]:
    """What :func:`suspension.study.run.plan.plan` makes rows of, point-major.

    Returns ``(point index, point, scenario overrides, row keys)``: without
    replicates one entry per point and no extras; with N replicates N entries
    per point, each overriding ``road.seed`` with the replicate's
    :func:`road_seed` (derived from the scenario's own ``road.seed``, so the
    study's road is still chosen in the scenario) and adding the row keys
    ``replicate`` and ``road_seed``. The seed is in the run spec, hence in the run_id.
    """
    n = count(study)
    if n is None:
        return [(i, p, {}, {}) for i, p in enumerate(points)]
    base = int(study.scenario.road["seed"])
    return [(i // n, p, {"road.seed": seed}, {"replicate": k, "road_seed": seed})
            for i, (p, k, seed) in enumerate(replicate(points, n, base))]
