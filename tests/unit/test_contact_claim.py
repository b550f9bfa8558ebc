"""The contact map's blocks on the claims page: regenerated from the study, held equal here."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from suspension.analysis.claim import current_block
from suspension.analysis.contact_claim import FINDINGS_MARKER, MARKER, findings_block, markdown_block

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "explanations" / "paper-claim.md"


def test_docs_blocks_are_the_commands_output():
    """`suspension claim contact_map` wrote claims/contact_map.csv and both blocks from one table."""
    table = pd.read_csv(ROOT / "claims" / "contact_map.csv")
    text = PAGE.read_text(encoding="utf-8")
    assert current_block(text, MARKER) == markdown_block(table)
    assert current_block(text, FINDINGS_MARKER) == findings_block(table)
    assert "So `leyni` has 400 mm ramps" in findings_block(table)  # the shipped scenario's ramp


def _table() -> pd.DataFrame:
    """Ratio = ramp / 1000 at 45 km/h (0.2 at 200 mm), halved at 60 km/h; one suspension, one spring."""
    rows = []
    for speed, scale in ((45.0, 1.0), (60.0, 0.5)):
        for ramp in (100.0, 150.0, 200.0, 250.0, 300.0):
            ratio = scale * ramp / 1000.0
            rows.append({"suspension": "reference", "speed_kmh": speed, "spring_pct": 0.0, "ramp_mm": ramp,
                         "tire_load_min_ratio": ratio, "tire_load_min_N": 2700.0 * ratio,
                         "liftoff_s": 0.0 if ratio > 0.05 else 0.01})
    return pd.DataFrame(rows)


def test_the_table_centres_on_the_shortest_ramp_that_keeps_contact():
    block = markdown_block(_table())
    # two ramps either side of 150 mm, as far as the map goes
    assert block.splitlines()[0] == "| ramp [mm] at 45 km/h | 100 | 150 | 200 | 250 |"
    assert "| reference, spring 0 % | 0.100 | 0.150 | 0.200 | 0.250 |" in block
    words = findings_block(_table())
    # 15 % first kept at 150 mm (0.150 >= 0.15), and every longer ramp keeps it
    assert "So `leyni` has 150 mm ramps" in words and "(reference, spring 0 %) keeps 405 N" in words
    assert "At 60 km/h 300 mm ramps already keep it; on 150 mm ramps the worst ratio is 0.075." in words
