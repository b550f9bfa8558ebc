"""The paper_claim findings in words, every number read from the claim table.

:func:`findings_block` is the "In plain words" list of the docs page
(docs/explanations/paper-claim.md) and :func:`summary_block` the README's paragraph;
``suspension claim`` writes both beside the table (:mod:`.claim`), so no figure
in them is copied by hand: a re-run that moves a number moves the text, and
``suspension claim --check`` fails until it is written back.
"""
from __future__ import annotations

import pandas as pd

SHIPPED_KINK_MM = 67.1
REFITTED_KINK_MM = 60.5
SAME, MATCHED, SCALED = "same damper", "same wheel damping", "same damper x 1.5"
ACC = (("wheel_acc_max_ms2", "|a|"), ("wheel_acc_up_max_ms2", "upward"), ("wheel_acc_down_max_ms2", "downward"))


def _row(table: pd.DataFrame, bump: str, damper: str, kg: float = 0.0, kink: float = SHIPPED_KINK_MM) -> pd.Series:
    hit = table[(table["bump"] == bump) & (table["damper"] == damper) & (table["extra_unsprung_kg"] == kg)
                & (table["rate_change_mm"] == kink)]
    if len(hit) != 1:
        raise ValueError(f"claim table: expected one row for {bump}, {damper}, +{kg:g} kg, {kink:g} mm; "
                         f"found {len(hit)}")
    return hit.iloc[0]


def _pct(value: float) -> str:
    return f"{value:+.1f} %".replace("-", "−")


def _d(r: pd.Series, metric: str) -> str:
    return _pct(r[f"d_{metric}_pct"])


def _acc(r: pd.Series) -> str:
    """The three acceleration peaks' Δ %: the paper does not say which one its 7 % is."""
    return ", ".join(f"{_d(r, m)} {label}" for m, label in ACC)


def _span(values) -> str:
    lo, hi = min(values), max(values)
    return f"{_pct(lo)} to {_pct(hi)}"


def _damping(r: pd.Series) -> str:
    """"14.1 % less" (or more) damping at the wheel of the eccentric than of the reference."""
    pct = 100.0 * (r["ecc_damping_wheel_bump_Ns_per_m"] / r["ref_damping_wheel_bump_Ns_per_m"] - 1.0)
    return f"{abs(pct):.1f} % {'less' if pct < 0 else 'more'}"


def _larger_peak(r: pd.Series) -> str:
    """Which signed peak the absolute one is, for both suspensions (its Δ is that peak's Δ)."""
    d_abs = r["d_wheel_acc_max_ms2_pct"]
    for metric, label in ACC[1:]:
        if d_abs == r[f"d_{metric}_pct"]:
            return f"the absolute peak is the {label} one"
    return "the absolute peak is the upward one for one suspension and the downward for the other"


def _rate2(r: pd.Series) -> str:
    depth = r["ref_spring_rate2_travel_max_mm"]
    return "never reached" if depth == 0.0 else f"{depth:.1f} mm"


