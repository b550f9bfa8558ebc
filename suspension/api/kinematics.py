"""Kinetostatic questions of templates (paper sections 2.1-2.3), answered as tables.

``load_template``, ``describe``, ``curves``, ``check`` and ``fit``: numpy,
scipy and pandas only, no Exudyn.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Sequence

from suspension.config.templates import Template
from suspension.kinetostatics.feasibility import Feasibility
from suspension.kinetostatics.fit import DEFAULT_OBJECTIVE, RELATIVE_SPAN, FitResult

if TYPE_CHECKING:
    import pandas as pd

#: Largest load factor of :func:`check`: far beyond any design case (the paper's is 1), far below float overflow.
MAX_LOAD_FACTOR = 1000.0


def load_template(name_or_path: str | Path, overrides: Mapping[str, Any] | None = None) -> Template:
    """A suspension template, resolved: flat dotted params, their sources and its file.

    Parameters
    ----------
    name_or_path : str or Path
        A shipped name (``"eccentric"``, ``"reference"``), a name under
        ``./templates/suspensions/`` or a YAML file.
    overrides : mapping, optional
        ``{key: value}`` in the template's own addressing (``"spring.rate_N_per_mm"``).

    Returns
    -------
    Template
        ``name, kind, params, sources, file, lines``.

    >>> import suspension as s
    >>> t = s.load_template("eccentric")
    >>> t.kind, t.params["geometry.FG_mm"]
    ('eccentric', 8.8)
    """
    from suspension.config.templates import load_suspension

    return load_suspension(str(name_or_path), dict(overrides) if overrides else None)


def describe(name: str | Path, kind: str = "suspension") -> "pd.DataFrame":
    """Every key of a template: ``key, unit, range, value, source`` (what ``suspension describe`` prints).

    Parameters
    ----------
    name : str or Path
        A shipped template name or a file.
    kind : {"suspension", "scenario", "tire"}
        What ``name`` is.

    Returns
    -------
    pandas.DataFrame
        One row per key; ``attrs["title"]`` says which template and file.

    >>> import suspension as s
    >>> s.describe("eccentric").set_index("key").loc["spring.rate_N_per_mm", "unit"]
    'N/mm'
    >>> s.describe("rear_190_55_17", kind="tire").set_index("key").loc["radius_m", "unit"]
    'm'
    """
    import pandas as pd

    from suspension.core.errors import UsageError

    readers = {"suspension": _suspension_keys, "scenario": _scenario_keys, "tire": _tire_keys}
    if kind not in readers:
        raise UsageError(f"--kind: must be one of {', '.join(readers)}, got {kind!r}")
    title, rows = readers[kind](str(name))
    out = pd.DataFrame(rows, columns=["key", "unit", "range", "value", "source"])
    out.attrs["title"] = title
    return out


def _suspension_keys(name: str) -> tuple[str, list[tuple]]:
    from suspension.config.suspension_schema import SCHEMAS

    t = load_template(name)
    rows = [(key, fld.unit or "-", fld.range_text(), t.params.get(key),
             t.sources.get(key, "default" if key not in t.lines else "")) for key, fld in SCHEMAS[t.kind].items()]
    return f"{t.name} ({t.kind}) from {t.file}", rows


def _scenario_keys(name: str) -> tuple[str, list[tuple]]:
    from suspension.config.scenarios import SCENARIO_SCHEMA, load_scenario

    sc = load_scenario(name)
    rows = [(key, fld.unit or "-", fld.range_text(), sc.params[key], "file" if key in sc.lines else "default")
            for key, fld in SCENARIO_SCHEMA.items() if key in sc.params]
    # The road's keys are checked by the road's own schema (suspension.road.profile), per road kind.
    rows += [(key, _unit(key), "-", v, "file" if key in sc.lines else "default")
             for key, v in sc.params.items() if key.startswith("road.")]
    return f"{sc.name} ({sc.kind}) from {sc.file}", rows


def _tire_keys(name: str) -> tuple[str, list[tuple]]:
    from suspension.tire.file import TIRE_SCHEMA, load_tire
    from suspension.core.folders import find_template
    from suspension.core.yamlio import flatten, load_yaml

    path = find_template(name, "tires")
    stem, values = load_tire(name)
    sources = flatten(load_yaml(path).get("sources") or {})
    rows = [(key, fld.unit or "-", fld.range_text(), values.get(key), str(sources.get(key, "")))
            for key, fld in TIRE_SCHEMA.items()]
    return f"{stem} (tire) from {path}", rows


def _unit(key: str) -> str:
    for suffix, unit in (("_mm", "mm"), ("_m", "m"), ("_kmh", "km/h"), ("_s", "s")):
        if key.endswith(suffix):
            return unit
    return "-"


def wheel_at_sag(template: str | Path | Template) -> dict[str, float]:
    """The wheel-referenced numbers at the kinetostatic sag: rate, damping, natural frequencies, masses.

    With the template's own tire and damper; ``damper.match`` against the shipped
    reference. Units are in the names (and :data:`suspension.api.curve_table.WHEEL_UNITS`).

    Raises
    ------
    InfeasibleError
        The template has no sag (the spring cannot hold the static load within the travel).

    >>> from suspension.api.kinematics import wheel_at_sag
    >>> round(wheel_at_sag("eccentric")["lever_ratio_sag"], 2) > 0
    True
    """
    from suspension.api.curve_table import wheel_numbers

    return wheel_numbers(template if isinstance(template, Template) else load_template(template))


def _step(step_mm: float) -> None:
    from suspension.core.errors import UsageError

    if not step_mm > 0:
        raise UsageError(f"--step-mm: must be > 0, got {step_mm:g}")


def curves(*templates: str | Path | Template, step_mm: float = 1.0) -> "pd.DataFrame":
    """Kinetostatic curves over the travel: one row per (suspension, WT).

    Parameters
    ----------
    *templates : str, Path or Template
        Suspension templates by name or file, or already loaded.
    step_mm : float, default 1
        WT step [mm].

    Returns
    -------
    pandas.DataFrame
        ``suspension, wt_mm, wo_mm, shock_length_mm, lever_ratio, spring_force_N,
        wheel_load_N, wheel_rate_N_per_mm, transmission_deg`` and each point's
        ``<P>_x_mm, <P>_y_mm``.

    >>> import suspension as s
    >>> c = s.curves("reference", "eccentric", step_mm=5)
    >>> c.groupby("suspension").wt_mm.max().round().to_dict()
    {'eccentric': 170.0, 'reference': 170.0}
    """
    import pandas as pd

    from suspension.api.curve_table import curve_frame

    _step(step_mm)
    loaded = [t if isinstance(t, Template) else load_template(t) for t in templates]
    return pd.concat([curve_frame(t, step_mm)[0] for t in loaded], ignore_index=True)


@dataclass
class Check:
    """Structural check of one template over its travel (paper section 2.3).

    Attributes
    ----------
    template : Template
    links : pandas.DataFrame
        Per link: mass, inertia, cg, worst force and stress, ``safety_factor``, ``at_wt_mm``.
    joints : pandas.DataFrame
        Per joint: force on ``link`` from ``other``, largest and at sag.
    feasibility : Feasibility
        Whether the geometry moves over its whole travel.
    load_factor : float
    """

    template: Template
    links: "pd.DataFrame"
    joints: "pd.DataFrame"
    feasibility: Feasibility
    load_factor: float

    @property
    def worst(self) -> "pd.Series":
        """The link row with the smallest safety factor."""
        return self.links.loc[self.links["safety_factor"].idxmin()]

    @property
    def required(self) -> float:
        """The template's required safety factor (``structure.safety_factor_min``, default 3)."""
        return float(self.template.params.get("structure.safety_factor_min", 3.0))

    @property
    def meets(self) -> bool:
        """Whether the worst safety factor is above :attr:`required` (``suspension check`` exits 1 when not)."""
        return bool(self.worst["safety_factor"] > self.required)

    def lines(self) -> list[str]:
        """What ``suspension check`` prints, each item one ``print``: material, load case, tables, verdict.

        >>> import suspension as s
        >>> s.check("eccentric").lines()[-1].startswith("\\nworst safety factor")
        True
        """
        import pandas as pd

        t, p, joints = self.template, self.template.params, self.joints.to_dict("records")
        lines = [f"{t.name} ({t.kind}): {p['material.name']}, E {p['material.E_MPa']:g} MPa, yield "
                 f"{p['material.yield_MPa']:g} MPa, density {p['material.density_kg_per_m3']:g} kg/m^3",
                 f"load case: at every WT the wheel load the spring holds there, x {self.load_factor:g}; largest "
                 f"{self.load_factor * max(r['max_force_N'] for r in joints if r['joint'] == 'B'):.0f} N at the axle "
                 f"(full bump); links massless; safety factor = yield / max stress, or Euler load / compression"]
        with pd.option_context("display.max_rows", None, "display.max_columns", None, "display.width", 220):
            lines += ["\njoints (force on 'link' from 'other', magnitude):",
                      self.joints.drop(columns=["sag_mm"]).to_string(index=False, float_format=lambda v: f"{v:.1f}"),
                      "\nlinks (cg in frame coordinates at full extension; inertia about the cg):",
                      self.links.to_string(index=False, formatters=_LINK_FORMATS)]
        if not self.feasibility.feasible:  # forces still computed: the loop closes, but a user should know
            lines.append(f"\nnote: outside the feasibility limits at WT {self.feasibility.wt_mm:.0f} mm: "
                         f"{self.feasibility.reason}")
        worst = self.worst
        lines.append(f"\nworst safety factor {worst['safety_factor']:.2f} ({worst['link']}, {worst['mode']}, at WT "
                     f"{worst['at_wt_mm']:.0f} mm): {'meets' if self.meets else 'FAILS'} the required > "
                     f"{self.required:g}")
        return lines

    def write_links(self, path: str | Path) -> Path:
        """Write the per-link table to a CSV file (not a symlink, device or store file); the path written."""
        from suspension.core.out_files import write_file

        return write_file(path, self.links.to_csv(index=False, float_format="%.9g").encode())


