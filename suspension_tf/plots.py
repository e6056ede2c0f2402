"""Matplotlib figures: the strut's forces, the equivalent car's frequency responses and PSDs,
the fixed point, time histories, Monte Carlo and the paper's studies.

Every function returns a :class:`matplotlib.figure.Figure` (no pyplot state), names the
quantity and its unit on every axis, says in the title what is shown (the paper's figure
number in brackets) and keeps its legends off the data.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from matplotlib.ticker import MaxNLocator

from .linear.spectra import response_psd
from .linear.transfer import RESPONSE_UNITS, RESPONSES

__all__ = [
    "band_limited_road_velocity",
    "bode_plot",
    "design_chart_plot",
    "force_characteristics_plot",
    "friction_share_plot",
    "hysteresis_plot",
    "iri_plot",
    "iteration_plot",
    "monte_carlo_plot",
    "profile_plot",
    "profile_psd_plot",
    "psd_plot",
    "stiffness_plot",
    "sweep_tradeoff_plot",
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
    """Bode magnitude and phase of Eq. 25–26 (road displacement input), the modes marked.

    The phase is wrapped to (-180°, 180°] and its line broken where it wraps (an unwrapped phase
    of the velocity and acceleration outputs runs to -440° and reads as a fault; a line drawn
    across the wrap reads as a jump of the response). The body and wheel modes are dotted
    lines. At most three outputs a row, each a gain panel above its phase panel;
    ``fig.bode_axes[name]`` gives the (gain, phase) axes of an output.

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
    >>> len(fig.axes), fig.bode_axes["tire_deflection"][1].get_ylabel()
    (10, 'Phase (deg)')
    """
    outputs = list(RESPONSES if outputs is None else outputs)
    f = default_frequencies(car) if frequencies is None else np.asarray(frequencies, float)
    tfs = car.transfer_functions()
    ncols = min(3, len(outputs))
    rows = math.ceil(len(outputs) / ncols)
    fig = _figure(figsize=(4.2 * ncols, 4.6 * rows), layout="constrained")
    grid = fig.subplots(2 * rows, ncols, squeeze=False)
    modes = car.modes()
    fig.bode_axes = {}
    for j, name in enumerate(outputs):
        ax_m, ax_p = grid[2 * (j // ncols), j % ncols], grid[2 * (j // ncols) + 1, j % ncols]
        ax_p.sharex(ax_m)
        h = np.array([complex(tfs[name](2j * math.pi * fi)) for fi in f])
        ax_m.loglog(f, np.abs(h))
        ax_m.set_title(f"{_TITLES[name]} / road", fontsize=9)
        unit = RESPONSE_UNITS[name].replace("^2", "²")
        ax_m.set_ylabel(f"Gain |H| ({unit} per m)")
        phase = np.degrees(np.angle(h))
        wraps = np.flatnonzero(np.abs(np.diff(phase)) > 180.0)
        shown = phase.copy()
        shown[wraps + 1] = np.nan  # break the line where the phase wraps
        ax_p.semilogx(f, shown)
        ax_p.set_ylim(-185.0, 185.0)
        ax_p.set_yticks([-180, -90, 0, 90, 180])
        ax_p.set_ylabel("Phase (deg)")
        ax_p.set_xlabel("Frequency f (Hz)")
        for (fn, _), label in zip(modes, ("body", "wheel")):
            for ax in (ax_m, ax_p):
                ax.axvline(fn, color="0.4", lw=0.8, ls=":")
            ax_m.text(fn, 0.02, f" {label} {fn:.3g} Hz", transform=ax_m.get_xaxis_transform(),
                      fontsize=7, color="0.3", rotation=90, va="bottom")  # fmt: skip
        for ax in (ax_m, ax_p):
            ax.grid(True, which="both", alpha=0.3)
        fig.bode_axes[name] = (ax_m, ax_p)
    for j in range(len(outputs), rows * ncols):
        fig.delaxes(grid[2 * (j // ncols), j % ncols])
        fig.delaxes(grid[2 * (j // ncols) + 1, j % ncols])
    fig.suptitle("Frequency response of the equivalent linear car: road displacement to each "
                 "response [Eq. 25–26]; dotted: the body and wheel modes", fontsize=10)  # fmt: skip
    return fig


def psd_plot(car, road, frequencies=None, outputs=None):
    """Response PSDs (Eq. 30) beside the road PSD: one-sided, temporal, per Hz.

    The frequency axis runs to 80 Hz at least, the band of the ISO 2631-1 Wk weighting, whose
    weighted body acceleration is drawn dashed beside the unweighted one; each panel's range is
    six decades below its peak, so that no axis spends decades on an empty tail.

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
    from .linear.weighting import frequency_weighting

    outputs = list(RESPONSES if outputs is None else outputs)
    if frequencies is None:
        f = default_frequencies(car)
        f = np.geomspace(f[0], max(f[-1], 80.0), f.size)
    else:
        f = np.asarray(frequencies, float)
    spec = response_psd(car, road, f)
    ncols = 3
    nrows = math.ceil((len(outputs) + 1) / ncols)
    fig = _figure(figsize=(4.0 * ncols, 3.2 * nrows), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    axes[0].loglog(f, spec.road, color="0.3")
    axes[0].set_title("Road displacement (input)", fontsize=9)
    axes[0].set_ylabel("Road displacement PSD (m²/Hz)")
    for ax, name in zip(axes[1:], outputs):
        ax.loglog(f, spec[name], label="unweighted")
        if name == "body_acceleration":
            wk = np.abs(frequency_weighting(f, "k")) ** 2 * spec[name]
            ax.loglog(f, wk, ls="--", color="C1", label="ISO 2631-1 Wk-weighted")
            ax.legend(fontsize=7, loc="lower center")
        ax.set_title(_TITLES[name], fontsize=9)
        ax.set_ylabel(f"{_TITLES[name]} PSD ({_squared(RESPONSE_UNITS[name])}/Hz)")
    for ax in axes[len(outputs) + 1 :]:
        ax.set_visible(False)
    for ax in axes[: len(outputs) + 1]:
        top = max(float(np.nanmax(line.get_ydata())) for line in ax.lines)
        ax.set_ylim(top * 1e-6, top * 3.0)
        ax.set_xlim(f[0], f[-1])
        ax.set_xlabel("Frequency f (Hz)")
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Response PSDs of the equivalent linear car, one-sided per Hz (temporal) "
                 f"[Eq. 30]\n{_road_title(road)}", fontsize=9)  # fmt: skip
    return fig


