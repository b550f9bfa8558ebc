"""The paper's comparison (-13 % wheel height, -7 % wheel acceleration) against its unknowns.

:func:`claim_table` turns the result table of ``studies/paper_claim.yaml`` into one
row per design point: the point's assumptions (bump, the reference's rate change,
extra unsprung mass on the eccentric, the eccentric's damper), the wheel-load
error of that point's pair (the refitted reference against the eccentric), the
eccentric's Δ % of every peak metric against the reference at the same point
(:func:`suspension.core.delta.delta_table`) and both suspensions' road holding.
:func:`markdown_block` writes it for the docs page (docs/explanations/paper-claim.md), :func:`replace_block` puts it
between the ``<!-- paper_claim -->`` markers; :func:`page_blocks` and :func:`front_blocks` are every
block the docs page and the README hold, the table and its findings in words (:mod:`.claim_text`).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from suspension.core.delta import delta_table
from suspension.analysis.table import OK

MARKER = "<!-- paper_claim -->"
#: The docs page's findings in words and the README's paragraph (:mod:`.claim_text`), regenerated
#: with the table so that no number in them is copied by hand.
FINDINGS_MARKER = "<!-- paper_claim:findings -->"
SUMMARY_MARKER = "<!-- paper_claim:summary -->"
#: The model page's table of the two benches under the paper's assumption (the same damper).
BENCH_MARKER = "<!-- paper_claim:bench -->"
#: The peak metrics whose Δ % the claim is about, and their headings in the block.
#: The paper says "acceleration ~7 % lower" without saying which peak: |a|, up and down are all shown.
PEAKS = {"wheel_height_above_r0_max_mm": "Δ height above R0", "wheel_rise_max_mm": "Δ rise",
         "wheel_height_p2p_mm": "Δ p2p", "wheel_acc_max_ms2": "Δ acc (abs)", "wheel_acc_up_max_ms2": "Δ acc up",
         "wheel_acc_down_max_ms2": "Δ acc down", "tire_load_max_N": "Δ Fz max"}
HOLDING = ("tire_load_min_N", "tire_load_dlc", "liftoff_s")
#: How far the reference gets into its spring's second rate (the eccentric has one rate: NaN).
RATE2 = ("spring_rate2_travel_max_mm", "spring_rate2_time_s")
#: Columns the findings explain the deltas by: damping at the wheel, the linkage's own unsprung
#: mass and the shock travel (kept in the CSV, not in the table).
CONTEXT = ("damping_wheel_bump_Ns_per_m", "unsprung_mass_eff_kg", "shock_travel_max_mm")
RAMP, KINK = "scenario.road.ramp_mm", "reference.spring.rate_change_mm"
MASS, MATCH, SCALE = "eccentric.masses.wheel_kg", "eccentric.damper.match", "eccentric.damper.scale"
#: The factor columns a table must have to be read as the claim (those of studies/paper_claim.yaml).
FACTORS = (RAMP, KINK, MASS, MATCH, SCALE)
SHIPPED_WHEEL_KG = 14.7
BUMPS = {400.0: "leyni", 50.0: "leyni_sharp"}


def _damper(match, scale) -> str:
    label = "same wheel damping" if match == "wheel" else "same damper"
    return label if float(scale) == 1.0 else f"{label} x {float(scale):g}"


def pair_error_pct(reference_over: dict, eccentric_over: dict) -> float:
    """Max WL error (%) of the eccentric against the reference, both with the point's overrides.

    The 1 mm grid of ``suspension curves`` over the common travel, relative to the reference.
    """
    from suspension.config.templates import load_suspension
    from suspension.kinetostatics import solve
    from suspension.kinetostatics.curve_error import wheel_load_error

    ref = load_suspension("reference", reference_over).params
    ecc = load_suspension("eccentric", eccentric_over).params
    travel = min(ref["travel.wheel_travel_mm"], ecc["travel.wheel_travel_mm"])
    wt = np.linspace(0.0, travel, int(round(travel)) + 1)
    return 100.0 * wheel_load_error(solve(ref, wt), solve(ecc, wt))["max_rel"]


def _overrides(row: pd.Series, owner: str) -> dict:
    out = {}
    for col, value in row.items():
        if isinstance(col, str) and col.startswith(owner + ".") and not (isinstance(value, float) and np.isnan(value)):
            out[col.split(".", 1)[1]] = value.item() if hasattr(value, "item") else value
    return out


def claim_table(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per design point of a paper_claim result table (see module doc).

    Parameters
    ----------
    runs : DataFrame
        ``runs.parquet`` of the study (``point``, ``suspension``, factor columns, metrics).

    Returns
    -------
    DataFrame
        ``bump, rate_change_mm, extra_unsprung_kg, damper, kin_max_error_pct``, one
        ``d_<metric>_pct``, ``ref_<metric>`` and ``ecc_<metric>`` per :data:`PEAKS`, ``ref_`` / ``ecc_`` columns of
        :data:`HOLDING` and ``ref_`` columns of :data:`RATE2`, sorted by bump, rate change, mass and damper. Points
        whose pair is not ``ok`` are left out.
    """
    ok = runs[runs["status"] == OK]
    pair = ok.groupby("point")["suspension"].nunique()
    ok = ok[ok["point"].isin(pair[pair == 2].index)]
    delta = delta_table(ok, list(PEAKS), by="point")
    ref = ok[ok["suspension"] == "reference"].set_index("point")
    ecc = ok[ok["suspension"] == "eccentric"].set_index("point")
    d = delta[ok["suspension"] == "eccentric"].set_index("point")
    rows = []
    for point in sorted(ecc.index):
        e, r = ecc.loc[point], ref.loc[point]
        row = {"bump": BUMPS.get(float(e[RAMP]), f"{float(e[RAMP]):g} mm ramps"),
               "rate_change_mm": float(r[KINK]), "extra_unsprung_kg": round(float(e[MASS]) - SHIPPED_WHEEL_KG, 3),
               "damper": _damper(e[MATCH], e[SCALE]),
               "kin_max_error_pct": pair_error_pct(_overrides(r, "reference"), _overrides(e, "eccentric"))}
        row.update({f"d_{m}_pct": float(d.loc[point, m]) for m in PEAKS})
        for m in PEAKS:  # the values behind each Δ (the model page's bench table quotes them)
            row[f"ref_{m}"], row[f"ecc_{m}"] = float(r[m]), float(e[m])
        for m in HOLDING:
            row[f"ref_{m}"], row[f"ecc_{m}"] = float(r[m]), float(e[m])
        for m in RATE2:
            row[f"ref_{m}"] = float(r[m])
        for m in CONTEXT:  # what the findings explain the deltas by; NaN in a table made without them
            row[f"ref_{m}"], row[f"ecc_{m}"] = float(r.get(m, np.nan)), float(e.get(m, np.nan))
        rows.append(row)
    out = pd.DataFrame(rows)
    order = {"same damper": 0, "same wheel damping": 1}
    out["_d"] = out["damper"].map(lambda s: order.get(s, 2))
    out["_b"] = out["bump"].map(lambda s: list(BUMPS.values()).index(s) if s in BUMPS.values() else 9)
    out = out.sort_values(["_b", "rate_change_mm", "extra_unsprung_kg", "_d"], ascending=[True, False, True, True])
    return out.drop(columns=["_d", "_b"]).reset_index(drop=True)


