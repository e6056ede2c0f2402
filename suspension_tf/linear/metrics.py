"""Ride-comfort, road-holding and rattle-space metrics of a linearized car, for arrays of designs.

All of them assume the Gaussian stationary response of the equivalent linear system:

* the five RMS responses (closed forms of :func:`~suspension_tf.closed_forms.car_variances`)
  and the ISO 2631-1 Wk-weighted body acceleration (:func:`~suspension_tf.weighting.
  weighted_variance`);
* ``lift_off_probability``: P(relative dynamic load < -1), the fraction of time in which the
  linear model's tire force would be negative (the real tire leaves the road);
* with an available stroke S from the static position (m): ``bump_stop_rate``, contacts per km
  by Rice's formula (up-crossings of +S plus down-crossings of -S by the deflection
  z2 ~ N(m, σz²) with velocity std σv), and ``stroke_exceedance_probability``, the fraction
  of time beyond either stop.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ndtr

from .closed_forms import car_variances_unchecked
from .weighting import weighted_variance

__all__ = [
    "METRIC_UNITS",
    "RMS_NAMES",
    "estimate_lines",
    "lift_off_probability",
    "output_unit",
    "quantity_lines",
    "response_rms",
    "stroke_metrics",
    "weighted_acceleration_variance",
]

RMS_NAMES = (
    "body_acceleration",
    "suspension_deflection",
    "suspension_velocity",
    "tire_deflection",
    "relative_dynamic_load",
    "weighted_body_acceleration",
)
"""The keys of an ``rms`` dict: the five responses of the paper and the ISO 2631-1 one."""

METRIC_UNITS = {
    "body_acceleration": "m/s^2",
    "suspension_deflection": "m",
    "suspension_velocity": "m/s",
    "tire_deflection": "m",
    "relative_dynamic_load": "1",
    "weighted_body_acceleration": "m/s^2",
    "lift_off_probability": "1",
    "bump_stop_rate": "1/km",
    "stroke_exceedance_probability": "1",
}


def quantity_lines(values, units=None, indent="  "):
    """Aligned ``name  value unit`` lines of a dict of numbers (the short text of a result in
    Jupyter); ``units`` maps names to SI units (default :data:`METRIC_UNITS`; "1",
    dimensionless, is not printed), a value may be a string (printed as is).

    Examples
    --------
    >>> print(quantity_lines({"body_acceleration": 1.2543, "suspension_deflection": 0.00792}))
      body_acceleration          1.254 m/s^2
      suspension_deflection    0.00792 m
    """
    units = METRIC_UNITS if units is None else units
    width = max((len(name) for name in values), default=0)
    lines = []
    for name, v in values.items():
        text = v if isinstance(v, str) else f"{v:10.4g}"
        unit = units.get(name, "")
        # dimensionless ("1") values carry no unit
        lines.append(f"{indent}{name:<{width}} {text}" + (f" {unit}" if unit != "1" and unit
                                                            else ""))  # fmt: skip
    return "\n".join(lines)


def estimate_lines(values, stderr, units, relative_error=None, indent="  "):
    """:func:`quantity_lines` of estimates: ``value ± standard error unit`` per name, and the
    prediction's relative error beside it where ``relative_error`` has the name.

    Examples
    --------
    >>> print(estimate_lines({"tire_deflection": 0.0065}, {"tire_deflection": 0.0006},
    ...                      METRIC_UNITS, {"tire_deflection": -0.02}))
      tire_deflection     0.0065 ± 0.0006 m  (prediction -2.00 %)
    """
    rows = {}
    for name, v in values.items():
        unit = units.get(name, "")
        rows[name] = f"{v:10.4g} ± {stderr[name]:.2g}" + (f" {unit}" if unit not in ("", "1")
                                                          else "")  # fmt: skip
        if relative_error and name in relative_error:
            rows[name] += f"  (prediction {100 * relative_error[name]:+.2f} %)"
    return quantity_lines(rows, {}, indent)


def output_unit(name):
    """The SI unit of a quarter car's or a vehicle's output by name (a vehicle's are
    ``heave_acceleration``, ``pitch_acceleration``, ``<wheel>.suspension_deflection``,
    ``<point>.acceleration``, …; "1": dimensionless).

    Examples
    --------
    >>> output_unit("pitch_acceleration"), output_unit("rear.suspension_velocity")
    ('rad/s^2', 'm/s')
    """
    last = name.rsplit(".", 1)[-1]
    if last in ("pitch_acceleration", "roll_acceleration"):
        return "rad/s^2"
    if last in ("heave_acceleration", "acceleration", "weighted_acceleration"):
        return "m/s^2"
    return METRIC_UNITS.get(last, "")


def weighted_acceleration_variance(m1, m2, kt, k, lam, intensity, cutoff, filtered=True):
    """Variance of the Wk-weighted body acceleration, (m/s²)², for arrays of linear cars.

    Parameters as in :func:`~suspension_tf.closed_forms.car_variances`; ``filtered`` selects
    the road model of the whole batch (the white road has no filter pole).
    """
    m1, m2, kt, k, lam, intensity, cutoff = np.broadcast_arrays(
        *(
            np.atleast_1d(np.asarray(v, dtype=float))
            for v in (m1, m2, kt, k, lam, intensity, cutoff)
        )
    )
    wt = np.sqrt(kt / m1)
    mm = m1 * m2
    # monic D(s) of Eq. 25 in physical terms, then scaled to x = s / ωt
    d3, d2 = lam * (m1 + m2) / mm, (k * (m1 + m2) + kt * m2) / mm
    d1, d0 = lam * kt / mm, k * kt / mm
    gain = np.sqrt(intensity)
    if filtered:
        a = cutoff
        den = np.column_stack([np.ones_like(a), d3 + a, d2 + a * d3, d1 + a * d2, d0 + a * d1,
                               a * d0])  # fmt: skip
        num = gain[:, None] * np.column_stack([d1, d0, np.zeros_like(d0), np.zeros_like(d0)])
    else:
        den = np.column_stack([np.ones_like(d0), d3, d2, d1, d0])
        num = gain[:, None] * np.column_stack([d1, d0, np.zeros_like(d0)])
    p = den.shape[1] - 1
    den = den / wt[:, None] ** np.arange(p + 1)[None, :]
    q = num.shape[1] - 1
    num = num * wt[:, None] ** (np.arange(q, -1, -1)[None, :] - p)
    return weighted_variance(num, den, wt)


def response_rms(m1, m2, kt, k, lam, intensity, cutoff, gravity, filtered=True, weighted=True):
    """RMS of the responses of :data:`RMS_NAMES` (m/s², m, m/s, m, 1, m/s²), arrays.

    Examples
    --------
    >>> r = response_rms(650.0, 3250.0, 7.8e5, 2.7e5, 3.0e4, 0.0158, 4.0 * math.pi * 0.11, 9.81)
    >>> sorted(r) == sorted(RMS_NAMES)
    True
    """
    var = car_variances_unchecked(m1, m2, kt, k, lam, intensity, cutoff, gravity)
    out = {name: np.atleast_1d(np.sqrt(v)) for name, v in var.items()}
    if weighted:
        out["weighted_body_acceleration"] = np.sqrt(
            weighted_acceleration_variance(m1, m2, kt, k, lam, intensity, cutoff, filtered)
        )
    return out


def lift_off_probability(relative_dynamic_load_rms):
    """P(relative dynamic load < -1) for a zero-mean Gaussian load of the given RMS.

    Examples
    --------
    >>> float(lift_off_probability(0.5)) == float(ndtr(-2.0))
    True
    """
    s = np.asarray(relative_dynamic_load_rms, dtype=float)
    return ndtr(-1.0 / s)


def stroke_metrics(stroke, mean, deflection_std, velocity_std, speed):
    """Rice's bump-stop contact rate (1/km) and the stroke-exceedance probability.

    Parameters
    ----------
    stroke : array_like
        Available stroke S from the static position in both directions, m (> |mean|).
    mean, deflection_std : array_like
        Mean m and standard deviation σz of the suspension deflection, m.
    velocity_std : array_like
        Standard deviation σv of the deflection velocity, m/s.
    speed : array_like
        Vehicle speed v, m/s (contacts per second become per km through it).

    Returns
    -------
    (bump_stop_rate, stroke_exceedance_probability) : tuple of ndarray
        Contacts per km: ``(1000/v) (σv / (2π σz)) [e^{-(S-m)²/2σz²} + e^{-(S+m)²/2σz²}]``;
        and ``P(z2 > S) + P(z2 < -S)``.

    Examples
    --------
    >>> rate, p = stroke_metrics(0.02, 0.0, 0.01, 0.1, 20.0)
    >>> round(float(p), 4)  # 2 Φ(-2)
    0.0455
    """
    s = np.asarray(stroke, dtype=float)
    m = np.asarray(mean, dtype=float)
    sz = np.asarray(deflection_std, dtype=float)
    up, down = (s - m) / sz, (s + m) / sz
    per_second = (
        velocity_std / (2.0 * math.pi * sz) * (np.exp(-0.5 * up**2) + np.exp(-0.5 * down**2))
    )
    return per_second * 1000.0 / np.asarray(speed, dtype=float), ndtr(-up) + ndtr(-down)
