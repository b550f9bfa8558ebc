"""Multibody runs: statics vs kinetostatics, loop closure, energy, metrics, CLI."""
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

pytest.importorskip("exudyn")

from suspension import kinetostatics  # noqa: E402
from suspension.config.scenarios import load_scenario  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.multibody.simulate import simulate  # noqa: E402
from suspension.config.runspec import resolve  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BOTH = ["reference", "eccentric"]


def run(name, scenario, over=None, solver=None):
    return simulate(resolve(load_suspension(name), load_scenario(scenario, over), solver))


@pytest.fixture(scope="module")
def leyni():
    return {n: run(n, "leyni") for n in BOTH}


@pytest.mark.parametrize("name", BOTH)
def test_static_sweep_matches_kinetostatics(name):
    res = run(name, "static_sweep")
    assert len(res["sweep"]) >= 5
    p = load_suspension(name).params
    for row in res["sweep"]:
        ks = float(kinetostatics.solve(p, [row["wt_mm"]])["wheel_load_N"][0])
        assert abs(ks - row["wheel_load_N"]) <= 0.005 * row["wheel_load_N"]
    wts = [r["wt_mm"] for r in res["sweep"]]
    assert wts == sorted(wts) and wts[-1] - wts[0] > 100.0  # spans the travel


@pytest.mark.parametrize("name", BOTH)
def test_leyni_run(leyni, name):
    res = leyni[name]
    m, sig, st = res["metrics"], res["signals"], res["static"]
    assert st["tire_fz_static_N"] == pytest.approx(2700.0, rel=1e-4)  # lowered to the Eq. 2 load
    # t = 0 is static equilibrium: the signals start flat
    first = sig["t_s"] < 0.3
    assert np.ptp(sig["wheel_y_mm"][first]) < 0.05 and np.ptp(sig["tire_fz_N"][first]) < 5.0
    # static axle height below road + R0 by the tire deflection
    assert sig["wheel_y_mm"][0] == pytest.approx(320.0 - st["tire_deflection_static_mm"], abs=1e-6)
    assert 15.0 < st["tire_deflection_static_mm"] < 19.0
    assert abs(st["sag_mm"] - kinetostatics.sag_mm(load_suspension(name).params)) < 3.0
    assert 20.0 < m["wheel_rise_max_mm"] < 60.0 and m["wheel_acc_max_ms2"] > 50.0
    # issue 10, item 4: the default bench keeps contact with the contact map's margin
    # (>= 15 % of the static load; 0.241 / 0.248 at 400 mm ramps, docs/explanations/paper-claim.md, "the contact map")
    assert m["liftoff_s"] == 0.0 and m["tire_load_min_ratio"] >= 0.15
    assert math.isnan(m["frame_vdv_ms175"])  # frame driven on the bench: n/a, not 0
    # the absolute peak is the larger signed one, each at least what the samples show
    ay = sig["wheel_ay_ms2"]
    assert m["wheel_acc_max_ms2"] == max(m["wheel_acc_up_max_ms2"], m["wheel_acc_down_max_ms2"])
    assert m["wheel_acc_up_max_ms2"] >= ay.max() > 0.99 * m["wheel_acc_up_max_ms2"]
    assert m["wheel_acc_down_max_ms2"] >= -ay.min() > 0.99 * m["wheel_acc_down_max_ms2"]
    # the shipped reference never reaches its rate change on leyni; the eccentric has one rate
    if name == "reference":
        assert m["spring_rate2_travel_max_mm"] == 0.0 and m["spring_rate2_time_s"] == 0.0
    else:
        assert math.isnan(m["spring_rate2_travel_max_mm"]) and math.isnan(m["spring_rate2_time_s"])
    assert np.all(np.diff(sig["t_s"]) == pytest.approx(1e-3))
    # four bumps: four separate peaks of the wheel height
    peaks = np.flatnonzero(np.diff((sig["wheel_y_mm"] > sig["wheel_y_mm"][0] + 15.0).astype(int)) == 1)
    assert peaks.size == 4


def test_eccentric_loop_stays_closed(leyni):
    assert leyni["eccentric"]["checks"]["loop_gap_max_m"] < 1e-6


@pytest.mark.parametrize("name", BOTH)
@pytest.mark.parametrize("load_N", [None, 1500.0, 4000.0])
def test_held_frame_preload_finds_the_free_frame_equilibrium(name, load_N):
    """The bench holds its frame still and lifts it until the tire carries the load; the
    quarter vehicle's frame is a free body that settles there in one static solve. Both
    are the same equilibrium: sag within 1e-4 mm (the static solves' tolerance, not a
    modelling allowance), tire load within 1e-6. 1500 N tops the eccentric out (its
    preload carries more), 4000 N is far below the start: the preload's steps must cross
    the wheel's kinks without losing the tire.
    """
    over = {"road.count": 1, "duration_s": 0.02} | ({} if load_N is None else {"static_load_N": load_N})
    bench, free = run(name, "leyni", over)["static"], run(name, "quarter_vehicle", over)["static"]
    assert bench["sag_mm"] == pytest.approx(free["sag_mm"], abs=1e-4)
    assert bench["tire_fz_static_N"] == pytest.approx(free["tire_fz_static_N"], rel=1e-6)
    if load_N is not None:
        assert bench["tire_fz_static_N"] == pytest.approx(load_N, rel=1e-6)


