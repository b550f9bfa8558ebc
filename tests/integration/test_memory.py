"""One process running many simulations keeps its memory (the ~0.6 MB per run leak)."""
from __future__ import annotations

import gc

import pytest

from suspension.study.design import check as design_check
from suspension.study.run import plan
from suspension.study.run.worker import rss_mb

pytestmark = pytest.mark.slow


def test_simulate_does_not_grow_per_run(tmp_path):
    from suspension.multibody.simulate import simulate

    path = tmp_path / "m.yaml"
    path.write_text("suspensions: [eccentric]\nscenario: leyni\n")
    run_spec = plan.plan(*design_check.load(str(path)))[0]["spec"]
    rss = []
    for _ in range(25):
        simulate(run_spec)
        gc.collect()
        rss.append(rss_mb())
    # 0.05 MB per run: the bound; the cycle through Exudyn cost 0.6 (12 MB over these 20 runs).
    assert (rss[-1] - rss[4]) / 20 <= 0.05, rss


def test_a_model_built_outside_simulate_is_left_alone(tmp_path):
    from suspension.multibody import model
    from suspension.multibody.simulate import simulate

    path = tmp_path / "m.yaml"
    path.write_text("suspensions: [eccentric]\nscenario: leyni\n")
    run_spec = plan.plan(*design_check.load(str(path)))[0]["spec"]
    mine = model.build(run_spec, wt0_mm=10.0, frame_y_m=0.0)
    n_objects = mine.mbs.systemData.NumberOfObjects()
    simulate(run_spec)
    assert mine.mbs.systemData.NumberOfObjects() == n_objects > 0