def findings_block(table: pd.DataFrame) -> str:
    """The docs page's list under the table (markdown, ends with a newline)."""
    same = table[(table["damper"] == SAME) & (table["extra_unsprung_kg"] == 0.0)]
    ley, sharp = _row(table, "leyni", SAME), _row(table, "leyni_sharp", SAME)
    peaks = [c for c in table.columns if c.startswith("d_") and c.endswith("_pct")]
    kink_move = 0.0
    for (bump, kg, damper), g in table.groupby(["bump", "extra_unsprung_kg", "damper"]):
        if len(g) == 2:
            kink_move = max(kink_move, float((g[peaks].max() - g[peaks].min()).max()))
    ley_k2 = _row(table, "leyni", SAME, kink=REFITTED_KINK_MM)
    sharp_k2 = _row(table, "leyni_sharp", SAME, kink=REFITTED_KINK_MM)
    matched = _row(table, "leyni", MATCHED)
    scaled, sharp_scaled = _row(table, "leyni", SCALED), _row(table, "leyni_sharp", SCALED)
    both, heavy = _row(table, "leyni_sharp", SCALED, 3.0), _row(table, "leyni_sharp", SAME, 3.0)
    ley_heavy_scaled, ley_heavy = _row(table, "leyni", SCALED, 3.0), _row(table, "leyni", SAME, 3.0)
    linkage_kg = ley["ecc_unsprung_mass_eff_kg"] - ley["ref_unsprung_mass_eff_kg"]
    lines = [
        "- **With the paper's own assumption, the same damper, the claim is not reached** on either "
        f"bump: height above R0 {_span(same['d_wheel_height_above_r0_max_mm_pct'])}, acceleration |a| "
        f"{_span(same['d_wheel_acc_max_ms2_pct'])} over the four cases (the eccentric's higher lever "
        f"ratio at sag gives it {_damping(ley)} damping at the wheel).",
        "- **The rate change does not decide it**: moving the reference's into the bump range "
        f"({REFITTED_KINK_MM:g} mm) changes any Δ by at most {kink_move:.1f} points, because the "
        f"reference then runs only {ley_k2['ref_spring_rate2_travel_max_mm']:.1f} mm "
        f"({ley_k2['ref_spring_rate2_time_s']:.3f} s) into its second rate on `leyni` and "
        f"{sharp_k2['ref_spring_rate2_travel_max_mm']:.1f} mm ({sharp_k2['ref_spring_rate2_time_s']:.3f} s) "
        f"on `leyni_sharp` (as shipped: {_rate2(ley)} on `leyni`, {_rate2(sharp)} on `leyni_sharp`): "
        "once the WL curves must agree within 3.8 %, the kink is too small to matter.",
        f"- **The damping at the wheel decides it**: with it matched (`match: wheel`) the two are alike "
        f"(`leyni`: height {_d(matched, 'wheel_height_above_r0_max_mm')}, acceleration {_acc(matched)}).",
        "- **A 1.5 x stiffer damper on the eccentric** gives the height claim: "
        f"{_d(scaled, 'wheel_height_above_r0_max_mm')} above R0 on `leyni` (acceleration {_acc(scaled)}) and "
        f"{_d(sharp_scaled, 'wheel_height_above_r0_max_mm')} on `leyni_sharp` "
        f"(acceleration {_acc(sharp_scaled)}). It costs nothing in road holding on `leyni`: the eccentric's "
        f"minimum tire load is {scaled['ecc_tire_load_min_N']:.0f} against {scaled['ref_tire_load_min_N']:.0f} N, "
        f"its DLC {scaled['ecc_tire_load_dlc']:.3f} against {scaled['ref_tire_load_dlc']:.3f}.",
        "- **Both −13 % and −7 % together need tire lift-off and 3 kg more at the eccentric's wheel**: "
        f"on the sharp bump (where the tire lifts off, which the paper rules out) with the damper x 1.5 and "
        f"+3 kg, height {_d(both, 'wheel_height_above_r0_max_mm')}, acceleration {_acc(both)}; +3 kg alone "
        f"gives acceleration {_acc(heavy)} with height {_d(heavy, 'wheel_height_above_r0_max_mm')}. The "
        f"linkage itself adds {linkage_kg:.2f} kg of effective unsprung mass, not 3 kg. The cost is road "
        f"holding: lift-off grows from {both['ref_liftoff_s']:.3f} to {both['ecc_liftoff_s']:.3f} s, and on "
        f"`leyni` the same +3 kg drops the eccentric's minimum tire load to "
        f"{ley_heavy_scaled['ecc_tire_load_min_N']:.0f} N ({ley_heavy['ecc_tire_load_min_N']:.0f} N with the "
        "same damper).",
        "- **Which acceleration peak the paper's 7 % is, it does not say**; the three differ: with the "
        f"same damper on `leyni` {_acc(ley)} ({_larger_peak(ley)}).",
        "",
        f"The eccentric needs less shock travel per wheel travel ({ley['ecc_shock_travel_max_mm']:.1f} vs "
        f"{ley['ref_shock_travel_max_mm']:.1f} mm on `leyni`, {sharp['ecc_shock_travel_max_mm']:.1f} vs "
        f"{sharp['ref_shock_travel_max_mm']:.1f} mm on `leyni_sharp`), so the same damper gives it less "
        "damping at the wheel and slightly higher peaks.",
    ]
    return "\n".join(lines) + "\n"