def test_preload_that_cannot_settle_is_a_solver_failure(monkeypatch):
    """One solve is never enough from the kinetostatic start: the run fails with a reason, no hang."""
    import suspension.multibody.simulate as simulate_module

    monkeypatch.setattr(simulate_module, "_PRELOAD_MAX_SOLVES", 1)
    with pytest.raises(simulate_module.SolverFailure, match=r"static preload: tire load .* after 1 solves, wanted"):
        run("reference", "leyni", {"road.count": 1, "duration_s": 0.02})


def test_a_singular_system_fails_its_solve_with_the_project_settings():
    """A singular system must fail its solve, not return an answer, with the linear solver
    integrate.settings picks (Eigen's dense LU, 1-4 % fewer instructions, does not report
    one itself): a free body under a load (statics) and a coordinate held twice (dynamics)."""
    import exudyn as exu
    import exudyn.itemInterface as eii
    from suspension.multibody.integrate import quiet, settings

    quiet()
    spec = resolve(load_suspension("reference"), load_scenario("leyni"))

    def body_under_load(double_hold: bool):
        sc = exu.SystemContainer()
        mbs = sc.AddSystem()
        ground = mbs.AddNode(eii.NodePointGround())
        node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[0.0, 0.0, 0.0]))
        mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=1.0, inertia=1.0))
        m_ground = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
        m_y = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=1))
        for _ in range(2 if double_hold else 0):
            mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[m_ground, m_y]))
        mbs.AddLoad(eii.LoadCoordinate(markerNumber=m_y, load=-1.0))
        mbs.Assemble()
        return sc, mbs

    def fails(solve) -> bool:  # False or an Exudyn error: both become a failed run in simulate
        try:
            return not solve(ss)
        except exu.ExudynError:
            return True

    ss = settings(spec["solver"], end_s=0.01)
    ss.timeIntegration.numberOfSteps = 10
    free_sc, free = body_under_load(double_hold=False)
    held_sc, held = body_under_load(double_hold=True)
    assert fails(free.SolveStatic)
    assert fails(held.SolveDynamic)


def test_quarter_vehicle_has_ride_metrics():
    res = run("reference", "quarter_vehicle", {"road.count": 1, "road.run_out_m": 3.0})
    m = res["metrics"]
    assert m["frame_acc_wk_rms_ms2"] > 0.0 and m["frame_vdv_ms175"] > 0.0
    load = kinetostatics.statics.rear_static_load_N(load_suspension("reference").params)
    assert res["static"]["frame_mass_kg"] == pytest.approx(load / 9.81 - res["static"]["parts_mass_kg"], rel=1e-9)
    assert res["static"]["tire_fz_static_N"] == pytest.approx(load, rel=1e-6)


@pytest.mark.parametrize("name", BOTH)
def test_energy_conserved_without_damping_and_slip(name):
    over = {"speed_kmh": 0.0, "duration_s": 1.0, "model.damper_enabled": False,
            "model.tire_damping_enabled": False, "model.slip_enabled": False}
    solver = {"record_energy": True}
    eq = run(name, "leyni", over, solver)["signals"]["energy_J"]
    sag = kinetostatics.sag_mm(load_suspension(name).params)
    res = run(name, "leyni", {**over, "release.wt_mm": sag + 9.0}, solver)
    e = res["signals"]["energy_J"]
    oscillation = e[0] - eq[0]
    assert oscillation > 1.0 and res["metrics"]["tire_load_min_N"] > 0.0  # in contact, inside the stops
    assert np.max(np.abs(e - e[0])) <= 0.005 * oscillation


def _cli(*args, cwd):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "suspension", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


