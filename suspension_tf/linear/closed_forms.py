"""Closed forms for the stationary variances of the linear quarter car (Eq. 31 and 33, corrected).

With the road velocity a white noise of intensity W (m²/s), the variances of the Eq. 24
responses have closed forms in (ξe, γ, μ, ωt). The paper prints them (Eq. 31) for its own
convention, ``W = 2π S0``; ISO 8608's one-sided PSD gives ``W = π S0`` (errata E11). The
relative-dynamic-load form is printed with a spurious factor 2/ξe (errata E13). Each form here
is re-derived with sympy in ``tests/test_closed_forms.py``.

:func:`car_variances` extends them to the filtered road (Eq. 34) and to arrays: the James
integral of order 5 in the physical parameters (m1, m2, kt, k, λ, a). Every term of those
forms is positive (the one difference of the tire-deflection form is rewritten as a sum of
squares), so they lose no digits to cancellation, whatever the parameters; they are what the
batched statistical linearization evaluates in its inner loop.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from .transfer import DimensionlessParameters

__all__ = [
    "SQRT_2_OVER_PI",
    "SQRT_8_OVER_PI",
    "car_variances",
    "deflection_variances",
    "velocity_rate_variance",
    "white_road_damping",
    "white_road_variances",
]


def _require(name, value, unit, low="positive"):
    """``value`` as an array, all finite and > 0 (or >= 0): else a ParameterError naming it."""
    arr = np.asarray(value, dtype=float)
    bad = ~np.isfinite(arr) | ((arr <= 0.0) if low == "positive" else (arr < 0.0))
    if np.any(bad):
        first = arr.ravel()[np.flatnonzero(bad.ravel())[0]]
        need = "> 0" if low == "positive" else ">= 0"
        raise ParameterError(f"{name} must be finite and {need} {unit}, got {float(first)!r}")
    return arr


# Gaussian equivalents: E[v R v|v|]/σ² = sqrt(8/π) R σ; E[v Ff sign(v)]/σ² = sqrt(2/π) Ff/σ
SQRT_8_OVER_PI = math.sqrt(8.0 / math.pi)
SQRT_2_OVER_PI = math.sqrt(2.0 / math.pi)


def white_road_variances(
    p: DimensionlessParameters, intensity: float, gravity: float
) -> dict[str, float]:
    """Variances of the five responses on a white-velocity road (Eq. 31, corrected).

    Parameters
    ----------
    p : DimensionlessParameters
        (ξe, γ, μ, ωt).
    intensity : float
        Intensity W of the road velocity, m²/s (:attr:`ISO8608Road.velocity_intensity`).
    gravity : float
        g, m/s².

    Returns
    -------
    dict
        Variances in (m/s²)², m², (m/s)², m² and dimensionless.

    Examples
    --------
    >>> p = DimensionlessParameters(0.3, 0.2, 5.0, 60.0)
    >>> v = white_road_variances(p, intensity=1.0, gravity=9.81)
    >>> round(v["suspension_velocity"], 4)  # W ωt / (4 μ ξ γ)
    50.0
    """
    _require("intensity", intensity, "m^2/s")
    _require("gravity", gravity, "m/s^2")
    xi, g, mu, wt = p.damping_ratio, p.frequency_ratio, p.mass_ratio, p.tire_frequency
    half_w = intensity / 2.0  # the paper's π S0 is W/2
    tire = (
        half_w
        / wt
        * (
            1.0 / (2 * g * xi)
            + g**3 * (1 + mu) ** 3 / (2 * xi)
            - g * (1 + mu) / xi
            + 2 * g * xi * (1 + mu) ** 2
        )
        / mu
    )
    return {
        "body_acceleration": half_w * wt**3 * (2 * g * xi / mu + (1 + 1 / mu) * g**3 / (2 * xi)),
        "suspension_deflection": half_w * (1 + mu) / (2 * mu * g * xi * wt),
        "suspension_velocity": half_w * wt / (2 * mu * xi * g),
        "tire_deflection": tire,
        "relative_dynamic_load": tire * wt**4 / ((1 + mu) * gravity) ** 2,
    }


def white_road_damping(hydraulic_damping, friction_force, tire_stiffness, intensity):
    """Equivalent damping λ on a white-velocity road, N·s/m (Eq. 33, corrected).

    On this road ``σ_ż2² = W kt / (2 λ)`` whatever the stiffness, so
    ``λ = sqrt(8/π) R σ_ż2 + sqrt(2/π) Ff / σ_ż2`` closes on λ alone: with ``u = sqrt(λ)``,
    ``u³ - β u² - α = 0``, ``α = sqrt(8/π) R c``, ``β = sqrt(2/π) Ff / c``, ``c = sqrt(W kt/2)``,
    which has exactly one positive root. With Ff = 0, ``λ = (4 R² W kt / π)^(1/3)``; in the
    paper's convention (W = 2π S0) that is the printed ``(8 R² k S0)^(1/3)`` with the *tire*
    stiffness kt where the paper prints k1 (errata E15). Arrays broadcast.

    Parameters
    ----------
    hydraulic_damping : float or array_like
        R, N·s²/m².
    friction_force : float or array_like
        Ff, N.
    tire_stiffness : float or array_like
        kt, N/m.
    intensity : float or array_like
        Intensity W of the road velocity, m²/s.

    Returns
    -------
    float or ndarray
        λ, N·s/m.

    Examples
    --------
    >>> import math
    >>> lam = white_road_damping(1.7e5, 0.0, 7.8e5, intensity=math.pi * 0.01)
    >>> round(float(lam / (4 * 1.7e5**2 * 7.8e5 * 0.01) ** (1 / 3)), 12)
    1.0
    """
    _require("hydraulic_damping", hydraulic_damping, "N*s^2/m^2", low="nonnegative")
    _require("friction_force", friction_force, "N", low="nonnegative")
    _require("tire_stiffness", tire_stiffness, "N/m")
    _require("intensity", intensity, "m^2/s")
    return white_road_damping_unchecked(
        hydraulic_damping, friction_force, tire_stiffness, intensity
    )


def white_road_damping_unchecked(hydraulic_damping, friction_force, tire_stiffness, intensity):
    """:func:`white_road_damping` without the argument checks (the engine's inner loop)."""
    c = np.sqrt(np.multiply(intensity, tire_stiffness) / 2.0)
    alpha = SQRT_8_OVER_PI * np.asarray(hydraulic_damping, dtype=float) * c
    beta = SQRT_2_OVER_PI * np.asarray(friction_force, dtype=float) / c
    # Cardano for the one real root, written so that every term is positive (no cancellation):
    # u = β/3 + c + β²/(9c), c = cbrt(A + sqrt(D)), A = α/2 + β³/27, D = α²/4 + α β³/27;
    # then one Newton step, elementwise, for the last bits
    b3 = beta * beta * beta / 27.0
    c = np.cbrt(alpha / 2.0 + b3 + np.sqrt(alpha * alpha / 4.0 + alpha * b3))
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(c > 0.0, beta / 3.0 + c + beta * beta / (9.0 * c), beta)
        f = u * u * (u - beta) - alpha
        df = u * (3.0 * u - 2.0 * beta)
        u = np.where(df > 0.0, u - f / df, u)
    lam = u * u
    return float(lam) if np.ndim(lam) == 0 else lam


def deflection_variances(m1, m2, kt, k, lam, intensity, cutoff):
    """Variances of the suspension deflection (m²) and its velocity (m²/s²): the map's input.

    The filtered road (cutoff ``a = 2π n00 v`` > 0, rad/s) or the white-velocity road
    (``a = 0``); arrays broadcast. See :func:`car_variances`.
    """
    a = cutoff
    big_m = m1 + m2
    q = _q(m1, m2, kt, k, lam, a)
    scale = intensity * kt / (2.0 * lam * q)
    var_z = scale * (a * a * m1 * m2 + a * lam * big_m + k * big_m)
    var_v = scale * kt * (a * a * m2 + a * lam + k)
    return var_z, var_v


def velocity_rate_variance(m1, m2, kt, k, lam, intensity, cutoff):
    """Variance of the deflection acceleration d(ż2)/dt, (m/s²)², in closed form.

    ``W kt² (a³ λ m2 + a² (k + kt) m2 + a kt λ + k kt) / (2 m1 λ Q)`` (the c4² term of the
    order-5 James integral; checked against the Lyapunov equation in the tests). On the white
    road (a = 0) it is ``W kt² / (2 m1 λ)``, so the velocity's mean frequency
    sqrt(Var d(ż2)/dt / Var ż2) is exactly the tire frequency sqrt(kt/m1) there.
    """
    a = cutoff
    q = _q(m1, m2, kt, k, lam, a)
    return intensity * kt * kt * (a**3 * lam * m2 + a * a * (k + kt) * m2 + a * kt * lam
                                  + k * kt) / (2.0 * m1 * lam * q)  # fmt: skip


def _q(m1, m2, kt, k, lam, a):
    """m1 m2 D(a) for the monic car denominator D: every term positive."""
    big_m = m1 + m2
    a2 = a * a
    return (
        a2 * a2 * m1 * m2
        + a2 * a * lam * big_m
        + a2 * (k * big_m + kt * m2)
        + a * kt * lam
        + k * kt
    )


def car_variances(m1, m2, kt, k, lam, intensity, cutoff, gravity):
    """Variances of the five responses of the Eq. 24 car on an ISO 8608 road, in closed form.

    The road velocity is white with intensity W (``cutoff = 0``, Eq. 28) or the output of the
    first-order filter of Eq. 34 with pole ``a = cutoff`` (rad/s) driven by white noise of
    intensity W. With ``M = m1 + m2`` and ``Q = m1 m2 D(a)``,
    ``Q = a⁴ m1 m2 + a³ λ M + a² (k M + kt m2) + a kt λ + k kt``, the James integral of order
    5 gives

    * ``σ_z2² = W kt (a² m1 m2 + a λ M + k M) / (2 λ Q)``
    * ``σ_ż2² = W kt² (a² m2 + a λ + k) / (2 λ Q)``
    * ``σ_acc² = W kt [k² (a² m1 m2 + a λ M + k M) + λ² kt (a² m2 + a λ + k)] / (2 λ m2² Q)``
    * ``σ_z1² = W P / (2 kt λ m2² Q)`` with
      ``P = a³ kt λ m1 m2³ + a² (m1 m2 C + kt λ² m2 M²) + (a λ + k) E``,
      ``E = B + kt λ² M²``, ``B = ((k M² - kt m1 m2)² + kt² m1 m2³) / M``,
      ``C = (k M - kt m2 (2 m1 + m2)/(2M))² + kt² m2³ (4 m1 + 3 m2) / (4 M²)``
    * relative dynamic load: ``(kt / (M g))² σ_z1²``.

    At ``a = 0`` they reduce to the white-road forms of :func:`white_road_variances`.

    Parameters
    ----------
    m1, m2 : array_like
        Unsprung and sprung mass, kg.
    kt, k : array_like
        Tire and suspension stiffness, N/m.
    lam : array_like
        Suspension damping λ, N·s/m.
    intensity : array_like
        W, m²/s.
    cutoff : array_like
        Pole a of the road filter, rad/s (0 for the white-velocity road).
    gravity : array_like
        g, m/s².

    Returns
    -------
    dict of ndarray
        Keyed by :data:`~suspension_tf.quarter_car.RESPONSES`: (m/s²)², m², (m/s)², m², 1.

    Examples
    --------
    >>> v = car_variances(650.0, 3250.0, 7.8e5, 2.7e5, 3.0e4, 0.01, 0.0, 9.81)
    >>> float(v["suspension_velocity"]) == 0.01 * 7.8e5 / (2 * 3.0e4)   # W kt / (2 λ)
    True
    """
    for name, value, unit in (
        ("m1", m1, "kg"),
        ("m2", m2, "kg"),
        ("kt", kt, "N/m"),
        ("k", k, "N/m"),
        ("lam", lam, "N*s/m"),
        ("intensity", intensity, "m^2/s"),
        ("gravity", gravity, "m/s^2"),
    ):
        _require(name, value, unit)
    _require("cutoff", cutoff, "rad/s", low="nonnegative")
    return car_variances_unchecked(m1, m2, kt, k, lam, intensity, cutoff, gravity)


def car_variances_unchecked(m1, m2, kt, k, lam, intensity, cutoff, gravity):
    """:func:`car_variances` without the argument checks (the engine's inner loop)."""
    if np.ndim(cutoff) == 0 and cutoff == 0.0:
        return _white_car_variances(m1, m2, kt, k, lam, intensity, gravity)
    a = cutoff
    big_m = m1 + m2
    q = _q(m1, m2, kt, k, lam, a)
    a2 = a * a
    nz = a2 * m1 * m2 + a * lam * big_m + k * big_m
    nv = a2 * m2 + a * lam + k
    half = intensity / (2.0 * lam * q)
    b = ((k * big_m * big_m - kt * m1 * m2) ** 2 + kt * kt * m1 * m2**3) / big_m
    c = (k * big_m - kt * m2 * (2.0 * m1 + m2) / (2.0 * big_m)) ** 2 + kt * kt * m2**3 * (
        4.0 * m1 + 3.0 * m2
    ) / (4.0 * big_m * big_m)
    e = b + kt * lam * lam * big_m * big_m
    p = a2 * a * kt * lam * m1 * m2**3 + a2 * (m1 * m2 * c + kt * lam * lam * m2 * big_m**2)
    p = p + (a * lam + k) * e
    tire = half * p / (kt * m2 * m2)
    return {
        "body_acceleration": half * kt * (k * k * nz + lam * lam * kt * nv) / (m2 * m2),
        "suspension_deflection": half * kt * nz,
        "suspension_velocity": half * kt * kt * nv,
        "tire_deflection": tire,
        "relative_dynamic_load": tire * (kt / (big_m * gravity)) ** 2,
    }


def _white_car_variances(m1, m2, kt, k, lam, intensity, gravity):
    """:func:`car_variances` at a = 0 (white road velocity): the short forms."""
    big_m = m1 + m2
    h = intensity / (2.0 * lam)  # W / (2 λ)
    hm = h / (m2 * m2)
    b = ((k * big_m * big_m - kt * m1 * m2) ** 2 + kt * kt * m1 * m2**3) / big_m
    tire = hm * (b + kt * lam * lam * big_m * big_m) / (kt * kt)
    return {
        "body_acceleration": hm * (k * k * big_m + lam * lam * kt),
        "suspension_deflection": h * big_m,
        "suspension_velocity": h * kt,
        "tire_deflection": tire,
        "relative_dynamic_load": tire * (kt / (big_m * gravity)) ** 2,
    }
