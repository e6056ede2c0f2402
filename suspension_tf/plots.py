"""Matplotlib figures of the linear quarter car: Bode plots and response PSDs.

Every function returns the :class:`matplotlib.figure.Figure` and labels its axes in SI units.
"""

from __future__ import annotations

import math

import numpy as np

from .quarter_car import RESPONSE_UNITS, RESPONSES
from .spectra import response_psd

__all__ = [
    "bode_plot",
    "design_chart_plot",
    "friction_share_plot",
    "monte_carlo_plot",
    "psd_plot",
    "stiffness_plot",
    "time_history_plot",
]

_TITLES = {
    "body_acceleration": "Body acceleration",
    "suspension_deflection": "Suspension deflection",
    "suspension_velocity": "Suspension velocity",
    "tire_deflection": "Tire deflection",
    "relative_dynamic_load": "Relative dynamic tire load",
    "unsprung_displacement": "Unsprung displacement",
    "sprung_displacement": "Sprung displacement",
}


def _figure(**kwargs):
    from matplotlib.figure import Figure

    return Figure(**kwargs)


def _squared(unit: str) -> str:
    """'m' -> 'm²', 'm/s' -> '(m/s)²', '1' -> '1'."""
    if unit == "1":
        return "1"
    return f"{unit}²" if "/" not in unit else f"({unit})²"


def default_frequencies(car, points: int = 600):
    """Log-spaced grid (Hz) from a decade below the body mode to a decade above the wheel mode."""
    a, _, _ = car.velocity_matrices()
    wn = np.abs(np.linalg.eigvals(a)) / (2 * math.pi)
    return np.logspace(math.log10(wn.min() / 10), math.log10(wn.max() * 10), points)


def bode_plot(car, outputs=None, frequencies=None):
    """Bode magnitude and phase of Eq. 25–26 (road displacement input).

    Parameters
    ----------
    car : QuarterCar
    outputs : sequence of str, optional
        Output names; defaults to the five responses.
    frequencies : array_like, optional
        Frequencies, Hz.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from suspension_tf import QuarterCar
    >>> fig = bode_plot(QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0))
    >>> len(fig.axes)
    10
    """
    outputs = list(RESPONSES if outputs is None else outputs)
    f = default_frequencies(car) if frequencies is None else np.asarray(frequencies, float)
    tfs = car.transfer_functions()
    fig = _figure(figsize=(3.2 * len(outputs), 5.5), layout="constrained")
    axes = fig.subplots(2, len(outputs), sharex=True, squeeze=False)
    for j, name in enumerate(outputs):
        h = np.array([complex(tfs[name](2j * math.pi * fi)) for fi in f])
        mag, ax_m, ax_p = np.abs(h), axes[0, j], axes[1, j]
        ax_m.loglog(f, mag)
        ax_m.set_title(_TITLES[name], fontsize=9)
        ax_m.set_ylabel(f"|H| ({RESPONSE_UNITS[name].replace('^2', '²')} per m)")
        ax_p.semilogx(f, np.degrees(np.unwrap(np.angle(h))))
        ax_p.set_ylabel("Phase (deg)")
        ax_p.set_xlabel("Frequency f (Hz)")
        for ax in (ax_m, ax_p):
            ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Road displacement to response, Eq. 25–26")
    return fig


def psd_plot(car, road, frequencies=None, outputs=None):
    """Response PSDs (Eq. 30) beside the road PSD, one-sided per Hz.

    Parameters
    ----------
    car : QuarterCar
    road : ISO8608Road
    frequencies : array_like, optional
        Frequencies > 0, Hz.
    outputs : sequence of str, optional
        Responses to show; defaults to all five.

    Returns
    -------
    matplotlib.figure.Figure
    """
    outputs = list(RESPONSES if outputs is None else outputs)
    f = default_frequencies(car) if frequencies is None else np.asarray(frequencies, float)
    spec = response_psd(car, road, f)
    ncols = 3
    nrows = math.ceil((len(outputs) + 1) / ncols)
    fig = _figure(figsize=(4.0 * ncols, 3.2 * nrows), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    axes[0].loglog(f, spec.road, color="0.3")
    axes[0].set_title("Road displacement", fontsize=9)
    axes[0].set_ylabel("PSD (m²/Hz)")
    for ax, name in zip(axes[1:], outputs):
        ax.loglog(f, spec[name])
        ax.set_title(_TITLES[name], fontsize=9)
        ax.set_ylabel(f"PSD ({_squared(RESPONSE_UNITS[name])}/Hz)")
    for ax in axes[len(outputs) + 1 :]:
        ax.set_visible(False)
    for ax in axes[: len(outputs) + 1]:
        ax.set_xlabel("Frequency f (Hz)")
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"One-sided PSDs per Hz — {road.describe()}", fontsize=9)
    return fig


