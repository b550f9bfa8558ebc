"""`make bench` section ``scale``: a 100 000-run study through the whole framework (issue 11, item 7).

One geometry (the shipped eccentric), speed x bump height (two scenario
factors, so every run has its own scenario and spec), the process executor
with 2 workers, and a stand-in for simulate that costs nothing
(:func:`instant`, through the runner's private ``_simulate="module:function"`` test
hook), so that what is timed is the framework: planning, the pre-pass,
shipping specs to the workers, storing records, building the tables.

Each step runs the driver in a fresh process, which reports its own peak RSS:

1. the kinetostatic pre-pass of the one geometry, timed alone;
2. the study from scratch: wall, framework cost per run, driver peak RSS (goals: <= 1 ms
   per run, <= 1 GB). Framework cost per run = max(driver CPU per run, workers' CPU per run /
   2 workers): CPU, not wall, because on a shared machine the wall time also counts the
   neighbours; the busier side, because driver and workers run in parallel, so with a core
   each and a no-cost simulate the wall time per run is bounded by the slower of the two.
   The workers' CPU excludes the fork server's (it forks each worker);
3. a cached re-run of the finished study (goal <= 10 s);
4. the study killed with -9 mid-way, then run again: every run progress had counted
   before the kill is stored, and the final table is complete, without duplicates.

    python bench/scale.py [--runs N]      (default 100 000; N is rounded to speeds x 100 heights)
"""
from __future__ import annotations

import argparse
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
STUDY = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {{start: 20, stop: 70, num: {speeds}}}
    scenario.road.height_mm: {{start: 10, stop: 40, num: {heights}}}
execution: {{workers: 2}}
"""
DRIVER = """\
import resource, sys, time
from suspension.study.run.runner import run
t0, c0 = time.perf_counter(), time.process_time()
s = run(sys.argv[1], results_dir=sys.argv[2], executor="process", workers=2, _simulate="scale:instant")
print("RESULT", time.perf_counter() - t0, s["runs_executed"], s["rows"],
      resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, time.process_time() - c0, flush=True)
"""
_COUNTED = re.compile(r": (\d+)/(\d+) runs")


_BORN: dict = {}


def instant(run_spec: dict) -> dict:
    """Stand-in for simulate: a metric from the spec, no model (only the framework is timed).

    It also reports the worker's CPU time so far (its own cost is ~1 us): the
    largest value per worker process, summed over processes, is the
    workers' CPU, start-up included (a forked worker's clock starts at 0).
    """
    pid = os.getpid()
    return {"metrics": {"wheel_rise_max_mm": run_spec["scenario"]["road.height_mm"],
                        "worker_cpu_s": time.process_time(), "worker_pid": float(pid),
                        "worker_born": _BORN.setdefault(pid, time.time())}, "signals": {}, "static": {}}


def _workers_cpu_s(results: Path) -> float:
    """The workers' CPU (s): per worker process (pid, birth), its last reported CPU time."""
    import pandas as pd

    t = pd.read_parquet(results / "scale" / "runs.parquet", columns=["worker_pid", "worker_born", "worker_cpu_s"])
    return float(t.groupby(["worker_pid", "worker_born"])["worker_cpu_s"].max().sum())


def _env() -> dict:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), str(REPO), os.environ.get("PYTHONPATH", "")])}


def _children_cpu_s() -> float:
    import resource

    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _drive(study: Path, results: Path) -> tuple[float, int, int, float, float, float]:
    """(wall s, runs executed, rows, driver peak RSS MB, driver CPU s of the run, of the whole process)."""
    before = _children_cpu_s()
    # cwd=REPO: ``python -c`` puts the working directory first on sys.path, so run from elsewhere it
    # would time whichever ``suspension`` that directory holds, not this tree's.
    out = subprocess.run([sys.executable, "-c", DRIVER, str(study), str(results)], env=_env(), cwd=REPO,
                         capture_output=True, text=True, check=False)
    line = [ln for ln in out.stdout.splitlines() if ln.startswith("RESULT")]
    if out.returncode != 0 or not line:
        raise SystemExit(f"scale: driver failed ({out.returncode}): {out.stderr[-2000:]}")
    wall, executed, rows, rss_mb, cpu = line[0].split()[1:]
    # The driver process with its imports and start-up (its workers are children of the fork
    # server, which is not reaped, so their CPU is not in this figure).
    return float(wall), int(executed), int(rows), float(rss_mb), float(cpu), _children_cpu_s() - before


