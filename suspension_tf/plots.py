"""Matplotlib figures of the linear quarter car: Bode plots and response PSDs.

Every function returns the :class:`matplotlib.figure.Figure` and labels its axes in SI units.
"""

from __future__ import annotations

import math

import numpy as np

from .quarter_car import RESPONSE_UNITS, RESPONSES
from .spectra import response_psd

__all__ = ["bode_plot", "psd_plot"]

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
