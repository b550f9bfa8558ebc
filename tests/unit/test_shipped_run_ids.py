"""The run_ids of every shipped grid study, pinned: a move of code must not move a cached result.

The ids are computed with the model and Exudyn versions fixed, so what is held
is the spec half of each id (the study's design, its templates, the run-spec
resolution and its encoding). A restructure of the package may change the
model version (the worker's code is hashed by file), never these. A change
that truly changes what a study runs (a new point, a new default) updates its
line here and says why in the commit.
"""
from __future__ import annotations

import hashlib

import pytest

from suspension.study.store import code_version
from suspension.study.design import check as design_check
from suspension.study.run import plan

from suspension.core.folders import shipped

#: study name -> (number of rows, sha256 of their run_ids one a line in plan order).
PINNED = {
    # + the eccentric with damper.match: wheel (90 rows); the 180 rows of the two others kept their ids
    # (6470041b... over those rows alone).
    "comfort_random_road": (270, "6e9401931f1636a60e34b45392cad0b9c5b75f9fc9927adfe89b522a22b9558b"),
    "contact_map": (90, "fcad359cc72a4a5f2a6f0e1b73f60df9acf01b06d58069c22e6fa2c4f17ad811"),
    "eccentric_geometry_lhs": (64, "499631ea5c34b239bfd960982fca34bcf4222a6bc1d522420e399265330073ee"),
    "eccentric_sobol": (256, "cb5428734c873db3d8b957fcc896e1101113269e547b1b841681fab0a807576b"),
    "eccentric_sobol_10k": (9216, "14794be0b24d82ec65287d6055fd7b86ce7d4b5f040f328a167fea18cd637ab4"),
    "eccentric_tolerances": (1542, "d8da6c0d9515c1b63281772c9ad548869351d40a2e89c9a440182d4bf3301a91"),
    "leyni": (2, "41d9b5c964459da4829fe3f25cfd13a9e87146f79138789f5fcd64c65d034871"),
    "quarter_vehicle_comfort": (3, "f22156280834dc8adc353b2766d8578265b5ac00207048e4bc81f0c3ddcd9dbd"),
    "paper_claim": (48, "04912ebe1c2c89ac25ac9b0d3b461372fe3c254204f6f0e37189426b49051ef0"),
    "speed_sweep": (12, "05f970fec7c892265ac3f86120d567308b35a4ee99ec15c100201822226ac8e7"),
    "spring_rate_speed": (54, "d1e6356f9adb29a278044143d8c447bff8f88cfa8a005b33816a64b44eaf6613"),
    "swingarm_pivot": (20, "51e910f841dd188e4618de35ad8c550a7ceba6a2c385bab713c6c5eb8540bf96"),
}
#: Planning 9216 rows takes seconds; the same machinery is held by eccentric_sobol in `make test`.
SLOW = {"eccentric_sobol_10k"}


@pytest.fixture
def fixed_versions(monkeypatch):
    monkeypatch.setattr(code_version, "model_version", lambda: "model-fixed")
    monkeypatch.setattr(code_version, "exudyn_version", lambda: "exudyn-fixed")


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW else n
                                  for n in sorted(PINNED)])
def test_shipped_run_ids_are_pinned(name, fixed_versions):
    study, points = design_check.load(str(shipped("studies", f"{name}.yaml")))
    ids = [row["run_id"] for row in plan.plan(study, list(points))]
    assert (len(ids), hashlib.sha256("\n".join(ids).encode()).hexdigest()) == PINNED[name]


def test_every_shipped_grid_study_is_pinned():
    grids = {p.stem for p in shipped("studies").glob("*.yaml") if "optimize:" not in p.read_text(encoding="utf-8")}
    assert grids == set(PINNED)
