"""The Sobol block of the studies page: its numbers are the 10 000-run study's, written by `suspension claim`."""
from __future__ import annotations

import json
import math
import subprocess
import sys
import warnings
from pathlib import Path

import pandas as pd
import pytest

from suspension.analysis.claim import current_block
from suspension.analysis.sobol_claim import MARKER, markdown_block, sobol_table
from suspension.analysis.table import AnalysisError
from suspension.study.design.points import expand

ROOT = Path(__file__).resolve().parents[2]
PAGE = "docs/explanations/studies.md"
X = ["eccentric.ishigami.x1", "eccentric.ishigami.x2", "eccentric.ishigami.x3"]
#: Ishigami (a = 7, b = 0.1): x2 alone, x1 alone and through x3, x3 only through x1.
ST = {"x1": 0.5576, "x2": 0.4424, "x3": 0.2437}


def test_docs_block_is_the_commands_output_of_the_10k_study():
    """`suspension claim eccentric_sobol_10k` wrote claims/eccentric_sobol_10k.csv and the page's block
    from one table: a hand edit of either, or numbers of a smaller study, fail here."""
    table = pd.read_csv(ROOT / "claims" / "eccentric_sobol_10k.csv")
    assert set(table["runs"]) == {9216} and set(table["blocks_total"]) == {1024}  # N = 1024, 7 factors
    assert sorted(set(table["response"])) == ["kin_max_error_pct", "wheel_acc_max_ms2"]
    assert len(table) == 2 * 7
    text = (ROOT / PAGE).read_text(encoding="utf-8")
    assert current_block(text, MARKER) == markdown_block(table, "eccentric_sobol_10k")


def _ishigami(p: dict) -> float:
    x1, x2, x3 = (p[n] for n in X)
    return math.sin(x1) + 7.0 * math.sin(x2) ** 2 + 0.1 * x3 ** 4 * math.sin(x1)


def _study(folder: Path, n: int = 256) -> dict:
    design = {"method": "saltelli", "samples": n, "seed": 3, "calc_second_order": False,
              "factors": {x: {"low": -math.pi, "high": math.pi} for x in X}}
    points = expand(design)
    df = pd.DataFrame(points)
    df.insert(0, "suspension", "eccentric")
    df.insert(0, "point", range(len(df)))
    df.insert(0, "run_id", [f"r{i}" for i in range(len(df))])
    df["wheel_acc_max_ms2"] = [_ishigami(p) for p in points]
    df["status"] = "ok"
    df.loc[5, "status"] = "infeasible"  # one base sample lost
    df.loc[5, "wheel_acc_max_ms2"] = math.nan
    folder.mkdir(parents=True)
    df.to_parquet(folder / "runs.parquet", index=False)
    study = {"design": design, "responses": ["wheel_acc_max_ms2"]}
    (folder / "manifest.json").write_text(json.dumps({"resolved_study": study}))
    return study


def test_table_and_block_rank_ishigamis_factors(tmp_path):
    study = _study(tmp_path / "s", n=1024)
    runs = pd.read_parquet(tmp_path / "s" / "runs.parquet")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        table = sobol_table(runs, study["design"], study["responses"])
    assert list(table["factor"]) == X and set(table["blocks_used"]) == {1023} and set(table["runs"]) == {5120}
    for x, st in zip(X, table["ST"]):
        assert st == pytest.approx(ST[x.rsplit(".", 1)[1]], abs=0.05)  # SALib's own Ishigami tolerance
    block = markdown_block(table, "s")
    assert "5120 runs, 1023 of 1024 base samples complete" in block
    # ranked by ST: x1, x2, x3 (all above 0.05)
    line = next(li for li in block.splitlines() if li.startswith("- "))
    assert line.index("`ishigami.x1`") < line.index("`ishigami.x2`") < line.index("`ishigami.x3`")
    assert "below" not in line
    with pytest.raises(AnalysisError, match="not a Saltelli study"):
        sobol_table(runs, {"method": "sobol"}, ["wheel_acc_max_ms2"])


@pytest.mark.slow  # whole `suspension claim` processes: seconds each; run by `make test-slow` in CI
def test_cli_writes_the_sobol_block_then_check_passes(tmp_path):
    _study(tmp_path / "res" / "ishi")
    page = tmp_path / PAGE  # a Saltelli study's default --page, relative to the folder the command runs in
    page.parent.mkdir(parents=True)
    page.write_text(f"intro\n{MARKER}\nstale\n{MARKER}\nend\n")
    base = [sys.executable, "-m", "suspension", "claim", "ishi", "--results", str(tmp_path / "res")]
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 1
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    written = page.read_text()
    assert "stale" not in written and written.startswith("intro\n") and written.endswith("end\n")
    assert current_block(written, MARKER) == markdown_block(pd.read_csv(tmp_path / "claims" / "ishi.csv"), "ishi")
    assert subprocess.run([*base, "--check"], cwd=tmp_path, capture_output=True).returncode == 0
    page.write_text("no markers\n")
    r = subprocess.run(base, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "needs exactly two <!-- sobol_claim --> lines, found 0" in r.stderr
    assert r.stderr.strip().count("\n") == 0


@pytest.mark.slow  # whole `suspension claim` processes: seconds each; run by `make test-slow` in CI
def test_sobol_intervals_are_the_same_in_every_process(tmp_path):
    """SALib leaves a seed of 0 unseeded; the wrapper's default 0 must still give one answer."""
    _study(tmp_path / "s")
    code = ("import pandas as pd, json, warnings; from suspension.analysis.sensitivity import sensitivity; "
            "warnings.simplefilter('ignore'); "
            f"d = json.load(open({str(tmp_path / 's' / 'manifest.json')!r}))['resolved_study']['design']; "
            f"r = sensitivity(pd.read_parquet({str(tmp_path / 's' / 'runs.parquet')!r}), 'wheel_acc_max_ms2', "
            "'sobol', design=d, missing='drop'); print(r[['S1_conf', 'ST_conf']].to_numpy().tolist())")
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
            for _ in range(2)]
    assert runs[0] == runs[1] and runs[0].strip()
