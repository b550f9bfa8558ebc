"""Least-squares models of a design's factors: adjusted level means and type II ANOVA.

Every factor is a categorical term (a binned continuous factor: its bins), so
the model assumes nothing about the shape of an effect, only which terms are
in it: ``additive`` (one term per factor) or, for a pair ``a, b``, the
additive model plus the ``a:b`` term. Fitted with statsmodels' OLS (a
rank-deficient design is solved by its pseudo-inverse, as statsmodels does).

Estimated marginal means (least-squares means, as Minitab, JMP and emmeans
call them): the model's prediction at a level, averaged with equal weight over
every level of each other factor. On a balanced design they equal the plain
level means; on an unbalanced one they are what the level means would be had
every combination been run equally often, so a level that alone contains the
runs of a high speed no longer looks like a better spring. The average over
the other factors is exact without building their full grid: the model is
additive in them, so it is the prediction at their first levels plus, per
other factor, the mean change over its levels.
"""
from __future__ import annotations

import warnings

import numpy as np
import pandas as pd


#: ANOVA row of the variation correlated factors share (see :meth:`Model.anova`).
SHARED = "shared by correlated factors"
#: Smallest share (% of the total) shown as that row: below it, round-off and rounding.
SHARED_PCT = 0.5


def one_to_one(a: pd.Series, b: pd.Series) -> bool:
    """Whether two level columns split the rows the same way (each level of one is one of the other)."""
    return len(set(zip(a, b))) == a.nunique() == b.nunique()


def _alias(i: int) -> str:
    return f"x{i}"


def _codes(levels: pd.Series) -> tuple[pd.Series, list]:
    """Text codes ``L0, L1, ...`` of a level column (sorted where possible), and the levels."""
    uniq = list(dict.fromkeys(levels))
    try:
        uniq = sorted(uniq)
    except TypeError:
        pass
    index = {v: i for i, v in enumerate(uniq)}
    return levels.map(lambda v: f"L{index[v]}"), uniq