def _road_title(road):
    """The road in a figure title, its level in the units of the temporal PSDs shown."""
    if getattr(road, "model", "") == "measured":
        return road.describe()
    g1 = float(road.temporal_psd(1.0))
    what = f"ISO 8608 class {road.road_class}" if road.road_class else "ISO 8608 road"
    return (f"{what}, {road.model} model, at {road.speed:g} m/s: G(1 Hz) = {g1:.3g} m²/Hz "
            f"(one-sided, temporal; from Gd(n0) = {road.roughness_coefficient:.3g} m³, "
            f"spatial)")  # fmt: skip


ROAD_VELOCITY_WINDOW = 0.01
"""Averaging window of the plotted road velocity, s: the sampled road velocity is white noise
at the time step (its variance grows as dt shrinks) and plots as a solid block; its mean over
10 ms (a band limit of about 50 Hz, far above the wheel-hop mode) shows what the car feels."""


def band_limited_road_velocity(history, window: float = ROAD_VELOCITY_WINDOW):
    """(time, velocity): the road velocity averaged over ``window`` seconds, m/s.

    The mean of the road velocity over a window is the road displacement's change across it
    divided by the window, so this is exact for the sampled road, not a filter's estimate.
    """
    t, zr = history.time, history.road_displacement
    dt = float(t[1] - t[0]) if t.size > 1 else window
    step = max(1, round(window / dt))
    idx = np.arange(0, t.size - step, step)
    return t[idx] + 0.5 * step * dt, (zr[idx + step] - zr[idx]) / (step * dt)


