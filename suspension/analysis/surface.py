"""Linear and quadratic response surfaces on coded factors.

Coding: a numeric factor x becomes (x - centre) / half_range with centre and
half range of the used rows, so every factor spans [-1, 1] and coefficients
are the response change from centre to edge, comparable across units. A
two-level categorical factor (``suspension``) is coded -1 / +1 in sorted
level order; one with k > 2 levels becomes k - 1 indicator columns
``factor=level`` against the first level.

Terms: ``intercept``, every coded column, and for ``order=2`` the squares
``f^2`` of numeric factors with at least 3 distinct values and all products
``a*b`` of columns of different factors. Ordinary least squares.

Quality: R^2 on the fit; Q^2 = 1 - PRESS / SS_tot with PRESS from the exact
leave-one-out residuals e_i / (1 - h_ii); NaN when some point has leverage 1
(that point's LOO prediction is undefined).

Ranking: terms by |standardised coefficient| = |b_j| sd(X_j) / sd(y).
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from suspension.analysis.columns import is_numeric, resolve_factors, varying
from suspension.analysis.table import AnalysisError, split_usable

_LEVERAGE_ONE = 1.0 - 1e-10


@dataclass
class Surface:
    """A fitted response surface.

    ``attrs`` carries the exclusion record (same convention as the DataFrame
    results: ``excluded``, ``n_used``).
    """

    response: str
    order: int
    factors: list[str]
    coding: dict            # factor -> ("numeric", centre, half) | ("categorical", levels)
    terms: list[str]
    coefficients: pd.DataFrame   # index term; coef (coded units), std_err, std_coef
    r2: float
    q2: float
    ranking: pd.DataFrame        # term, std_coef, abs_std_coef, best first
    attrs: dict = field(default_factory=dict)

    def design_matrix(self, frame: pd.DataFrame) -> np.ndarray:
        """Model matrix of ``frame`` (real units) in this surface's terms."""
        return _model_matrix(_coded(frame, self.coding), self.terms)

    def predict(self, frame: pd.DataFrame) -> np.ndarray:
        """Predicted response at the rows of ``frame`` (factor columns in real units)."""
        return self.design_matrix(frame) @ self.coefficients["coef"].to_numpy()


def _coding(used: pd.DataFrame, factors: list[str]) -> dict:
    coding: dict[str, tuple] = {}
    for f in factors:
        s = used[f]
        if is_numeric(s):
            lo, hi = float(s.min()), float(s.max())
            if hi == lo:
                raise AnalysisError(f"fit_surface: factor {f!r} is constant ({lo:g}) in the usable rows")
            coding[f] = ("numeric", (lo + hi) / 2.0, (hi - lo) / 2.0)
        else:
            levels = sorted(s.astype(str).unique())
            if len(levels) < 2:
                raise AnalysisError(f"fit_surface: factor {f!r} has one level ({levels[0]}) "
                                    "in the usable rows")
            coding[f] = ("categorical", levels)
    return coding


def _coded(frame: pd.DataFrame, coding: dict) -> dict[str, tuple[str, np.ndarray]]:
    """Coded columns: name -> (factor, values)."""
    cols = {}
    for f, code in coding.items():
        if code[0] == "numeric":
            _, centre, half = code
            cols[f] = (f, (frame[f].to_numpy(dtype=float) - centre) / half)
        else:
            levels, text = code[1], frame[f].astype(str).to_numpy()
            unknown = set(text) - set(levels)
            if unknown:
                raise AnalysisError(f"{f}: level(s) {sorted(unknown)} not in the fitted surface")
            if len(levels) == 2:
                cols[f] = (f, np.where(text == levels[1], 1.0, -1.0))
            else:
                for lv in levels[1:]:
                    cols[f"{f}={lv}"] = (f, (text == lv).astype(float))
    return cols


def _terms(coded: dict, coding: dict, order: int, used: pd.DataFrame) -> list[str]:
    names = list(coded)
    terms = ["intercept", *names]
    if order == 2:
        terms += [f"{n}^2" for n in names if coding.get(n, ("",))[0] == "numeric"
                  and used[n].nunique() >= 3]
        terms += [f"{a}*{b}" for a, b in itertools.combinations(names, 2)
                  if coded[a][0] != coded[b][0]]
    return terms


