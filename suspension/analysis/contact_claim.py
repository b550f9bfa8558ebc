"""The contact map's blocks for the docs page: the table around the chosen ramp and what it says.

From :func:`.contact_map.contact_table` of ``studies/contact_map.yaml``:
:func:`markdown_block` is the minimum tire load over the static load at the
bench speed, per suspension and spring level, on the ramps around the shortest
one that keeps contact; :func:`findings_block` the sentences under it (the
chosen ramp, its worst case, the other speeds). ``suspension claim contact_map``
writes both between ``<!-- contact_map -->`` and ``<!-- contact_map:findings -->``
markers of docs/explanations/paper-claim.md, so none of their numbers is copied.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from suspension.analysis.contact_map import BENCH_SPEED_KMH, CONTACT_RATIO, RATIO, shortest_ramp

MARKER = "<!-- contact_map -->"
FINDINGS_MARKER = "<!-- contact_map:findings -->"
#: Ramps shown on either side of the chosen one, in the map's own steps.
SIDE = 2


def _at(table: pd.DataFrame, speed_kmh: float) -> pd.DataFrame:
    return table[np.isclose(table["speed_kmh"], speed_kmh)]


def _level(pct: float) -> str:
    """A spring level in %: "-10", "0", "+10"."""
    return f"{pct:+g}" if pct else "0"


def _shown_ramps(table: pd.DataFrame) -> list[float]:
    ramps = sorted(_at(table, BENCH_SPEED_KMH)["ramp_mm"].unique())
    best = shortest_ramp(table)
    if not math.isfinite(best):
        return [float(r) for r in ramps]
    i = ramps.index(best)
    return [float(r) for r in ramps[max(i - SIDE, 0):i + SIDE + 1]]


def markdown_block(table: pd.DataFrame) -> str:
    """The docs page's table at the bench speed: a row per suspension, its spring levels side by side."""
    at = _at(table, BENCH_SPEED_KMH)
    ramps = _shown_ramps(table)
    head = [f"ramp [mm] at {BENCH_SPEED_KMH:g} km/h", *[f"{r:g}" for r in ramps]]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for susp in dict.fromkeys(at["suspension"]):
        rows = at[at["suspension"] == susp]
        levels = sorted(rows["spring_pct"].unique())
        label = f"{susp}, spring " + " / ".join(_level(lv) for lv in levels) + " %"
        cells = []
        for r in ramps:
            by_level = rows[rows["ramp_mm"] == r].set_index("spring_pct")[RATIO]
            cells.append(" / ".join(f"{by_level[lv]:.3f}" if by_level[lv] else "0" for lv in levels))
        lines.append("| " + " | ".join([label, *cells]) + " |")
    return "\n".join(lines) + "\n"


def findings_block(table: pd.DataFrame) -> str:
    """The sentences under the table (markdown, ends with a newline)."""
    best = shortest_ramp(table)
    if not math.isfinite(best):
        return f"No ramp of the map keeps {100 * CONTACT_RATIO:g} % at {BENCH_SPEED_KMH:g} km/h for every row.\n"
    worst = _at(table, BENCH_SPEED_KMH)
    worst = worst[worst["ramp_mm"] == best].sort_values("tire_load_min_N").iloc[0]
    text = [f"So `leyni` has {best:g} mm ramps: the shortest that keeps at least {100 * CONTACT_RATIO:g} % of the static "
            f"load at {BENCH_SPEED_KMH:g} km/h for every suspension and spring level, at every longer ramp too; "
            f"the worst case there ({worst['suspension']}, spring {_level(worst['spring_pct'])} %) keeps "
            f"{worst['tire_load_min_N']:.0f} N."]
    for speed in sorted(set(table["speed_kmh"]) - {BENCH_SPEED_KMH}):
        at = _at(table, speed)
        ramp = shortest_ramp(table, speed)
        on_best = at[at["ramp_mm"] == best]
        said = (f"{ramp:g} mm ramps already keep it" if math.isfinite(ramp)
                else "no ramp of the map keeps it")
        lift = on_best["liftoff_s"].max()
        text.append(f"At {speed:g} km/h {said}; on {best:g} mm ramps the worst ratio is "
                    f"{on_best[RATIO].min():.3g}" + (f" (lift-off {lift:.3f} s)." if lift > 0 else "."))
    return " ".join(text) + "\n"
