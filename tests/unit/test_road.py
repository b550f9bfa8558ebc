"""Road polylines: exact geometry, O(log n) look-ups, ISO 8608 statistics, validation."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import signal

from suspension.core.errors import ConfigError
from suspension.road.profile import (
    Road, build_road, bump_windows_m, course_length_m, iso8608_gd_m3,
)

LEYNI = {"kind": "bumps", "height_mm": 30, "ramp_up_mm": 100, "top_mm": 200,
         "ramp_down_mm": 150, "spacing_m": 2.0, "count": 4, "run_in_m": 5.0,
         "run_out_m": 3.0}


def iso_spec(**over):
    spec = {"kind": "iso8608", "class": "C", "seed": 3, "length_m": 1000.0,
            "run_in_m": 4.0}
    spec.update(over)
    return spec


# ------------------------------------------------------------------ geometry

def test_bump_vertices_exact():
    road = build_road(LEYNI)
    xs, ys = [0.0], [0.0]
    for i in range(4):
        x0 = 5.0 + 2.0 * i
        xs += [x0, x0 + 0.1, x0 + 0.3, x0 + 0.45]
        ys += [0.0, 0.03, 0.03, 0.0]
    xs.append(5.0 + 6.0 + 0.45 + 3.0)
    ys.append(0.0)
    np.testing.assert_allclose(road.x_m, xs, rtol=0, atol=1e-12)
    np.testing.assert_allclose(road.y_m, ys, rtol=0, atol=1e-15)
    assert road.length_m == pytest.approx(14.45, abs=1e-12)


def test_bump_slopes_and_heights():
    road = build_road(LEYNI)
    x = np.array([-1.0, 2.0, 5.05, 5.2, 5.4, 6.0, 7.05, 100.0])
    np.testing.assert_allclose(road.slope(x), [0, 0, 0.3, 0, -0.2, 0, 0.3, 0], atol=1e-12)
    np.testing.assert_allclose(road.height_m([5.05, 5.2, 5.4]), [0.015, 0.03, 0.01],
                               atol=1e-12)
    # scalar in, scalar out
    assert road.slope(5.05) == pytest.approx(0.3)


def test_triangle_bump_has_single_apex():
    road = build_road({**LEYNI, "top_mm": 0, "count": 1})
    np.testing.assert_allclose(road.x_m, [0, 5.0, 5.1, 5.25, 8.25], atol=1e-12)
    np.testing.assert_allclose(road.y_m, [0, 0, 0.03, 0, 0], atol=1e-15)


def test_step_is_a_one_mm_ramp():
    road = build_road({"kind": "step", "height_mm": 20, "run_in_m": 2, "run_out_m": 3})
    np.testing.assert_allclose(road.x_m, [0, 2, 2.001, 5.001], atol=1e-12)
    np.testing.assert_allclose(road.y_m, [0, 0, 0.02, 0.02])
    assert road.height_m(50.0) == pytest.approx(0.02)  # flat beyond the end
    assert road.slope(2.0005) == pytest.approx(20.0)


def test_sine_samples_and_accuracy():
    spec = {"kind": "sine", "amplitude_mm": 10, "wavelength_m": 2.0, "cycles": 3,
            "run_in_m": 1.0, "run_out_m": 1.0}
    road = build_road(spec)
    inner = (road.x_m >= 1.0) & (road.x_m <= 7.0)
    assert inner.sum() >= 64 * 3 + 1
    x = np.linspace(1.0, 7.0, 5001)
    exact = 0.01 * np.sin(2 * np.pi * (x - 1.0) / 2.0)
    # chord error of a 64-point sine is A (1 - cos(pi/64)) = 0.12 % of A
    assert np.max(np.abs(road.height_m(x) - exact)) < 0.0013 * 0.01
    assert road.height_m(7.5) == 0.0 and road.x_m[-1] == pytest.approx(8.0)


def test_flat_road():
    road = build_road({"kind": "flat", "length_m": 12})
    assert road.length_m == 12.0 and np.all(road.height_m([-1, 3, 20]) == 0)


def test_road_rejects_non_increasing_x_and_is_read_only():
    with pytest.raises(ValueError):
        Road(np.array([0.0, 1.0, 1.0]), np.zeros(3))
    road = build_road(LEYNI)
    with pytest.raises(ValueError):
        road.y_m[0] = 1.0


# ---------------------------------------------------------------- look-ups

def brute_segments(x_m, lo, hi):
    """Last vertex <= lo, all inside, first vertex >= hi, by plain loops."""
    idx = {i for i, x in enumerate(x_m) if lo <= x <= hi}
    before = [i for i, x in enumerate(x_m) if x <= lo]
    after = [i for i, x in enumerate(x_m) if x >= hi]
    idx |= {before[-1]} if before else set()
    idx |= {after[0]} if after else set()
    if not idx:
        idx = {0}
    return sorted(idx)


@settings(max_examples=300, deadline=None)
@given(lo=st.floats(-3.0, 18.0), width=st.floats(0.0, 4.0))
def test_segments_in_matches_brute_force(lo, width):
    road = build_road(LEYNI)
    hi = lo + width
    got = list(road.segments_in(lo, hi))
    assert got == brute_segments(road.x_m, lo, hi)


def test_segments_in_on_vertices_and_errors():
    road = build_road(LEYNI)
    r = road.segments_in(5.1, 5.3)  # exactly the top of the first bump
    assert list(r) == [2, 3]
    assert list(road.segments_in(100.0, 101.0)) == [road.x_m.size - 1]
    with pytest.raises(ValueError):
        road.segments_in(2.0, 1.0)


# ---------------------------------------------------------------- windows

def test_course_length_and_windows():
    assert course_length_m(LEYNI) == pytest.approx(14.45)
    wins = bump_windows_m(LEYNI)
    np.testing.assert_allclose(wins, [(5 + 2 * i, 5.45 + 2 * i) for i in range(4)])
    assert bump_windows_m({"kind": "flat", "length_m": 5}) == []
    assert bump_windows_m(iso_spec()) == []
    assert course_length_m(iso_spec()) == pytest.approx(1004.0)
    for spec in (LEYNI, iso_spec(length_m=50.0),
                 {"kind": "step", "height_mm": 5, "run_in_m": 1, "run_out_m": 1}):
        assert build_road(spec).x_m[-1] == pytest.approx(course_length_m(spec))


# ---------------------------------------------------------------- ISO 8608

def test_iso8608_psd_matches_class_in_band():
    spec = iso_spec()
    road = build_road(spec)
    rough = road.x_m >= 4.0
    n, psd = signal.welch(road.y_m[rough], fs=100.0, nperseg=2 ** 14)
    target = iso8608_gd_m3(n[1:], "C")
    ratio = psd[1:] / target
    edges = np.geomspace(0.03, 2.5, 9)
    for lo, hi in zip(edges[:-1], edges[1:]):
        band = (n[1:] >= lo) & (n[1:] < hi)
        level = np.exp(np.mean(np.log(ratio[band])))
        # factor 1.5, tighter than asked: a missing factor 2 in amplitude^2 must fail
        assert 1 / 1.5 < level < 1.5, (lo, hi, level)
    # above the band the generator puts nothing
    assert np.all(ratio[n[1:] > 4.0] < 1e-3)


def test_iso8608_deterministic_and_scales_with_class():
    a, b = build_road(iso_spec()), build_road(iso_spec())
    assert np.array_equal(a.y_m, b.y_m)
    other = build_road(iso_spec(seed=4))
    assert not np.allclose(a.y_m, other.y_m)
    # two classes apart is 16x the PSD, 4x the amplitude, same phases
    d, bcls = build_road(iso_spec(**{"class": "D"})), build_road(iso_spec(**{"class": "b"}))
    np.testing.assert_allclose(d.y_m, 4.0 * bcls.y_m, atol=1e-12)


def test_iso8608_starts_flat_and_fades_in():
    road = build_road(iso_spec(length_m=100.0))
    assert np.all(road.height_m([-1.0, 0.0, 2.0, 4.0]) == 0.0)
    assert road.x_m[1] == 4.0
    # the raised-cosine fade leaves the run-in with (nearly) zero slope
    assert abs(road.slope(4.0)) < 1e-3 < np.max(np.abs(road.slope(road.x_m[road.x_m > 10])))
    assert np.std(road.y_m[road.x_m > 10.0]) > 1e-3


def test_iso8608_coarse_dx_limits_band_to_nyquist():
    road = build_road(iso_spec(dx_m=0.25, length_m=400.0))
    assert np.allclose(np.diff(road.x_m[1:]), 0.25)
    assert np.all(np.isfinite(road.y_m))


# ---------------------------------------------------------------- validation

def test_unknown_kind_message():
    with pytest.raises(ConfigError) as err:
        build_road({"kind": "x"})
    assert str(err.value) == ("road.kind: unknown road 'x'; expected one of "
                              "bumps, flat, iso8608, sine, step")


def test_all_problems_reported_at_once():
    spec = dict(LEYNI, height_mm=-3, ramp_up_mm=0, count=2.5, heigth_mm=30)
    del spec["run_out_m"]
    with pytest.raises(ConfigError) as err:
        build_road(spec)
    keys = sorted(p.key for p in err.value.problems)
    assert keys == sorted(["road.count", "road.heigth_mm", "road.height_mm",
                           "road.ramp_up_mm", "road.run_out_m"])
    assert "road.height_mm: must be > 0, got -3" in str(err.value).splitlines()


@pytest.mark.parametrize("spec, key", [
    ({"kind": "flat", "length_m": 0}, "road.length_m"),
    ({"kind": "flat"}, "road.length_m"),
    ({"kind": "flat", "length_m": "long"}, "road.length_m"),
    (dict(LEYNI, spacing_m=0.4), "road.spacing_m"),
    (iso_spec(**{"class": "Z"}), "road.class"),
    (iso_spec(seed=-1), "road.seed"),
    (iso_spec(dx_m=-0.01), "road.dx_m"),
    ({"kind": "sine", "amplitude_mm": 5, "wavelength_m": 1, "cycles": 1.3,
      "run_in_m": 1, "run_out_m": 1}, "road.cycles"),
])
def test_bad_specs(spec, key):
    with pytest.raises(ConfigError) as err:
        build_road(spec)
    assert [p.key for p in err.value.problems] == [key]
    with pytest.raises(ConfigError):
        course_length_m(spec)


def test_where_prefix():
    with pytest.raises(ConfigError) as err:
        build_road({"kind": "flat", "length_m": -1}, where="scenario.road")
    assert str(err.value) == "scenario.road.length_m: must be > 0, got -1"


# ------------------------------------------------------- one key for both ramps

SYMMETRIC = {k: v for k, v in LEYNI.items() if k not in ("ramp_up_mm", "ramp_down_mm")}


def test_ramp_mm_sets_both_ramps_and_an_own_ramp_key_wins():
    both = build_road(dict(SYMMETRIC, ramp_mm=400))
    assert both.x_m[1:5].tolist() == pytest.approx([5.0, 5.4, 5.6, 6.0])
    up_own = build_road(dict(SYMMETRIC, ramp_mm=400, ramp_up_mm=100))
    assert up_own.x_m[1:5].tolist() == pytest.approx([5.0, 5.1, 5.3, 5.7])
    # the same bump as the spelled-out spec
    same = build_road(dict(SYMMETRIC, ramp_mm=100, ramp_down_mm=150))
    assert np.array_equal(same.x_m, build_road(LEYNI).x_m)


def test_leyni_ramp_is_one_scenario_key():
    from suspension.config.scenarios import load_scenario
    shipped, sharp = load_scenario("leyni").road, load_scenario("leyni", {"road.ramp_mm": 50.0}).road
    r0, r1 = build_road(shipped), build_road(sharp)
    assert np.diff(r0.x_m)[1:4].tolist() == pytest.approx([0.4, 0.1, 0.4])  # the contact map's 400 mm
    assert np.diff(r1.x_m)[1:4].tolist() == pytest.approx([0.05, 0.1, 0.05])
    assert build_road(load_scenario("leyni_sharp").road).x_m.tolist() == r1.x_m.tolist()  # the old road exactly


@pytest.mark.parametrize("spec, keys, text", [
    (SYMMETRIC, ["road.ramp_down_mm", "road.ramp_up_mm"], "missing (or give ramp_mm for both ramps)"),
    (dict(LEYNI, ramp_mm=50), ["road.ramp_mm"], "has no effect: ramp_up_mm and ramp_down_mm are both given"),
    (dict(SYMMETRIC, ramp_mm=-5), ["road.ramp_mm"], "must be > 0, got -5"),
])
def test_ramp_key_problems(spec, keys, text):
    with pytest.raises(ConfigError) as err:
        build_road(spec)
    assert sorted(p.key for p in err.value.problems) == keys
    assert text in str(err.value)


# ------------------------------------------------------ shipped random roads

def _shipped_road(cls: str) -> dict:
    from suspension.config.scenarios import load_scenario
    return load_scenario(f"random_road_{cls.lower()}").road


#: Octave bands [cycles/m] the comfort study excites: from the body mode (~1 Hz) at
#: 90 km/h (0.04 cycles/m) to 20 Hz, above the wheel hop, at 30 km/h (2.4 cycles/m).
EXCITED_BANDS = np.array([0.04, 0.08, 0.16, 0.32, 0.64, 1.28, 2.4])


def _band_levels(road, cls):
    """Mean of Welch PSD / ISO 8608 PSD in each excited octave band (82 m Hann segments)."""
    rough = road.y_m[road.x_m >= road.x_m[1]]
    dx_m = road.x_m[2] - road.x_m[1]
    n, psd = signal.welch(rough, fs=1.0 / dx_m, nperseg=int(round(81.92 / dx_m)))
    ratio = psd[1:] / iso8608_gd_m3(n[1:], cls)
    # Arithmetic means: the geometric mean of a periodogram is biased low (e^-gamma = 0.56).
    return np.array([ratio[(n[1:] >= lo) & (n[1:] < hi)].mean()
                     for lo, hi in zip(EXCITED_BANDS[:-1], EXCITED_BANDS[1:])])


@pytest.mark.parametrize("cls", ["A", "B", "C"])
def test_shipped_random_roads_match_their_class_psd(cls):
    from suspension.study.design.replicates import road_seed
    spec = _shipped_road(cls)
    assert spec["class"] == cls and spec["length_m"] >= 200.0
    levels = np.array([_band_levels(build_road({**spec, "seed": road_seed(spec["seed"], k)}), cls)
                       for k in range(10)])                       # the study's 10 replicate roads
    # One 200 m profile: above 0.32 cycles/m a band holds >= 26 Welch bins of 3 averaged
    # segments; over 60 seeds the band means stayed within 0.75-1.23. +-35 % fails a
    # missing factor 2 in the amplitude^2 (0.5) and a class off by one (0.25 or 4).
    assert np.all(np.abs(levels[:, 3:] - 1.0) < 0.35), levels[:, 3:]
    # The low bands hold 2-13 bins each: single profiles scatter (0.4-1.6), their mean over the
    # study's 10 roads has a standard error of ~0.1, so +-30 % is 3 of them and still fails 0.5.
    assert np.all(np.abs(levels.mean(axis=0) - 1.0) < 0.30), levels.mean(axis=0)


def test_random_road_is_pinned_across_platforms():
    # numpy's PCG64 (default_rng) with an explicit seed, summed by an inverse real FFT:
    # the same road everywhere. nm-rounded samples hash the same unless the generator,
    # its seed handling or the synthesis changes (FFT round-off is ~1e-18 m).
    import hashlib
    road = build_road({"kind": "iso8608", "class": "B", "seed": 2631, "length_m": 200.0, "run_in_m": 10.0})
    assert road.x_m.size == 20002
    np.testing.assert_allclose(road.y_m[[500, 5000, 10000, 15000, 20000]],
                               [-0.0015167293614821713, -0.004038903013581979, -0.007370782201206185,
                                -0.00034000356875635627, 0.0005003651184252877], rtol=0, atol=1e-12)
    digest = hashlib.sha256(np.round(road.y_m * 1e9).astype(np.int64).tobytes()).hexdigest()[:16]
    assert digest == "a533e6a37fb4d683"
