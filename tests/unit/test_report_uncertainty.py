"""The report's Tolerances section on a synthetic tolerance table: its tables, figures and numbers."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd

from suspension.analysis.report import write_report

FG, RATE = "eccentric.geometry.FG_mm", "eccentric.spring.rate_N_per_mm"
WIDTH = f"uncertainty.{FG}"


def _folder(root: Path) -> Path:
    """Two FG widths, 64 draws each, error = 3 + 8 |dFG| + 0.2 |dK %|; one infeasible draw at the wide one."""
    rng = np.random.default_rng(0)
    z = rng.uniform(-1, 1, (64, 2))
    rows = []
    for p, width in enumerate((0.05, 0.2)):
        for k in range(-1, 64):
            d_fg, d_k = (0.0, 0.0) if k < 0 else (width * z[k, 0], 2.0 * z[k, 1])
            status = "infeasible" if (p == 1 and k == 5) else "ok"
            rows.append({"run_id": f"r{p}-{k}", "point": p, "suspension": "eccentric", "sample": k, WIDTH: width,
                         FG: 8.8 + d_fg, RATE: 90.4 * (1 + d_k / 100),
                         "kin_max_error_pct": 3 + 8 * abs(d_fg) + 0.2 * abs(d_k) if status == "ok" else np.nan,
                         "safety_factor_worst": 5.0 - d_fg if status == "ok" else np.nan,
                         "status": status, "error": "" if status == "ok" else "loop does not close", "wall_s": 0.1})
    folder = root / "tol"
    folder.mkdir()
    pd.DataFrame(rows).to_parquet(folder / "runs.parquet", index=False)
    study = {"description": "synthetic tolerances", "design": {"method": "list", "rows": [{WIDTH: 0.05}, {WIDTH: 0.2}]},
             "responses": ["kin_max_error_pct", "safety_factor_worst"],
             "uncertainty": {"samples": 64, "seed": 0, "method": "random",
                             "inputs": {FG: {"uniform": 0.05}, RATE: {"uniform_pct": 2}},
                             "limits": {"kin_max_error_pct": "<= 3.8", "safety_factor_worst": ">= 3"}}}
    (folder / "manifest.json").write_text(json.dumps({"resolved_study": study}))
    return folder


def test_the_tolerance_section(tmp_path):
    folder = _folder(tmp_path)
    html = Path(write_report(folder)).read_text()
    assert "<h2" in html and "Tolerances" in html
    assert (folder / "report" / "tolerance_ecdf.png").is_file()
    assert (folder / "report" / "tolerance_contributions.png").is_file()
    assert "Main effects" not in html  # draws are not a design
    # point 0: |dFG| <= 0.05 -> error <= 3 + 0.4 + 0.4 < 3.8, never broken; 0 of 64: [0, 5.6 %]
    assert "0.00 % [0.00, 5.60]" in html
    # point 1: the infeasible draw counts as broken, out of 64 judged
    runs = pd.read_parquet(folder / "runs.parquet")
    wide = runs[(runs["point"] == 1) & (runs["sample"] >= 0)]
    broken = int((wide["kin_max_error_pct"] > 3.8).sum()) + 1
    assert re.search(rf"{100 * broken / 64:.2f} % \[", html)
    assert "FG (eccentricity) ± 0.2 mm" in html  # the width factor labelled for people, with its unit
    assert "draw by draw" in html  # the paired comparison of the two widths
    # 64 draws, none broken: below 1 - 0.025^(1/64) = 5.60 %; 1 % needs ln 0.025 / ln 0.99 -> 368 draws
    assert "below 5.60 % (95 %)" in html and "at least 368 draws" in html
