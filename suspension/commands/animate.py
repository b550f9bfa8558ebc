"""suspension animate: a multibody run of one suspension drawn as a film (GIF or MP4)."""
from __future__ import annotations

import sys
from pathlib import Path

from ..errors import UsageError

HELP = "draw one suspension's multibody run (linkage, tire, road) as a GIF or MP4, slow motion on the bumps"


def add_arguments(p) -> None:
    p.add_argument("suspension", metavar="NAME_OR_PATH", help="a suspension template: a shipped name or a path")
    p.add_argument("--scenario", default="leyni", help="scenario template (default leyni)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override <suspension>.<key>, scenario.<key> or solver.<key> (repeatable)")
    p.add_argument("--out", required=True, metavar="FILE", help="FILE.gif (Pillow) or FILE.mp4 (needs ffmpeg)")
    p.add_argument("--no-slow-motion", action="store_true",
                   help="real time throughout (a bump passage then gets about one frame)")


def run(args) -> int:
    from ..config.runspec import apply_set, resolve
    from ..config.scenarios import load_scenario
    from ..config.templates import load_suspension
    from ..figures.animation import animate_run, writer_for

    out = Path(args.out)
    writer_for(str(out))  # a bad suffix or a missing ffmpeg fails before the run
    if out.is_dir():
        raise UsageError(f"--out {out}: is a folder; give a file name ending in .gif or .mp4")
    key = Path(args.suspension).stem if args.suspension.endswith((".yaml", ".yml")) else args.suspension
    per, scen_over, solver_over = apply_set(args.set, [key])
    scenario = load_scenario(args.scenario, scen_over)
    if scenario.kind == "static_sweep":
        raise UsageError(f"--scenario {args.scenario}: a static sweep has no motion to draw")
    template = load_suspension(args.suspension, per[key] or None, override_prefix=f"{key}.")
    spec = resolve(template, scenario, solver_over)

    from ..multibody.integrate import SolverFailure
    from ..multibody.simulate import simulate

    try:
        result = simulate(spec)
    except SolverFailure as err:
        print(f"{template.name}: {err}", file=sys.stderr)
        return 1
    out.parent.mkdir(parents=True, exist_ok=True)
    frames = animate_run(spec, result["signals"], str(out), slow_motion=not args.no_slow_motion)
    print(f"wrote {out} ({frames} frames)", file=sys.stderr)
    return 0