def markdown_block(table: pd.DataFrame) -> str:
    """The docs page's table of the claim (Δ % to 1 decimal, loads to the newton)."""
    head = (["bump", "rate change [mm]", "ecc. +kg", "ecc. damper", "WL err. %"] + list(PEAKS.values())
            + ["ref. rate 2 depth [mm] / time [s]", "Fz min ref / ecc [N]", "DLC ref / ecc", "lift-off ref / ecc [s]"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        cells = [r["bump"], f"{r['rate_change_mm']:g}", f"{r['extra_unsprung_kg']:+g}", r["damper"],
                 f"{r['kin_max_error_pct']:.2f}"]
        cells += [f"{r[f'd_{m}_pct']:+.1f} %" for m in PEAKS]
        cells += [f"{r['ref_spring_rate2_travel_max_mm']:.1f} / {r['ref_spring_rate2_time_s']:.3f}"]
        cells += [f"{r['ref_tire_load_min_N']:.0f} / {r['ecc_tire_load_min_N']:.0f}",
                  f"{r['ref_tire_load_dlc']:.3f} / {r['ecc_tire_load_dlc']:.3f}",
                  f"{r['ref_liftoff_s']:.3f} / {r['ecc_liftoff_s']:.3f}"]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(lines) + "\n"


def replace_block(text: str, block: str, marker: str = MARKER) -> str:
    """``text`` with everything between the two ``marker`` lines replaced by ``block``.

    Raises
    ------
    ValueError
        Unless the text holds exactly two markers.
    """
    parts = text.split(marker)
    if len(parts) != 3:
        raise ValueError(f"expected two {marker} markers, found {len(parts) - 1}")
    return parts[0] + marker + "\n" + block + marker + parts[2]


def current_block(text: str, marker: str = MARKER) -> str:
    """What stands between the two ``marker`` lines now (ValueError unless there are exactly two)."""
    parts = text.split(marker)
    if len(parts) != 3:
        raise ValueError(f"expected two {marker} markers, found {len(parts) - 1}")
    return parts[1].lstrip("\n")


def page_blocks(table: pd.DataFrame) -> dict[str, str]:
    """The docs page's blocks by marker: the table and the findings in words."""
    from suspension.analysis.claim_text import findings_block

    return {MARKER: markdown_block(table), FINDINGS_MARKER: findings_block(table)}


def bench_blocks(table: pd.DataFrame) -> dict[str, str]:
    """The model page's blocks by marker: both suspensions on both benches with the same damper."""
    from suspension.analysis.claim_text import bench_block

    return {BENCH_MARKER: bench_block(table)}


def front_blocks(table: pd.DataFrame) -> dict[str, str]:
    """The README's blocks by marker: the paragraph on what the comparison shows."""
    from suspension.analysis.claim_text import summary_block

    return {SUMMARY_MARKER: summary_block(table)}
