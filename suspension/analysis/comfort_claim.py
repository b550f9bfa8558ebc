"""The comfort comparison's blocks for the docs: each Δ with the damping matched at the wheel and not.

A comfort study (a free frame: ``frame_acc_wk_rms_ms2`` has values) that runs the
reference, the eccentric and ``eccentric_match_wheel`` (the eccentric with
``damper.match: wheel``) answers whether the eccentric's comfort gain is its curve
or its lower damping at the wheel. :func:`comfort_claim_table` has one row per
design point and suspension against the reference (mean over the replicate roads,
paired Δ % and its 95 % half width by :func:`.replicates.replicate_summary`; an
unreplicated study is one replicate: no interval); :func:`markdown_block` is the
docs page's table and :func:`summary_block` the README's sentence. ``suspension
claim NAME`` writes both between ``<!-- comfort:NAME -->`` and
``<!-- comfort:NAME:summary -->`` markers.
"""
from __future__ import annotations

import math

import pandas as pd

from suspension.analysis.replicate_stats import REFERENCE, replicate_summary

#: The responses of the block: frame comfort and the tire's road holding.
RESPONSES = {"frame_acc_wk_rms_ms2": "Wk RMS", "frame_vdv_ms175": "VDV", "tire_load_dlc": "DLC"}
#: Point factors shown, in this order, with their headings.
FACTORS = {"scenario.road.class": "class", "scenario.speed_kmh": "speed [km/h]"}
MATCHED = "eccentric_match_wheel"
ECCENTRIC = "eccentric"


def applies(runs: pd.DataFrame) -> bool:
    """A free frame's comfort, the reference and the eccentric both with and without matched damping."""
    return ("frame_acc_wk_rms_ms2" in runs.columns and runs["frame_acc_wk_rms_ms2"].notna().any()
            and {REFERENCE, ECCENTRIC, MATCHED} <= set(runs["suspension"].astype(str)))


def markers(name: str) -> tuple[str, str]:
    """(the docs page's table marker, the README's sentence marker) of study ``name``."""
    return f"<!-- comfort:{name} -->", f"<!-- comfort:{name}:summary -->"


def comfort_claim_table(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per (design point, suspension other than the reference), see the module doc.

    Columns: the point's factors of :data:`FACTORS` present, ``suspension``, and per
    response R of :data:`RESPONSES`: ``ref_R`` and ``R`` (means over the replicates),
    ``d_R_pct`` (paired Δ %) and ``d_R_half_pct`` (its 95 % half width; NaN unreplicated),
    and ``replicates`` (the study's number of roads per point, for the summary's words).
    """
    if "replicate" not in runs.columns:
        runs = runs.assign(replicate=0)
    replicates = int(runs["replicate"].nunique())
    factors = [f for f in FACTORS if f in runs.columns]
    merged = None
    for response in RESPONSES:
        s = replicate_summary(runs, response)
        ref = s[s["suspension"] == REFERENCE].set_index("point")["mean"]
        other = s[s["suspension"] != REFERENCE].copy()
        other[f"ref_{response}"] = other["point"].map(ref)
        other = other.rename(columns={"mean": response, "delta_pct": f"d_{response}_pct"})
        other[f"d_{response}_half_pct"] = (other["delta_ci_high_pct"] - other["delta_ci_low_pct"]) / 2
        keep = ["point", "suspension", *factors, f"ref_{response}", response, f"d_{response}_pct",
                f"d_{response}_half_pct"]
        part = other[keep]
        merged = part if merged is None else merged.merge(part, on=["point", "suspension", *factors])
    assert merged is not None
    order = {ECCENTRIC: 0, MATCHED: 1}
    merged = merged.assign(_s=merged["suspension"].map(lambda s: order.get(s, 2)))
    sort = [f for f in factors] + ["_s", "suspension"]
    if "scenario.speed_kmh" in factors:  # slow to fast within a class
        merged["scenario.speed_kmh"] = merged["scenario.speed_kmh"].astype(float)
    merged = merged.sort_values(sort).drop(columns=["_s", "point"]).reset_index(drop=True)
    return merged.assign(replicates=replicates)


def _sig(x: float) -> str:
    """Three significant digits."""
    return f"{x:#.3g}".rstrip(".") if math.isfinite(x) else "–"


def _delta(d: float, half: float) -> str:
    if not math.isfinite(d):
        return "–"
    text = f"{d:+.1f}" + (f" ± {half:.1f}" if math.isfinite(half) else "")
    return text + " %"


def markdown_block(table: pd.DataFrame) -> str:
    """The docs page's table: per point and suspension, each response's means and its paired Δ %."""
    factors = [f for f in FACTORS if f in table.columns]
    head = [FACTORS[f] for f in factors] + ["suspension"]
    for label in RESPONSES.values():
        head += [f"{label} ref / this", f"Δ {label}"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        cells = [f"{r[f]:g}" if isinstance(r[f], float) else str(r[f]) for f in factors] + [str(r["suspension"])]
        for m in RESPONSES:
            cells += [f"{_sig(r[f'ref_{m}'])} / {_sig(r[m])}", _delta(r[f"d_{m}_pct"], r[f"d_{m}_half_pct"])]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _span(values) -> str:
    lo, hi = float(min(values)), float(max(values))
    text = f"{lo:+.1f} %" if round(lo, 1) == round(hi, 1) else f"{lo:+.1f} to {hi:+.1f} %"
    return text.replace("-", "−")


def _where(table: pd.DataFrame, name: str, replicates: int) -> str:
    parts = []
    if "scenario.road.class" in table.columns:
        parts.append("ISO 8608 class " + ", ".join(str(c) for c in sorted(table["scenario.road.class"].unique())))
    if "scenario.speed_kmh" in table.columns:
        parts.append(", ".join(f"{v:g}" for v in sorted(table["scenario.speed_kmh"].unique())) + " km/h")
    parts.append(f"{replicates} roads each" if replicates > 1 else "one run each")
    return f"In `{name}` ({'; '.join(parts)})"


def summary_block(table: pd.DataFrame, name: str) -> str:
    """The README's sentence: the eccentric's Wk RMS Δ with and without the damping matched at the wheel."""
    d, replicates = "d_frame_acc_wk_rms_ms2_pct", int(table["replicates"].max())
    ecc, matched = table[table["suspension"] == ECCENTRIC], table[table["suspension"] == MATCHED]
    return (f"{_where(table, name, replicates)}: the eccentric's Wk-weighted frame acceleration is "
            f"{_span(ecc[d])} against the reference, and {_span(matched[d])} with its damping matched at "
            "the wheel (`damper.match: wheel`).\n")
