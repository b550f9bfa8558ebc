"""Joint forces, link stresses and safety factors (paper section 2.3), and `suspension check`."""
from __future__ import annotations

import csv

import numpy as np
import pytest

from suspension.cli import main
from suspension.config.templates import load_suspension
from suspension.kinetostatics import structure
from suspension.kinetostatics.sections import LINKS, Section
from suspension.kinetostatics.swingarm import cross


@pytest.fixture(scope="module", params=["eccentric", "reference"])
def case(request):
    p = load_suspension(request.param).params
    return p, structure.joint_forces(p, step_mm=2.0)


def test_every_link_is_in_equilibrium(case):
    """Sum of forces and of moments (about the pivot O) on every free body, from action and reaction."""
    p, jf = case
    bodies = structure.free_bodies(jf)
    assert set(bodies) == set(LINKS[p["kind"]])
    for link, (loads, couple) in bodies.items():
        force = sum(f for _, _, f in loads)
        moment = sum(cross(pt, f) for _, pt, f in loads) + couple
        f_scale = max(np.max(np.hypot(*f.T)) for _, _, f in loads)
        m_scale = f_scale * max(np.max(np.hypot(*pt.T)) for _, pt, _ in loads)
        assert np.max(np.abs(force)) / f_scale < 1e-6, link
        assert np.max(np.abs(moment)) / m_scale < 1e-6, link


def test_equilibrium_shock_force_is_the_spring_force_virtual_work(case):
    """The axle load of Eq. 1 needs exactly the spring's own force: statics and virtual work agree."""
    _, jf = case
    assert np.allclose(jf["shock_force_N"], jf["spring_force_N"], rtol=1e-9)


def test_eccentric_chain_is_one_two_force_member_between_c_and_f():
    """Damper, eccentric and rod together touch only the swing arm at C and the frame at F."""
    p = load_suspension("eccentric").params
    jf = structure.joint_forces(p, step_mm=5.0)
    c, f = jf["joints"]["C"][2], jf["joints"]["F"][2]
    assert np.allclose(c, -f, atol=1e-6 * np.max(np.abs(c)))
    line = jf["points"]["F"] - jf["points"]["C"]
    assert np.max(np.abs(cross(line, c)) / (np.hypot(*line.T) * np.hypot(*c.T))) < 1e-9


def test_load_factor_scales_forces_and_divides_safety_factors():
    p = load_suspension("eccentric").params
    one = structure.link_stresses(p, structure.joint_forces(p, step_mm=10.0))
    two = structure.link_stresses(p, structure.joint_forces(p, step_mm=10.0, load_factor=2.0))
    for link in one:
        if link == "rod":  # buckling is linear in the load as well
            assert np.allclose(two[link]["safety_factor"], one[link]["safety_factor"] / 2)
        assert np.allclose(two[link]["stress_MPa"], 2 * one[link]["stress_MPa"])


@pytest.mark.parametrize("sec", [Section("rect", 20.0, 8.0), Section("round", 14.0), Section("round", 40.0, 0, 5.0),
                                 Section("rect", 110.0, 60.0, 4.0)])
def test_bar_in_pure_tension_is_force_over_area(sec):
    assert structure.beam_stress_MPa(5000.0, 0.0, sec) == pytest.approx(5000.0 / sec.area_mm2, rel=1e-12)


def test_section_properties_are_textbook():
    rect = Section("rect", 20.0, 8.0)
    assert rect.area_mm2 == 160.0 and rect.second_moment_mm4 == pytest.approx(8 * 20**3 / 12)
    assert rect.min_second_moment_mm4 == pytest.approx(20 * 8**3 / 12)
    tube = Section("round", 40.0, 0.0, 5.0)
    assert tube.area_mm2 == pytest.approx(np.pi / 4 * (40**2 - 30**2))
    assert tube.second_moment_mm4 == pytest.approx(np.pi / 64 * (40**4 - 30**4))
    # pure bending of a solid rectangle: M c / I = 6 M / (b h^2)
    assert structure.beam_stress_MPa(0.0, 1e5, rect) == pytest.approx(6e5 / (8 * 20**2))


