"""``simulate``: multibody runs of suspension templates in one scenario, as tables.

One call resolves the templates and the scenario, applies the overrides
(addressed as a study's factors), runs each suspension and returns a
:class:`Run` (one template) or :class:`Runs` (several).
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Mapping, Sequence, TextIO

from suspension.api.runs import Run, Runs
from suspension.config.runspec import RunSpec


def parse_overrides(assignments: Sequence[str] | None) -> dict[str, Any]:
    """``["KEY=VALUE", ...]`` (``--set``) as the ``overrides`` of :func:`simulate`, each value read as YAML.

    >>> parse_overrides(["scenario.speed_kmh=60", "eccentric.damper.match=wheel"])
    {'scenario.speed_kmh': 60, 'eccentric.damper.match': 'wheel'}
    """
    from suspension.config.runspec import parse_assignments

    return parse_assignments(list(assignments or ()))


def address(name: str | Path) -> str:
    """How overrides address a suspension: its name, or a path's file stem."""
    text = str(name)
    return Path(text).stem if text.endswith((".yaml", ".yml")) else text


def resolve_specs(templates: tuple[str | Path, ...], scenario: str | Path = "leyni",
                  overrides: Mapping[str, Any] | None = None, where: str = "overrides") -> dict[str, RunSpec]:
    """The run spec of each template in the scenario, with the overrides applied (see :func:`simulate`).

    >>> specs = resolve_specs(("eccentric",), overrides={"eccentric.spring.rate_N_per_mm": 95})
    >>> specs["eccentric"]["params"]["spring.rate_N_per_mm"] == 95
    True
    """
    from suspension.config.runspec import match_reference_of, resolve, split_overrides
    from suspension.config.scenarios import load_scenario
    from suspension.config.templates import load_suspension
    from suspension.core.errors import ConfigError, SuspensionError, UsageError

    if not templates:
        raise UsageError("simulate: name at least one suspension template")
    keys = [address(n) for n in templates]
    if len(set(keys)) != len(keys):
        raise UsageError(f"suspensions: each may be given once, got {' '.join(map(str, templates))}")
    per, scen_over, solver_over = split_overrides(overrides, keys, where)
    problems: list = []  # every bad value of every template in one pass, not one template per pass

    def collect(load):
        try:
            return load()
        except SuspensionError as err:
            problems.extend(err.problems)
            return None

    scen = collect(lambda: load_scenario(str(scenario), scen_over, override_where=where))
    loaded = [collect(lambda n=n, k=k: load_suspension(str(n), per[k] or None, override_prefix=f"{k}."))
              for n, k in zip(templates, keys)]
    if problems:
        raise ConfigError(problems)
    reference = match_reference_of(loaded)  # damper.match: wheel copies this one (else the shipped reference)
    return {k: resolve(t, scen, solver_over, match_reference=reference) for k, t in zip(keys, loaded)}


def simulate(*templates: str | Path, scenario: str | Path = "leyni",
             overrides: Mapping[str, Any] | None = None, where: str = "overrides") -> Run | Runs:
    """Run suspension templates in one scenario (paper section 2.4).

    Parameters
    ----------
    *templates : str or Path
        Suspension template names (``"eccentric"``, ``"reference"``) or files.
    scenario : str or Path, default "leyni"
        A scenario template: ``leyni``, ``quarter_vehicle``, ``static_sweep`` or a file.
    overrides : mapping, optional
        Values addressed as a study's factors: ``"<suspension>.<key>"``,
        ``"scenario.<key>"``, ``"solver.<key>"`` (e.g. ``{"solver.step_s": 5e-4}``).
    where : str, default "overrides"
        What an error message names as the overrides' source (the CLI says ``--set``).

    Returns
    -------
    Run or Runs
        A :class:`Run` for one template, :class:`Runs` for several.

    Raises
    ------
    SolverFailure
        When a run does not converge; its message starts with the suspension's name.

    >>> import suspension as s
    >>> run = s.simulate("eccentric", overrides={"eccentric.spring.rate_N_per_mm": 95, "scenario.speed_kmh": 60})
    >>> run.spec["scenario"]["speed_kmh"] == 60, run.spec["params"]["spring.rate_N_per_mm"] == 95
    (True, True)
    >>> bool(run.metrics["wheel_acc_max_ms2"] > 0)
    True
    """
    specs = resolve_specs(templates, scenario, overrides, where)

    from suspension.multibody.integrate import SolverFailure
    from suspension.multibody.simulate import simulate as run_model

    runs = []
    for name, spec in specs.items():
        try:
            runs.append(Run(name, spec, run_model(spec)))
        except SolverFailure as err:
            raise SolverFailure(f"{name}: {err}") from err
    return runs[0] if len(runs) == 1 else Runs(runs)


def animate(template: str | Path, out: str | Path, scenario: str | Path = "leyni",
            overrides: Mapping[str, Any] | None = None, *, slow_motion: bool = True,
            where: str = "overrides", progress: TextIO | None = None) -> int:
    """Run one suspension and draw the run as a film (linkage, tire, road), slow motion on the bumps.

    Parameters
    ----------
    template : str or Path
        One suspension template.
    out : str or Path
        ``FILE.gif`` (Pillow) or ``FILE.mp4`` (needs ffmpeg).
    scenario, overrides, where
        As for :func:`simulate`; a static sweep has no motion to draw.
    slow_motion : bool
        Slow down while the tire passes an obstacle (else about one frame per bump).
    progress : file, optional
        Where the run's start and a bar of frames written go; default stderr (drawing takes tens of seconds).

    Returns
    -------
    int
        The number of frames written to ``out``.

    >>> import suspension as s
    >>> one_bump = {"scenario.road.count": 1, "scenario.road.run_in_m": 7.0, "scenario.road.run_out_m": 1.0}
    >>> s.animate("eccentric", "film.gif", overrides=one_bump) > 10
    True
    """
    from suspension.core.errors import UsageError
    from suspension.figures.animation import animate_run, writer_for
    from suspension.multibody.integrate import SolverFailure
    from suspension.multibody.simulate import simulate as run_model

    from suspension.core.out_files import check_target, written

    path = Path(out).expanduser()
    writer_for(str(path))  # a bad suffix or a missing ffmpeg fails before the run
    if path.is_dir():
        raise UsageError(f"--out {path}: is a folder; give a file name ending in .gif or .mp4")
    check_target(path)  # a device, FIFO, symlink or a store's file: refused before the run
    (name, spec), = resolve_specs((template,), scenario, overrides, where).items()
    if spec["scenario"]["kind"] == "static_sweep":
        raise UsageError(f"--scenario {scenario}: a static sweep has no motion to draw")
    stream = sys.stderr if progress is None else progress
    print(f"{name}: running {Path(str(scenario)).stem}, then drawing the frames", file=stream, flush=True)
    try:
        result = run_model(spec)
    except SolverFailure as err:
        raise SolverFailure(f"{name}: {err}") from err
    with written(path) as inner:  # the animation writers want a path: a private one, then the one write path
        return animate_run(dict(spec), result["signals"], str(inner), slow_motion=slow_motion, progress=stream)