def time_history_plot(history, window: float = ROAD_VELOCITY_WINDOW):
    """Time histories of one run in the layout of the paper's Figs. 16–20.

    Parameters
    ----------
    history : TimeHistory
        From :func:`suspension_tf.simulation.time_history`.
    window : float, optional
        Averaging window of the road velocity panel, s (:func:`band_limited_road_velocity`).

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
    tv, vr = band_limited_road_velocity(history, window)
    panels = [
        ("Road displacement [Fig. 16a]", [("road zr", t, history.road_displacement * 1e3)],
         "Road displacement (mm)"),
        (f"Road velocity, mean over {1e3 * window:g} ms [Fig. 16b]",
         [("road velocity", tv, vr)], "Road velocity (m/s)"),
        ("Body and wheel displacement [Fig. 17]",
         [("sprung zs", t, history.sprung_displacement * 1e3),
          ("unsprung zu", t, history.unsprung_displacement * 1e3)], "Displacement (mm)"),
        ("Tire and suspension deflection [Fig. 18]",
         [("tire z1", t, history.tire_deflection * 1e3),
          ("suspension z2", t, history.suspension_deflection * 1e3)], "Deflection (mm)"),
        ("Body acceleration [Fig. 19]", [("body", t, history.body_acceleration)],
         "Body acceleration (m/s²)"),
        ("Relative dynamic tire load kt z1 / ((m1+m2) g) [Fig. 20]",
         [("load", t, history.relative_dynamic_load)], "Relative dynamic load (-)"),
    ]  # fmt: skip
    for ax, (title, lines, ylabel) in zip(axes, panels):
        for label, x, y in lines:
            ax.plot(x, y, lw=0.7, label=label)
        ax.set_title(title, fontsize=9)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if len(lines) > 1:
            ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    for ax in axes[-2:]:
        ax.set_xlabel("Time t (s)")
    return fig


def monte_carlo_plot(result, z: float = 1.96, absolute: bool = False):
    """The linearization against Monte Carlo: its error, or both RMS values in their units.

    By default one axis: for each response the linearization's difference from the Monte
    Carlo RMS, in %, as a point with the Monte Carlo's ±z standard errors as its error bar,
    on a zero line (no bar of Monte Carlo at 1, which says nothing). With ``absolute=True``,
    one panel a response (at most three a row): the Monte Carlo RMS with its error bar and the
    linearization's, in SI units.

    Parameters
    ----------
    result : MonteCarloResult
    z : float, optional
        Error-bar half-width in standard errors (1.96: 95 %).
    absolute : bool, optional
        Absolute values, one panel per response.

    Returns
    -------
    matplotlib.figure.Figure
    """
    names = list(RESPONSES)
    mc = np.array([result.rms[n] for n in names])
    se = np.array([result.rms_stderr[n] for n in names])
    pred = None if result.prediction is None else np.array([result.prediction[n] for n in names])
    note = (f"{result.runs} runs × {result.duration:g} s, dt = {result.dt:g} s; error bars "
            f"±{z:g} standard errors of the Monte Carlo")  # fmt: skip
    if absolute:
        return _monte_carlo_absolute(names, mc, se, pred, z, note, result.prediction_note)
    fig = _figure(figsize=(8.5, 4.0), layout="constrained")
    ax = fig.subplots()
    x = np.arange(len(names))
    ax.axhline(0.0, color="0.3", lw=0.8)
    if pred is not None:
        diff = 100.0 * (pred / mc - 1.0)
        ax.errorbar(x, diff, yerr=100.0 * z * se / mc, fmt="o", capsize=4, color="C1",
                    label="linearization − Monte Carlo")  # fmt: skip
        for xi, d in zip(x, diff):
            ax.annotate(f"{d:+.1f} %", (xi, d), xytext=(8, 0), textcoords="offset points",
                        ha="left", va="center", fontsize=8)  # fmt: skip
        reach = float(np.max(np.abs(diff) + 100.0 * z * se / mc))
        ax.set_ylim(-1.25 * max(reach, 1.0), 1.25 * max(reach, 1.0))
    ax.set_xticks(x, [_TITLES[n] for n in names], rotation=20, ha="right", fontsize=8)
    ax.set_xlim(-0.5, len(names) - 0.3)
    ax.set_ylabel("Linearized RMS / Monte Carlo RMS − 1 (%)")
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title(f"Linearized RMS against Monte Carlo ({note})\n{result.prediction_note}",
                 fontsize=8)  # fmt: skip
    return fig


def _monte_carlo_absolute(names, mc, se, pred, z, note, prediction_note):
    ncols = 3
    rows = math.ceil(len(names) / ncols)
    fig = _figure(figsize=(3.4 * ncols, 2.8 * rows), layout="constrained")
    axes = fig.subplots(rows, ncols, squeeze=False).ravel()
    for ax, name, m, e, k in zip(axes, names, mc, se, range(len(names))):
        ax.errorbar([0], [m], yerr=[z * e], fmt="o", capsize=4, color="C0", label="Monte Carlo")
        if pred is not None:
            ax.plot([1], [pred[k]], "s", color="C1", label="linearization")
        ax.set_xlim(-0.7, 1.7)
        ax.set_xticks([0, 1], ["Monte Carlo", "linearized"], fontsize=8)
        ax.set_ylabel(f"RMS ({RESPONSE_UNITS[name].replace('^2', '²')})")
        ax.set_title(_TITLES[name], fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
    for ax in axes[len(names) :]:
        fig.delaxes(ax)
    fig.suptitle(f"RMS of the nonlinear car and of its linearization ({note})\n"
                 f"{prediction_note}", fontsize=8)  # fmt: skip
    return fig


def force_characteristics_plot(suspension, stroke=None, velocity=None):
    """The strut's forces: gas spring against deflection, damper against velocity (Figs. 3–5).

    Parameters
    ----------
    suspension : HydropneumaticSuspension
    stroke : float, optional
        Largest |deflection| shown, m (default: 60 % of the gas-volume limit V0/A).
    velocity : float, optional
        Largest |velocity| shown, m/s (default 0.5).

    Returns
    -------
    matplotlib.figure.Figure
        Left: the exact gas law (Eq. 6), its two-term Taylor series (Eq. 18) and the linear
        term k1 z2, with bump stops if any. Right: the orifice force, the Coulomb friction and
        their sum (with a damper table if any).
    """
    s = suspension
    zmax = 0.6 * s.gas_limit_deflection if stroke is None else float(stroke)
    vmax = 0.5 if velocity is None else float(velocity)
    z = np.linspace(-zmax, zmax, 401)
    v = np.linspace(-vmax, vmax, 401)
    k1, k2, _ = s.taylor_coefficients
    fig = _figure(figsize=(10.0, 4.0), layout="constrained")
    a, b = fig.subplots(1, 2)
    a.plot(z * 1e3, s.spring_force(z) / 1e3, label="gas law (Eq. 6)")
    a.plot(z * 1e3, (k1 * z + k2 * z * z) / 1e3, "--", label="Taylor k1 z + k2 z² (Eq. 18)")
    a.plot(z * 1e3, k1 * z / 1e3, ":", color="0.4", label="linear k1 z")
    if s.bump_stop_stiffness > 0:
        a.plot(z * 1e3, (s.spring_force(z) + s.bump_stop_force(z)) / 1e3, label="gas + stops")
    a.set_xlabel("Suspension deflection z2 (mm, + compression)")
    a.set_ylabel("Spring force F_k (kN)")
    a.set_title("Gas spring force against deflection [Figs. 3–4]", fontsize=9)
    orifice = np.where(v > 0, s.compression_coefficient, s.rebound_coefficient) * v * np.abs(v)
    b.plot(v, orifice / 1e3, label="orifice R ż2|ż2| (Eq. 3–5)")
    if s.friction_force > 0:
        b.plot(v, s.friction_force * np.sign(v) / 1e3, label="Coulomb Ff sign ż2")
    if s.damper_table is not None:
        b.plot(v, s.damper_table.force_at(v) / 1e3, label="damper table")
    b.plot(v, s.damper_force(v) / 1e3, color="k", lw=1.2, label="total damper force")
    b.set_xlabel("Suspension velocity ż2 (m/s, + compression)")
    b.set_ylabel("Damper force F_d (kN)")
    b.set_title("Damper forces against velocity [Fig. 5]", fontsize=9)
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", fontsize=7, framealpha=0.9)
    if s.friction_force > 0:  # the friction is small beside the orifice: a zoom where it shows
        inset = b.inset_axes([0.6, 0.08, 0.37, 0.37])
        vz = np.linspace(-0.05 * vmax, 0.05 * vmax, 201)
        inset.plot(vz, s.friction_force * np.sign(vz) / 1e3, color="C1")
        inset.plot(vz, s.damper_force(vz) / 1e3, color="k", lw=1.0)
        inset.set_title(f"|ż2| < {0.05 * vmax:g} m/s", fontsize=7)
        inset.tick_params(labelsize=6)
        inset.grid(True, alpha=0.3)
    return fig


def hysteresis_plot(suspension, amplitudes, frequency, equivalent=None, cycles=1):
    """Strut force against deflection under a sinusoidal deflection: the loops of Figs. 6–7.

    ``z2 = a sin(2π f t)`` for each amplitude a; the total strut force (gas law, orifice,
    friction, table and stops as the suspension has them) against z2, and, if ``equivalent``
    is given, the equivalent linear force ``k (z2 - m) + λ ż2`` over it (dashed).

    Parameters
    ----------
    suspension : HydropneumaticSuspension
    amplitudes : sequence of float
        Deflection amplitudes, m.
    frequency : float
        Frequency f of the deflection, Hz.
    equivalent : LinearizationResult, optional
        Its λ (N·s/m) and k (N/m) give the dashed loops.
    cycles : int, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    s = suspension
    t = np.linspace(0.0, cycles / frequency, 400 * cycles + 1)
    w = 2 * math.pi * frequency
    fig = _figure(figsize=(7.0, 4.2), layout="constrained")
    ax = fig.subplots()
    for a in amplitudes:
        z, v = a * np.sin(w * t), a * w * np.cos(w * t)
        force = s.spring_force(z) + s.bump_stop_force(z) + s.damper_force(v)
        (line,) = ax.plot(z * 1e3, force / 1e3, label=f"a = {1e3 * a:g} mm")
        if equivalent is not None:
            lin = equivalent.equivalent_stiffness * z + equivalent.equivalent_damping * v
            ax.plot(z * 1e3, lin / 1e3, "--", color=line.get_color(), lw=0.8)
    ax.set_xlabel("Suspension deflection z2 (mm, + compression)")
    ax.set_ylabel("Strut force F (kN)")
    extra = "; dashed: the equivalent linear force k z2 + λ ż2" if equivalent is not None else ""
    ax.set_title(f"Strut force loops at f = {frequency:g} Hz [Figs. 6–7]{extra}", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    return fig


def iteration_plot(result):
    """The fixed point's iterates: λ, k and the relative residual per Newton iteration.

    Parameters
    ----------
    result : LinearizationResult
        Its ``history`` of ``(λ, k, residual)``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    hist = np.array(result.history, dtype=float)
    it = np.arange(hist.shape[0])
    fig = _figure(figsize=(10.0, 3.4), layout="constrained")
    a, b, c = fig.subplots(1, 3)
    a.plot(it, hist[:, 0] / 1e3, "o-")
    a.set_ylabel("Equivalent damping λ (kN·s/m)")
    b.plot(it, hist[:, 1] / 1e3, "o-")
    b.set_ylabel("Equivalent stiffness k (kN/m)")
    c.semilogy(it, np.maximum(hist[:, 2], 1e-17), "o-")
    c.axhline(1e-10, color="0.4", ls=":", lw=0.8)
    c.set_ylabel("Relative residual (-)")
    for ax in (a, b, c):
        ax.set_xlabel("Newton iteration")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"Statistical linearization, iterate by iterate ({result.spring} spring, "
                 f"{result.closure} closure); dotted: tol 1e-10", fontsize=9)  # fmt: skip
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
    from .road.iso8608 import ROAD_CLASSES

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
    """Equivalent stiffness against roughness for several loads (Fig. 9), and its change.

    Left, as the paper: k (kN/m), dashed the small-deflection stiffness k1 of each load. Right:
    k/k1 − 1 in %, on a range that shows the trend (the loads' k1 differ by far more than each
    k moves with the road).

    Parameters
    ----------
    study : StiffnessStudy
        From :func:`suspension_tf.design.stiffness_study`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _figure(figsize=(11.0, 4.0), layout="constrained")
    ax, rel = fig.subplots(1, 2)
    for m2, k, k1 in zip(study.sprung_mass, study.stiffness, study.linear_stiffness):
        (line,) = ax.semilogx(study.roughness, k / 1e3, label=f"m2 = {m2:g} kg")
        ax.axhline(k1 / 1e3, color=line.get_color(), ls="--", lw=0.8)
        rel.semilogx(study.roughness, 100.0 * (k / k1 - 1.0), color=line.get_color())
    for a in (ax, rel):
        _road_classes(a, study.roughness.min(), study.roughness.max())
        a.set_xlabel("Road roughness Gd(n0) at n0 = 0.1 cycles/m (m³)")
        a.grid(True, which="both", alpha=0.3)
    ax.set_ylabel("Equivalent stiffness k (kN/m)")
    rel.set_ylabel("k / k1 − 1 (%)")
    ax.legend(loc="best", fontsize=8)
    ax.set_title("Equivalent stiffness against road roughness; dashed: k1 [Fig. 9]", fontsize=9,
                 pad=14)  # fmt: skip
    rel.set_title("Its change from the small-deflection stiffness k1", fontsize=9, pad=14)
    return fig


def sweep_tradeoff_plot(result, x="weighted_body_acceleration", y="relative_dynamic_load",
                        along="hydraulic_damping", by="gas_volume"):  # fmt: skip
    """Two responses of a 2-D sweep against each other: one curve per value of ``by``, with an
    arrow in the direction ``along`` grows (comfort against road holding as R varies).

    Parameters
    ----------
    result : BatchResult
        A :func:`~suspension_tf.sweep` over exactly ``along`` and ``by`` (in either order).
    x, y : str
        Result columns (SI units, :data:`~suspension_tf.linearization.batch.UNITS`).
    along, by : str
        The swept inputs: along each curve, and one curve each.

    Examples
    --------
    >>> import suspension_tf as st
    >>> res = st.sweep({"hydraulic_damping": [1e5, 2e5, 3e5], "gas_volume": [1.5e-3, 3e-3]})
    >>> fig = sweep_tradeoff_plot(res)
    >>> len(fig.axes[0].lines)
    2
    """
    from .linearization.batch import UNITS

    grid = {name: result.grid(name) for name in (x, y, along, by)}
    axis = 0 if np.ptp(grid[along][:, 0] if grid[along].ndim == 2 else grid[along]) > 0 else 1
    if axis == 1:
        grid = {k: v.T for k, v in grid.items()}
    fig = _figure(figsize=(7.5, 4.2), layout="constrained")
    ax = fig.subplots()
    for j in range(grid[by].shape[1]):
        xs, ys = grid[x][:, j], grid[y][:, j]
        (line,) = ax.plot(xs, ys, "o-", ms=3,
                          label=f"{by} = {grid[by][0, j]:.4g} {UNITS.get(by, '')}")  # fmt: skip
        k = len(xs) // 2
        if len(xs) > 2 and np.isfinite(xs[k : k + 2]).all() and np.isfinite(ys[k : k + 2]).all():
            ax.annotate(
                "",
                xy=(xs[k + 1], ys[k + 1]),
                xytext=(xs[k], ys[k]),
                arrowprops={"arrowstyle": "->", "color": line.get_color(), "lw": 1.5},
            )
    unit = {n: UNITS.get(n, "") for n in (x, y)}
    ax.set_xlabel(f"{x.replace('_', ' ')} RMS ({unit[x].replace('^2', '²') or '-'})")
    ax.set_ylabel(f"{y.replace('_', ' ')} RMS ({unit[y].replace('^2', '²') or '-'})")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"{y.replace('_', ' ')} against {x.replace('_', ' ')}; arrows: "
                 f"{along.replace('_', ' ')} increasing", fontsize=9)  # fmt: skip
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
    from .design.studies import TABLE_1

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


