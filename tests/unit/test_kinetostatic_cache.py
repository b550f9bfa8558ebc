"""The per-process kinetostatic cache of the multibody runs: the answer the inputs give, never another's."""
import numpy as np
import pytest

pytest.importorskip("exudyn")

from suspension import kinetostatics  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.kinetostatics.masses import link_properties  # noqa: E402
from suspension.multibody import kinetostatic_cache as cache  # noqa: E402


@pytest.fixture(autouse=True)
def empty_cache():
    cache.clear()
    yield
    cache.clear()


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_cached_answers_are_the_direct_ones(name):
    p = load_suspension(name).params
    for _ in range(2):  # computed, then from the cache
        sag = cache.sag_mm(p)
        assert sag == kinetostatics.sag_mm(p)
        assert cache.feasibility(p) == kinetostatics.check(p)
        points, length = cache.positions_mm(p, sag)
        direct = kinetostatics.positions(p, [sag], kinetostatics.travel_span_mm(p))  # a closing geometry's
        assert length == direct["shock_length_mm"][0]
        assert set(points) == set(direct["points"])
        for k, xy in points.items():
            assert np.array_equal(xy, direct["points"][k][0])
        assert cache.link_properties(p) == link_properties(p, kinetostatics.travel_span_mm(p))


@pytest.mark.parametrize("key, factor", [("spring.rate_N_per_mm", 1.1), ("geometry.FG_mm", 1.02),
                                         ("vehicle.payload_kg", 0.5)])
def test_any_changed_parameter_is_a_new_entry(key, factor):
    """The key is the whole parameter dict: a spring, a link length or the load each change the sag."""
    p = load_suspension("eccentric").params
    before = cache.sag_mm(p)
    q = dict(p, **{key: p[key] * factor})
    assert cache.sag_mm(q) == kinetostatics.sag_mm(q) != before
    assert cache.sag_mm(p) == before


def test_cached_values_cannot_be_changed_by_a_caller():
    p = load_suspension("eccentric").params
    points, _ = cache.positions_mm(p, 30.0)
    with pytest.raises(ValueError):
        points["B"][1] += 1.0  # read-only array
    points["B"] = np.zeros(2)  # the dict is the caller's copy
    links = cache.link_properties(p)
    links["rod"]["mass_kg"] = -1.0
    links["rod"]["points_mm"]["D"] = (0.0, 0.0)
    links.pop("eccentric")
    assert cache.positions_mm(p, 30.0)[0]["B"][1] != 0.0
    again = cache.link_properties(p)
    assert again["rod"]["mass_kg"] > 0.0 and again["rod"]["points_mm"]["D"] != (0.0, 0.0) and "eccentric" in again
    assert again == link_properties(p, kinetostatics.travel_span_mm(p))
