"""suspension check: joint forces, link stresses, safety factors, masses and inertias (paper section 2.3)."""
from __future__ import annotations

from pathlib import Path

from suspension.core.errors import UsageError

HELP = ("joint forces, link stresses and safety factors over the travel, with link masses and inertias "
        "(exit 1 when a safety factor is below the template's structure.safety_factor_min)")


def add_arguments(p) -> None:
    p.add_argument("suspension", metavar="NAME_OR_PATH")
    p.add_argument("--out", help="write the per-link table to FILE.csv")
    p.add_argument("--load-factor", type=float, default=1.0,
                   help="multiply the wheel load at every WT (default 1: the spring's own load, largest at full bump)")
    p.add_argument("--step-mm", type=float, default=1.0, help="WT step (default 1 mm)")


def run(args) -> int:
    import pandas as pd

    from suspension.api.kinematics import check

    if args.out and Path(args.out).suffix != ".csv":
        raise UsageError(f"--out: must end in .csv, got {args.out}")
    result = check(args.suspension, load_factor=args.load_factor, step_mm=args.step_mm)
    t, link_table, joint_table, joints = result.template, result.links, result.joints, result.joints.to_dict("records")
    p = t.params
    print(f"{t.name} ({t.kind}): {p['material.name']}, E {p['material.E_MPa']:g} MPa, yield "
          f"{p['material.yield_MPa']:g} MPa, density {p['material.density_kg_per_m3']:g} kg/m^3")
    print(f"load case: at every WT the wheel load the spring holds there, x {args.load_factor:g}; largest "
          f"{args.load_factor * max(r['max_force_N'] for r in joints if r['joint'] == 'B'):.0f} N at the axle "
          f"(full bump); links massless; safety factor = yield / max stress, or Euler load / compression")
    with pd.option_context("display.max_rows", None, "display.max_columns", None, "display.width", 220):
        print("\njoints (force on 'link' from 'other', magnitude):")
        print(joint_table.drop(columns=["sag_mm"]).to_string(index=False, float_format=lambda v: f"{v:.1f}"))
        print("\nlinks (cg in frame coordinates at full extension; inertia about the cg):")
        print(link_table.to_string(index=False, formatters=_formats()))
    state = result.feasibility
    if not state.feasible:  # forces still computed: the loop closes, but a user should know
        print(f"\nnote: outside the feasibility limits at WT {state.wt_mm:.0f} mm: {state.reason}")
    worst, need = result.worst, result.required
    verdict = "meets" if worst["safety_factor"] > need else "FAILS"
    print(f"\nworst safety factor {worst['safety_factor']:.2f} ({worst['link']}, {worst['mode']}, at WT "
          f"{worst['at_wt_mm']:.0f} mm): {verdict} the required > {need:g}")
    if args.out:
        from suspension.core.out_files import write_file

        write_file(args.out, link_table.to_csv(index=False, float_format="%.9g").encode())
    return 0 if verdict == "meets" else 1


def _formats():
    return {"mass_kg": "{:.4f}".format, "inertia_kg_m2": "{:.3e}".format, "cg_x_mm": "{:.1f}".format,
            "cg_y_mm": "{:.1f}".format, "max_force_N": "{:.0f}".format, "max_stress_MPa": "{:.1f}".format,
            "safety_factor": "{:.2f}".format, "at_wt_mm": "{:.0f}".format}
