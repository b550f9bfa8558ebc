"""The key reference, written from the schema objects the loaders validate against.

Every table row is a :class:`suspension.core.fields.Field` (or, for the study
file's own sections, a name the parser accepts), so the page lists exactly the
keys ``suspension describe`` and ``suspension validate`` know. A section key
the parser accepts but this module has no meaning for fails the build
(:func:`_meaning`), so a new key cannot go undocumented.
"""
from __future__ import annotations

from typing import Any, Iterable, Mapping


def _cell(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _default(fld) -> str:
    if fld.required:
        return "required"
    return "-" if fld.default is None else f"`{fld.default!r}`" if isinstance(fld.default, str) else f"`{fld.default}`"


def field_table(schema: Mapping[str, Any], prefix: str = "", values: Mapping[str, Mapping[str, Any]] | None = None) -> str:
    """A markdown table of ``schema``: key, unit, range, default, meaning (and shipped values)."""
    values = values or {}
    head = ["key", "unit", "range", "default", *(f"{name}" for name in values), "meaning"]
    rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key, fld in schema.items():
        shipped = [_cell(_value(v.get(key))) for v in values.values()]
        rows.append("| " + " | ".join([f"`{prefix}{key}`", _cell(fld.unit or "-"), _cell(fld.range_text()),
                                       _cell(_default(fld)), *shipped, _cell(fld.doc)]) + " |")
    return "\n".join(rows) + "\n"


def _value(v: Any) -> str:
    if v is None:
        return "-"
    text = f"{v:g}" if isinstance(v, float) else str(v)
    return text if len(text) <= 40 else text[:37] + "..."  # free text (a description) is not the point here


#: Meanings of the study file's sections and of the design options (the parser holds only the names).
STUDY_MEANINGS = {
    "description": "free text shown by `suspension list` and the report",
    "suspensions": "a list of template names, or {name: {template: T, set: {KEY: VALUE}}}",
    "scenario": "a scenario template name, or {template: T, set: {KEY: VALUE}}",
    "solver": "solver settings for every run (keys below, without the `solver.` prefix)",
    "design": "how design points are made: method, factors and the method's options (below)",
    "outputs": "what is stored beside runs.parquet (keys below)",
    "execution": "workers, limits and the default executor (keys below)",
    "tags": "names that select the study, e.g. `nightly` for `suspension nightly`",
    "nightly": "the nightly gate: {tolerances: {METRIC: '1%' or '0.5mm'}, default: '0.5%'}",
    "responses": "result columns `suspension report` analyses by default",
    "optimize": "an optimisation instead of a design (keys below)",
    "analysis": "limits on what the analysis shows: `constraints:` as in `optimize.constraints` (fronts and "
                "best points use only the rows that meet them; the report says how many each removed)",
    "uncertainty": "a tolerance study: inputs scattered around every design point (keys below)",
}
DESIGN_MEANINGS = {
    "method": "the design method (one of the methods listed below)",
    "seed": "random seed; required by the sampling and SALib methods",
    "samples": "number of samples (latin_hypercube, sobol, random) or the Saltelli base sample",
    "factors": "FACTOR: [values] | {start, stop, num} (grid methods) | {low, high} (sampling methods)",
    "rows": "list design: the rows, each a {FACTOR: value} mapping",
    "calc_second_order": "saltelli: also the second-order Sobol indices (more runs)",
    "trajectories": "morris: number of trajectories",
    "levels": "morris: grid levels of each factor",
    "replicates": "repeat every point N times on a random road (common random numbers: replicate k "
                  "drives the same road seed at every point)",
}
UNCERTAINTY_MEANINGS = {
    "samples": "draws per design point (plus the nominal row, sample -1)",
    "seed": "random seed of the draws (draw k is the same deviates at every point)",
    "method": "sobol (scrambled, scipy.stats.qmc) | random",
    "inputs": "KEY: {normal: sd} | {uniform: half-width} in the key's unit, or normal_pct / uniform_pct in %",
    "limits": "COLUMN: '<= X' | '>= X': the probability of breaking each is estimated per point",
}
OPTIMIZE_MEANINGS = {
    "variables": "FACTOR: {low, high}; every variable addresses the same suspension (the design member)",
    "objectives": "COLUMN or delta_pct(COLUMN): min | max",
    "constraints": "COLUMN: '<= X' | '>= X' | 'LOW .. HIGH'; a bound may be a template key",
    "trials": "trial budget",
    "seed": "random seed of the sampler",
    "sampler": "nsga2 (default for several objectives) | tpe | random",
    "population": "nsga2: one generation, also the batch",
    "batch": "tpe, random: trials asked before the next tell",
}


def _meaning(table: Mapping[str, str], key: str, where: str) -> str:
    if key not in table:
        raise KeyError(f"docs: {where} key {key!r} has no meaning in docs/hooks/ref_keys.py: add one")
    return table[key]


def _name_table(keys: Iterable[str], table: Mapping[str, str], where: str, prefix: str = "") -> str:
    rows = ["| key | meaning |", "|---|---|"]
    rows += [f"| `{prefix}{k}` | {_cell(_meaning(table, k, where))} |" for k in keys]
    return "\n".join(rows) + "\n"


def _shipped(kind: str, names: Iterable[str]) -> dict[str, dict[str, Any]]:
    import suspension as s

    out = {}
    for name in names:
        table = s.describe(name, kind)
        out[name] = dict(zip(table.key, table.value))
    return out


def suspension_section() -> str:
    from suspension.config.suspension_schema import COMMON, ECCENTRIC, REFERENCE

    both = _shipped("suspension", ["reference", "eccentric"])
    return ("### Both kinds\n\nThe shipped `reference` and `eccentric` templates' values beside the schema.\n\n"
            + field_table(COMMON, values=both)
            + "\n### `kind: reference` only\n\n" + field_table(REFERENCE, values={"reference": both["reference"]})
            + "\n### `kind: eccentric` only\n\n" + field_table(ECCENTRIC, values={"eccentric": both["eccentric"]}))


def scenario_section() -> str:
    from suspension.config.scenarios import SCENARIO_SCHEMA

    return field_table(SCENARIO_SCHEMA)


def road_section() -> str:
    # road_spec holds the road schema as two tables (required keys, optional keys with defaults) that
    # check_spec reads; the page reads the same tables, so a new road key appears here by itself.
    from suspension.road import spec as road_spec
    from suspension.core.names import split_unit

    rows = ["| road kind | key | unit | default |", "|---|---|---|---|"]
    for kind in road_spec.ROAD_KINDS:
        rows.append(f"| `{kind}` | `road.kind` | - | required |")
        for key in road_spec._REQUIRED[kind]:
            rows.append(f"| `{kind}` | `road.{key}` | {split_unit(key)[1] or '-'} | required |")
        for key, default in road_spec._OPTIONAL.get(kind, {}).items():
            # None: the bump's ramps, each its own key or both from ramp_mm (road_spec._fill_ramps)
            shown = ("`ramp_up_mm` and `ramp_down_mm`, or `ramp_mm` for both" if key == "ramp_mm" else
                     "`ramp_mm`" if default is None else f"`{default}`")
            rows.append(f"| `{kind}` | `road.{key}` | {split_unit(key)[1] or '-'} | {shown} |")
    return "\n".join(rows) + "\n"


def tire_section() -> str:
    from suspension.tire.file import TIRE_SCHEMA

    return field_table(TIRE_SCHEMA, values=_shipped("tire", ["rear_190_55_17"]))


def solver_section() -> str:
    from suspension.config.solver import SOLVER_SCHEMA

    return field_table(SOLVER_SCHEMA, prefix="solver.")


def study_section() -> str:
    from suspension.config.study.keys import DESIGN_KEYS, EXECUTION_SCHEMA, OUTPUTS_SCHEMA, TOP_KEYS
    from suspension.study.design.points import METHODS
    from suspension.study.design.optimize_schema import KEYS as OPTIMIZE_KEYS
    from suspension.study.design.uncertainty import KEYS as UNCERTAINTY_KEYS

    return ("### Sections\n\n" + _name_table(TOP_KEYS, STUDY_MEANINGS, "study")
            + "\n### `design:`\n\nMethods: " + ", ".join(f"`{m}`" for m in METHODS) + ".\n\n"
            + _name_table(DESIGN_KEYS, DESIGN_MEANINGS, "design", "design.")
            + "\n### `outputs:`\n\n" + field_table(OUTPUTS_SCHEMA, prefix="outputs.")
            + "\n### `execution:`\n\n" + field_table(EXECUTION_SCHEMA, prefix="execution.")
            + "\n### `optimize:`\n\n" + _name_table(OPTIMIZE_KEYS, OPTIMIZE_MEANINGS, "optimize", "optimize.")
            + "\n### `uncertainty:`\n\nSee [tolerance studies](../explanations/tolerances.md).\n\n"
            + _name_table(UNCERTAINTY_KEYS, UNCERTAINTY_MEANINGS, "uncertainty", "uncertainty."))


SECTIONS = {"keys-suspension": suspension_section, "keys-scenario": scenario_section, "keys-road": road_section,
            "keys-tire": tire_section, "keys-solver": solver_section, "keys-study": study_section}