#: How :meth:`Check.lines` shows the per-link table's columns.
_LINK_FORMATS = {"mass_kg": "{:.4f}".format, "inertia_kg_m2": "{:.3e}".format, "cg_x_mm": "{:.1f}".format,
                 "cg_y_mm": "{:.1f}".format, "max_force_N": "{:.0f}".format, "max_stress_MPa": "{:.1f}".format,
                 "safety_factor": "{:.2f}".format, "at_wt_mm": "{:.0f}".format}


def check(template: str | Path | Template, *, load_factor: float = 1.0, step_mm: float = 1.0) -> Check:
    """Joint forces, link stresses, safety factors, masses and inertias over the travel.

    Parameters
    ----------
    template : str, Path or Template
    load_factor : float, default 1
        Multiplies the wheel load the spring holds at every WT.
    step_mm : float, default 1
        WT step [mm].

    Returns
    -------
    Check

    >>> import suspension as s
    >>> c = s.check("eccentric")
    >>> bool(c.worst["safety_factor"] > c.required)
    True
    """
    import pandas as pd

    from suspension.core.errors import UsageError
    from suspension.kinetostatics import check as feasibility, structure

    # Bounded: a factor of 1e308 overflows the forces to inf (and the stresses to nan).
    if not (math.isfinite(load_factor) and 0 < load_factor <= MAX_LOAD_FACTOR):
        raise UsageError(f"--load-factor: must be > 0 and <= {MAX_LOAD_FACTOR:g}, got {load_factor:g}")
    _step(step_mm)
    t = template if isinstance(template, Template) else load_template(template)
    links, joints = structure.report(t.params, load_factor=load_factor, step_mm=step_mm)
    return Check(t, pd.DataFrame(links), pd.DataFrame(joints), feasibility(t.params), load_factor)


