"""Benchmark of geometry sweeps against speed sweeps (issue 24).

1. 192 eccentric runs over 192 distinct geometries (FG 8.6-9.0 mm, CH 56.7-57.3 mm,
   Latin hypercube) against 192 runs of one geometry at 192 speeds, alternating five times,
   process pool of 2 workers: wall ratio of the medians (goal <= 1.15x) and time to
   the first line of output (goal <= 2 s), after one warm-up;
2. one ``simulate`` of a new eccentric geometry against one of a geometry seen
   before (CPU time, median), and the kinetostatic work of a new geometry alone
   (feasibility, sag, start positions, link table: goal <= 3 ms); with
   ``--against DIR`` (a source tree of another commit, e.g. ``git archive PARENT |
   tar -x -C DIR`` and a copy of ``suspension/multibody/compiled_tire*.so``, which
   git archive leaves out) the same in that tree, alternating child processes so
   that both see the same load (goal: a repeated geometry no slower than there;
   CPU times of child processes scatter by tens of % on a shared machine, and
   ``bench/callgrind_sweeps.py`` / ``bench/callgrind_kinetostatics.py`` count
   instructions instead);
3. a Saltelli study over Table 1's seven variables (the ``eccentric_sobol`` box,
   ``studies/eccentric_sobol_10k.yaml``: 1024 samples, 9216 runs) and its report,
   wall time (goal <= 5 min on 2 idle cores). ``--saltelli-samples N`` runs it with
   N base samples instead (9 N runs), ``0`` skips it.

Each figure is printed with the tree it ran on and the machine's load.

    python bench/geometry.py [--against DIR] [--saltelli-samples N]
    python bench/run.py geometry        (SUSPENSION_BENCH_AGAINST=DIR, SUSPENSION_BENCH_SALTELLI=N)
"""
from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

GOAL_RATIO, GOAL_FIRST_S, GOAL_KIN_MS, GOAL_SALTELLI_S = 1.15, 2.0, 3.0, 300.0
RUNS = 192
GEOMETRIES = f"""\
suspensions: [eccentric]
scenario: leyni
design:
  method: latin_hypercube
  seed: 1
  samples: {RUNS}
  factors:
    eccentric.geometry.FG_mm: {{low: 8.6, high: 9.0}}
    eccentric.geometry.CH_mm: {{low: 56.7, high: 57.3}}
"""
SPEEDS = f"""\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {{start: 25, stop: 70, num: {RUNS}}}
"""
WARM = """\
suspensions: [eccentric]
scenario: leyni
"""

# Child: CPU times of simulate (new and repeated geometry) and of a new geometry's kinetostatics, one tree.
_CHILD = r"""
import json, sys, time
tree, repeat = sys.argv[1], int(sys.argv[2])
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]  # not the installed tree
sys.path.insert(0, tree)
import suspension
assert suspension.__file__.startswith(tree), suspension.__file__
from suspension.config.scenarios import load_scenario
from suspension.config.templates import load_suspension
try:
    from suspension.config.runspec import resolve
except ImportError:
    from suspension.runspec import resolve
from suspension.multibody import kinetostatic_cache as kc
from suspension.multibody.simulate import simulate

base = resolve(load_suspension("eccentric"), load_scenario("leyni"))
simulate(base)  # warm-up: imports, road table, compiled laws


def geometry(i):
    return {**base, "params": {**base["params"], "geometry.FG_mm": 8.6 + 1e-4 * i}}


def cpu(fun):
    c0 = time.process_time()
    fun()
    return time.process_time() - c0


def chain(p):
    kc.feasibility(p)
    sag = kc.sag_mm(p)
    kc.positions_mm(p, sag)
    kc.positions_mm(p, 0.0)
    kc.link_properties(p)


offset = int(sys.argv[3])
new = [cpu(lambda: simulate(geometry(offset + i))) for i in range(repeat)]
same = [cpu(lambda: simulate(base)) for _ in range(repeat)]
kin = [cpu(lambda: chain(geometry(offset + 10_000 + i)["params"])) for i in range(20 * repeat)]
print(json.dumps({"new": new, "same": same, "kin": kin}))
"""


class _Stamped(io.StringIO):
    """A stream that remembers when its first line came."""

    def __init__(self):
        super().__init__()
        self.first = None

    def write(self, text):
        if self.first is None and text.strip():
            self.first = time.monotonic()
        return super().write(text)


def _tree_name(tree: Path) -> str:
    r = subprocess.run(["git", "-C", str(tree), "describe", "--always", "--dirty"], capture_output=True, text=True)
    return r.stdout.strip() or f"{tree} (not a git checkout)"


def _load() -> str:
    return f"load {os.getloadavg()[0]:.1f}"


def _study(folder: Path, text: str, name: str) -> str:
    path = folder / f"{name}.yaml"
    path.write_text(text)
    return str(path)


