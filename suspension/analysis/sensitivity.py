"""Sobol indices and Morris elementary effects (SALib) on designs made for them.

Sobol needs a ``saltelli`` design, Morris a ``morris`` one (see
:mod:`suspension.study.design.salib`). The table is checked to BE such a
design: points are ordered by ``point`` and the block structure is verified
row by row (in a Saltelli block, ``AB_i`` differs from ``A`` in factor i only;
in a Morris trajectory consecutive rows differ in one factor). The factor
order is read off that structure, so a reordered table cannot mislabel the
indices. With ``design=`` (the manifest's resolved design block) the points
are also compared with the regenerated sample.

Lost runs (status not ok, NaN response, or a point absent from the table)
break the estimators, which need every run of a base sample / trajectory:

``missing="refuse"`` (default)
    raise :class:`AnalysisError` saying how many runs and blocks were lost.
``missing="drop"``
    discard every Saltelli block / Morris trajectory with a lost run and
    analyse the complete ones (N' < N). This is no imputation: the estimators
    are exact for the N' blocks that remain, only less precise (wider
    confidence intervals). ``attrs["complete"]`` is then False and
    ``attrs["blocks_used"] / attrs["blocks_total"]`` say how many were kept.

Replicated points (several ok rows with the same ``point``) are averaged.
The analysis is done per ``by`` group (default ``suspension``); a group in
which the design factors are all NaN (another suspension's factors) is
skipped and listed in ``attrs["skipped"]``.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from suspension.study.design.salib import salib_matrix, second_order
from suspension.analysis.columns import factor_columns, varying
from suspension.analysis.table import OK, AnalysisError, mask_foreign_factors, require, split_usable, stamp

_DESIGN_FOR = {"sobol": "saltelli", "morris": "morris"}


def _differs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return ~np.isclose(a, b, rtol=1e-12, atol=0.0)


def _saltelli_order(x: np.ndarray, step: int, d: int) -> list[int] | None:
    """Column of factor i in the table (from AB_i vs A), or None if not Saltelli-shaped."""
    order = None
    for start in range(0, len(x) - step + 1, step):
        blk = x[start:start + step]
        if np.isnan(blk).any():
            continue
        cols = []
        for i in range(d):
            diff = np.flatnonzero(_differs(blk[1 + i], blk[0]))
            if diff.size != 1:
                return None
            cols.append(int(diff[0]))
            if step == 2 * d + 2 and np.flatnonzero(_differs(blk[1 + d + i], blk[-1])).tolist() != cols[-1:]:
                return None
        if sorted(cols) != list(range(d)) or (order is not None and cols != order):
            return None
        order = cols
    return order


def _morris_ok(x: np.ndarray, step: int) -> bool:
    """Every trajectory moves each factor exactly once, one at a time."""
    for start in range(0, len(x) - step + 1, step):
        blk = x[start:start + step]
        if np.isnan(blk).any():
            continue
        moved = [np.flatnonzero(_differs(blk[k + 1], blk[k])) for k in range(step - 1)]
        if any(m.size != 1 for m in moved) or sorted(int(m[0]) for m in moved) != list(range(step - 1)):
            return False
    return True


def _structure(method: str, x: np.ndarray, design: dict | None) -> tuple[int, list[int]]:
    """(rows per block, table column of each SALib factor) or AnalysisError."""
    d = x.shape[1]
    if method == "morris":
        if len(x) % (d + 1) or not _morris_ok(x, d + 1):
            raise AnalysisError(f"morris: the {len(x)} points are not Morris trajectories of "
                                f"{d} factors (need a 'morris' design)")
        return d + 1, list(range(d))
    steps = [2 * d + 2 if second_order(design) else d + 2] if design else [2 * d + 2, d + 2]
    for step in steps:
        if len(x) % step == 0:
            order = _saltelli_order(x, step, d)
            if order is not None:
                return step, order
    raise AnalysisError(f"sobol: the {len(x)} points are not a Saltelli sample of {d} factors "
                        "(need a 'saltelli' design)")


def _group_inputs(g: pd.DataFrame, response: str, names: list[str], n_points: int | None):
    """(X by point, Y by point (NaN = lost), exclusion record) of one group."""
    _, excluded = split_usable(g, [response])
    n = n_points if n_points is not None else int(g["point"].max()) + 1
    x = g.groupby("point")[names].first().reindex(range(n)).to_numpy(dtype=float)
    ok = g[(g["status"].astype(str) == OK) & g[response].notna()]
    y = ok.groupby("point")[response].mean().reindex(range(n)).to_numpy(dtype=float)
    absent = n - g["point"].nunique()
    if absent:
        excluded["point absent from table"] = int(absent)
    return x, y, excluded


#: SALib's Sobol analysis draws its bootstrap from the unseeded global generator when its seed is
#: falsy: with this wrapper's default seed 0 the intervals changed from one call to the next (a
#: report's, a docs block's). Seed 0 is passed to it as this fixed seed instead.
_SOBOL_SEED_FOR_0 = 2**31 - 1


def _analyse(method, names, x, y, step, second, levels, conf_level, num_resamples, seed):
    from SALib.analyze import morris as morris_analyze
    from SALib.analyze import sobol as sobol_analyze

    problem = {"num_vars": len(names), "names": names,
               "bounds": [[float(np.nanmin(x[:, j])), float(np.nanmax(x[:, j]))] for j in range(len(names))]}
    if method == "sobol":
        si = sobol_analyze.analyze(problem, y, calc_second_order=second, conf_level=conf_level,
                                   num_resamples=num_resamples, seed=seed or _SOBOL_SEED_FOR_0)
        out = pd.DataFrame({"factor": names, "S1": si["S1"], "S1_conf": si["S1_conf"],
                            "ST": si["ST"], "ST_conf": si["ST_conf"]})
        s2 = pd.DataFrame(si["S2"], index=names, columns=names) if second else None
        return out, s2
    si = morris_analyze.analyze(problem, x, y, conf_level=conf_level, num_resamples=num_resamples,
                                num_levels=levels, seed=seed)
    return pd.DataFrame({"factor": names, "mu": si["mu"], "mu_star": si["mu_star"],
                         "mu_star_conf": si["mu_star_conf"], "sigma": si["sigma"]}), None


def sensitivity(df: pd.DataFrame, response: str, method: str = "sobol", *, design: dict | None = None,
                by: str | None = "suspension", missing: str = "refuse", levels: int | None = None,
                conf_level: float = 0.95, num_resamples: int = 1000, seed: int = 0) -> pd.DataFrame:
    """Sobol S1/ST (with confidence intervals) or Morris mu, mu*, sigma of ``response``.

    Parameters
    ----------
    design : dict, optional
        The study's resolved ``design`` block (``manifest["study"]["design"]``);
        checks the method and the points, and gives Morris its ``levels``.
    missing : {"refuse", "drop"}
        What to do with lost runs (module docstring).
    levels : int, optional
        Morris grid levels when no ``design`` is given (default 4, SALib's).

    Returns
    -------
    DataFrame
        ``[by], factor, S1, S1_conf, ST, ST_conf`` or ``[by], factor, mu,
        mu_star, mu_star_conf, sigma``. ``attrs``: ``excluded`` (rows, summed
        over groups), ``n_used`` (design points analysed), ``complete``, ``groups`` (per group: excluded,
        blocks_used, blocks_total), ``S2`` (group -> DataFrame, second order),
        ``skipped``.
    """
    if method not in _DESIGN_FOR:
        raise AnalysisError(f"sensitivity: method must be 'sobol' or 'morris', got {method!r}")
    if missing not in ("refuse", "drop"):
        raise AnalysisError(f"sensitivity: missing must be 'refuse' or 'drop', got {missing!r}")
    require(df, ["point", "status", response])
    needed = _DESIGN_FOR[method]
    names, n_points, expected = None, None, None
    if design is not None:
        if design.get("method") != needed:
            raise AnalysisError(f"{method} indices need a '{needed}' design; this study's design is "
                                f"{design.get('method', 'full_factorial')!r}")
        expected, problem, _ = salib_matrix(needed, design)
        names, n_points = problem["names"], len(expected)
        levels = int(design.get("levels", 4))
        require(df, names)
    df = mask_foreign_factors(df)
    groups = [(None, df)] if by is None or by not in df.columns else list(df.groupby(by, sort=True))
    frames, info, s2, skipped, n_used = [], {}, {}, [], 0
    total_excluded: dict[str, int] = {}
    for key, g in groups:
        cols = names or varying(g, [c for c in factor_columns(g) if c != "suspension"])
        if not cols or g[cols].isna().all().all():
            skipped.append(key)
            continue
        x, y, excluded = _group_inputs(g, response, cols, n_points)
        if expected is not None:
            seen = ~np.isnan(x).any(axis=1)
            if not np.allclose(x[seen], expected[seen], rtol=1e-9, atol=0.0):
                raise AnalysisError(f"{method} ({key}): the table's points do not match the "
                                    f"'{needed}' design regenerated from the manifest")
        step, order = _structure(method, x, design)
        cols = [cols[j] for j in order]
        x = x[:, order]
        blocks = np.isnan(y).reshape(-1, step).any(axis=1)
        if blocks.any() and missing == "refuse":
            lost = int(np.isnan(y).sum())
            why = ", ".join(f"{k} {v}" for k, v in excluded.items())
            unit = "trajectories" if method == "morris" else "base samples"
            raise AnalysisError(
                f"{method} of {response} ({key}): {lost} of {len(y)} runs lost ({why}), breaking "
                f"{int(blocks.sum())} of {blocks.size} {unit}; "
                "re-run them, or pass missing='drop' to analyse the complete ones only")
        if blocks.all():
            raise AnalysisError(f"{method} of {response} ({key}): every block lost a run; nothing to analyse")
        keep = np.repeat(~blocks, step)
        out, second = _analyse(method, cols, x[keep], y[keep], step, step == 2 * len(cols) + 2,
                               levels or 4, conf_level, num_resamples, seed)
        if by is not None and key is not None:
            out.insert(0, by, key)
        frames.append(out)
        if second is not None:
            s2[key] = second
        # Points of dropped blocks whose own run was fine are unused too: count them.
        dropped_ok = int((~np.isnan(y) & ~keep).sum())
        if dropped_ok:
            excluded["ok run in a dropped block"] = dropped_ok
        info[key] = {"excluded": excluded, "blocks_used": int((~blocks).sum()),
                     "blocks_total": int(blocks.size)}
        for k, v in excluded.items():
            total_excluded[k] = total_excluded.get(k, 0) + v
        n_used += int(keep.sum())
    if not frames:
        raise AnalysisError(f"{method} of {response}: no group has values of the design factors")
    complete = all(v["blocks_used"] == v["blocks_total"] for v in info.values())
    return stamp(pd.concat(frames, ignore_index=True), total_excluded, n_used, unit="points",
                 complete=complete, groups=info, S2=s2, skipped=skipped, method=method,
                 response=response)
