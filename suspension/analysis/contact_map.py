"""Where a bump road keeps tire contact: minimum tire load over ramp length and speed.

A contact map is a study whose design varies ``scenario.road.ramp_mm`` and
``scenario.speed_kmh`` (studies/contact_map.yaml); the response is
``tire_load_min_ratio``, the run's minimum tire load over its static load.
The Leyni bench asks for contact with margin: a minimum of at least
:data:`CONTACT_RATIO` of the static load, for every suspension and every
spring rate the map holds, at the bench speed. :func:`shortest_ramp` is the
shortest ramp of the map that meets it with every longer ramp meeting it too,
which is how the shipped ``leyni`` scenario's ramp was chosen.

The spring level of a row is its spring-rate factor against that factor's
most common level (the template's own value in the shipped map), in %.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suspension.core import names as display
from suspension.analysis.table import OK, mask_foreign_factors
from suspension.core.out_files import write_figure

RAMP = "scenario.road.ramp_mm"
SPEED = "scenario.speed_kmh"
RATIO = "tire_load_min_ratio"
#: Minimum tire load the bench must keep, as a share of the static load.
CONTACT_RATIO = 0.15
BENCH_SPEED_KMH = 45.0


def applies(runs: pd.DataFrame) -> bool:
    """True when the table is a contact map: ramp and speed vary and the ratio is there."""
    return all(c in runs.columns for c in (RAMP, SPEED, RATIO)) and runs[RAMP].nunique() > 1


def _spring_pct(runs: pd.DataFrame) -> pd.Series:
    """Each row's spring rate against its factor's most common level, in % (0 without one)."""
    pct = pd.Series(0.0, index=runs.index)
    cols = [c for c in runs.columns if isinstance(c, str) and ".spring.rate" in c]
    for c in cols:
        values = pd.to_numeric(runs[c], errors="coerce")
        if values.notna().sum() == 0:
            continue
        nominal = values.mode().iloc[0]
        # the first rate column of a row's own suspension decides (the reference's two rates move together)
        take = values.notna() & (pct == 0.0)
        pct[take] = (100.0 * (values[take] / nominal - 1.0)).round(1)
    return pct


def contact_table(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per ok run: suspension, speed, spring level, ramp, minimum load ratio, lift-off.

    Returns
    -------
    pandas.DataFrame
        Columns ``suspension, speed_kmh, spring_pct, ramp_mm, tire_load_min_ratio,
        tire_load_min_N, liftoff_s``, sorted; failed runs are left out (the report's
        status section counts them).
    """
    ok = mask_foreign_factors(runs[runs["status"] == OK])
    out = pd.DataFrame({"suspension": ok["suspension"].astype(str), "speed_kmh": ok[SPEED].astype(float),
                        "spring_pct": _spring_pct(ok), "ramp_mm": ok[RAMP].astype(float),
                        RATIO: ok[RATIO].astype(float), "tire_load_min_N": ok["tire_load_min_N"].astype(float),
                        "liftoff_s": ok["liftoff_s"].astype(float)})
    order = {name: i for i, name in enumerate(dict.fromkeys(out["suspension"]))}  # the study's order
    out["_order"] = out["suspension"].map(order)
    out = out.sort_values(["_order", "speed_kmh", "spring_pct", "ramp_mm"]).drop(columns="_order")
    return out.reset_index(drop=True)


def shortest_ramp(table: pd.DataFrame, speed_kmh: float = BENCH_SPEED_KMH,
                  ratio: float = CONTACT_RATIO) -> float:
    """Shortest ramp (mm) at ``speed_kmh`` where every row of it and of every longer ramp keeps ``ratio``.

    Parameters
    ----------
    table : DataFrame
        :func:`contact_table`.
    speed_kmh : float
        Bench speed [km/h].
    ratio : float
        Minimum tire load over the static load that counts as contact kept.

    Returns
    -------
    float
        The ramp [mm], NaN when no ramp of the map qualifies.
    """
    at = table[np.isclose(table["speed_kmh"], speed_kmh)]
    worst = at.groupby("ramp_mm")[RATIO].min().sort_index()
    good = worst >= ratio
    best = math.nan
    for ramp in reversed(worst.index):
        if not good[ramp]:
            break
        best = float(ramp)
    return best


def contact_map_plot(table: pd.DataFrame, path, ratio: float = CONTACT_RATIO) -> str:
    """Minimum tire load over the static load against ramp length, one panel per suspension.

    One line per speed (solid at the template's spring rate, dashed and dotted
    at the other spring levels), the ``ratio`` line in red. Returns the path.
    """
    names = list(dict.fromkeys(table["suspension"]))
    fig = Figure(figsize=(5.2 * len(names), 4.2))
    axes = [fig.add_subplot(1, len(names), i + 1) for i in range(len(names))]
    speeds = sorted(table["speed_kmh"].unique())
    colours = dict(zip(speeds, ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown"] * 4))
    styles: dict[float, str] = {}
    for ax, name in zip(axes, names):
        for (speed, spring), g in table[table["suspension"] == name].groupby(["speed_kmh", "spring_pct"]):
            style = "-" if not spring else styles.setdefault(spring, ["--", ":", "-."][len(styles) % 3])
            label = f"{speed:g} km/h" + (f", spring {spring:+g} %" if spring else "")
            ax.plot(g["ramp_mm"], g[RATIO], style, marker="o", ms=3, color=colours[speed], label=label)
        ax.axhline(ratio, color="tab:red", lw=1)
        ax.text(ax.get_xlim()[0], ratio, f" {100 * ratio:g} % of the static load", color="tab:red",
                va="bottom", fontsize=8)
        ax.set_title(name)
        ax.set_xlabel(display.label(RAMP))
        ax.set_ylabel(display.label(RATIO))
        ax.set_ylim(bottom=-0.03)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("Tire contact on the bump road (ramp up = ramp down): 0 means the tire lifts off",
                 fontsize=10.5)
    fig.tight_layout()
    write_figure(fig, path, 90)
    return str(path)


def add_section(page, out, runs: pd.DataFrame) -> None:
    """The report's "Tire contact" section (figure, map table, chosen ramp), when the study is a map."""
    from suspension.analysis import html as h

    if not applies(runs):
        return
    table = contact_table(runs)
    s = page.section("Tire contact")
    contact_map_plot(table, out / "contact_map.png")
    s.append(h.image(out / "contact_map.png", "minimum tire load over static load against ramp length"))
    wide = table.pivot_table(index=["speed_kmh", "spring_pct", "ramp_mm"], columns="suspension",
                             values=[RATIO, "liftoff_s"]).reset_index()
    heads = {"speed_kmh": "speed [km/h]", "spring_pct": "spring rate [%]", "ramp_mm": "ramp [mm]",
             RATIO: "min. tire load / static,", "liftoff_s": "lift-off [s],"}
    wide.columns = [" ".join(heads.get(str(p), str(p)) for p in c if p != "").strip() for c in wide.columns]
    s.append(h.table(wide, float_format="{:.3g}"))
    ramp = shortest_ramp(table)
    verdict = (f"shortest ramp keeping >= {100 * CONTACT_RATIO:g} % of the static load at {BENCH_SPEED_KMH:g} km/h "
               f"for every suspension and spring level (and every longer ramp): "
               + (f"{ramp:g} mm" if not math.isnan(ramp) else "none of the map's ramps"))
    s.append(h.para(verdict))