def _model_matrix(coded: dict, terms: list[str]) -> np.ndarray:
    n = len(next(iter(coded.values()))[1]) if coded else 0
    cols = []
    for t in terms:
        if t == "intercept":
            cols.append(np.ones(n))
        elif t.endswith("^2") and t[:-2] in coded:
            cols.append(coded[t[:-2]][1] ** 2)
        elif t in coded:
            cols.append(coded[t][1])
        else:
            a, b = t.split("*", 1) if "*" in t else (t, None)
            if b is None or a not in coded or b not in coded:
                raise AnalysisError(f"unknown surface term {t!r}")
            cols.append(coded[a][1] * coded[b][1])
    return np.column_stack(cols)


def fit_surface(df: pd.DataFrame, response: str, order: int = 1, factors=None) -> Surface:
    """Least-squares response surface of ``response`` on coded factors.

    Parameters
    ----------
    df : DataFrame
        Tidy result table.
    response : str
        Response column.
    order : {1, 2}
        Linear, or quadratic with squares and two-factor products.
    factors : list of str, optional
        Default: every recognised factor varying in the usable rows. Rows
        where a used factor is NaN (another suspension's factor) are excluded
        and counted as ``missing <factor>``; a factor left constant after
        that is dropped from the automatic selection.

    Raises
    ------
    AnalysisError
        Fewer usable rows than terms, or terms that the design cannot separate.
    """
    if order not in (1, 2):
        raise AnalysisError(f"fit_surface: order must be 1 or 2, got {order!r}")
    used, excluded = split_usable(df, [response])
    chosen = resolve_factors(used, factors)
    used, more = split_usable(used, [response, *chosen])
    excluded.update(more)
    if factors is None:
        chosen = varying(used, chosen)
    if not chosen:
        raise AnalysisError(f"fit_surface({response}): no factor varies in the {len(used)} usable rows")
    coding = _coding(used, chosen)
    coded = _coded(used, coding)
    terms = _terms(coded, coding, order, used)
    x = _model_matrix(coded, terms)
    y = used[response].to_numpy(dtype=float)
    n, p = x.shape
    if n <= p:
        raise AnalysisError(f"fit_surface({response}, order={order}): {n} usable rows for {p} terms; "
                            "need more rows than terms")
    q, r = np.linalg.qr(x)
    rank = int(np.sum(np.abs(np.diag(r)) > 1e-10 * np.abs(r).max()))
    if rank < p:
        raise AnalysisError(f"fit_surface({response}, order={order}): the design cannot separate "
                            f"{p} terms (rank {rank}); use order=1 or fewer factors")
    coef = np.linalg.solve(r, q.T @ y)
    resid = y - x @ coef
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    ss_res = float(np.sum(resid ** 2))
    lev = np.sum(q ** 2, axis=1)
    press = np.nan if np.any(lev > _LEVERAGE_ONE) else float(np.sum((resid / (1.0 - lev)) ** 2))
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else np.nan
    q2 = 1.0 - press / ss_tot if ss_tot > 0 else np.nan
    rinv = np.linalg.inv(r)
    std_err = np.sqrt(ss_res / (n - p) * np.sum(rinv ** 2, axis=1))
    sd_y = float(y.std())
    std_coef = coef * x.std(axis=0) / sd_y if sd_y > 0 else np.full(p, np.nan)
    table = pd.DataFrame({"coef": coef, "std_err": std_err, "std_coef": std_coef},
                         index=pd.Index(terms, name="term"))
    ranking = (table.drop(index="intercept")[["std_coef"]].assign(abs_std_coef=lambda t: t.std_coef.abs())
               .sort_values("abs_std_coef", ascending=False).reset_index())
    return Surface(response, order, chosen, coding, terms, table, float(r2), float(q2), ranking,
                   attrs={"excluded": excluded, "n_used": n})
