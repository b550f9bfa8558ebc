"""design.replicates: common random road seeds, in the run spec and the run_id."""
from __future__ import annotations

import pytest

from suspension.cli import main
from suspension.core.errors import ConfigError
from suspension.study.design import check as design_check
from suspension.study.store import identity
from suspension.study.run import plan
from suspension.study.design.replicates import road_seed

ROAD = """\
kind: leyni
description: Leyni bench on a random ISO 8608 class B road.
speed_kmh: 45.0
road: {kind: iso8608, class: B, seed: 7, length_m: 30.0, run_in_m: 5.0}
"""

STUDY = """\
suspensions: [reference, eccentric]
scenario: {road}
design:
  replicates: 3
  factors:
    eccentric.spring.rate_N_per_mm: [80.0, 90.0, 100.0]
"""


def files(tmp_path, study=STUDY):
    road = tmp_path / "random_road.yaml"
    road.write_text(ROAD)
    path = tmp_path / "rep.yaml"
    path.write_text(study.format(road=road))
    return str(path)


def test_common_random_numbers_across_points(tmp_path):
    rows = plan.plan(*design_check.load(files(tmp_path)))
    assert len(rows) == 3 * 3 * 2
    assert [(r["point"], r["replicate"], r["suspension"]) for r in rows[:4]] == \
        [(0, 0, "reference"), (0, 0, "eccentric"), (0, 1, "reference"), (0, 1, "eccentric")]
    seeds = {}
    for r in rows:
        seeds.setdefault(r["replicate"], set()).add(r["road_seed"])
        assert r["spec"]["scenario"]["road.seed"] == r["road_seed"], "the seed drives the scenario's road"
    assert all(len(s) == 1 for s in seeds.values()), "one seed per replicate, at every point"
    per_rep = [next(iter(seeds[k])) for k in range(3)]
    assert len(set(per_rep)) == 3, "replicates drive different roads"
    assert per_rep == [road_seed(7, k) for k in range(3)], "derived from the scenario's road.seed"


def test_the_seed_is_part_of_the_run_id(tmp_path):
    rows = plan.plan(*design_check.load(files(tmp_path)))
    ecc = [r for r in rows if r["suspension"] == "eccentric" and r["point"] == 0]
    assert len({r["run_id"] for r in ecc}) == 3, "same point, three roads: three runs"
    for r in ecc:
        assert r["run_id"] == identity.run_id(r["spec"])
        other = {**r["spec"], "scenario": {**r["spec"]["scenario"], "road.seed": r["road_seed"] + 1}}
        assert identity.run_id(other) != r["run_id"]
    ref = [r for r in rows if r["suspension"] == "reference" and r["replicate"] == 1]
    assert len({r["run_id"] for r in ref}) == 1, "the unvaried reference on the same road is one run"


def test_no_replicates_no_extra_keys(tmp_path):
    rows = plan.plan(*design_check.load(files(tmp_path, STUDY.replace("  replicates: 3\n", ""))))
    assert len(rows) == 6 and not any("replicate" in r or "road_seed" in r for r in rows)
    assert {r["spec"]["scenario"]["road.seed"] for r in rows} == {7}


@pytest.mark.parametrize("edit, key, message", [
    (("replicates: 3", "replicates: 0"), "design.replicates", "must be >= 1"),
    (("    eccentric.spring", "    scenario.road.seed: [1, 2]\n    eccentric.spring"),
     "design.factors.scenario.road.seed", "the road seed is set by design.replicates"),
])
def test_bad_replicates_name_their_line(tmp_path, edit, key, message):
    with pytest.raises(ConfigError) as err:
        design_check.load(files(tmp_path, STUDY.replace(*edit)))
    [problem] = err.value.problems
    assert problem.key == key and message in problem.message and problem.line is not None


def test_validate_counts_replicates(tmp_path, capsys):
    assert main(["validate", files(tmp_path)]) == 0
    assert "3 points x 3 replicates (road seeds) x 2 suspensions" in capsys.readouterr().out
