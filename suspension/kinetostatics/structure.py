"""Joint forces from static equilibrium of every link, link stresses, safety factors.

Paper section 2.3 checks the links "under maximum static loads". Our load
case: at every WT of the travel, the vertical wheel load the spring holds
there (the kinetostatic WL curve) acts at the axle B, times ``load_factor``.
The largest is at full bump (~4.7 kN for the shipped eccentric, 1.75 x the
2700 N static rear load): the largest load the linkage carries before the
bump stop. Links are massless here, as in the kinetostatics (Eq. 1).

Eccentric: the wheel load W at B is given; the 12 unknowns are the rod
tension R, the joint forces at G, F, C and O, the prismatic pair's transverse
force N and couple M at H, and the shock force S -- which must come out as
the spring's own force (virtual work, Eq. 1), a check on both models. The
12 equations: forces and moment of the eccentric EFG, the damper's upper body
(G, sliding in H), its lower body (C, D, H) and the swing arm (O, B, C).
Reference: the shock is a two-force member, the swing arm gives 3 equations
for O and S.

Stresses, per link, from its free-body diagram (``free_bodies``):
* rod DE, a two-force bar: sigma = R / A; in compression also Euler
  buckling, pinned-pinned, about the weaker axis: P_cr = pi^2 E I_min / L^2;
* eccentric EFG: each arm F-E and F-G a cantilever from the pivot F loaded at
  its eye: sigma = |N|/A + |M| c/I at the root;
* damper lower body C-D-H and upper body H-G, swing arm O-(C)-B, the
  reference shock: beams along their axis, axial force plus bending moment at
  every load point (moments are linear between loads, so the extremes are
  there); the swing arm's bracket C is taken at its projection on O-B.
Gross sections, no stress concentration at eyes: the safety factor is
yield / max stress, or P_cr / compression where that is smaller.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from suspension.kinetostatics import solve
from suspension.kinetostatics.sections import LINKS, Section, material, section
from suspension.kinetostatics.swingarm import cross

_Y = np.array([0.0, 1.0])


def _unit(v):
    return v / np.hypot(v[..., 0], v[..., 1])[..., None]


def _perp(v):
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


def _cross_rows(r):
    """Moment row of a force (fx, fy) at arm r: r x f = r_x f_y - r_y f_x, as coefficients of (fx, fy)."""
    return np.stack([-r[..., 1], r[..., 0]], axis=-1)


def _eccentric_unknowns(pts, w):
    """Solve the 12 equilibrium equations; x = [R, Gx, Gy, Fx, Fy, N, M, Cx, Cy, Ox, Oy, S]."""
    n = w.size
    b, c, d, e, f, g, h = (pts[k] for k in "BCDEFGH")
    u, ed = _unit(g - c), _unit(e - d)   # damper axis C->G; rod direction D->E
    nv = _perp(u)
    a = np.zeros((n, 12, 12))
    rhs = np.zeros((n, 12))
    # eccentric: -R ed (at E) + G + F = 0; moment about F
    a[:, 0:2, 0], a[:, 0:2, 1:3], a[:, 0:2, 3:5] = -ed, np.eye(2), np.eye(2)
    a[:, 2, 0] = -cross(e - f, ed)
    a[:, 2, 1:3] = _cross_rows(g - f)
    # upper body: -G + S u + N n = 0; moment about H: (G-H) x (-G) + M = 0
    a[:, 3:5, 1:3], a[:, 3:5, 11], a[:, 3:5, 5] = -np.eye(2), u, nv
    a[:, 5, 1:3], a[:, 5, 6] = -_cross_rows(g - h), 1.0
    # lower body: C + R ed - S u - N n = 0; moment about H: (C-H) x C + (D-H) x R ed - M = 0
    a[:, 6:8, 7:9], a[:, 6:8, 0], a[:, 6:8, 11], a[:, 6:8, 5] = np.eye(2), ed, -u, -nv
    a[:, 8, 7:9], a[:, 8, 0], a[:, 8, 6] = _cross_rows(c - h), cross(d - h, ed), -1.0
    # swing arm: O + W y - C = 0; moment about O: B x W y - C x C = 0
    a[:, 9:11, 9:11], a[:, 9:11, 7:9] = np.eye(2), -np.eye(2)
    rhs[:, 9:11] = -w[:, None] * _Y
    a[:, 11, 7:9] = -_cross_rows(c)
    rhs[:, 11] = -w * b[:, 0]
    return np.linalg.solve(a, rhs[..., None])[..., 0], u, ed, nv


def joint_forces(params: dict, wt_mm: ArrayLike | None = None, *, load_factor: float = 1.0,
                 step_mm: float = 1.0) -> dict:
    """Forces in every joint over the travel, under the wheel load times ``load_factor``.

    Returns ``wt_mm``, ``wheel_load_N``, ``shock_force_N`` (from equilibrium),
    ``spring_force_N`` (from the spring law, for comparison), ``points``,
    ``joints`` {name: (link, other link, (n, 2) force on link from other, N)}
    and for the eccentric ``prismatic_couple_Nmm`` (couple on the upper body at H).
    """
    sol = solve(params, wt_mm, step_mm=step_mm)
    w = load_factor * sol["wheel_load_N"]
    pts = {k: np.asarray(v, float) for k, v in sol["points"].items()}
    pts["O"] = np.zeros_like(pts["B"])
    out = {"wt_mm": sol["wt_mm"], "wheel_load_N": w, "spring_force_N": load_factor * sol["spring_force_N"],
           "points": pts, "kind": params["kind"]}
    if params["kind"] == "reference":
        u = _unit(pts["A"] - pts["C"])   # shock axis, C towards A
        # moment about O: B x (W y) + C x (-S u) = 0  ->  S
        s = w * pts["B"][:, 0] / cross(pts["C"], u)
        o = s[:, None] * u - w[:, None] * _Y
        out.update(shock_force_N=s, axis=u, joints={
            "O": ("swingarm", "frame", o), "B": ("swingarm", "wheel", w[:, None] * _Y),
            "C": ("swingarm", "shock", -s[:, None] * u), "A": ("shock", "frame", -s[:, None] * u)})
        return out
    x, u, ed, nv = _eccentric_unknowns(pts, w)
    r, gf, ff, n_h, m_h, cf, of, s = x[:, 0], x[:, 1:3], x[:, 3:5], x[:, 5], x[:, 6], x[:, 7:9], x[:, 9:11], x[:, 11]
    out.update(shock_force_N=s, axis=u, rod_tension_N=r, prismatic_couple_Nmm=m_h, joints={
        "O": ("swingarm", "frame", of), "B": ("swingarm", "wheel", w[:, None] * _Y),
        "C": ("damper_lower", "swingarm", cf), "D": ("damper_lower", "rod", r[:, None] * ed),
        "E": ("eccentric", "rod", -r[:, None] * ed), "F": ("eccentric", "frame", ff),
        "G": ("eccentric", "damper_upper", gf),
        "H": ("damper_upper", "damper_lower", s[:, None] * u + n_h[:, None] * nv)})
    return out


def free_bodies(jf: dict) -> dict:
    """Each link's loads: {link: ([(point name, (n,2) point, (n,2) force)], (n,) couple N mm)}.

    Built from the joint forces by action and reaction, so a test can check
    that every link is in equilibrium without trusting the solver.
    """
    pts, n = jf["points"], jf["wt_mm"].size
    bodies: dict[str, tuple[list, np.ndarray]] = {link: ([], np.zeros(n)) for link in LINKS[jf["kind"]]}
    for name, (link, other, force) in jf["joints"].items():
        bodies[link][0].append((name, pts[name], force))
        if other in bodies:
            bodies[other][0].append((name, pts[name], -force))
    if "prismatic_couple_Nmm" in jf:
        m = jf["prismatic_couple_Nmm"]
        bodies["damper_upper"] = (bodies["damper_upper"][0], m)
        bodies["damper_lower"] = (bodies["damper_lower"][0], -m)
    return bodies


def beam_stress_MPa(axial_N: np.ndarray, moment_Nmm: np.ndarray, sec: Section) -> np.ndarray:
    """Largest normal stress of a straight beam: |N| / A + |M| c / I (tension and compression alike)."""
    return np.abs(axial_N) / sec.area_mm2 + np.abs(moment_Nmm) * sec.extreme_fibre_mm / sec.second_moment_mm4


def section_loads(loads, start, axis, stations):
    """Axial force (tension +) and bending moment at cuts across a beam, just before and after each station.

    A cut at a station meets the beam's axis there; the internal loads are
    those of every load whose point projects nearer ``start``, taken at its
    real point, so a bracket off the axis (swing-arm C) brings its own moment.
    """
    out = []
    for st in stations:
        s_st = np.sum((st - start) * axis, axis=-1)
        for side in (-1e-9, 1e-9):
            f_sum, m_sum = np.zeros_like(axis), np.zeros(axis.shape[0])
            for _, p, f in loads:
                near = np.sum((p - start) * axis, axis=-1) < s_st + side
                f_sum = f_sum + np.where(near[:, None], f, 0.0)
                m_sum = m_sum + np.where(near, cross(p - st, f), 0.0)
            out.append((-np.sum(f_sum * axis, axis=-1), m_sum))
    return out


def link_stresses(params: dict, jf: dict) -> dict:
    """{link: {stress_MPa (n,), safety_factor (n,), mode (n,) str}} over the travel."""
    mat = material(params)
    pts, bodies, out = jf["points"], free_bodies(jf), {}
    for link, (loads, couple) in bodies.items():
        sec = section(params, link)
        if link == "rod":
            r = jf["rod_tension_N"]
            length = params["geometry.DE_mm"]
            sigma = np.abs(r) / sec.area_mm2
            p_cr = np.pi**2 * mat.E_MPa * sec.min_second_moment_mm4 / length**2
            sf_y = mat.yield_MPa / np.maximum(sigma, 1e-12)  # an unloaded rod (static sag) is not a failure
            sf_b = np.where(r < 0, p_cr / np.maximum(-r, 1e-12), np.inf)
            out[link] = _entry(sigma, np.minimum(sf_y, sf_b), np.where(sf_b < sf_y, "buckling", "axial"))
            continue
        if link == "eccentric":
            sig = []
            for _, p, f in (ld for ld in loads if ld[0] in ("E", "G")):
                arm = p - pts["F"]
                length = np.hypot(arm[:, 0], arm[:, 1])
                a = arm / length[:, None]
                sig.append(beam_stress_MPa(np.sum(f * a, axis=-1), length * cross(a, f), sec))
            sigma = np.maximum(*sig)
        else:
            start, end = {"swingarm": ("O", "B"), "damper_lower": ("C", "H"), "damper_upper": ("G", "H"),
                          "shock": ("C", "A")}[link]
            axis = _unit(pts[end] - pts[start])
            # stations: the foot of every load on the axis; the far end only from its near side,
            # where the loads beyond it (the couple at H) have not yet entered
            feet = [pts[start] + np.sum((p - pts[start]) * axis, -1)[:, None] * axis for _, p, _ in loads]
            cuts = section_loads(loads, pts[start], axis, feet)
            far = [i for i, (nm, _, _) in enumerate(loads) if nm == end]
            if far and np.any(couple):
                cuts = [c for k, c in enumerate(cuts) if k // 2 not in far or k % 2 == 0]
            sigma = np.max([beam_stress_MPa(nx, mx, sec) for nx, mx in cuts], axis=0)
        out[link] = _entry(sigma, mat.yield_MPa / np.maximum(sigma, 1e-12),
                           np.full(sigma.shape, "axial+bending", dtype=object))
    return out


def _entry(sigma, sf, mode):
    return {"stress_MPa": np.asarray(sigma, float), "safety_factor": np.asarray(sf, float), "mode": np.asarray(mode)}


def report(params: dict, *, load_factor: float = 1.0, step_mm: float = 1.0) -> tuple[list[dict], list[dict]]:
    """Rows per link (mass, inertia, worst force, stress, safety factor) and per joint, over the travel.

    Plain dicts, so the command (or a study) makes its own table. The worst
    safety factor of a link and the WT where it occurs are over the whole
    travel; ``max_force_N`` is the largest force in any joint of the link.
    Joint rows also give the force at static sag (the 2700 N rear load case).
    """
    from suspension.kinetostatics import sag_mm
    from suspension.kinetostatics.masses import link_properties

    jf = joint_forces(params, load_factor=load_factor, step_mm=step_mm)
    stresses, props, wt = link_stresses(params, jf), link_properties(params), jf["wt_mm"]
    sf_min = params.get("structure.safety_factor_min", 3.0)
    mags = {name: np.hypot(f[:, 0], f[:, 1]) for name, (_, _, f) in jf["joints"].items()}
    link_rows = []
    for link, st in stresses.items():
        joints = [name for name, (a, b, _) in jf["joints"].items() if link in (a, b)]
        j_max = max(joints, key=lambda name: mags[name].max())
        i = int(np.argmin(st["safety_factor"]))
        pr = props[link]
        link_rows.append({
            "link": link, "section": section(params, link).text(), "mass_kg": pr["mass_kg"],
            "cg_x_mm": pr["cg_mm"][0], "cg_y_mm": pr["cg_mm"][1], "inertia_kg_m2": pr["inertia_kg_m2"],
            "mass_source": pr["source"], "max_force_N": float(mags[j_max].max()), "max_force_joint": j_max,
            "max_stress_MPa": float(st["stress_MPa"].max()), "safety_factor": float(st["safety_factor"][i]),
            "mode": str(st["mode"][i]), "at_wt_mm": float(wt[i]), "ok": bool(st["safety_factor"][i] > sf_min)})
    sag = sag_mm(params)
    joint_rows = []
    for name, (a, b, _) in jf["joints"].items():
        i = int(np.argmax(mags[name]))
        joint_rows.append({"joint": name, "link": a, "other": b, "max_force_N": float(mags[name][i]),
                           "at_wt_mm": float(wt[i]), "force_at_sag_N": float(np.interp(sag, wt, mags[name])),
                           "sag_mm": sag})
    return link_rows, joint_rows


def worst_safety_factor(params: dict, *, load_factor: float = 1.0, step_mm: float = 1.0) -> float:
    """The smallest safety factor of any link over the travel (the ``safety_factor_worst`` column).

    Parameters
    ----------
    params : dict
        Flat suspension params (a resolved template).
    load_factor : float, default 1.0
        Multiplier on the kinetostatic wheel load, as in :func:`report`.
    step_mm : float, default 1.0
        WT grid step, mm; the default is ``suspension check``'s, so both agree.

    Returns
    -------
    float
        min over links and WT of yield / stress (or buckling load / compression), -.
    """
    jf = joint_forces(params, load_factor=load_factor, step_mm=step_mm)
    return float(min(np.min(st["safety_factor"]) for st in link_stresses(params, jf).values()))
