"""The paper_claim block: its numbers, its Δ % and the docs page that must show them."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.claim import MARKER, claim_table, current_block, markdown_block, replace_block

ROOT = Path(__file__).resolve().parents[2]
PAGE = "docs/explanations/paper-claim.md"


def test_docs_block_is_the_commands_output():
    """`suspension claim` wrote claims/paper_claim.csv and the docs page's block from one table:
    a hand edit of either, or a re-run whose numbers were not written back, fails here."""
    table = pd.read_csv(ROOT / "claims" / "paper_claim.csv")
    assert len(table) == 24  # 2 bumps x 2 rate changes x 2 masses x 3 dampers
    assert current_block((ROOT / PAGE).read_text(encoding="utf-8")) == markdown_block(table)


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
                         "tire_load_min_N": 600.0 if ref else 0.0, "tire_load_dlc": 0.2, "liftoff_s": 0.0,
                         "status": "ok"})
    return pd.DataFrame(rows)


def test_claim_table_deltas_labels_and_pair_error():
    t = claim_table(_runs())
    assert list(t["bump"]) == ["leyni", "leyni_sharp"]
    assert list(t["extra_unsprung_kg"]) == [0.0, 3.0] and set(t["damper"]) == {"same wheel damping x 1.5"}
    assert t.loc[0, "d_wheel_height_above_r0_max_mm_pct"] == pytest.approx(-13.0)  # the paper's number
    assert t.loc[0, "d_wheel_acc_max_ms2_pct"] == pytest.approx(-7.0)
    assert t.loc[1, "d_wheel_acc_max_ms2_pct"] == pytest.approx(100 * (94 - 101) / 101)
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
])
def test_cli_errors_exit_2_with_one_line(tmp_path, args, text):
    folder = tmp_path / "res" / "paper_claim"
    folder.mkdir(parents=True)
    _runs().to_parquet(folder / "runs.parquet", index=False)
    (tmp_path / "README.md").write_text("no markers\n")
    argv = [a.format(tmp=tmp_path) for a in args]
    if "--results" not in argv:
        argv += ["--results", str(tmp_path / "res")]
    r = subprocess.run([sys.executable, "-m", "suspension", "claim", *argv], capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and text in r.stderr, r.stderr
    assert (tmp_path / "README.md").read_text() == "no markers\n"  # nothing half-written


def test_cli_writes_block_and_table_then_check_passes(tmp_path):
    folder = tmp_path / "res" / "paper_claim"
    folder.mkdir(parents=True)
    _runs().to_parquet(folder / "runs.parquet", index=False)
    page = tmp_path / PAGE  # the default --page, relative to the folder the command runs in
    page.parent.mkdir(parents=True)
    page.write_text(f"intro\n{MARKER}\nstale\n{MARKER}\nend\n")
    base = [sys.executable, "-m", "suspension", "claim", "--results", str(tmp_path / "res")]
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 1
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    written = page.read_text()
    assert "| leyni | 67.1 | +0 | same wheel damping x 1.5 |" in written and "stale" not in written
    assert current_block(written) == markdown_block(pd.read_csv(tmp_path / "claims" / "paper_claim.csv"))
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 0
