"""What ``simulate`` returns: a :class:`Run` of one suspension, :class:`Runs` of several.

Their tables, lines and figures are what ``suspension simulate`` and
``suspension rerun`` print and write.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator, Mapping

from suspension.config.runspec import RunSpec

if TYPE_CHECKING:  # pandas only when a table is asked for
    import pandas as pd


@dataclass
class Run:
    """One suspension's multibody run.

    Attributes
    ----------
    name : str
        The suspension's name (a template name, or a path's file stem).
    spec : RunSpec
        Everything the run used, by value (``config.runspec.resolve``).
    result : dict
        What ``multibody.simulate.simulate`` returned: ``metrics``,
        ``static``, ``signals`` (arrays), or ``sweep`` for a static sweep.
    """

    name: str
    spec: RunSpec
    result: dict

    @property
    def metrics(self) -> "pd.Series":
        """The run's metrics (units in their names), a pandas Series named for the suspension.

        Also the wheel-referenced columns at sag (rate, damping, modes, unsprung
        mass) and the chain drive's (anti-squat, chain growth, progression), as in
        a study's ``runs.parquet``. A static sweep has no dynamic
        metrics: its table is :attr:`sweep`.

        >>> import suspension as s
        >>> round(float(s.simulate("eccentric").metrics["wheel_acc_max_ms2"]), 1) > 0
        True
        """
        import pandas as pd

        from suspension.kinetostatics.chain_drive import COLUMNS as DRIVE_COLUMNS
        from suspension.study.store.wheel_columns import COLUMNS, of_spec

        values = {k: (math.nan if v is None else float(v)) for k, v in (self.result.get("metrics") or {}).items()}
        if "wheel" not in self.result:  # a kinetostatic solve: once per run, when first asked
            self.result["wheel"] = of_spec(dict(self.spec))
        values.update({c: float(self.result["wheel"].get(c, math.nan)) for c in (*COLUMNS, *DRIVE_COLUMNS)})
        return pd.Series(values, name=self.name, dtype=float)

    @property
    def static(self) -> dict[str, float]:
        """The static equilibrium before the dynamic run (sag, preloads), as ``{name: value}``."""
        return {k: float(v) for k, v in (self.result.get("static") or {}).items()
                if isinstance(v, (int, float)) and not isinstance(v, bool)}

    @property
    def timeseries(self) -> "pd.DataFrame":
        """Signals in long form: columns ``t_s, signal, value`` (empty for a static sweep).

        >>> import suspension as s
        >>> ts = s.simulate("eccentric").timeseries
        >>> list(ts.columns)
        ['t_s', 'signal', 'value']
        """
        import numpy as np
        import pandas as pd

        sig = self.result.get("signals") or {}
        if not sig:
            return pd.DataFrame({"t_s": [], "signal": [], "value": []})
        t = np.asarray(sig["t_s"], dtype=float)
        parts = [pd.DataFrame({"t_s": t, "signal": name, "value": np.asarray(v, dtype=float)})
                 for name, v in sig.items() if name != "t_s"]
        return pd.concat(parts, ignore_index=True)

    @property
    def sweep(self) -> "pd.DataFrame":
        """A static sweep's equilibria against the kinetostatic wheel load at the same WT.

        Columns: those of the sweep (``wt_mm``, ``wheel_load_N``, ...) plus
        ``kinetostatic_load_N`` and ``load_error_pct``; empty for a dynamic run.
        """
        import pandas as pd

        from suspension import kinetostatics

        rows = []
        for row in self.result.get("sweep") or ():
            ks = float(kinetostatics.solve(self.spec["params"], [row["wt_mm"]])["wheel_load_N"][0])
            rows.append({"suspension": self.name, **row, "kinetostatic_load_N": ks,
                         "load_error_pct": 100.0 * (ks - row["wheel_load_N"]) / row["wheel_load_N"]})
        return pd.DataFrame(rows)

    @property
    def table(self) -> "pd.DataFrame":
        """What ``suspension simulate`` prints: one metrics row, or the sweep table."""
        import pandas as pd

        if self.spec["scenario"]["kind"] == "static_sweep":
            return self.sweep
        return pd.DataFrame([{"suspension": self.name, **self.metrics.to_dict()}])

    def plot_signals(self, path: str | Path, title: str | None = None) -> str:
        """Draw every signal against time, one panel each, into a PNG (what ``suspension rerun --plot`` writes).

        Parameters
        ----------
        path : str or Path
            The image file (not a symlink, a device or a file of a study's store).
        title : str, optional
            Default: the suspension, the scenario and its speed, and a rerun's stored run_id.

        Returns
        -------
        str
            The path written.

        >>> import suspension as s
        >>> s.simulate("eccentric").plot_signals("signals.png").endswith("signals.png")
        True
        """
        from matplotlib.figure import Figure

        from suspension.core import names
        from suspension.core.errors import UsageError
        from suspension.core.out_files import write_figure

        signals = self.result.get("signals") or {}
        keys = [k for k in signals if k != "t_s"]
        if not keys:
            raise UsageError(f"{self.name}: the run has no signals to draw (a static sweep?)")
        if title is None:
            spec: Mapping[str, Any] = self.spec
            title = (f"{spec.get('suspension', 'run')}, {spec.get('scenario_name', 'scenario')} at "
                     f"{spec['scenario'].get('speed_kmh', float('nan')):g} km/h")
            if "stored" in self.result:
                title += f" (run {self.result['stored']['run_id'][:8]})"
        fig = Figure(figsize=(8, 1.9 * len(keys) + 0.4))
        axes = fig.subplots(len(keys), 1, sharex=True, squeeze=False)
        for ax, key in zip(axes[:, 0], keys):
            ax.plot(signals["t_s"], signals[key], lw=0.8)
            ax.set_ylabel(names.label(key), fontsize=7)
            ax.grid(alpha=0.3)
        axes[-1, 0].set_xlabel(names.label("t_s"))
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        return write_figure(fig, path, 120)


class Runs:
    """Several suspensions run in one scenario; indexable by name or position.

    >>> import suspension as s
    >>> runs = s.simulate("reference", "eccentric")
    >>> list(runs.metrics.suspension), runs["eccentric"].name
    (['reference', 'eccentric'], 'eccentric')
    """

    def __init__(self, runs: list[Run]):
        self._runs = list(runs)

    def __len__(self) -> int:
        return len(self._runs)

    def __iter__(self) -> Iterator[Run]:
        return iter(self._runs)

    def __getitem__(self, key: int | str) -> Run:
        if isinstance(key, int):
            return self._runs[key]
        for run in self._runs:
            if run.name == key:
                return run
        raise KeyError(f"no suspension '{key}' in these runs ({', '.join(self.names)})")

    @property
    def names(self) -> list[str]:
        """The suspensions' names, in the order given."""
        return [r.name for r in self._runs]

    @property
    def metrics(self) -> "pd.DataFrame":
        """One row per suspension: a ``suspension`` column, then the metrics."""
        import pandas as pd

        return pd.concat([r.table for r in self._runs], ignore_index=True)

    @property
    def timeseries(self) -> "pd.DataFrame":
        """Every run's signals: ``suspension, t_s, signal, value``."""
        import pandas as pd

        return pd.concat([r.timeseries.assign(suspension=r.name)[["suspension", "t_s", "signal", "value"]]
                          for r in self._runs], ignore_index=True)

    @property
    def static_sweep(self) -> bool:
        """Whether the scenario is a static sweep (equilibria over the travel: no motion, no signals)."""
        return bool(self._runs) and self._runs[0].spec["scenario"]["kind"] == "static_sweep"

    def lines(self) -> list[str]:
        """What ``suspension simulate`` prints, each item one ``print``.

        One suspension: a metric per line, named for people (NaN, a metric that
        does not apply to the scenario, left out). Several: the metrics side by
        side with Δ % against ``reference`` (else the first), as ``suspension
        compare`` prints them. A static sweep: its table.

        >>> import suspension as s
        >>> s.Runs([s.simulate("eccentric")]).lines()[0].split()[:3]
        ['Static', 'sag,', 'multibody']
        """
        import pandas as pd

        table = self.metrics
        if self.static_sweep:
            with pd.option_context("display.max_columns", None, "display.width", 250,
                                   "display.float_format", "{:.4g}".format):
                return [table.to_string(index=False)]
        if len(self) > 1:
            from suspension.analysis.side_by_side import compare
            from suspension.api.comparison import comparison_lines

            return comparison_lines(compare(table.assign(point=0, run_id=table["suspension"], status="ok")))
        from suspension.core import names

        return [f"{names.label(col):<45} {value:.4g}" for col in table.columns[1:]
                if (value := table[col].iloc[0]) == value]  # NaN: the metric does not apply to this scenario

    def write(self, folder: str | Path) -> list[Path]:
        """Write ``folder/metrics.csv`` and (unless a static sweep) ``folder/timeseries.parquet``; the paths written.

        >>> import suspension as s
        >>> [p.name for p in s.Runs([s.simulate("eccentric")]).write("out")]
        ['metrics.csv', 'timeseries.parquet']
        """
        from suspension.core.out_files import write_file

        out = Path(folder).expanduser()
        written = [write_file(out / "metrics.csv", self.metrics.to_csv(index=False, float_format="%.10g").encode())]
        if not self.static_sweep:
            written.append(write_file(out / "timeseries.parquet", self.timeseries.to_parquet(index=False)))
        return written

    def figures(self, folder: str | Path) -> list[str]:
        """Write the paper's Fig. 10 and Fig. 11 (wheel-centre height and acceleration) into ``folder``; their paths.

        A static sweep has no motion to draw: nothing is written.
        """
        if self.static_sweep:
            return []
        from suspension.figures.dynamics import dynamics_figures

        return dynamics_figures({r.name: r.result for r in self._runs}, {r.name: r.spec for r in self._runs},
                                Path(folder).expanduser())

    def __repr__(self) -> str:
        return f"Runs({', '.join(self.names)})"
