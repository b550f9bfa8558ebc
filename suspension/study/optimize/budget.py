"""What ``suspension validate`` says about an optimisation: its trial budget and its problem."""
from __future__ import annotations

from suspension.study.optimize import loop
from suspension.study.design import optimize_schema as schema
from typing import TYPE_CHECKING


if TYPE_CHECKING:
    from suspension.config.study.parse import Study
    from suspension.study.store.store import Store


def budget_lines(study: Study, store: Store) -> list[str]:
    """Lines: the budget (trials, batches, reference runs, stored trials), then one per variable and goal."""
    opt = schema.require(study)
    stored = len(loop.read_history(store).get("trials", []))
    refs = len(study.members) - 1
    batches = -(-opt.trials // opt.batch)
    what = f"generations of {opt.population}" if opt.sampler == "nsga2" else f"batches of {opt.batch}"
    lines = [f"{study.file}: valid; optimisation of {opt.member} with {opt.sampler} (seed {opt.seed}): "
             f"budget {opt.trials} trials in {batches} {what}, at most {opt.trials} multibody runs "
             f"+ {refs} reference run{'s' if refs != 1 else ''}; {min(stored, opt.trials)} trials already stored"]
    lines.append("\t".join(["variable", "low", "high"]))
    lines += [f"{name}\t{low:g}\t{high:g}" for name, (low, high) in opt.variables.items()]
    lines.append("objectives: " + ", ".join(f"{q.name} {d}" for q, d in opt.objectives))
    if opt.constraints:
        lines.append("constraints: " + ", ".join(c.text for c in opt.constraints))
    return lines
