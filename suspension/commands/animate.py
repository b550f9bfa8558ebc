"""suspension animate: a multibody run of one suspension drawn as a film (GIF or MP4)."""
from __future__ import annotations

import argparse
import sys

HELP = "draw one suspension's multibody run (linkage, tire, road) as a GIF or MP4, slow motion on the bumps"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suspension", metavar="NAME_OR_PATH", help="a suspension template: a shipped name or a path")
    p.add_argument("--scenario", default="leyni", help="scenario template (default leyni)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override <suspension>.<key>, scenario.<key> or solver.<key> (repeatable)")
    p.add_argument("--out", required=True, metavar="FILE", help="FILE.gif (Pillow) or FILE.mp4 (needs ffmpeg)")
    p.add_argument("--no-slow-motion", action="store_true",
                   help="real time throughout (a bump passage then gets about one frame)")


def run(args: argparse.Namespace) -> int:
    from suspension import SolverFailure
    from suspension.api.simulation import animate, parse_overrides

    overrides = parse_overrides(args.set)
    try:
        frames = animate(args.suspension, args.out, args.scenario, overrides, slow_motion=not args.no_slow_motion,
                         where="--set")
    except SolverFailure as err:
        print(err, file=sys.stderr)
        return 1
    print(f"wrote {args.out} ({frames} frames)", file=sys.stderr)
    return 0
