"""The paper_claim block: its numbers, its Δ % and the docs page that must show them."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.claim import (FINDINGS_MARKER, MARKER, SUMMARY_MARKER, bench_blocks, claim_table,
                                       current_block, front_blocks, markdown_block, page_blocks, replace_block)

ROOT = Path(__file__).resolve().parents[2]
PAGE = "docs/explanations/paper-claim.md"


def test_docs_blocks_are_the_commands_output():
    """`suspension claim` wrote claims/paper_claim.csv, the docs page's table and findings and the
    README's paragraph from one table: a hand edit of any, or a re-run whose numbers were not
    written back, fails here."""
    table = pd.read_csv(ROOT / "claims" / "paper_claim.csv")
    assert len(table) == 24  # 2 bumps x 2 rate changes x 2 masses x 3 dampers
    page = (ROOT / PAGE).read_text(encoding="utf-8")
    assert current_block(page) == markdown_block(table)
    for marker, block in page_blocks(table).items():
        assert current_block(page, marker) == block, marker
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for marker, block in front_blocks(table).items():
        assert current_block(readme, marker) == block, marker
    model = (ROOT / "docs" / "explanations" / "model.md").read_text(encoding="utf-8")
    for marker, block in bench_blocks(table).items():
        assert current_block(model, marker) == block, marker


def test_the_claims_three_accelerations_and_second_rate_travel_are_shown():
    """The paper does not say which peak its 7 % is: the table and the text show all three."""
    table = pd.read_csv(ROOT / "claims" / "paper_claim.csv")
    block = markdown_block(table)
    assert all(h in block.splitlines()[0] for h in ("Δ acc (abs)", "Δ acc up", "Δ acc down", "rate 2 depth"))
    words = page_blocks(table)[FINDINGS_MARKER] + front_blocks(table)[SUMMARY_MARKER]
    assert "does not say" in words and "|a|" in words and "upward" in words and "downward" in words
    # the shipped reference never reaches its rate change on the bumps; refitted to 60.5 mm it does
    shipped = table[table["rate_change_mm"] == 67.1]
    refitted = table[table["rate_change_mm"] == 60.5]
    assert (shipped["ref_spring_rate2_travel_max_mm"] == 0.0).all()
    assert (refitted["ref_spring_rate2_travel_max_mm"] > 0.0).all() and (refitted["ref_spring_rate2_time_s"] > 0).all()


def _runs() -> pd.DataFrame:
    rows = []
    for point, (ramp, kink, kg) in enumerate([(400.0, 67.1, 14.7), (50.0, 60.5, 17.7)]):
        ref_acc, ecc_acc = 100.0 + point, 93.0 + point
        for s, acc in (("reference", ref_acc), ("eccentric", ecc_acc)):
            ref = s == "reference"
            rows.append({"point": point, "suspension": s, "scenario.road.ramp_mm": ramp,
                         "reference.spring.rate_change_mm": kink if ref else np.nan,
                         "reference.spring.rate2_N_per_mm": (209.5 if kink == 67.1 else 154.8) if ref else np.nan,
                         "reference.spring.preload_mm": (17.4 if kink == 67.1 else 16.9) if ref else np.nan,
                         "eccentric.masses.wheel_kg": np.nan if ref else kg,
                         "eccentric.damper.match": None if ref else "wheel",
                         "eccentric.damper.scale": np.nan if ref else 1.5,
                         "wheel_height_above_r0_max_mm": 20.0 if ref else 17.4, "wheel_rise_max_mm": 30.0,
                         "wheel_height_p2p_mm": 40.0, "wheel_acc_max_ms2": acc, "tire_load_max_N": 5000.0,
                         "wheel_acc_up_max_ms2": acc / 2, "wheel_acc_down_max_ms2": acc,
                         "spring_rate2_travel_max_mm": (0.0 if kink == 67.1 else 0.9) if ref else np.nan,
                         "spring_rate2_time_s": (0.0 if kink == 67.1 else 0.04) if ref else np.nan,
                         "tire_load_min_N": 600.0 if ref else 0.0, "tire_load_dlc": 0.2, "liftoff_s": 0.0,
                         "status": "ok"})
    return pd.DataFrame(rows)


def _full_runs() -> pd.DataFrame:
    """All 24 points of studies/paper_claim.yaml (the findings name several), made-up values."""
    rows = []
    levels = [(ramp, kink, kg, match, scale) for ramp in (400.0, 50.0) for kink in (67.1, 60.5)
              for kg in (14.7, 17.7) for match, scale in (("none", 1.0), ("wheel", 1.0), ("none", 1.5))]
    for point, (ramp, kink, kg, match, scale) in enumerate(levels):
        for s in ("reference", "eccentric"):
            ref = s == "reference"
            acc = 100.0 if ref else 100.0 - 4.0 * (scale - 1.0) * 10 - (kg - 14.7)
            rows.append({"point": point, "suspension": s, "scenario.road.ramp_mm": ramp,
                         "reference.spring.rate_change_mm": kink if ref else np.nan,
                         "reference.spring.rate2_N_per_mm": (209.5 if kink == 67.1 else 154.8) if ref else np.nan,
                         "reference.spring.preload_mm": (17.4 if kink == 67.1 else 16.9) if ref else np.nan,
                         "eccentric.masses.wheel_kg": np.nan if ref else kg,
                         "eccentric.damper.match": None if ref else match,
                         "eccentric.damper.scale": np.nan if ref else scale,
                         "wheel_height_above_r0_max_mm": 20.0 if ref else 20.0 - scale, "wheel_rise_max_mm": 30.0,
                         "wheel_height_p2p_mm": 40.0, "wheel_acc_max_ms2": acc, "wheel_acc_up_max_ms2": acc / 2 + (0.0 if ref else 1.0),
                         "wheel_acc_down_max_ms2": acc, "tire_load_max_N": 5000.0,
                         "spring_rate2_travel_max_mm": (0.0 if kink == 67.1 else 0.9) if ref else np.nan,
                         "spring_rate2_time_s": (0.0 if kink == 67.1 else 0.04) if ref else np.nan,
                         "damping_wheel_bump_Ns_per_m": 1200.0 if ref else 1000.0, "unsprung_mass_eff_kg": 17.6,
                         "shock_travel_max_mm": 60.0 if ref else 54.0,
                         "tire_load_min_N": 600.0 if ramp == 400.0 else 0.0, "tire_load_dlc": 0.2,
                         "liftoff_s": 0.0 if ramp == 400.0 else 0.08, "status": "ok"})
    return pd.DataFrame(rows)


def test_findings_read_their_numbers_from_the_table():
    """A number in the words moves with the table: 1000 vs 1200 N s/m is 16.7 % less damping."""
    t = claim_table(_full_runs())
    words = page_blocks(t)[FINDINGS_MARKER]
    assert "16.7 % less damping at the wheel" in words
    assert "0.9 mm (0.040 s) into its second rate" in words and "never reached on `leyni`" in words
    assert "the absolute peak is the downward one" in words
    summary = front_blocks(t)[SUMMARY_MARKER]
    assert "16.7 % less damping" in summary and "|a| −23.0 %" in summary  # sharp bump, x 1.5, +3 kg: 77 vs 100
    with pytest.raises(ValueError, match="expected one row"):
        page_blocks(t[t["bump"] == "leyni"])


def test_claim_table_deltas_labels_and_pair_error():
    t = claim_table(_runs())
    assert list(t["bump"]) == ["leyni", "leyni_sharp"]
    assert list(t["extra_unsprung_kg"]) == [0.0, 3.0] and set(t["damper"]) == {"same wheel damping x 1.5"}
    assert t.loc[0, "d_wheel_height_above_r0_max_mm_pct"] == pytest.approx(-13.0)  # the paper's number
    assert t.loc[0, "d_wheel_acc_max_ms2_pct"] == pytest.approx(-7.0)
    assert t.loc[1, "d_wheel_acc_max_ms2_pct"] == pytest.approx(100 * (94 - 101) / 101)
    assert t.loc[0, "d_wheel_acc_up_max_ms2_pct"] == pytest.approx(-7.0)  # halves of both: the same Δ %
    assert t.loc[0, "d_wheel_acc_down_max_ms2_pct"] == pytest.approx(-7.0)
    assert list(t["ref_spring_rate2_travel_max_mm"]) == [0.0, 0.9] and list(t["ref_spring_rate2_time_s"]) == [0.0, 0.04]
    assert t.loc[0, "ref_tire_load_min_N"] == 600.0 and t.loc[0, "ecc_tire_load_min_N"] == 0.0
    # the shipped pair's WL error (docs, the model: 2.98 %), and the refitted one inside the paper's 3.8 %
    assert t.loc[0, "kin_max_error_pct"] == pytest.approx(2.98, abs=0.005)
    assert 3.7 < t.loc[1, "kin_max_error_pct"] <= 3.8


def test_a_point_without_both_suspensions_ok_is_left_out():
    runs = _runs()
    runs.loc[3, "status"] = "failed"
    assert list(claim_table(runs)["bump"]) == ["leyni"]


def test_replace_block_needs_two_markers():
    text = f"a\n{MARKER}\nold\n{MARKER}\nb\n"
    assert replace_block(text, "new\n") == f"a\n{MARKER}\nnew\n{MARKER}\nb\n"
    assert current_block(replace_block(text, "new\n")) == "new\n"
    with pytest.raises(ValueError, match="two"):
        replace_block("a\n" + MARKER, "x\n")


@pytest.mark.parametrize("args, text", [
    (["--results", "{tmp}/none"], "claim: no results at"),
    (["--readme", "{tmp}/README.md"], "needs exactly two <!-- paper_claim --> lines, found 0"),
    (["--page", "{tmp}/README.md"], "needs exactly two <!-- paper_claim --> lines, found 0"),
    (["--page", "{tmp}/none.md"], "claim: --page: no file"),
    (["--page", "{tmp}/page.md", "--front", "{tmp}/none.md"], "claim: --front: no file"),
    (["--page", "{tmp}/page.md", "--front", "{tmp}/one_summary.md"],
     "needs exactly two <!-- paper_claim:summary --> lines, found 1"),
    (["--page", "{tmp}/one_findings.md"], "needs exactly two <!-- paper_claim:findings --> lines, found 1"),
    (["--page", "{tmp}/page.md", "--front", "{tmp}/page.md", "--results", "{tmp}/part"],
     "paper_claim: claim table: expected one row for leyni, same damper, +0 kg, 67.1 mm; found 0"),
])
def test_cli_errors_exit_2_with_one_line(tmp_path, args, text):
    folder = tmp_path / "res" / "paper_claim"
    folder.mkdir(parents=True)
    _full_runs().to_parquet(folder / "runs.parquet", index=False)
    (tmp_path / "part" / "paper_claim").mkdir(parents=True)  # two points: too few for the findings' words
    _runs().to_parquet(tmp_path / "part" / "paper_claim" / "runs.parquet", index=False)
    (tmp_path / "README.md").write_text("no markers\n")
    (tmp_path / "page.md").write_text(f"{MARKER}\n{MARKER}\n{FINDINGS_MARKER}\n{FINDINGS_MARKER}\n")
    (tmp_path / "one_findings.md").write_text(f"{MARKER}\n{MARKER}\n{FINDINGS_MARKER}\n")
    (tmp_path / "one_summary.md").write_text(f"{SUMMARY_MARKER}\n")
    argv = [a.format(tmp=tmp_path) for a in args]
    if "--results" not in argv:
        argv += ["--results", str(tmp_path / "res")]
    r = subprocess.run([sys.executable, "-m", "suspension", "claim", *argv], capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and text in r.stderr, r.stderr
    assert (tmp_path / "README.md").read_text() == "no markers\n"  # nothing half-written


def test_cli_writes_blocks_and_table_then_check_passes(tmp_path):
    folder = tmp_path / "res" / "paper_claim"
    folder.mkdir(parents=True)
    _full_runs().to_parquet(folder / "runs.parquet", index=False)
    page = tmp_path / PAGE  # the default --page and --front, relative to the folder the command runs in
    page.parent.mkdir(parents=True)
    page.write_text(f"intro\n{MARKER}\nstale\n{MARKER}\nmid\n{FINDINGS_MARKER}\nold words\n{FINDINGS_MARKER}\nend\n")
    front = tmp_path / "README.md"
    front.write_text(f"top\n{SUMMARY_MARKER}\nold summary\n{SUMMARY_MARKER}\nbottom\n")
    model = tmp_path / "docs" / "explanations" / "model.md"  # the bench table's page, beside the claims page
    bench = next(iter(bench_blocks(claim_table(_full_runs()))))
    model.write_text(f"m\n{bench}\nold bench\n{bench}\n")
    base = [sys.executable, "-m", "suspension", "claim", "--results", str(tmp_path / "res")]
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 1
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    written, table = page.read_text(), pd.read_csv(tmp_path / "claims" / "paper_claim.csv")
    assert "| leyni | 67.1 | +0 | same wheel damping |" in written and "stale" not in written
    assert "old words" not in written and "old summary" not in front.read_text()
    assert current_block(written) == markdown_block(table)
    assert current_block(front.read_text(), SUMMARY_MARKER) == front_blocks(table)[SUMMARY_MARKER]
    assert current_block(model.read_text(), bench) == bench_blocks(table)[bench] and "old bench" not in model.read_text()
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 0
    front.write_text(front.read_text().replace("alike", "the same"))  # a hand edit of the README's words
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 1


def test_a_page_with_only_the_table_gets_the_table(tmp_path):
    """Notes of one's own (the tutorial's) hold just the table's markers, and no README is there."""
    folder = tmp_path / "res" / "paper_claim"
    folder.mkdir(parents=True)
    _full_runs().to_parquet(folder / "runs.parquet", index=False)
    notes = tmp_path / "notes.md"
    notes.write_text(f"mine\n{MARKER}\n{MARKER}\n")
    base = [sys.executable, "-m", "suspension", "claim", "--results", str(tmp_path / "res"), "--page", str(notes)]
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "no <!-- paper_claim:findings --> lines; that block is not written" in r.stderr
    assert "no README.md here" in r.stderr
    assert current_block(notes.read_text()) == markdown_block(pd.read_csv(tmp_path / "claims" / "paper_claim.csv"))
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 0
