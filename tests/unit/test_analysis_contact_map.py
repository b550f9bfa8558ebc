"""The contact map: the shortest contact-keeping ramp, its figure and its report section."""
from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd

from suspension.analysis.contact_map import contact_table, shortest_ramp
from suspension.analysis.report import write_report

RAMP, SPEED = "scenario.road.ramp_mm", "scenario.speed_kmh"
ECC_RATE, REF_RATE = "eccentric.spring.rate_N_per_mm", "reference.spring.rate1_N_per_mm"
PNG = b"\x89PNG\r\n\x1a\n"


def _runs(ratio) -> pd.DataFrame:
    """Both suspensions, ramps 100..500 at 30/45 km/h, +-10 % spring at 45 km/h; ratio(susp, ramp, speed, k)."""
    rows = []
    points = [(r, s, 1.0) for s in (30.0, 45.0) for r in (100, 200, 300, 400, 500)]
    points += [(r, 45.0, k) for k in (0.9, 1.1) for r in (100, 200, 300, 400, 500)]
    for p, (ramp, speed, k) in enumerate(points):
        for s in ("reference", "eccentric"):
            q = ratio(s, ramp, speed, k)
            rows.append({"run_id": f"{s}-{p}", "point": p, "suspension": s, RAMP: float(ramp), SPEED: speed,
                         ECC_RATE: 90.4 * k if s == "eccentric" else np.nan,
                         REF_RATE: 85.0 * k if s == "reference" else np.nan,
                         "tire_load_min_ratio": q, "tire_load_min_N": 2700.0 * q,
                         "liftoff_s": 0.0 if q > 0 else 0.05, "status": "ok", "error": None, "wall_s": 1.0})
    return pd.DataFrame(rows)


def _gentle(s, ramp, speed, k):
    # contact grows with the ramp, falls with speed; the soft reference is the worst case
    q = max(0.0, (ramp - 250.0) / 1000.0 - (speed - 45.0) / 100.0)
    return q - (0.1 if (s, k) == ("reference", 0.9) and ramp == 400 else 0.0)


def test_spring_levels_and_table():
    t = contact_table(_runs(_gentle))
    assert sorted(t["spring_pct"].unique()) == [-10.0, 0.0, 10.0]
    assert len(t) == 40 and set(t["suspension"]) == {"reference", "eccentric"}


def test_shortest_ramp_needs_every_suspension_spring_and_longer_ramp():
    # 400 mm meets 0.15 at the template rate (0.15) but not with the soft reference (0.05): 500 mm
    assert shortest_ramp(contact_table(_runs(_gentle))) == 500.0
    # without that dip the 45 km/h worst case reaches 0.15 at 400 mm
    assert shortest_ramp(contact_table(_runs(lambda s, r, v, k: max(0.0, (r - 250.0) / 1000.0)))) == 400.0
    # a longer ramp that loses contact again disqualifies the shorter ones
    dip = shortest_ramp(contact_table(_runs(lambda s, r, v, k: 0.0 if r == 500 else 0.5)))
    assert math.isnan(dip)
    # at 30 km/h the same road keeps more load: 300 mm gives 0.2
    assert shortest_ramp(contact_table(_runs(_gentle)), speed_kmh=30.0) == 300.0


def test_report_has_the_contact_section(tmp_path):
    folder = tmp_path / "contact_map"
    folder.mkdir()
    _runs(_gentle).to_parquet(folder / "runs.parquet", index=False)
    (folder / "manifest.json").write_text(json.dumps({"study": {"description": "map", "design": {"method": "list"}}}))
    page = open(write_report(folder, ["tire_load_min_ratio"]), encoding="utf-8").read()
    section = page[page.index('<section id="tire_contact">'):]
    assert "data:image/png;base64," in section  # the figure, embedded
    assert "at 45 km/h for every suspension and spring level (and every longer ramp): 500 mm" in page
    assert (folder / "report" / "contact_map.png").read_bytes()[:8] == PNG