def time_history_plot(history):
    """Time histories of one run in the layout of the paper's Figs. 16–20.

    Parameters
    ----------
    history : TimeHistory
        From :func:`suspension_tf.simulation.time_history`.

    Returns
    -------
    matplotlib.figure.Figure
        Six panels: road displacement and velocity (Fig. 16), sprung and unsprung
        displacement (Fig. 17), tire and suspension deflection (Fig. 18), body acceleration
        (Fig. 19) and relative dynamic tire load (Fig. 20).
    """
    t = history.time
    fig = _figure(figsize=(11.0, 8.0), layout="constrained")
    axes = fig.subplots(3, 2, sharex=True).ravel()
    panels = [
        ("Road (Fig. 16a)", [("road displacement", history.road_displacement * 1e3)], "mm"),
        ("Road velocity (Fig. 16b)", [("road velocity", history.road_velocity)], "m/s"),
        (
            "Masses (Fig. 17)",
            [
                ("sprung zs", history.sprung_displacement * 1e3),
                ("unsprung zu", history.unsprung_displacement * 1e3),
            ],
            "mm",
        ),
        (
            "Deflections (Fig. 18)",
            [
                ("tire z1", history.tire_deflection * 1e3),
                ("suspension z2", history.suspension_deflection * 1e3),
            ],
            "mm",
        ),
        ("Body acceleration (Fig. 19)", [("body", history.body_acceleration)], "m/s²"),
        (
            "Relative dynamic tire load (Fig. 20)",
            [("kt z1 / ((m1+m2) g)", history.relative_dynamic_load)],
            "1",
        ),
    ]
    for ax, (title, lines, unit) in zip(axes, panels):
        for label, y in lines:
            ax.plot(t, y, lw=0.7, label=label)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel(f"({unit})")
        ax.grid(True, alpha=0.3)
        if len(lines) > 1:
            ax.legend(fontsize=8, loc="upper right")
    for ax in axes[-2:]:
        ax.set_xlabel("Time t (s)")
    return fig


def monte_carlo_plot(result, z: float = 1.96):
    """Bar chart: Monte Carlo RMS (with ±z standard errors) beside the linearization.

    Each response is normalised by its Monte Carlo RMS, so the five share one axis.

    Parameters
    ----------
    result : MonteCarloResult
    z : float, optional
        Error-bar half-width in standard errors (1.96: 95 %).

    Returns
    -------
    matplotlib.figure.Figure
    """
    names = list(RESPONSES)
    x = np.arange(len(names))
    mc = np.array([result.rms[n] for n in names])
    se = np.array([result.rms_stderr[n] for n in names])
    fig = _figure(figsize=(8.0, 4.0), layout="constrained")
    ax = fig.subplots()
    ratios = [1.0]
    ax.bar(x - 0.2, np.ones_like(mc), 0.4, yerr=z * se / mc, capsize=4, label="Monte Carlo")
    if result.prediction is not None:
        pred = np.array([result.prediction[n] for n in names]) / mc
        ratios += list(pred)
        ax.bar(x + 0.2, pred, 0.4, label="linearization")
        for xi, r in zip(x, pred):
            ax.annotate(f"{100 * (r - 1):+.1f} %", (xi + 0.2, r), ha="center", va="bottom",
                        fontsize=8)  # fmt: skip
    ax.set_xticks(x, [_TITLES[n] for n in names], rotation=20, ha="right", fontsize=8)
    ax.set_ylabel("RMS / Monte Carlo RMS (-)")
    ax.axhline(1.0, color="0.3", lw=0.8)
    # a ratio chart: zoom on the differences (the axis does not start at 0)
    spread = max(0.05, max(abs(r - 1.0) for r in ratios) + 3 * float(np.max(z * se / mc)))
    ax.set_ylim(1.0 - 1.6 * spread, 1.0 + 1.4 * spread)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(
        f"{result.runs} runs x {result.duration:g} s, dt = {result.dt:g} s; "
        f"error bars +/-{z:g} SE; {result.prediction_note}",
        fontsize=8,
    )
    return fig


# --- the paper's studies (suspension_tf.studies) -------------------------------------------------
_QUANTITY = {
    "body_acceleration": ("Body acceleration RMS", "m/s²"),
    "weighted_body_acceleration": ("Wk-weighted body acceleration RMS", "m/s²"),
    "suspension_deflection": ("Suspension deflection RMS", "mm"),
    "suspension_velocity": ("Suspension velocity RMS", "m/s"),
    "tire_deflection": ("Tire deflection RMS", "mm"),
    "relative_dynamic_load": ("Relative dynamic tire load RMS", "-"),
}
_SCALE = {"suspension_deflection": 1e3, "tire_deflection": 1e3}
_SYMBOL = {"damping_ratio": "ξe", "frequency_ratio": "γ", "mass_ratio": "μ"}
_AXIS_LABEL = {
    "damping_ratio": "Damping ratio ξe (-)",
    "frequency_ratio": "Frequency ratio γ (-)",
    "mass_ratio": "Mass ratio μ (-)",
}