# --- measured roads -----------------------------------------------------------------------------
def profile_plot(profile):
    """Elevation (mm) against distance (m) of a road profile.

    Examples
    --------
    >>> from suspension_tf.road import synthetic_profile
    >>> fig = profile_plot(synthetic_profile(256e-6, 200.0, seed=0))
    >>> fig.axes[0].get_xlabel()
    'Distance (m)'
    """
    fig = _figure(figsize=(9.0, 3.0), layout="constrained")
    ax = fig.subplots()
    ax.plot(profile.distance, 1e3 * (profile.elevation - np.mean(profile.elevation)), lw=0.6)
    ax.set_xlabel("Distance (m)")
    ax.set_ylabel("Elevation about the mean (mm)")
    ax.grid(True, alpha=0.3)
    ax.set_title(f"Road profile {profile.name}: {profile.length:.6g} m at "
                 f"{profile.spacing:.3g} m spacing", fontsize=9)  # fmt: skip
    return fig


def profile_psd_plot(spectrum, fit=None):
    """A profile's one-sided spatial PSD Gd(n) (m³) on ISO 8608's class bands, with its fit.

    The class limits (A/B ... G/H, dashed) are Gd(n0) (n/n0)^-2 at the geometric midpoints of
    the classes; the fit is drawn over the band it used, with its octave-band averages.

    Examples
    --------
    >>> from suspension_tf.road import synthetic_profile
    >>> p = synthetic_profile(256e-6, 1000.0, seed=0)
    >>> fig = profile_psd_plot(p.psd(), p.fit_iso8608())
    >>> fig.axes[0].get_ylabel()
    'Displacement PSD Gd(n) (m³), one-sided'
    """
    from .road.iso8608 import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES

    n0 = REFERENCE_SPATIAL_FREQUENCY
    fig = _figure(figsize=(7.5, 5.0), layout="constrained")
    ax = fig.subplots()
    n, gd = spectrum.spatial_frequency[1:], spectrum.psd[1:]
    ax.loglog(n, gd, color="0.55", lw=0.7, label="Welch estimate")
    grid = np.geomspace(0.011, 2.83, 50)
    letters = list(ROAD_CLASSES)
    for a, b in itertools.pairwise(letters):
        limit = 2.0 * ROAD_CLASSES[a]
        ax.loglog(grid, limit * (grid / n0) ** -2.0, color="0.2", lw=0.6, ls="--")
        ax.text(grid[-1], limit * (grid[-1] / n0) ** -2.0, f" {a}/{b}", fontsize=7,
                va="center")  # fmt: skip
    if fit is not None:
        band = np.geomspace(*fit.band, 50)
        ax.loglog(band, fit.psd(band), color="C3", lw=1.6,
                  label=f"ISO 8608 fit: class {fit.road_class}, Gd(n0) = "
                        f"{fit.roughness:.3g} m³, w = {fit.waviness:.2f}")  # fmt: skip
        ax.loglog(fit.centres, fit.band_psd, "o", color="C3", ms=4, label="octave-band means")
    ax.set_xlim(min(n[0], 0.011), max(n[-1], 2.83))
    ax.set_xlabel("Spatial frequency n (cycles/m)")
    ax.set_ylabel("Displacement PSD Gd(n) (m³), one-sided")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title("Road spectrum on the ISO 8608 classes (one-sided spatial PSD)", fontsize=9)
    return fig


def iri_plot(iri_result):
    """IRI (m/km) per fixed segment, with the whole profile's as a line.

    Examples
    --------
    >>> from suspension_tf.road import synthetic_profile
    >>> fig = iri_plot(synthetic_profile(256e-6, 500.0, seed=0).iri(segment_length=100.0))
    >>> fig.axes[0].get_ylabel()
    'IRI (m/km)'
    """
    fig = _figure(figsize=(8.0, 3.2), layout="constrained")
    ax = fig.subplots()
    segs = iri_result.segments
    if segs:
        starts = np.array([a for a, _, _ in segs])
        widths = np.array([b - a for a, b, _ in segs])
        ax.bar(starts, [v for *_, v in segs], width=widths, align="edge", color="C0",
               edgecolor="white", label="per segment")  # fmt: skip
    ax.axhline(iri_result.iri, color="C3", lw=1.2, label=f"whole profile {iri_result.iri:.2f}")
    ax.set_ylim(0.0, None)
    ax.set_xlabel("Distance (m)")
    ax.set_ylabel("IRI (m/km)")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    ax.set_title("International Roughness Index (ASTM E1926)", fontsize=9)
    return fig