def sweeps(rounds: int = 5) -> None:
    """The two sweeps alternating, ``rounds`` times each, speed first (the first study after the warm-up runs slower)."""
    from suspension.study.run import runner

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # The pool's fork server imports the model once per driver process (~1 s): warm it.
        runner.run(_study(tmp, WARM, "warm"), results_dir=tmp / "warm", executor="process", workers=2,
                   stream=io.StringIO())
        walls: dict = {"speed": [], "geometry": []}
        firsts: dict = {"speed": [], "geometry": []}
        for r in range(rounds):
            for name, text in (("speed", SPEEDS), ("geometry", GEOMETRIES)):
                path, stream = _study(tmp, text, name), _Stamped()
                t0 = time.monotonic()
                summary = runner.run(path, results_dir=tmp / f"{name}{r}", executor="process", workers=2,
                                     stream=stream)
                walls[name].append(time.monotonic() - t0)
                firsts[name].append((stream.first or float("nan")) - t0)
                print(f"  {name} sweep, {RUNS} runs, 2 workers: {walls[name][-1]:.1f} s, first output after "
                      f"{firsts[name][-1]:.2f} s ({_load()})  {summary['status_counts']}", flush=True)
        ratio = statistics.median(walls["geometry"]) / statistics.median(walls["speed"])
        first = max(firsts["geometry"])
        print(f"  geometry / speed sweep wall (medians of {rounds}): {ratio:.2f}x  (goal <= {GOAL_RATIO}x); "
              f"geometry sweep's first output at most {first:.2f} s  (goal <= {GOAL_FIRST_S:g} s)  "
              f"{'met' if ratio <= GOAL_RATIO and first <= GOAL_FIRST_S else 'MISSED'}")


def simulate_times(against: Path | None, repeat: int = 5, rounds: int = 3) -> None:
    trees = {"this": ROOT, **({"against": against.resolve()} if against else {})}
    acc = {k: {"new": [], "same": [], "kin": []} for k in trees}
    for r in range(rounds):
        for key, tree in trees.items():
            res = subprocess.run([sys.executable, "-c", _CHILD, str(tree), str(repeat), str(1000 * r)],
                                 capture_output=True, text=True, check=True)
            for k, v in json.loads(res.stdout.strip().splitlines()[-1]).items():
                acc[key][k] += v
    med = {key: {k: 1000 * statistics.median(v) for k, v in t.items()} for key, t in acc.items()}
    for key, tree in trees.items():
        m = med[key]
        print(f"  {key} tree ({_tree_name(tree)}): eccentric leyni simulate, CPU median of {rounds} x {repeat}: "
              f"new geometry {m['new']:.1f} ms, repeated geometry {m['same']:.1f} ms; a new geometry's "
              f"kinetostatics {m['kin']:.2f} ms ({_load()})")
    kin_ok = med["this"]["kin"] <= GOAL_KIN_MS
    line = f"  new-geometry kinetostatics {med['this']['kin']:.2f} ms  (goal <= {GOAL_KIN_MS:g} ms)"
    if against:
        ratio = med["this"]["same"] / med["against"]["same"]
        line += f"; repeated geometry {ratio:.2f}x the --against tree's  (goal <= 1.0x, within noise)"
    print(line + f"  {'met' if kin_ok else 'MISSED'}")


def saltelli(samples: int) -> None:
    from suspension.api.studies import report
    from suspension.study.run import runner

    text = (ROOT / "studies" / "eccentric_sobol_10k.yaml").read_text()
    if samples != 1024:
        text = text.replace("samples: 1024", f"samples: {samples}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        path = _study(tmp, text, "eccentric_sobol_10k")
        stream = _Stamped()
        t0 = time.monotonic()
        summary = runner.run(path, results_dir=tmp / "res", executor="process", workers=2, stream=stream)
        run_s = time.monotonic() - t0
        page = report("eccentric_sobol_10k", results=tmp / "res")
        wall = time.monotonic() - t0
    scaled = "" if samples == 1024 else f", {9 * samples} runs instead of 9216: x{9216 / (9 * samples):.0f} " \
        f"is ~{wall * 9216 / (9 * samples) / 60:.1f} min"
    del page
    print(f"  Saltelli study, {summary['rows']} runs, 2 workers: runs {run_s:.1f} s, with its report {wall:.1f} s, "
          f"first output {(stream.first or float('nan')) - t0:.2f} s ({_load()}; tree {_tree_name(ROOT)}{scaled})"
          f"  {summary['status_counts']}  (goal <= {GOAL_SALTELLI_S:g} s for 9216 runs on 2 idle cores)")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", type=Path, default=os.environ.get("SUSPENSION_BENCH_AGAINST") or None)
    ap.add_argument("--saltelli-samples", type=int, default=int(os.environ.get("SUSPENSION_BENCH_SALTELLI", 1024)))
    ap.add_argument("--sweeps-only", action="store_true", help="item 1 only")
    args = ap.parse_args(argv or [])
    print(f"tree {_tree_name(ROOT)}")
    sweeps()
    if args.sweeps_only:
        return
    simulate_times(args.against)
    if args.saltelli_samples:
        saltelli(args.saltelli_samples)


if __name__ == "__main__":
    main(sys.argv[1:])
