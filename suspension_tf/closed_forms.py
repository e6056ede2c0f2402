"""Closed forms for the white-velocity road (Eq. 31 and Eq. 33, corrected).

With the road velocity a white noise of intensity W (m²/s), the variances of the Eq. 24
responses have closed forms in (ξe, γ, μ, ωt). The paper prints them (Eq. 31) for its own
convention, ``W = 2π S0``; ISO 8608's one-sided PSD gives ``W = π S0`` (errata E6). The
relative-dynamic-load form is printed with a spurious factor 2/ξe (errata E8). Each form here
is re-derived with sympy in ``tests/test_closed_forms.py``.
"""

from __future__ import annotations

import math

import numpy as np

from .quarter_car import DimensionlessParameters

__all__ = ["white_road_damping", "white_road_variances"]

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


def white_road_damping(
    hydraulic_damping: float, friction_force: float, tire_stiffness: float, intensity: float
) -> float:
    """Equivalent damping λ on a white-velocity road, N·s/m (Eq. 33, corrected).

    On this road ``σ_ż2² = W kt / (2 λ)`` whatever the stiffness, so
    ``λ = sqrt(8/π) R σ_ż2 + sqrt(2/π) Ff / σ_ż2`` closes on λ alone: with ``u = sqrt(λ)``,
    ``u³ - β u² - α = 0``, ``α = sqrt(8/π) R c``, ``β = sqrt(2/π) Ff / c``, ``c = sqrt(W kt/2)``,
    which has exactly one positive root. With Ff = 0, ``λ = (4 R² W kt / π)^(1/3)``; in the
    paper's convention (W = 2π S0) that is the printed ``(8 R² k S0)^(1/3)`` with the *tire*
    stiffness kt where the paper prints k1 (errata E9).

    Examples
    --------
    >>> import math
    >>> lam = white_road_damping(1.7e5, 0.0, 7.8e5, intensity=math.pi * 0.01)
    >>> round(float(lam / (4 * 1.7e5**2 * 7.8e5 * 0.01) ** (1 / 3)), 12)
    1.0
    """
    c = math.sqrt(intensity * tire_stiffness / 2.0)
    alpha = SQRT_8_OVER_PI * hydraulic_damping * c
    beta = SQRT_2_OVER_PI * friction_force / c
    roots = np.roots([1.0, -beta, 0.0, -alpha])
    u = max(r.real for r in roots if abs(r.imag) <= 1e-9 * max(1.0, abs(r)) and r.real > 0)
    # one Newton polish: np.roots is accurate to ~1e-15 relative, not better
    u -= (u**3 - beta * u**2 - alpha) / (3 * u**2 - 2 * beta * u)
    return u * u