def test_section_loads_of_a_cantilever_and_a_simply_supported_beam():
    n, length, load = 1, 300.0, 1000.0
    axis = np.tile([1.0, 0.0], (n, 1))
    at = lambda x: np.tile([x, 0.0], (n, 1))  # noqa: E731
    down = np.tile([0.0, -load], (n, 1))
    # cantilever clamped at x = L (loads listed are those on the beam: the tip load only)
    cuts = structure.section_loads([("tip", at(0.0), down)], at(0.0), axis, [at(length)])
    assert abs(cuts[0][1][0]) == pytest.approx(load * length)
    # simply supported, central load: M = P L / 4 under the load; an axial pull gives N = P
    pull = np.tile([-load, 0.0], (n, 1))
    loads = [("a", at(0.0), -down / 2 + pull), ("mid", at(length / 2), down), ("b", at(length), -down / 2 - pull)]
    cuts = structure.section_loads(loads, at(0.0), axis, [at(length / 2)])
    assert max(abs(m[0]) for _, m in cuts) == pytest.approx(load * length / 4)
    assert all(nx[0] == pytest.approx(load) for nx, _ in cuts)


def test_rod_buckling_is_euler_pinned_pinned():
    p = load_suspension("eccentric").params
    jf = structure.joint_forces(p)
    st = structure.link_stresses(p, jf)["rod"]
    r = jf["rod_tension_N"]
    sec = Section("round", p["links.rod.depth_mm"])
    p_cr = np.pi**2 * p["material.E_MPa"] * sec.second_moment_mm4 / p["geometry.DE_mm"] ** 2
    i = np.argmin(r)
    assert r[i] < 0, "the rod is in compression at full bump"
    assert st["safety_factor"][i] == pytest.approx(min(p_cr / -r[i], p["material.yield_MPa"] * sec.area_mm2 / -r[i]))
    assert st["stress_MPa"][i] == pytest.approx(-r[i] / sec.area_mm2)


@pytest.mark.parametrize("name", ["eccentric", "reference"])
def test_shipped_links_have_safety_factors_above_three(name):
    links, joints = structure.report(load_suspension(name).params)
    assert {r["link"] for r in links} == set(LINKS[load_suspension(name).kind])
    assert min(r["safety_factor"] for r in links) > 3.0
    assert next(j for j in joints if j["joint"] == "B")["at_wt_mm"] == 170.0, "largest load at full bump"


def test_check_command_prints_and_writes_the_table(tmp_path, capsys):
    out = tmp_path / "check.csv"
    assert main(["check", "eccentric", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "worst safety factor" in printed and "meets the required > 3" in printed
    rows = list(csv.DictReader(out.open()))
    assert {r["link"] for r in rows} == set(LINKS["eccentric"])
    for col in ("link", "mass_kg", "inertia_kg_m2", "max_force_N", "safety_factor", "at_wt_mm"):
        assert col in rows[0]
    assert all(float(r["safety_factor"]) > 3 for r in rows)


@pytest.mark.parametrize("argv, message", [
    (["check", "eccentirc"], "unknown suspension template 'eccentirc'; did you mean 'eccentric'? "
                             "(shipped: eccentric, reference)"),
    (["check", "eccentric", "--out", "x.txt"], "--out: must end in .csv, got x.txt"),
    (["check", "eccentric", "--load-factor", "0"], "--load-factor: must be > 0 and <= 1000, got 0"),
    (["check", "missing.yaml"], "missing.yaml: no such file"),
])
def test_bad_check_arguments_exit_2_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    assert capsys.readouterr().err.splitlines() == [message]


def test_check_of_an_infeasible_template_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("extends: eccentric\ngeometry:\n  DE_mm: 280.0\n")
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("infeasible")
