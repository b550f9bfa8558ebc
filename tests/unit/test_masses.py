"""Link masses, centres of mass and planar inertias from sections and density."""
from __future__ import annotations

import numpy as np
import pytest

from suspension.config.templates import load_suspension
from suspension.kinetostatics import positions
from suspension.kinetostatics.masses import bar_properties, combine, link_properties
from suspension.kinetostatics.sections import LINKS, Section

RHO = 2800.0


def test_uniform_slender_bar_inertia_is_m_l2_over_12():
    sec = Section("round", 1.0)            # 1 mm wire, 1 m long: the section term is 1e-7 of the total
    m, inertia = bar_properties(1000.0, sec, RHO)
    assert m == pytest.approx(RHO * sec.area_mm2 * 1e-6 * 1.0, rel=1e-12)   # rho A L
    assert inertia == pytest.approx(m * 1.0**2 / 12, rel=1e-6)


def test_thick_bar_adds_its_section_spread():
    """Solid rectangle of depth h: m (L^2 + h^2) / 12; solid round of radius r: m (L^2/12 + r^2/4)."""
    m, inertia = bar_properties(100.0, Section("rect", 30.0, 10.0), RHO)
    assert inertia == pytest.approx(m * (0.1**2 + 0.03**2) / 12, rel=1e-12)
    m, inertia = bar_properties(100.0, Section("round", 20.0), RHO)
    assert inertia == pytest.approx(m * (0.1**2 / 12 + 0.01**2 / 4), rel=1e-12)


def test_two_halves_combine_into_the_whole_bar():
    sec = Section("rect", 12.0, 6.0)
    m_half, i_half = bar_properties(50.0, sec, RHO)
    m, cg, inertia = combine([(m_half, (-25.0, 0.0), i_half), (m_half, (25.0, 0.0), i_half)])
    m_whole, i_whole = bar_properties(100.0, sec, RHO)
    assert m == pytest.approx(m_whole) and np.allclose(cg, 0.0)
    assert inertia == pytest.approx(i_whole, rel=1e-12)


@pytest.mark.parametrize("name", ["eccentric", "reference"])
def test_every_link_has_positive_mass_and_inertia(name):
    t = load_suspension(name)
    props = link_properties(t.params)
    assert set(props) == set(LINKS[t.kind])
    for link, pr in props.items():
        assert pr["mass_kg"] > 0 and pr["inertia_kg_m2"] > 0, link
    assert props["swingarm"]["mass_kg"] == t.params["masses.swingarm_kg"]
    assert props["swingarm"]["inertia_kg_m2"] == t.params["masses.swingarm_inertia_kg_m2"]
    assert np.hypot(*props["swingarm"]["cg_mm"]) == pytest.approx(t.params["masses.swingarm_cg_from_pivot_mm"])


def test_rod_mass_and_cg_follow_its_geometry_at_full_extension():
    p = load_suspension("eccentric").params
    rod = link_properties(p)["rod"]
    pts = positions(p, [0.0])["points"]
    assert np.allclose(rod["cg_mm"], 0.5 * (pts["D"][0] + pts["E"][0]))
    assert np.allclose(rod["points_mm"]["D"], pts["D"][0])
    sec = Section("round", p["links.rod.depth_mm"])
    length = p["geometry.DE_mm"] + sec.depth_mm     # pin to pin plus an eye boss at each end
    assert rod["mass_kg"] == pytest.approx(p["material.density_kg_per_m3"] * sec.area_mm2 * length * 1e-9)


def test_template_overrides_win():
    t = load_suspension("eccentric")
    base = link_properties(t.params)["eccentric"]
    only_mass = link_properties(dict(t.params, **{"links.eccentric.mass_kg": 2 * base["mass_kg"]}))["eccentric"]
    assert only_mass["mass_kg"] == pytest.approx(2 * base["mass_kg"])
    assert only_mass["inertia_kg_m2"] == pytest.approx(2 * base["inertia_kg_m2"]), "same shape, scaled"
    both = link_properties(dict(t.params, **{"links.eccentric.mass_kg": 0.3, "links.eccentric.inertia_kg_m2": 1e-4}))
    assert both["eccentric"]["mass_kg"] == 0.3 and both["eccentric"]["inertia_kg_m2"] == 1e-4
    assert both["eccentric"]["source"] == "template override"


def test_overrides_are_schema_keys():
    t = load_suspension("eccentric", {"links.rod.mass_kg": 0.25})
    assert link_properties(t.params)["rod"]["mass_kg"] == 0.25



def test_remembered_link_table_is_a_copy_and_the_computed_one():
    from suspension.kinetostatics import masses

    p = {**load_suspension("eccentric").params, "geometry.FG_mm": 8.77}
    masses.forget()
    first = link_properties(p)
    first["rod"]["mass_kg"] = -1.0
    first["rod"]["points_mm"]["D"] = (0.0, 0.0)
    again = link_properties(p)  # remembered
    masses.forget()
    assert again == link_properties(p) and again["rod"]["mass_kg"] > 0.0 and again["rod"]["points_mm"]["D"] != (0.0, 0.0)