class Model:
    """One OLS fit of ``y`` on categorical factors (``pairs``: two-way terms besides).

    Parameters
    ----------
    y : Series
        Response of the rows.
    levels : dict
        ``factor -> Series`` of each row's level (same index as ``y``); only
        factors with two or more levels enter the model.
    pairs : list of (str, str)
        Two-way terms to add (both factors must be in the model).
    """

    def __init__(self, y: pd.Series, levels: dict[str, pd.Series], pairs=()):
        from statsmodels.formula.api import ols

        varying = [f for f, s in levels.items() if s.nunique() > 1]
        # Factors that move together (the reference's two spring rates) are one term: fitting
        # both would split one effect between them at the pseudo-inverse's whim.
        self.aliased: dict[str, tuple[str, dict]] = {}
        self.factors: list[str] = []
        for f in varying:
            same = next((k for k in self.factors if one_to_one(levels[k], levels[f])), None)
            if same is None:
                self.factors.append(f)
            else:
                self.aliased[f] = (same, dict(zip(levels[f], levels[same])))
        self.alias = {f: _alias(i) for i, f in enumerate(self.factors)}
        self.levels: dict[str, list] = {}
        data = pd.DataFrame({"y": y.to_numpy(dtype=float)})
        for f in self.factors:
            codes, uniq = _codes(levels[f])
            data[self.alias[f]] = codes.to_numpy()
            self.levels[f] = uniq
        kept = {f: self.aliased[f][0] if f in self.aliased else f for f in varying}
        self.pairs = list(dict.fromkeys((kept[a], kept[b]) for a, b in pairs
                                        if a in kept and b in kept and kept[a] != kept[b]))
        terms = [f"C({self.alias[f]})" for f in self.factors]
        terms += [f"C({self.alias[a]}):C({self.alias[b]})" for a, b in self.pairs]
        self.formula = "y ~ " + (" + ".join(terms) if terms else "1")
        self.n = len(data)
        self.data = data
        with warnings.catch_warnings():
            # An empty cell of a two-way term leaves it rank-deficient; the pseudo-inverse still gives
            # the observed cells' means, which is all that is read from it.
            warnings.filterwarnings("ignore", message=".*rank-deficient.*")
            self.fit = ols(self.formula, data).fit()
        ss_tot = float(((data["y"] - data["y"].mean()) ** 2).sum())
        # A constant response has no variance to explain: R² is undefined, not 1.
        self.r2 = float(self.fit.rsquared) if ss_tot > 0 else float("nan")
        self.ss_total = ss_tot

    def _code(self, f: str, value) -> str:
        return f"L{self.levels[f].index(value)}"

    def has(self, factor: str) -> bool:
        """Whether ``factor`` is in the model (itself or through a factor it moves with)."""
        return factor in self.alias or factor in self.aliased

    def term_name(self, factor: str) -> str:
        """The factor's term: ``"a = b"`` for factors that move together."""
        together = [f for f, (k, _) in self.aliased.items() if k == factor]
        return " = ".join([factor, *together])

    def marginal_means(self, targets: list[str], cells: list[tuple]) -> np.ndarray:
        """Estimated marginal mean at each cell (a tuple of levels of ``targets``).

        Averaged with equal weight over every level of each model factor not in
        ``targets`` (see the module docstring: exact because no term joins them
        with the targets or with each other).
        """
        for i, f in enumerate(targets):
            if f in self.aliased:   # through the factor it moves with, at the matching level
                kept, level_map = self.aliased[f]
                targets = [*targets[:i], kept, *targets[i + 1:]]
                cells = [(*c[:i], level_map[c[i]], *c[i + 1:]) for c in cells]
        others = [f for f in self.factors if f not in targets]
        rows: list[dict] = []
        owner: list[tuple[int, str | None, int]] = []
        for k, cell in enumerate(cells):
            base = {self.alias[f]: self._code(f, v) for f, v in zip(targets, cell) if f in self.alias}
            base.update({self.alias[g]: "L0" for g in others})
            rows.append(base)
            owner.append((k, None, 0))
            for g in others:
                for j in range(len(self.levels[g])):
                    rows.append({**base, self.alias[g]: f"L{j}"})
                    owner.append((k, g, j))
        frame = pd.DataFrame(rows) if rows and rows[0] else pd.DataFrame(index=range(len(rows)))
        pred = np.asarray(self.fit.predict(frame), dtype=float)
        out = np.zeros(len(cells))
        sums: dict[tuple, list[float]] = {}
        for p, (k, varied, _) in zip(pred, owner):
            if varied is None:
                out[k] += p
            else:
                sums.setdefault((k, varied), []).append(p)
        base_pred = out.copy()
        for (k, _g), values in sums.items():
            out[k] += float(np.mean(values)) - base_pred[k]
        return out

    def _term_list(self) -> list[tuple[str, frozenset]]:
        terms = [(f"C({self.alias[f]})", frozenset([f])) for f in self.factors]
        return terms + [(f"C({self.alias[a]}):C({self.alias[b]})", frozenset([a, b])) for a, b in self.pairs]

    def _type2_by_comparison(self) -> pd.DataFrame:
        """Type II sums of squares from nested fits, for a model without a residual degree of freedom.

        statsmodels' ``anova_lm`` needs a residual variance; the sums of squares do not:
        SS(T) = SSR(terms not containing T) − SSR(the same plus T).
        """
        from statsmodels.formula.api import ols

        def fit(names):
            return ols("y ~ " + (" + ".join(names) if names else "1"), self.data).fit()

        terms = self._term_list()
        rows = {}
        for name, members in terms:
            kept = [n for n, m in terms if not (members < m) and n != name]
            without, with_t = fit(kept), fit(kept + [name])
            rows[name] = (float(without.ssr - with_t.ssr), float(without.df_resid - with_t.df_resid))
        rows["Residual"] = (float(self.fit.ssr), float(self.fit.df_resid))
        return pd.DataFrame({"sum_sq": [v[0] for v in rows.values()], "df": [v[1] for v in rows.values()],
                             "F": np.nan, "PR(>F)": np.nan}, index=list(rows))

    def anova(self) -> pd.DataFrame:
        """Type II sums of squares per term, % of the total, degrees of freedom, F and p.

        F and p are NaN when the model leaves no residual degree of freedom (or
        fits exactly). Type II: each term's sum of squares given every other
        term that does not contain it, so on an unbalanced design the terms
        need not add up to the total; the residual's share is shown beside them.
        """
        from statsmodels.stats.anova import anova_lm

        back = {f"C({a})": self.term_name(f) for f, a in self.alias.items()}
        back.update({f"C({self.alias[a]}):C({self.alias[b]})": f"{a} x {b}" for a, b in self.pairs})
        back["Residual"] = "Residual"
        resid_df = float(self.fit.df_resid)
        if not self.factors:
            table = pd.DataFrame({"sum_sq": [float(self.fit.ssr)], "df": [resid_df], "F": [np.nan],
                                  "PR(>F)": [np.nan]}, index=["Residual"])
        elif resid_df <= 0:
            table = self._type2_by_comparison()
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)   # an exact fit: F of 0 / 0
                table = anova_lm(self.fit, typ=2)
        table = table.rename(index=back).rename(columns={"PR(>F)": "p"})
        out = pd.DataFrame({"term": table.index, "sum_sq": table["sum_sq"].to_numpy(dtype=float),
                            "df": table["df"].to_numpy(dtype=float)})
        # No residual degree of freedom, or a residual of round-off (the model is exact): there is
        # nothing to test a term against, and F of a zero term over a zero residual is noise.
        untested = resid_df <= 0 or float(self.fit.ssr) <= 1e-20 * max(self.ss_total, 1e-300)
        out["F"] = np.nan if untested else table["F"].to_numpy(dtype=float)
        out["p"] = np.nan if untested else table["p"].to_numpy(dtype=float)
        out.loc[out["term"] == "Residual", ["F", "p"]] = np.nan
        out["contribution_pct"] = 100.0 * out["sum_sq"] / self.ss_total if self.ss_total > 0 else np.nan
        terms = out[out["term"] != "Residual"].sort_values("sum_sq", ascending=False, kind="stable")
        parts = [terms, out[out["term"] == "Residual"]]
        # Correlated factors (an unbalanced design) share variation that type II gives to no term;
        # shown, so that the column adds up to 100 % and nobody reads the gap as noise.
        shared = self.ss_total - float(out["sum_sq"].sum())
        if self.ss_total > 0 and abs(shared) > SHARED_PCT / 100.0 * self.ss_total:
            parts.append(pd.DataFrame({"term": [SHARED], "sum_sq": [shared], "df": [np.nan], "F": [np.nan],
                                       "p": [np.nan], "contribution_pct": [100.0 * shared / self.ss_total]}))
        return pd.concat(parts, ignore_index=True)