def fit(reference: str | Path = "reference", start: str | Path = "eccentric", *,
        vary: Sequence[str] | None = None, objective: str = DEFAULT_OBJECTIVE, span: float = RELATIVE_SPAN,
        global_search: bool = False, out: str | Path | None = None) -> FitResult:
    """Fit a template's dimensions to a reference wheel-load curve (paper section 2.2).

    Parameters
    ----------
    reference, start : str or Path
        The curve to match and the template to start from.
    vary : sequence of str, optional
        Keys to fit; default the Table 1 variables but the gas force.
    objective : {"max", "rms", "paper"}
    span : float
        Search box: start +- this fraction of a size (+- 100 span deg or mm of an angle or coordinate).
    global_search : bool
        Differential evolution over the box first (slow).
    out : str or Path, optional
        Write the fitted template there (a ``.yaml`` file).

    Returns
    -------
    FitResult
        ``params`` (the fitted flat params), ``max_rel``, ``rms_rel``, ``bounds`` ...

    >>> import suspension as s
    >>> r = s.fit(vary=["geometry.FG_mm"])
    >>> r.feasible, r.vary
    (True, ('geometry.FG_mm',))
    """
    from suspension.core.fields import suggest
    from suspension.config.suspension_schema import SCHEMAS
    from suspension.config.writer import write_template
    from suspension.core.errors import InfeasibleError, UsageError
    from suspension.kinetostatics.fit import fit as run_fit

    if out is not None and Path(out).suffix not in (".yaml", ".yml"):
        raise UsageError(f"--out: must end in .yaml, got {out}")
    if not (math.isfinite(span) and 0 < span < 1):
        raise UsageError(f"--span-pct: must be between 0 and 100, got {100 * span:g}")
    ref, first = load_template(reference), load_template(start)
    schema = SCHEMAS[first.kind]
    for key in vary or ():
        if key not in schema:
            raise UsageError(f"--vary: {key}: unknown parameter of a {first.kind} template{suggest(key, list(schema))}")
    res = run_fit(ref.params, first.params, vary=list(vary) if vary else None, objective=objective, span=span,
                  global_search=global_search)
    if not res.feasible:
        raise InfeasibleError(f"fit: {res.message}; try --global or a start nearer a working design")
    if out is not None:
        sources = dict(first.sources)
        for key in res.vary:
            sources[key] = (f"suspension fit: objective {res.objective} against '{ref.name}' from '{first.name}' "
                            f"({first.params[key]:g}); max WL error {100 * res.max_rel:.2f} %")
        params = dict(res.params, description=f"{first.name} fitted to the {ref.name} WL/WT curve by suspension fit")
        header = (f"Written by `suspension fit --reference {reference} --start {start} --objective "
                  f"{res.objective}`.\nFitted: {', '.join(res.vary)}; every other key as in {first.file}.")
        write_template(str(out), params, sources, header=header)
    return res
