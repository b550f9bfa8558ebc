"""Names people read: display name, unit, direction and accuracy of every quantity.

One table for every result column (metrics and derived responses), factor key,
signal and curve quantity, so that figures, report headings and CLI tables all
say "Peak wheel-centre acceleration [m/s²]" where the data says
``wheel_acc_max_ms2``. Column names stay as they are; only what is shown changes.

``better`` is the direction used to mark the better of two suspensions
("lower", "higher", or None when neither is better, e.g. the sag).

``accuracy`` is how far apart two values must be before a comparison calls
one better: below it the difference is within the solver's error and shown
as "≈". Multibody numbers take the step-convergence figures of ``make bench``
(worst peak error against a 10x finer step: tire force 0.18 %, acceleration
0.12 %, displacement 0.07 mm), rounded up: 0.2 % for forces and accelerations,
0.1 mm for displacements. ``accuracy_rel`` says whether it is relative
(fraction of the reference value) or absolute (in the column's unit).

Pure Python, on the lowest floor: config, analysis and commands all use it.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

#: Step-convergence accuracies (see module doc), rounded up from ``make bench``.
FORCE_ACC_REL = 0.002
DISPLACEMENT_MM = 0.1


@dataclass(frozen=True)
class Quantity:
    """How one quantity is shown.

    Parameters
    ----------
    name : str
        Display name, capitalised, no unit.
    unit : str
        Display unit ("" for dimensionless).
    better : str or None
        "lower", "higher" or None.
    accuracy : float or None
        Smallest meaningful difference (see ``accuracy_rel``); None: unknown.
    accuracy_rel : bool
        True: ``accuracy`` is a fraction of the reference value.
    """

    name: str
    unit: str = ""
    better: str | None = None
    accuracy: float | None = None
    accuracy_rel: bool = False

    @property
    def label(self) -> str:
        """``"Name [unit]"`` (or just the name when dimensionless)."""
        return f"{self.name} [{self.unit}]" if self.unit else self.name


def _m(name, unit, better=None, rel=None, mm=None):
    if rel is not None:
        return Quantity(name, unit, better, rel, True)
    return Quantity(name, unit, better, mm, False)


_F, _D = FORCE_ACC_REL, DISPLACEMENT_MM

#: Result columns: metrics of suspension.signals.metrics and responses the driver derives.
RESULTS: dict[str, Quantity] = {
    "sag_mm": _m("Static sag, multibody", "mm", mm=_D),
    "sag_kin_mm": _m("Static sag, kinetostatic", "mm", mm=0.01),
    "wheel_height_max_mm": _m("Peak wheel-centre height", "mm", "lower", mm=_D),
    "wheel_rise_max_mm": _m("Peak wheel-centre rise above static", "mm", "lower", mm=_D),
    "wheel_height_above_r0_max_mm": _m("Peak wheel-centre height above R0", "mm", "lower", mm=_D),
    "wheel_height_p2p_mm": _m("Wheel-centre height, peak to peak", "mm", "lower", mm=_D),
    # The absolute peak is the larger of the two signed ones below (y up). Both are positive
    # magnitudes, so "lower" is better for all three; on a bump crest the downward one is the
    # larger. The paper's "acceleration ~7 % lower" does not say which of the three it is.
    "wheel_acc_max_ms2": _m("Peak wheel-centre acceleration", "m/s²", "lower", rel=_F),
    # The upward peak converges more slowly with the step than the others: against a 1e-4 s
    # obstacle step sampled at 10 kHz it is 0.44 % high on leyni_sharp and quarter_vehicle
    # (0.19 % on leyni), so 0.5 %, not the 0.2 % of the other accelerations.
    "wheel_acc_up_max_ms2": _m("Peak upward wheel-centre acceleration", "m/s²", "lower", rel=0.005),
    "wheel_acc_down_max_ms2": _m("Peak downward wheel-centre acceleration", "m/s²", "lower", rel=_F),
    "wheel_acc_rms_ms2": _m("RMS wheel-centre acceleration", "m/s²", "lower", rel=_F),
    "shock_travel_max_mm": _m("Peak shock travel", "mm", None, mm=_D),
    # A dual-rate spring (the reference): how deep and how long a run is on the second rate, in
    # shock compression past spring.rate_change_mm (the unit the rate change is given in; the
    # reference's shock is nearly proportional to the wheel, WT ~ 2.2 x). 0 when the run never
    # gets there; NaN for a single-rate spring (the metric does not apply). No better direction:
    # they say which part of the spring a run tests, not how good it is.
    "spring_rate2_travel_max_mm": _m("Shock travel into the spring's second rate", "mm", None, mm=_D),
    "spring_rate2_time_s": _m("Time on the spring's second rate", "s", None, mm=0.001),
    "tire_load_min_N": _m("Minimum tire load", "N", "higher", rel=_F),
    "tire_load_min_ratio": _m("Minimum tire load over static load", "", "higher", rel=_F),
    "tire_load_max_N": _m("Peak tire load", "N", "lower", rel=_F),
    "tire_load_dlc": _m("Dynamic load coefficient", "", "lower", rel=_F),
    # Lift-off is counted in output samples: one sample (1 ms) is its resolution.
    "liftoff_s": _m("Tire lift-off time", "s", "lower", mm=0.001),
    "liftoff_max_s": _m("Longest tire lift-off", "s", "lower", mm=0.001),
    "frame_acc_wk_rms_ms2": _m("Frame acceleration, Wk-weighted RMS", "m/s²", "lower", rel=_F),
    "frame_vdv_ms175": _m("Frame vibration dose value", "m/s^1.75", "lower", rel=_F),
    "frame_mtvv_ms2": _m("Frame MTVV", "m/s²", "lower", rel=_F),
    # Kinetostatics on a 2 mm grid: differences below 0.01 %-points are interpolation.
    "kin_max_error_pct": _m("Max wheel-load error vs reference", "%", "lower", mm=0.01),
    # The optimisation's pre-pass columns (study.optimize.prepass): the structural check's worst
    # link over the travel and the kinetostatic sag as a share of the wheel travel.
    "safety_factor_worst": Quantity("Worst link safety factor", "", "higher"),
    "sag_travel_pct": Quantity("Static sag, share of wheel travel", "%"),
    # Wheel-referenced numbers at the kinetostatic sag (exact kinetostatics: no accuracy floor
    # beyond round-off, and no better direction: they are design choices, not merits).
    "lever_ratio_sag": Quantity("Lever ratio at sag"),
    "wheel_rate_sag_N_per_mm": Quantity("Wheel rate at sag", "N/mm"),
    "damping_wheel_bump_Ns_per_m": Quantity("Damping at the wheel, bump", "N s/m"),
    "damping_wheel_rebound_Ns_per_m": Quantity("Damping at the wheel, rebound", "N s/m"),
    "damping_ratio_bump": Quantity("Damping ratio, bump"),
    "damping_ratio_rebound": Quantity("Damping ratio, rebound"),
    "sprung_mass_kg": Quantity("Sprung corner mass", "kg"),
    "unsprung_mass_eff_kg": Quantity("Effective unsprung mass", "kg", "lower"),
    "body_freq_hz": Quantity("Body natural frequency", "Hz"),
    "wheel_hop_freq_hz": Quantity("Wheel-hop natural frequency", "Hz"),
    "damper_match_k": Quantity("Damper match factor"),
    # Chain drive (kinetostatics.chain_drive), exact kinetostatics: anti-squat near 100 % is what
    # a designer aims at (neither squat nor rise under power), so the directions are None except
    # for the chain growth, which a chain's slack has to take up.
    "anti_squat_sag_pct": Quantity("Anti-squat at sag", "%"),
    "anti_squat_min_pct": Quantity("Anti-squat, smallest over the travel", "%"),
    "anti_squat_max_pct": Quantity("Anti-squat, largest over the travel", "%"),
    "chain_growth_max_mm": Quantity("Chain growth, largest over the travel", "mm", "lower"),
    "progression_pct": Quantity("Leverage progression", "%"),
}

#: Time signals of a multibody run.
SIGNALS: dict[str, Quantity] = {
    "t_s": Quantity("Time", "s"),
    "wheel_y_mm": Quantity("Wheel-centre height above the flat road", "mm"),
    "wheel_ay_ms2": Quantity("Wheel-centre vertical acceleration", "m/s²"),
    "tire_fz_N": Quantity("Tire normal load", "N"),
    "tire_fx_N": Quantity("Tire longitudinal force", "N"),
    "shock_length_mm": Quantity("Shock length", "mm"),
    "frame_ay_ms2": Quantity("Frame vertical acceleration", "m/s²"),
}

#: Kinetostatic curve quantities (curves.parquet, `suspension curves`).
CURVES: dict[str, Quantity] = {
    "wt_mm": Quantity("Wheel travel WT", "mm"),
    "wo_mm": Quantity("Axle height WO", "mm"),
    "wheel_load_N": Quantity("Wheel load WL", "N"),
    "lever_ratio": Quantity("Lever ratio dWO/dl", ""),
    "wheel_rate_N_per_mm": Quantity("Wheel rate", "N/mm"),
    "spring_force_N": Quantity("Shock force", "N"),
    "shock_length_mm": Quantity("Shock length", "mm"),
    "transmission_deg": Quantity("Transmission angle", "deg"),
    "contact_x_mm": Quantity("Rear contact P, x", "mm"),
    "contact_y_mm": Quantity("Rear contact P, y", "mm"),
    "squat_point_x_mm": Quantity("Squat point I, x", "mm"),
    "squat_point_y_mm": Quantity("Squat point I, y", "mm"),
    "anti_squat_pct": Quantity("Anti-squat", "%"),
    "chain_growth_mm": Quantity("Chain growth from full extension", "mm"),
}

#: Template keys (the part of a factor after its owner), by key path.
KEYS: dict[str, str] = {
    "speed_kmh": "Bench speed",
    "spring.rate_N_per_mm": "Spring rate",
    "spring.rate1_N_per_mm": "First spring rate",
    "spring.rate2_N_per_mm": "Second spring rate",
    "spring.preload_mm": "Spring preload",
    "spring.gas_force_N": "Gas force",
    "geometry.CH_mm": "CH (swing-arm link)",
    "geometry.DH_mm": "DH (eccentric to rod)",
    "geometry.DE_mm": "DE (rod)",
    "geometry.EF_mm": "EF (rocker)",
    "geometry.FG_mm": "FG (eccentricity)",
    "geometry.omega_deg": "Eccentric angle ω",
    "chain.front_teeth": "Front sprocket teeth",
    "chain.rear_teeth": "Rear sprocket teeth",
    "chain.pitch_mm": "Chain pitch",
    "chain.sprocket_x_mm": "Countershaft sprocket x",
    "chain.sprocket_y_mm": "Countershaft sprocket y",
    "vehicle.cg_height_mm": "Centre of gravity height",
    "road.height_mm": "Bump height",
    "road.class": "ISO 8608 road class",
    "step_s": "Solver step",
}

#: Other things figures show (axis names that are not columns).
OTHER: dict[str, Quantity] = {
    "sobol_index": Quantity("Sobol index", ""),
    "morris_effect": Quantity("Elementary effect", ""),
    "count": Quantity("Runs", ""),
    "factor": Quantity("Factor", ""),
    "x_mm": Quantity("x", "mm"),
    "y_mm": Quantity("y", "mm"),
    # Mechanism drawings (figures.mechanism, figures.animation): frame coordinates.
    "pivot_x_mm": Quantity("x forward from the swing-arm pivot", "mm"),
    "pivot_y_mm": Quantity("y up from the swing-arm pivot", "mm"),
    "road_y_mm": Quantity("Height above the flat road", "mm"),
    # Random-road comfort (analysis.report_comfort, analysis.spectra_plots).
    "f_hz": Quantity("Frequency", "Hz"),
    "acc_psd": Quantity("Acceleration PSD", "(m/s²)²/Hz"),
    "wk_gain": Quantity("ISO 2631-1 Wk gain (dashed)", ""),
    "delta_paired_pct": Quantity("Δ % vs the reference, paired (95 % CI)", "%"),
    # An optimisation's history (analysis.report_optimisation).
    "trial": Quantity("Trial", ""),
    "hypervolume_pct_of_final": Quantity("Hypervolume", "% of final"),
    # Tolerance studies (analysis.uncertainty_plots).
    "ecdf_share": Quantity("Share of the draws at or below", ""),
    "first_order_index": Quantity("Share of the variance the tolerance explains alone (first-order index)", ""),
    # Fig. 10/11's difference traces (figures.dynamics): a run minus the reference run (short: a low panel).
    "delta_wheel_y_mm": Quantity("Δ height", "mm"),
    "delta_wheel_ay_ms2": Quantity("Δ acceleration", "m/s²"),
}

# Unit suffixes of column and key names, longest first so "N_per_mm" wins over "mm".
_UNITS = [("N_per_mm", "N/mm"), ("Ns_per_m", "N s/m"), ("N_per_m", "N/m"), ("hz", "Hz"), ("ms175", "m/s^1.75"), ("ms2", "m/s²"),
          ("kmh", "km/h"), ("kg_m2", "kg·m²"), ("deg", "deg"), ("pct", "%"), ("mm", "mm"),
          ("Nm", "N·m"), ("kg", "kg"), ("Hz", "Hz"), ("N", "N"), ("m", "m"), ("s", "s")]


def split_unit(key: str) -> tuple[str, str]:
    """``("rate", "N/mm")`` from ``"rate_N_per_mm"``; ``(key, "")`` without a unit suffix."""
    for suffix, unit in _UNITS:
        if key.endswith("_" + suffix):
            return key[: -len(suffix) - 1], unit
    return key, ""


def _generic(key: str) -> Quantity:
    """A readable fallback for a key not in the table: words and the unit of its suffix."""
    stem, unit = split_unit(key)
    words = re.sub(r"[._]+", " ", stem).strip()
    return Quantity(words[:1].upper() + words[1:], unit)


def factor(column: str) -> Quantity:
    """Display of a factor column ``<owner>.<key path>`` (or ``suspension``)."""
    if column == "suspension":
        return Quantity("Suspension")
    owner, _, key = column.partition(".")
    base = KEYS.get(key)
    unit = split_unit(key.rsplit(".", 1)[-1])[1]
    name = base if base is not None else _generic(key).name
    if owner == "scenario":
        return Quantity(name, unit)
    if owner == "solver":
        return Quantity(f"{name} (solver)", unit)
    return Quantity(f"{name}, {owner}", unit)


def quantity(column: str) -> Quantity:
    """The :class:`Quantity` of any column, signal, curve quantity or factor."""
    for table in (RESULTS, SIGNALS, CURVES, OTHER):
        if column in table:
            return table[column]
    if "." in column or column == "suspension":
        return factor(column)
    return _generic(column)


def label(column: str) -> str:
    """Axis label / heading: ``"Peak wheel-centre acceleration [m/s²]"``."""
    return quantity(column).label


def name(column: str) -> str:
    """Display name without the unit."""
    return quantity(column).name


def unit(column: str) -> str:
    """Display unit ("" when dimensionless)."""
    return quantity(column).unit


def better(column: str) -> str | None:
    """"lower", "higher" or None (neither is better)."""
    return quantity(column).better


def sense(column: str) -> str | None:
    """``"min"`` or ``"max"``: the direction an optimum or a Pareto front takes (None: neither)."""
    return {"lower": "min", "higher": "max"}.get(better(column) or "")


def accuracy(column: str, reference_value: float | None = None) -> float | None:
    """Smallest meaningful absolute difference of ``column`` near ``reference_value``.

    Returns None when the accuracy is unknown (no "≈" is claimed then).
    """
    q = quantity(column)
    if q.accuracy is None:
        return None
    if q.accuracy_rel:
        return None if reference_value is None else q.accuracy * abs(reference_value)
    return q.accuracy


# ------------------------------------------------------------------ colours

#: One colour per suspension in every figure: the reference blue, the eccentric orange.
SUSPENSION_COLOURS = {"reference": "#1f77b4", "eccentric": "#ff7f0e"}
_PALETTE = ("#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")


def colour(suspension: object) -> str:
    """The fixed colour of a suspension name (a stable pick from a palette for other names)."""
    key = str(suspension)
    if key in SUSPENSION_COLOURS:
        return SUSPENSION_COLOURS[key]
    # A name's own checksum (not hash(), which is salted per process) keeps it stable.
    return _PALETTE[sum(key.encode()) % len(_PALETTE)]