def _road_classes(ax, lo, hi):
    """Shade and name the ISO 8608 classes across a roughness axis (m³)."""
    from .road import ROAD_CLASSES

    for i, (name, gd) in enumerate(ROAD_CLASSES.items()):
        a, b = gd / 2, gd * 2
        if b < lo or a > hi:
            continue
        if i % 2 == 0:
            ax.axvspan(max(a, lo), min(b, hi), color="0.93", zorder=0)
        ax.text(math.sqrt(max(a, lo) * min(b, hi)), 1.0, name, transform=ax.get_xaxis_transform(),
                ha="center", va="bottom", fontsize=8, color="0.35")  # fmt: skip


def friction_share_plot(study):
    """Share of Coulomb friction in the equivalent damping against roughness (Fig. 8).

    Parameters
    ----------
    study : FrictionShare
        From :func:`suspension_tf.studies.friction_share`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _figure(figsize=(7.5, 4.0), layout="constrained")
    ax = fig.subplots()
    for value, share in zip(study.values, study.share):
        label = f"Ff = {value:g} N" if study.parameter == "friction_force" else f"m2 = {value:g} kg"
        ax.semilogx(study.roughness, share, label=label)
    _road_classes(ax, study.roughness.min(), study.roughness.max())
    ax.set_xlabel("Road roughness Gd(n0) at n0 = 0.1 cycles/m (m³)")
    ax.set_ylabel("Friction share of damping λ3/λ (-)")
    ax.set_ylim(0.0, 1.0)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    loop = "fixed point" if study.batch is not None else "paper's shortcut, ξe = 0.3, γ = 0.2"
    ax.set_title(f"Share of Coulomb friction in the equivalent damping ({loop}) [Fig. 8]",
                 fontsize=9, pad=14)  # fmt: skip
    return fig


def stiffness_plot(study):
    """Equivalent stiffness against roughness for several loads (Fig. 9).

    Dashed lines: the small-deflection stiffness k1 of each load.

    Parameters
    ----------
    study : StiffnessStudy
        From :func:`suspension_tf.studies.stiffness_study`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _figure(figsize=(7.5, 4.0), layout="constrained")
    ax = fig.subplots()
    for m2, k, k1 in zip(study.sprung_mass, study.stiffness, study.linear_stiffness):
        (line,) = ax.semilogx(study.roughness, k / 1e3, label=f"m2 = {m2:g} kg")
        ax.axhline(k1 / 1e3, color=line.get_color(), ls="--", lw=0.8)
    _road_classes(ax, study.roughness.min(), study.roughness.max())
    ax.set_xlabel("Road roughness Gd(n0) at n0 = 0.1 cycles/m (m³)")
    ax.set_ylabel("Equivalent stiffness k (kN/m)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_title("Equivalent stiffness against road roughness; dashed: k1 [Fig. 9]", fontsize=9,
                 pad=14)  # fmt: skip
    return fig


def design_chart_plot(chart, response="relative_dynamic_load", against="damping_ratio"):
    """A response against ξe or γ, two panels as in the paper's Figs. 10–15.

    (a) one curve per Table 1 value of the other ratio at μ = 10; (b) one curve per mass ratio
    μ with the other ratio at 0.2.

    Parameters
    ----------
    chart : DesignChart
        From :func:`suspension_tf.studies.design_chart`.
    response : str, optional
        A key of ``chart.rms``.
    against : {"damping_ratio", "frequency_ratio"}, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .studies import TABLE_1

    if against not in ("damping_ratio", "frequency_ratio"):
        raise ValueError(f"against must be 'damping_ratio' or 'frequency_ratio', got {against!r}")
    other = "frequency_ratio" if against == "damping_ratio" else "damping_ratio"
    name, unit = _QUANTITY[response]
    scale = _SCALE.get(response, 1.0)
    fig = _figure(figsize=(10.0, 3.8), layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    for value in TABLE_1[other]:
        x, y = chart.curve(response, against, **{other: value, "mass_ratio": 10.0})
        axes[0].plot(x, y * scale, label=f"{_SYMBOL[other]} = {value:g}")
    for mu in chart.mass_ratio:
        x, y = chart.curve(response, against, **{other: 0.2, "mass_ratio": mu})
        axes[1].plot(x, y * scale, label=f"μ = {mu:g}")
    axes[0].set_ylabel(f"{name} ({unit})")
    axes[0].set_title(f"(a) μ = 10, curves of {_SYMBOL[other]}", fontsize=9)
    axes[1].set_title(f"(b) {_SYMBOL[other]} = 0.2, curves of μ", fontsize=9)
    for ax in axes:
        ax.set_xlabel(_AXIS_LABEL[against])
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    figs = {
        ("relative_dynamic_load", "damping_ratio"): 10,
        ("relative_dynamic_load", "frequency_ratio"): 11,
        ("body_acceleration", "damping_ratio"): 12,
        ("body_acceleration", "frequency_ratio"): 13,
        ("suspension_deflection", "damping_ratio"): 14,
        ("suspension_deflection", "frequency_ratio"): 15,
    }
    num = figs.get((response, against))
    fig.suptitle(
        f"{name} against {_AXIS_LABEL[against].split(' (')[0].lower()}"
        + (f" [Fig. {num}]" if num else "")
        + f"\nωt = {chart.tire_frequency:g} rad/s; {chart.road.describe()}",
        fontsize=9,
    )
    return fig
