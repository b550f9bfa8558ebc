"""The comfort blocks: each Δ with the damping matched at the wheel and not, held equal to the docs."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.claim import current_block
from suspension.analysis.comfort_claim import comfort_claim_table, markdown_block, markers, summary_block
from suspension.analysis.report_comfort import comfort_table
from suspension.analysis.replicate_stats import replicate_summary

ROOT = Path(__file__).resolve().parents[2]
PAGE = "docs/explanations/ride-comfort.md"


@pytest.mark.parametrize("name", ["quarter_vehicle_comfort", "comfort_random_road"])
def test_docs_and_readme_blocks_are_the_commands_output(name):
    """`suspension claim NAME` wrote claims/NAME.csv, the docs page's table and the README's sentence
    from one table: a hand edit of any, or a re-run not written back, fails here."""
    table = pd.read_csv(ROOT / "claims" / f"{name}.csv")
    assert set(table["suspension"]) == {"eccentric", "eccentric_match_wheel"}
    page_marker, front_marker = markers(name)
    assert current_block((ROOT / PAGE).read_text(encoding="utf-8"), page_marker) == markdown_block(table)
    assert current_block((ROOT / "README.md").read_text(encoding="utf-8"), front_marker) == summary_block(table, name)


def _runs(replicates=3) -> pd.DataFrame:
    """2 points x 3 suspensions x replicates: the eccentric 5 % under the reference on every road,
    the matched eccentric 1 % over it."""
    rows = []
    for point, (cls, speed) in enumerate([("A", 30.0), ("C", 90.0)]):
        for k in range(replicates):
            ref = 1.0 + 0.1 * k + point
            for s, factor in (("reference", 1.0), ("eccentric", 0.95), ("eccentric_match_wheel", 1.01)):
                rows.append({"point": point, "suspension": s, "replicate": k, "status": "ok",
                             "scenario.road.class": cls, "scenario.speed_kmh": speed,
                             "frame_acc_wk_rms_ms2": ref * factor, "frame_vdv_ms175": 3 * ref * factor,
                             "tire_load_dlc": 0.1 * ref / factor})
    return pd.DataFrame(rows)


def test_table_has_each_delta_with_and_without_matched_damping():
    t = comfort_claim_table(_runs())
    assert list(zip(t["scenario.road.class"], t["suspension"])) == [
        ("A", "eccentric"), ("A", "eccentric_match_wheel"), ("C", "eccentric"), ("C", "eccentric_match_wheel")]
    np.testing.assert_allclose(t["d_frame_acc_wk_rms_ms2_pct"], [-5.0, 1.0, -5.0, 1.0], atol=1e-9)
    np.testing.assert_allclose(t["d_frame_acc_wk_rms_ms2_half_pct"], 0.0, atol=1e-9)  # the same Δ on every road
    np.testing.assert_allclose(t["d_tire_load_dlc_pct"], [100 / 0.95 - 100, 100 / 1.01 - 100] * 2, atol=1e-9)
    assert (t["replicates"] == 3).all()
    block = markdown_block(t)
    assert "| A | 30 | eccentric | 1.10 / 1.04 | -5.0 ± 0.0 % |" in block
    words = summary_block(t, "study")
    assert "(ISO 8608 class A, C; 30, 90 km/h; 3 roads each)" in words
    assert "is −5.0 % against the reference, and +1.0 % with its damping matched" in words


def test_an_unreplicated_study_is_one_run_without_an_interval():
    t = comfort_claim_table(_runs(1).drop(columns="replicate"))
    assert t["d_frame_acc_wk_rms_ms2_half_pct"].isna().all()
    assert "| -5.0 % |" in markdown_block(t) and "one run each" in summary_block(t, "study")


def test_report_table_names_each_suspensions_delta():
    """Two suspensions against the reference: one Δ column each, not one overwriting the other."""
    table = comfort_table(replicate_summary(_runs(), "frame_acc_wk_rms_ms2"))
    assert table.loc[0, "eccentric Δ % paired ± CI"] == "-5.0 ± 0.0"
    assert table.loc[0, "eccentric_match_wheel Δ % paired ± CI"] == "+1.0 ± 0.0"
    assert table.loc[0, "reference mean ± CI"].startswith("1.10")


@pytest.mark.slow  # whole `suspension claim` processes: seconds each; run by `make test-slow` in CI
def test_cli_writes_the_comfort_blocks_then_check_passes(tmp_path):
    folder = tmp_path / "res" / "comfy"
    folder.mkdir(parents=True)
    _runs().to_parquet(folder / "runs.parquet", index=False)
    page_marker, front_marker = markers("comfy")
    page = tmp_path / PAGE
    page.parent.mkdir(parents=True)
    page.write_text(f"a\n{page_marker}\nold\n{page_marker}\nb\n")
    front = tmp_path / "README.md"
    front.write_text(f"top\n{front_marker}\nold\n{front_marker}\n")
    base = [sys.executable, "-m", "suspension", "claim", "comfy", "--results", str(tmp_path / "res")]
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 1
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(tmp_path / "claims" / "comfy.csv")
    assert current_block(page.read_text(), page_marker) == markdown_block(table)
    assert current_block(front.read_text(), front_marker) == summary_block(table, "comfy")
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 0
    page.write_text("no markers\n")
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "needs exactly two <!-- comfort:comfy --> lines, found 0" in r.stderr
    assert r.stderr.strip().count("\n") == 0 and page.read_text() == "no markers\n"


@pytest.mark.slow  # whole `suspension claim` processes: seconds each; run by `make test-slow` in CI
def test_claim_all_checks_every_study_with_a_table(tmp_path):
    """--all: every claims/NAME.csv's study against its default pages; one stale block is exit 1."""
    for name in ("comfy", "cosy"):
        (tmp_path / "res" / name).mkdir(parents=True)
        _runs().to_parquet(tmp_path / "res" / name / "runs.parquet", index=False)
    page = tmp_path / PAGE
    page.parent.mkdir(parents=True)
    page.write_text("".join(f"{markers(n)[0]}\n{markers(n)[0]}\n" for n in ("comfy", "cosy")))
    (tmp_path / "README.md").write_text("".join(f"{markers(n)[1]}\n{markers(n)[1]}\n" for n in ("comfy", "cosy")))
    base = [sys.executable, "-m", "suspension", "claim", "--results", str(tmp_path / "res")]
    for name in ("comfy", "cosy"):
        assert subprocess.run([*base, name], cwd=tmp_path, capture_output=True).returncode == 0
    r = subprocess.run([*base, "--all", "--check"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.splitlines() == ["comfy: current", "cosy: current"], r.stderr
    page.write_text(page.read_text().replace("-5.0", "-4.0", 1))
    r = subprocess.run([*base, "--all", "--check"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 1 and "comfy: differs" in r.stdout
    r = subprocess.run([*base, "--all", "--page", "x.md"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "claim: --all takes no NAME, --page or --table" in r.stderr