def summary_block(table: pd.DataFrame) -> str:
    """The README's paragraph: the comparison under the paper's assumption and what decides it."""
    ley, matched = _row(table, "leyni", SAME), _row(table, "leyni", MATCHED)
    both = _row(table, "leyni_sharp", SCALED, 3.0)
    text = (
        "On the Leyni bench, with the paper's stated assumption (the same damper on both), the "
        f"eccentric's peaks come out slightly *higher* than the reference's (height above R0 "
        f"{_d(ley, 'wheel_height_above_r0_max_mm')}; acceleration {_acc(ley)}), not 13 % and 7 % lower as "
        f"the paper reports: its higher lever ratio gives it {_damping(ley)} damping at the "
        "wheel, and with the damping matched at the wheel (`damper.match: wheel`) the two are alike "
        f"(height {_d(matched, 'wheel_height_above_r0_max_mm')}, |a| {_d(matched, 'wheel_acc_max_ms2')}). "
        "Which acceleration peak the paper's 7 % is (|a|, upward or downward) it does not say. Both of its "
        "numbers together appear only on a bump where the tire lifts off, which the paper rules out, with a "
        "1.5 x stiffer damper and 3 kg more unsprung mass on the eccentric (height "
        f"{_d(both, 'wheel_height_above_r0_max_mm')}, |a| {_d(both, 'wheel_acc_max_ms2')})."
    )
    return text + "\n"


#: The bench table's rows: metric, what it is, how the paper reports it (the paper's own numbers).
BENCH_ROWS = (("wheel_height_above_r0_max_mm", "peak above the Fig. 10 road reference, R0",
               "−13 % (most plausibly this quantity)"),
              ("wheel_rise_max_mm", "peak rise above the static height", ""),
              ("wheel_acc_max_ms2", "peak wheel-centre acceleration, the larger of up and down", "−7 % (which peak, not said)"),
              ("wheel_acc_up_max_ms2", "peak upward", ""),
              ("wheel_acc_down_max_ms2", "peak downward", ""),
              ("tire_load_max_N", "peak tire load", ""))


def bench_block(table: pd.DataFrame) -> str:
    """Reference and eccentric on `leyni` and `leyni_sharp` with the same damper (model page)."""
    ley, sharp = _row(table, "leyni", SAME), _row(table, "leyni_sharp", SAME)
    head = ["", "reference", "eccentric", "difference", "`leyni_sharp` ref / ecc", "difference", "paper"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for metric, what, paper in BENCH_ROWS:
        cells = [f"`{metric}` ({what})", f"{ley[f'ref_{metric}']:.4g}", f"{ley[f'ecc_{metric}']:.4g}", _d(ley, metric),
                 f"{sharp[f'ref_{metric}']:.4g} / {sharp[f'ecc_{metric}']:.4g}", _d(sharp, metric), paper]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append(f"| `tire_load_min_N` | {ley['ref_tire_load_min_N']:.0f} | {ley['ecc_tire_load_min_N']:.0f} | "
                 f"| {sharp['ref_tire_load_min_N']:.0f} / {sharp['ecc_tire_load_min_N']:.0f} | | contact kept |")
    lines.append(f"| `liftoff_s` | {ley['ref_liftoff_s']:.3f} | {ley['ecc_liftoff_s']:.3f} | "
                 f"| {sharp['ref_liftoff_s']:.3f} / {sharp['ecc_liftoff_s']:.3f} | | |")
    return "\n".join(lines) + "\n"