def _prepass_s() -> float:
    from suspension import kinetostatics
    from suspension.config.templates import load_suspension
    from suspension.study.store import curve_records

    params = load_suspension("eccentric").params
    t0 = time.perf_counter()
    kinetostatics.check_with_curves(params, step_mm=curve_records.STEP_MM)
    return time.perf_counter() - t0


def _kill_and_resume(study: Path, results: Path, runs: int) -> str:
    import pandas as pd

    proc = subprocess.Popen([sys.executable, "-c", DRIVER, str(study), str(results)], env=_env(), cwd=REPO,
                            stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, start_new_session=True)
    counted = 0
    for line in proc.stderr:  # plain progress lines: every 10 % or 10 s
        m = _COUNTED.search(line)
        if m:
            counted = int(m.group(1))
            if counted >= runs // 2:
                os.killpg(proc.pid, signal.SIGKILL)
                break
    proc.wait()
    proc.stderr.close()
    sys.path.insert(0, str(REPO))
    from suspension.study.store.store import Store

    store = Store(results / study.stem)
    stored = len(store.stored_ids())
    store.close()
    wall, executed, rows, *_ = _drive(study, results)
    table = pd.read_parquet(results / study.stem / "runs.parquet", columns=["run_id", "point", "suspension"])
    complete = len(table) == runs and not table.duplicated(["point", "suspension"]).any()
    verdict = "ok" if complete and stored >= counted and executed == runs - stored else "FAILED"
    return (f"killed after {counted} runs counted, {stored} stored (nothing counted lost: {stored >= counted}); "
            f"resumed {executed} runs in {wall:.1f} s; table {len(table)} rows, complete without duplicates: "
            f"{complete}  [{verdict}]")


def _load() -> str:
    return f"{os.getloadavg()[0]:.1f}"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=100_000)
    args = parser.parse_args(argv or [])
    heights = 100
    speeds = max(1, args.runs // heights)
    runs = speeds * heights
    print(f"  pre-pass of the one geometry (kinetostatic check and curves, once per study): "
          f"{1000 * _prepass_s():.0f} ms")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        study = tmp / "scale.yaml"
        study.write_text(STUDY.format(speeds=speeds, heights=heights))
        wall, executed, rows, rss, cpu, total = _drive(study, tmp / "res")
        n = max(1, executed)
        workers = _workers_cpu_s(tmp / "res")
        # Framework cost per run: the CPU the framework spends per run on the busier side, the
        # driver (one process) or a worker (the workers' CPU shared by 2): with a core per
        # process and a simulate that costs nothing, the wall time per run is bounded by it.
        # CPU, not wall: on a shared machine the wall time also counts the neighbours.
        cost = max(cpu / n, workers / n / 2)
        index_kb = sum(f.stat().st_size for f in (tmp / "res" / "scale").glob("index.sqlite*")) / 1024 / max(1, rows)
        print(f"  {rows} runs from scratch, process pool, 2 workers (load {_load()}): {wall:.1f} s wall, "
              f"{1000 * wall / n:.2f} ms per run; framework cost {1000 * cost:.2f} ms per run (goal <= 1 ms) = "
              f"max(driver CPU {1000 * cpu / n:.2f} ms, workers' CPU {1000 * workers / n:.2f} ms / 2 workers); "
              f"driver with its start-up {1000 * total / n:.2f} ms; driver peak RSS {rss:.0f} MB (goal <= 1024 MB); "
              f"run index {index_kb:.2f} kB per run")
        again, executed, _, rss2, cpu2, total2 = _drive(study, tmp / "res")
        print(f"  cached re-run (load {_load()}): {again:.1f} s (driver CPU {cpu2:.1f} s, with start-up and "
              f"imports {total2:.1f} s), {executed} executed, driver peak RSS {rss2:.0f} MB (goal <= 10 s)")
        print(f"  kill -9 mid-way, then run (load {_load()}): " + _kill_and_resume(study, tmp / "kill", runs))


if __name__ == "__main__":
    main(sys.argv[1:])
