"""Scenario and tire templates: schema, loading, overrides, cross-checks.

A scenario says what the bench does (``leyni``: frame lowered to the static
load then held and moved over a road; ``quarter_vehicle``: the same with the
frame free vertically; ``static_sweep``: equilibrium at a list of axle loads).
The road section is checked by ``suspension.road.profile`` (pure numpy),
whose problems are reported here with the scenario's file and line.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from suspension.core.errors import ConfigError, Problem
from suspension.road.profile import bump_windows_m, course_length_m, road_section
from suspension.core.value_keys import value_key
from suspension.core.fields import Field, raise_if, validate
from suspension.tire.file import TIRE_SCHEMA
from suspension.config.templates import apply_overrides
from suspension.core.folders import find_template
from suspension.core.yamlio import flatten, load_yaml

KINDS = ("leyni", "quarter_vehicle", "static_sweep")
#: The flat road a bench needs before the first obstacle, whatever the speed.
MIN_RUN_IN_S = 0.5
#: Longest simulated time of one run: bounds its time steps and stored signals (~1e6 steps).
MAX_DURATION_S = 600.0
_POS: dict[str, Any] = dict(low=0.0, low_open=True)

SCENARIO_SCHEMA = {
    "kind": Field(str, choices=KINDS, doc="what the bench does"),
    "description": Field(str, required=False, default="", doc="free text"),
    # 130 km/h: the 1 ms contact step then advances <= 36 mm of road, a third of the
    # ~110 mm contact patch. A course's own limits (the Leyni run-in) are checked below.
    "speed_kmh": Field(float, "km/h", low=0.0, high=130.0, required=False, default=0.0,
                       doc="forward speed of the frame over the road"),
    "static_load_N": Field(float, "N", **_POS, required=False,
                           doc="static tire-road load; default: paper Eq. 2 from the suspension template"),
    "duration_s": Field(float, "s", **_POS, high=MAX_DURATION_S, required=False,
                        doc="simulated time; default: the course at speed_kmh"),
    "release.wt_mm": Field(float, "mm", low=0.0, required=False,
                           doc="start at rest from this wheel travel (frame held at its static height)"),
    "model.damper_enabled": Field(bool, required=False, default=True, doc="damper curve on"),
    "model.tire_damping_enabled": Field(bool, required=False, default=True, doc="tire radial damping on"),
    "model.slip_enabled": Field(bool, required=False, default=True, doc="Magic Formula longitudinal force on"),
    "model.gravity_enabled": Field(bool, required=False, default=True, doc="weights of the parts on"),
    "loads_N": Field(list, "N", required=False, doc="static_sweep: wheel loads at the axle"),
    **{f"tire.{k}": Field(f.type, f.unit, f.low, f.high, f.low_open, f.high_open, required=False,
                          choices=f.choices, doc=f"override of the tire template: {f.doc}")
       for k, f in TIRE_SCHEMA.items()},
}


@dataclass
class Scenario:
    name: str
    kind: str
    params: dict[str, Any]
    file: str = ""
    lines: dict[str, int] = field(default_factory=dict)

    @property
    def road(self) -> dict:
        return road_section(self.params)

    @property
    def tire_overrides(self) -> dict:
        return {k[5:]: v for k, v in self.params.items() if k.startswith("tire.")}


def load_scenario(name_or_path: str, overrides: dict | None = None, override_where: str = "--set") -> Scenario:
    """Load and check a scenario; ``overrides`` are flat keys without the 'scenario.' prefix."""
    return scenario_overrider(name_or_path, override_where)(overrides)


def scenario_overrider(name_or_path: str, override_where: str = "--set") -> Callable[[dict | None], Scenario]:
    """The scenario file read and checked once: a function ``overrides -> Scenario``.

    For a design that sets scenario keys at every point: each call checks only
    the overridden keys, then the cross-checks of the whole (they depend on
    the new values), with the same messages :func:`load_scenario` gives.
    Reading and validating the file per point was most of a study's planning
    cost per row.
    """
    path = find_template(name_or_path, "scenarios")
    doc = load_yaml(path)
    flat, lines, file = flatten(doc), dict(doc.lines), str(path)
    checked, file_problems = validate(flat, SCENARIO_SCHEMA, file=file, lines=lines, ignore=("road.",))
    courses: dict = {}  # a sweep of speeds repeats each road: its checked length and obstacles, once

    def with_overrides(overrides: dict | None = None) -> Scenario:
        overrides = dict(overrides or {})
        values, found = apply_overrides(checked, overrides, SCENARIO_SCHEMA, override_where, prefix="scenario.",
                                        passthrough=("road.",))
        def where(key):  # file/line of a key: the override if it came from one
            if key in overrides:
                return override_where, None, f"scenario.{key}"
            return file, lines.get(key), key

        first = file_problems + found
        if first:  # the road's own problems too, in the same pass (they need no other key)
            road = road_section(values)
            if road and values.get("kind") != "static_sweep":
                try:
                    _course(road, None)
                except ConfigError as err:
                    first += [Problem(p.message, *where(p.key)) for p in err.problems]
        raise_if(first)  # the file's, the overrides' and the road's problems in one pass
        raise_if(_cross_checks(values, where, courses))
        return Scenario(name=path.stem, kind=values["kind"], params=values, file=file, lines=lines)

    return with_overrides


#: Roads whose course was checked, remembered per scenario file (a sweep has a few hundred at most in a row).
_COURSES = 256


def _course(road: dict, courses: dict | None) -> tuple[float, list]:
    """(course length m, obstacle windows m) of a road, checked (ConfigError), remembered in ``courses``.

    Remembered by the road's typed value (``value_keys.value_key``: 1, 1.0 and
    True stay apart; never with a -0.0), and never what fails.
    """
    key = value_key(road) if courses is not None else None
    if key is not None and courses is not None:
        hit = courses.get(key)
        if hit is not None:
            return hit[0], list(hit[1])
    length_m, windows = course_length_m(road), bump_windows_m(road)
    if key is not None and courses is not None:
        if len(courses) >= _COURSES:
            courses.clear()
        courses[key] = (length_m, tuple(windows))
    return length_m, windows


def _cross_checks(v: dict, where: Callable[[str | None], tuple[str | None, int | None, str | None]],
                  courses: dict | None = None) -> list[Problem]:
    kind = v["kind"]
    road = road_section(v)
    if kind == "static_sweep":
        loads = v.get("loads_N")
        if loads is None:
            return [Problem("missing key", *where("loads_N")[:2], "loads_N")]
        bad = [x for x in loads if isinstance(x, bool) or not isinstance(x, (int, float)) or not x > 0]
        if bad or len(loads) < 1:
            return [Problem(f"must be a list of positive loads in N, got {loads!r}", *where("loads_N"))]
        return []
    problems = []
    if not road:
        return [Problem("missing section (the bench needs a road)", *where("road"))]
    try:
        length_m, windows = _course(road, courses)
    except ConfigError as err:
        for p in err.problems:  # road problems come with key 'road.<key>'
            problems.append(Problem(p.message, *where(p.key)))
        return problems
    speed = v["speed_kmh"] / 3.6
    if speed == 0.0 and "duration_s" not in v:
        problems.append(Problem("is 0: give duration_s too", *where("speed_kmh")))
    if speed > 0.0 and windows:
        flat_s = windows[0][0] / speed
        if flat_s < MIN_RUN_IN_S - 1e-12:
            problems.append(Problem(f"gives {flat_s:.2f} s of flat road before the first obstacle at "
                                    f"{v['speed_kmh']:g} km/h; needs >= {MIN_RUN_IN_S:g} s", *where("road.run_in_m")))
    if speed > 0.0 and "duration_s" not in v:
        if length_m / speed > MAX_DURATION_S:
            problems.append(Problem(f"takes {length_m / speed:.4g} s over the {length_m:.4g} m course; at most "
                                    f"{MAX_DURATION_S:g} s (raise the speed or shorten the road)",
                                    *where("speed_kmh")))
        else:
            v["duration_s"] = length_m / speed
    return problems
