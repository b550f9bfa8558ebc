"""Acceleration spectra of replicated random-road runs: averaged per suspension, drawn with Wk.

``spectra.parquet`` (``run_id, f_hz, signal, psd``, see :mod:`suspension.signals.spectra`)
holds one PSD per run and signal. Replicates of one design point drive
different roads of the same class, so their PSDs are averaged (the mean of N
Welch estimates, each already an average over segments). The figure puts both
suspensions on one panel per signal and speed, on log axes, with the
ISO 2631-1 Wk gain on a second axis and the body and wheel-hop peaks marked.
"""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suspension.core import names
from suspension.signals.metrics import wk_response
from suspension.signals.spectra import BODY_BAND_HZ, WHEEL_HOP_BAND_HZ, peak_hz
from suspension.analysis.table import OK, AnalysisError, require
from suspension.core.out_files import write_figure

#: The stored spectra drawn, in panel-row order (display names from suspension.core.names).
SIGNALS = ("frame_ay_ms2", "wheel_ay_ms2")
#: Which peak each signal's panel marks, and the band it is searched in [Hz].
PEAKS = {"frame_ay_ms2": ("body", BODY_BAND_HZ), "wheel_ay_ms2": ("wheel hop", WHEEL_HOP_BAND_HZ)}


def mean_spectra(spectra: pd.DataFrame, runs: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Replicate-mean PSD per ``keys`` (e.g. suspension, class, speed), signal and frequency.

    Only runs with status ok enter; ``n_runs`` says how many were averaged.
    """
    require(spectra, ["run_id", "f_hz", "signal", "psd"])
    require(runs, ["run_id", "status", *keys])
    ok = runs[runs["status"].astype(str) == OK].drop_duplicates("run_id")[["run_id", *keys]]
    merged = spectra.merge(ok, on="run_id", how="inner")
    if merged.empty:
        raise AnalysisError("no stored spectra for runs that finished ok")
    out = merged.groupby([*keys, "signal", "f_hz"], sort=True).agg(
        psd=("psd", "mean"), n_runs=("run_id", "nunique")).reset_index()
    return out


def spectra_plot(mean: pd.DataFrame, path, *, column: str, title: str, by: str = "suspension") -> str:
    """One row per signal, one column per value of ``column``; a line per ``by`` value.

    Parameters
    ----------
    mean : DataFrame
        From :func:`mean_spectra`, restricted to one value of every other key.
    column : str
        Key whose values are the panel columns (e.g. ``scenario.speed_kmh``).
    title : str
        Figure title.
    """
    signals = [s for s in SIGNALS if s in set(mean["signal"])]
    cols = sorted(mean[column].unique())
    if not signals or not cols:
        raise AnalysisError("no frame or wheel acceleration spectra to draw")
    fig = Figure(figsize=(4.3 * len(cols), 4.0 * len(signals) + 0.7))
    f_wk = np.geomspace(0.3, 50.0, 200)
    wk_gain = np.abs(wk_response(f_wk))
    for r, sig in enumerate(signals):
        name = names.name(sig)
        peak_name, band = PEAKS[sig]
        for c, value in enumerate(cols):
            ax = fig.add_subplot(len(signals), len(cols), r * len(cols) + c + 1)
            sub = mean[(mean["signal"] == sig) & (mean[column] == value) & (mean["f_hz"] > 0)]
            for key, g in sub.groupby(by, sort=True):
                colour = names.colour(key)
                f0 = peak_hz(g["f_hz"], g["psd"], band)
                # The peak's frequency in the legend, not beside its marker: two suspensions' peaks
                # lie a few pixels apart, and a label there covers the other's marker and the data.
                peak = f", {peak_name} ▼ {f0:.2f} Hz" if np.isfinite(f0) else ""
                ax.loglog(g["f_hz"], g["psd"], color=colour, lw=1.2,
                          label=f"{key} (n = {g['n_runs'].max()}){peak}")
                if np.isfinite(f0):
                    ax.plot([f0], [float(np.interp(f0, g["f_hz"], g["psd"]))], "v", color=colour, ms=7)
            wk_ax = ax.twinx()
            wk_ax.semilogx(f_wk, wk_gain, color="0.55", ls="--", lw=0.9)
            wk_ax.set_ylim(0.0, 1.25)
            wk_ax.tick_params(labelsize=7, colors="0.45")
            if c == len(cols) - 1:
                wk_ax.set_ylabel(names.label("wk_gain"), fontsize=8, color="0.45")
            ax.set_xlim(0.3, 50.0)
            ax.grid(True, alpha=0.25)
            shown = f"{value:g}" if isinstance(value, (int, float, np.number)) else value
            ax.set_title(f"{name}\n{names.label(column)} = {shown}", fontsize=9)
            ax.set_xlabel(names.label("f_hz"), fontsize=8)
            if c == 0:
                ax.set_ylabel(names.label("acc_psd"), fontsize=8)
            ax.tick_params(labelsize=7)
            # Below the panel, outside the data: every corner of a spectrum holds a line or the Wk gain.
            ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), borderaxespad=0.0)
    fig.suptitle(title, fontsize=10.5)
    fig.tight_layout()
    write_figure(fig, path, 90)
    return str(path)