def test_cli_writes_files_and_figures(tmp_path):
    out = tmp_path / "out"
    r = _cli("simulate", "reference", "eccentric", "--scenario", "leyni", "--out", str(out), "--plot",
             "--set", "scenario.road.count=1", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    # Two templates: the comparison table, metrics named for people, Δ % against the reference.
    assert "Peak wheel-centre rise above static [mm]" in r.stdout and "Δ % eccentric" in r.stdout
    table = pd.read_csv(out / "metrics.csv")
    assert list(table["suspension"]) == BOTH and table.columns[0] == "suspension"
    ts = pd.read_parquet(out / "timeseries.parquet")
    assert list(ts.columns) == ["suspension", "t_s", "signal", "value"]
    assert {"wheel_y_mm", "wheel_ay_ms2", "tire_fz_N", "tire_fx_N", "shock_length_mm", "frame_ay_ms2"} <= set(ts["signal"])
    assert sorted(p.name for p in out.iterdir()) == ["fig10_wheel_height.png", "fig11_wheel_acceleration.png",
                                                     "metrics.csv", "timeseries.parquet"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no stray files (solution/, ...)
    assert "EXUDYN" not in r.stdout + r.stderr


def test_cli_static_sweep_table(tmp_path):
    r = _cli("simulate", "eccentric", "--scenario", "static_sweep", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    table = pd.read_csv(tmp_path / "o" / "metrics.csv")
    assert list(table.columns[:3]) == ["suspension", "wheel_load_N", "wt_mm"] and len(table) >= 5


@pytest.mark.parametrize("args, text", [
    (["--scenario", "leyn"], "did you mean 'leyni'"),
    (["--scenario", "leyni", "--set", "eccentric.spring.rate_N_per_m=95"],
     "--set: eccentric.spring.rate_N_per_m: unknown parameter; did you mean 'rate_N_per_mm'"),
    (["--scenario", "leyni", "--set", "eccentric.geometry.FG_mm=-1"], "--set: eccentric.geometry.FG_mm: must be > 0, got -1"),
    (["--scenario", "leyni", "--set", "scenario.speed_kmh=500"], "scenario.speed_kmh: must be <= 130"),
    (["--scenario", "leyni", "--set", "solver.stepsize=1"], "solver.stepsize: unknown parameter"),
])
def test_cli_errors_exit_2_with_one_line(tmp_path, args, text):
    r = _cli("simulate", "eccentric", *args, cwd=tmp_path)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and text in r.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", BOTH)
def test_default_step_converged(name):
    from suspension.multibody.accuracy import finer, peak_errors
    from suspension.multibody.integrate import event_windows_s

    spec = resolve(load_suspension(name), load_scenario("leyni"))
    res, ref = simulate(spec), simulate({**spec, "solver": finer(spec["solver"])})
    windows = event_windows_s(spec["scenario"], spec["tire"], {**spec["solver"], "event_tail_s": 0.3},
                              spec["scenario"]["duration_s"])
    err = peak_errors(res, ref, windows)
    assert err["worst_force_acc_rel"] <= 0.01 and err["worst_disp_mm"] <= 0.2


@pytest.mark.parametrize("name", BOTH)
def test_peaks_and_liftoff_do_not_depend_on_the_output_rate(name):
    """Issue 10, item 2: the sharp bench's peak metrics within 0.3 % and each lift-off
    edge within 0.2 ms of a run with a 1e-4 s obstacle step sampled at 10 kHz (read at
    1 kHz samples the peak load was 1.2-1.4 % low and lift-off 3 % off)."""
    from suspension.multibody.accuracy import metric_errors, reference_solver

    spec = resolve(load_suspension(name), load_scenario("leyni_sharp"))
    res, ref = simulate(spec), simulate({**spec, "solver": reference_solver(spec["solver"])})
    err = metric_errors(res, ref)
    assert err["liftoff_count"] == 4  # leyni_sharp's 50 mm ramps throw the wheel at every bump
    # the upward peak converges more slowly with the step: 0.44 % off on this bench at the
    # default step, within the 0.5 % names.py gives it
    assert err["wheel_acc_up_max_ms2_rel"] <= 0.005, err
    others = {k: v for k, v in err.items() if k.endswith("_rel") and k not in ("wheel_acc_up_max_ms2_rel", "worst_peak_rel")}
    assert max(others.values()) <= 0.003, err
    assert err["liftoff_edge_s"] <= 2e-4, err
    assert res["metrics"]["liftoff_max_s"] == pytest.approx(max(b - a for a, b in res["extremes"]["liftoff_intervals_s"]))


def test_second_rate_depth_is_the_shock_travel_past_the_rate_change():
    """paper_claim's refitted reference (rate change at 60.5 mm) goes past it on leyni."""
    over = {"spring.rate_change_mm": 60.5, "spring.rate2_N_per_mm": 154.8, "spring.preload_mm": 16.9}
    m = simulate(resolve(load_suspension("reference", over), load_scenario("leyni")))["metrics"]
    assert m["spring_rate2_travel_max_mm"] == pytest.approx(m["shock_travel_max_mm"] - 60.5, abs=1e-9)
    assert 0.0 < m["spring_rate2_travel_max_mm"] < 5.0
    # four bumps, each a few hundredths of a second past the rate change
    assert 0.0 < m["spring_rate2_time_s"] < 4 * 0.05
