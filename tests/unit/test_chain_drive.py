"""Chain drive (kinetostatics.chain_drive): each definition against a construction that does not share its formula."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from suspension import kinetostatics
from suspension.cli import main
from suspension.config.templates import load_suspension
from suspension.api.curve_table import curve_frame, drive_summary
from suspension.kinetostatics import chain_drive as cd

ORIGIN = np.zeros(2)


def _line_normal(t_front, t_rear):
    """Unit normal of the line through two points, pointing up."""
    d = np.asarray(t_rear, float) - np.asarray(t_front, float)
    n = np.array([-d[1], d[0]]) / np.hypot(*d)
    return n if n[1] > 0 else -n


def test_pitch_radius_of_a_hexagon_is_the_pitch():
    # Six rollers a pitch apart on a circle form a regular hexagon: radius = side.
    assert cd.pitch_radius_mm(15.875, 6) == pytest.approx(15.875, rel=1e-15)
    # Many teeth: the circle's circumference tends to the polygon's N p, longer by (pi/N)^2 / 6 = 1.03e-5 at N 400.
    assert 2 * math.pi * cd.pitch_radius_mm(15.875, 400) == pytest.approx(400 * 15.875, rel=1.1e-5)
    assert 2 * math.pi * cd.pitch_radius_mm(15.875, 400) > 400 * 15.875
    with pytest.raises(ValueError):
        cd.pitch_radius_mm(15.875, 2)


@pytest.mark.parametrize("front, r_front, rear, r_rear", [
    ((70.0, 15.0), 38.2, (-541.0, -5.0), 101.1),      # the shipped drive at sag
    ((70.0, 15.0), 38.2, (-531.5, -101.0), 101.1),    # at full extension
    ((0.0, 0.0), 60.0, (-300.0, 80.0), 20.0),         # front larger, rear above
    ((120.0, -60.0), 30.0, (-420.0, 40.0), 30.0),     # equal radii
])
def test_tension_run_is_the_upper_tangent_by_minimum_distance(front, r_front, rear, r_rear):
    """Sampled circles: each touches the line (minimum distance 0 at the returned point) and lies below it."""
    tf, tr = cd.tension_run_mm(front, r_front, rear, r_rear)
    tf, tr = tf[0], tr[0]
    n = _line_normal(tf, tr)
    angle = np.linspace(0.0, 2 * math.pi, 200_001)
    ring = np.stack([np.cos(angle), np.sin(angle)], axis=1)
    # Sampling resolution: a circle sampled at step h sits up to r h^2 / 8 inside its true top.
    for centre, r, touch in ((front, r_front, tf), (rear, r_rear, tr)):
        pts = np.asarray(centre) + r * ring
        height = (pts - tf) @ n  # signed distance above the line
        assert height.max() == pytest.approx(0.0, abs=1e-6), "the line must touch the circle"
        assert height.max() <= 1e-9, "and never cut it: both circles lie below the upper run"
        nearest = pts[np.argmax(height)]
        assert np.hypot(*(nearest - touch)) < 1e-3 * r, "at the returned tangent point"
    # Upper: above both centres (the other external tangent lies below them).
    assert (np.asarray(front) - tf) @ n == pytest.approx(-r_front, abs=1e-9)
    assert (np.asarray(rear) - tf) @ n == pytest.approx(-r_rear, abs=1e-9)


def test_no_tangent_when_one_circle_holds_the_other():
    with pytest.raises(ValueError, match="holds"):
        cd.tension_run_mm((0.0, 0.0), 10.0, (-50.0, 0.0), 100.0)
    with pytest.raises(ValueError, match="holds"):
        cd.open_belt_length_mm((0.0, 0.0), 10.0, (-50.0, 0.0), 100.0)


def _hull_perimeter(centres_radii, links: int) -> float:
    """Perimeter of the convex hull of chain rollers around the circles: a polygon of ``links`` links per circle."""
    pts = []
    for (cx, cy), r in centres_radii:
        a = np.linspace(0.0, 2 * math.pi, links, endpoint=False)
        pts.append(np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1))
    hull = ConvexHull(np.concatenate(pts))
    return float(hull.area)  # the "area" of a 2-D hull is its perimeter


@pytest.mark.parametrize("front, r_front, rear, r_rear", [
    ((70.0, 15.0), 38.19, (-541.0, -5.0), 101.09),
    ((0.0, 0.0), 60.0, (-300.0, 80.0), 20.0),
    ((10.0, 5.0), 45.0, (-600.0, 30.0), 45.0),
])
def test_open_belt_length_against_a_polygon_of_many_links(front, r_front, rear, r_rear):
    """The chain wrapped tight is the convex hull of its rollers: 20000 links per sprocket.

    A chord of angle h is short of its arc by r h^3 / 24: over the wrap the
    polygon is ~r h^2 pi / 24 ~ 1e-6 mm short, far inside 1e-4 mm; a wrong
    wrap term (crossed belt, or pi (R + r) alone) is off by millimetres.
    """
    exact = float(cd.open_belt_length_mm(front, r_front, rear, r_rear)[0])
    polygon = _hull_perimeter([(front, r_front), (rear, r_rear)], 20_000)
    assert polygon == pytest.approx(exact, abs=1e-4)
    assert polygon < exact  # a chord is shorter than its arc


def test_squat_point_and_anti_squat_by_hand():
    """Arm along y = 0, chain line y = 100 - 0.1 x: I = (1000, 0); P (-500, -300): slope 0.2; h / wb 0.4: 50 %."""
    pivot, axle = ORIGIN, np.array([-500.0, 0.0])
    t_front, t_rear = np.array([0.0, 100.0]), np.array([-500.0, 150.0])
    assert cd.squat_point_mm(pivot, axle, t_front, t_rear)[0] == pytest.approx([1000.0, 0.0], abs=1e-9)
    pct = cd.anti_squat_pct([-500.0, -300.0], pivot, axle, t_front, t_rear, 600.0, 1500.0)
    assert pct[0] == pytest.approx(50.0, rel=1e-12)


def _parallel_params(sag_axle):
    """A chain drive with equal sprockets whose centre S lies on the swing-arm line O-B at ``sag_axle``."""
    s = -0.15 * np.asarray(sag_axle)
    return {"chain.front_teeth": 40, "chain.rear_teeth": 40, "chain.pitch_mm": 15.875,
            "chain.sprocket_x_mm": float(s[0]), "chain.sprocket_y_mm": float(s[1]), "vehicle.cg_height_mm": 600.0,
            "vehicle.wheelbase_mm": 1500.0, "swingarm.length_mm": float(np.hypot(*sag_axle)),
            "travel.wo_extended_mm": float(sag_axle[1]) - 50.0}


def test_parallel_chain_and_arm_put_the_squat_point_at_infinity():
    """Equal sprockets, S on the arm line: the tension run is parallel to the arm, I is at infinity (NaN),
    and the line P-I is parallel to the arm: anti-squat = 100 tan(arm) wb / h exactly."""
    axle = np.array([-500.0, -50.0])
    params = _parallel_params(axle)
    curves = cd.drive_curves(params, axle[None, :], 300.0)
    assert np.isnan(curves["squat_point_x_mm"][0]) and np.isnan(curves["squat_point_y_mm"][0])
    arm_slope = axle[1] / axle[0]
    assert curves["anti_squat_pct"][0] == pytest.approx(100.0 * arm_slope * 1500.0 / 600.0, rel=1e-12)
    # The limit is continuous: the sprocket a hair off the line gives a finite I far away, the same anti-squat.
    near = dict(params, **{"chain.sprocket_y_mm": params["chain.sprocket_y_mm"] + 1e-6})
    off = cd.drive_curves(near, axle[None, :], 300.0)
    assert abs(off["squat_point_x_mm"][0]) > 1e6
    assert off["anti_squat_pct"][0] == pytest.approx(curves["anti_squat_pct"][0], rel=1e-6)


def test_chain_growth_of_equal_sprockets_is_twice_the_centre_distance_change():
    """Equal radii: L = 2 d + 2 pi r, so the growth is 2 (d - d at full extension)."""
    axle0 = np.array([-500.0, -50.0])
    params = _parallel_params(axle0)
    length, wo0 = params["swingarm.length_mm"], params["travel.wo_extended_mm"]
    wo = np.array([wo0, wo0 + 40.0, wo0 + 120.0])
    axle = np.stack([-np.sqrt(length**2 - wo**2), wo], axis=1)
    s = np.array([params["chain.sprocket_x_mm"], params["chain.sprocket_y_mm"]])
    d = np.hypot(*(axle - s).T)
    growth = cd.drive_curves(params, axle, 300.0)["chain_growth_mm"]
    assert growth == pytest.approx(2.0 * (d - d[0]), abs=1e-9)
    assert growth[0] == 0.0


def test_anti_squat_is_invariant_when_the_whole_frame_is_translated():
    """Pivot, axle, sprocket and contact moved together: the same anti-squat, the squat point moved with them."""
    rng = np.random.default_rng(29)
    s, r_front, r_rear = np.array([70.0, 15.0]), 38.19, 101.09
    axle = np.array([[-531.5, -101.0], [-541.0, -5.0], [-536.6, 69.0]])
    contact = axle - [0.0, 303.1]
    tf, tr = cd.tension_run_mm(s, r_front, axle, r_rear)
    base = cd.anti_squat_pct(contact, ORIGIN, axle, tf, tr, 650.0, 1530.0)
    squat = cd.squat_point_mm(ORIGIN, axle, tf, tr)
    for shift in rng.uniform(-800.0, 800.0, size=(5, 2)):
        tf2, tr2 = cd.tension_run_mm(s + shift, r_front, axle + shift, r_rear)
        moved = cd.anti_squat_pct(contact + shift, shift, axle + shift, tf2, tr2, 650.0, 1530.0)
        assert moved == pytest.approx(base, rel=1e-9)
        assert cd.squat_point_mm(shift, axle + shift, tf2, tr2) == pytest.approx(squat + shift, abs=1e-6)
    # A wrong pivot (not moved with the frame) must show: the check can fail.
    wrong = cd.anti_squat_pct(contact + 100.0, ORIGIN, axle + 100.0, *cd.tension_run_mm(s + 100.0, r_front,
                                                                                           axle + 100.0, r_rear),
                              650.0, 1530.0)
    assert not np.allclose(wrong, base, rtol=1e-3)


def test_shipped_suspensions_have_equal_drive_curves_at_equal_wheel_travel():
    """Both shipped templates share swing arm, chain, tire and vehicle: equal anti-squat, growth, contact and
    squat point at every WT, whatever their linkages do."""
    frames = [curve_frame(load_suspension(name), 5.0)[0] for name in ("reference", "eccentric")]
    assert np.array_equal(frames[0]["wt_mm"], frames[1]["wt_mm"])
    for column in cd.CURVE_COLUMNS:
        a, b = (f[column].to_numpy() for f in frames)
        assert np.all(np.isfinite(a)), column
        assert a == pytest.approx(b, rel=1e-12, abs=1e-9), column
    # Anti-squat falls as the arm rises through the travel (I moves down the chain line): a real slope.
    anti = frames[0]["anti_squat_pct"].to_numpy()
    assert np.all(np.diff(anti) < 0.0) and anti[0] - anti[-1] > 50.0


def test_progression_and_the_study_columns_agree_with_the_curves():
    """progression from the lever ratio at the two ends; the run columns equal the curves at sag and over the travel."""
    assert cd.progression_pct([2.0, 1.9, 1.5]) == pytest.approx(25.0)
    t = load_suspension("eccentric")
    p = t.params
    tire = {"radius_m": 0.320, "vertical.stiffness_N_per_m": 160000.0}
    assert cd.loaded_radius_mm(p, tire) == pytest.approx(320.0 - 2700.0 / 160.0, abs=0.01)  # 2700 N (DOMAIN)
    sag = kinetostatics.sag_mm(p)
    q = cd.drive_quantities(p, tire, sag, step_mm=1.0)
    summary = drive_summary(t, sag)
    assert q["anti_squat_sag_pct"] == pytest.approx(summary["anti_squat_sag_pct"], rel=1e-12)
    assert q["progression_pct"] == pytest.approx(summary["progression_pct"], rel=1e-12)
    frame = curve_frame(t, 1.0)[0]
    assert q["anti_squat_min_pct"] == pytest.approx(frame["anti_squat_pct"].min(), rel=1e-12)
    assert q["anti_squat_max_pct"] == pytest.approx(frame["anti_squat_pct"].max(), rel=1e-12)
    assert q["chain_growth_max_mm"] == pytest.approx(frame["chain_growth_mm"].max(), abs=1e-9)
    lr = frame["lever_ratio"].to_numpy()
    assert q["progression_pct"] == pytest.approx(100.0 * (lr[0] - lr[-1]) / lr[0], rel=1e-9)
    # Without a chain drive only the progression is a number.
    bare = {k: v for k, v in p.items() if k not in cd.KEYS}
    q0 = cd.drive_quantities(bare, tire, sag)
    assert q0["progression_pct"] == pytest.approx(q["progression_pct"], rel=1e-9)
    assert all(math.isnan(q0[c]) for c in cd.COLUMNS if c != "progression_pct")


def _eccentric_without_chain_text() -> str:
    from suspension.core import folders

    text = folders.shipped("templates", "suspensions", "eccentric.yaml").read_text()
    lines, out, skip = text.splitlines(), [], False
    for line in lines:
        if line == "chain:":
            skip = True
            continue
        if skip and line.startswith("  "):
            continue
        skip = False
        if not line.strip().startswith("chain."):
            out.append(line)
    return "\n".join(out) + "\n"


def test_a_template_with_part_of_the_chain_drive_is_one_line(tmp_path, capsys):
    path = tmp_path / "half.yaml"
    path.write_text(_eccentric_without_chain_text())  # keeps vehicle.cg_height_mm, drops chain.*
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "cg_height_mm:" in t)
    out = tmp_path / "c.csv"
    assert main(["curves", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.splitlines() == [f"{path}:{line}: vehicle.cg_height_mm: the chain drive needs all of its keys: also "
                                "set chain.front_teeth, chain.rear_teeth, chain.pitch_mm, chain.sprocket_x_mm, "
                                "chain.sprocket_y_mm"]
    assert not out.exists()


@pytest.mark.parametrize("block, message", [
    ("chain:\n  front_teeth: 5\n", ":3: chain.front_teeth: must be >= 9, got 5"),
    ("chain:\n  front_teeth: 15.5\n", ":3: chain.front_teeth: must be an integer, got 15.5"),
    ("vehicle:\n  cg_height_mm: 5000\n", ":3: vehicle.cg_height_mm: must be <= 1500, got 5000"),
])
def test_chain_keys_are_bounded(tmp_path, capsys, block, message):
    path = tmp_path / "bad.yaml"
    path.write_text("extends: eccentric\n" + block)
    assert main(["curves", str(path), "--out", str(tmp_path / "c.csv")]) == 2
    assert capsys.readouterr().err.splitlines() == [f"{path}{message}"]


def test_a_chain_that_cannot_run_is_one_line(tmp_path, capsys):
    path = tmp_path / "huge.yaml"
    # A 250 mm arm brings the axle within the big rear sprocket's reach of the countershaft.
    path.write_text("extends: reference\nswingarm:\n  length_mm: 250.0\nchain:\n  rear_teeth: 70\n  pitch_mm: 20.0\n"
                    "  sprocket_x_mm: -200.0\n  sprocket_y_mm: -100.0\n")
    out = tmp_path / "c.csv"
    assert main(["curves", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.splitlines() == [f"{path}: chain: one sprocket's pitch circle holds the other's, they have no "
                                "common tangent"]
    assert not out.exists()


def test_the_numbers_the_readme_quotes():
    """docs/explanations/chain-drive.md and the `curves` summary lines of docs/explanations/model.md, from the shipped templates."""
    ref, ecc = load_suspension("reference"), load_suspension("eccentric")
    frame = curve_frame(ref, 1.0)[0]
    assert frame["anti_squat_pct"].iloc[0] == pytest.approx(116.6, abs=0.05)
    assert frame["anti_squat_pct"].iloc[-1] == pytest.approx(15.6, abs=0.05)
    s_ref, s_ecc = (drive_summary(t, kinetostatics.sag_mm(t.params)) for t in (ref, ecc))
    assert (round(s_ref["anti_squat_sag_pct"], 1), round(s_ecc["anti_squat_sag_pct"], 1)) == (58.3, 57.8)
    assert (round(s_ref["progression_pct"], 1), round(s_ecc["progression_pct"], 1)) == (2.5, 41.9)
    assert round(s_ref["chain_growth_bump_mm"], 1) == -7.1
    assert s_ref["chain_growth_max_mm"] == 0.0 and s_ref["chain_growth_max_at_wt_mm"] == 0.0
    # The chain is longest where S, O and B line up, B = -L S / |S|: 12.4 mm below full extension.
    p = ref.params
    s = np.array([p["chain.sprocket_x_mm"], p["chain.sprocket_y_mm"]])
    wo_longest = -p["swingarm.length_mm"] * s[1] / np.hypot(*s)
    assert p["travel.wo_extended_mm"] - wo_longest == pytest.approx(12.4, abs=0.05)
    wo = np.linspace(-130.0, -90.0, 40001)
    axle = np.stack([-np.sqrt(p["swingarm.length_mm"] ** 2 - wo ** 2), wo], axis=1)
    growth = cd.drive_curves(p, axle, 300.0)["chain_growth_mm"]
    assert wo[np.argmax(growth)] == pytest.approx(wo_longest, abs=2e-3)


def test_the_pivot_study_range_the_readme_quotes():
    """studies/swingarm_pivot.yaml: anti-squat at sag from 39 % (pivot -10 mm) to 112 % (+30 mm)."""
    from suspension.kinetostatics.pivot_move import moved_pivot

    tire = {"radius_m": 0.320, "vertical.stiffness_N_per_m": 160000.0}
    values = []
    for name in ("reference", "eccentric"):
        p = load_suspension(name).params
        for d, x in ((-10.0, 60.0), (-10.0, 80.0), (30.0, 60.0), (30.0, 80.0)):
            q = dict(p, **moved_pivot(p, d), **{"chain.sprocket_x_mm": x})
            values.append(cd.drive_quantities(q, tire, kinetostatics.sag_mm(q))["anti_squat_sag_pct"])
    assert round(min(values)) == 39
    assert round(max(values)) == 112
