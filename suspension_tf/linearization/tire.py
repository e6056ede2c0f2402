"""A tire that can only push: its Gaussian equivalent, in closed form.

The dynamic tire deflection y = w − z1 (m, compression positive) carries the dynamic force
kt y on top of the static load L = (m1 + m2) g; a unilateral tire transmits
F(y) = max(kt y, −L): it leaves the road when y < −c, c = L/kt. For a Gaussian
y ~ N(m, σ²) and α = (m + c)/σ (the distance to lift-off in standard deviations), with φ, Φ
the standard normal density and distribution:

* the equivalent stiffness (Price): k_eq = E[F'(y)] = kt Φ(α);
* the mean force E[F] = kt (m + σ (φ(α) − α Φ(−α))); the wheel's mean balance E[F] = 0 gives
  σ ψ(α) = c with ψ(α) = α Φ(α) + φ(α) (increasing: ψ' = Φ), so α and then
  m = σ α − c (< 0: on a rough road the wheel rides higher on average);
* the time off the road P(y < −c) = Φ(−α);
* the transmitted force's mean square E[F²]/kt² = m² Φ(α) + 2 m σ φ(α) + σ² (Φ(α) − α φ(α))
  + c² Φ(−α) (its mean is zero).

As σ/c → 0, α → ∞ and the bilateral tire's kt, m = 0, E[F²] = kt² σ² return.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ndtr

from ..model.suspension import TIRE_CONTACTS

__all__ = ["TIRE_CONTACTS", "unilateral_tire"]

_SQRT_2PI = math.sqrt(2.0 * math.pi)


def _pdf(x):
    return np.exp(-0.5 * x * x) / _SQRT_2PI


def _alpha(ratio):
    """α with α Φ(α) + φ(α) = ``ratio`` (= c/σ > 0), by Newton's method (ψ' = Φ > 0)."""
    ratio = np.asarray(ratio, dtype=float)
    # ψ is convex and ψ(α) >= α: Newton from α = ratio starts right of the root and descends
    # to it monotonically, never overshooting
    alpha = ratio.copy()
    for _ in range(100):
        cdf = ndtr(alpha)
        step = (alpha * cdf + _pdf(alpha) - ratio) / np.maximum(cdf, 1e-300)
        alpha = alpha - step
        if np.all(np.abs(step) <= 1e-14 * np.maximum(1.0, np.abs(alpha))):
            break
    return alpha


def unilateral_tire(tire_stiffness, static_load, deflection_std, mean_force=0.0):
    """Gaussian equivalents of a unilateral tire (see the module docstring).

    With a mean dynamic force F̄ (a statically indeterminate vehicle's wheels need not carry
    their static share on average) the mean condition is E[F] = F̄: σ ψ(α) = c + F̄/kt.

    Parameters
    ----------
    tire_stiffness : array_like
        kt, N/m.
    static_load : array_like
        L = (m1 + m2) g, N.
    deflection_std : array_like
        σ of the tire deflection y, m.
    mean_force : array_like, optional
        F̄, N (> −L): the mean dynamic tire force the wheel's balance asks for.

    Returns
    -------
    dict
        ``equivalent_stiffness`` kt Φ(α) (N/m), ``mean_deflection`` m (m), ``lift_off``
        Φ(−α), ``force_std`` the transmitted dynamic force's RMS about its mean (N),
        ``alpha`` α.

    Examples
    --------
    >>> out = unilateral_tire(7.8e5, 6.7e4, 0.043)  # σ half the lift-off deflection c = L/kt
    >>> round(float(out["lift_off"]), 4), round(float(out["mean_deflection"]) * 1e3, 3)  # -, mm
    (0.0234, -0.376)
    """
    kt = np.asarray(tire_stiffness, dtype=float)
    c = np.asarray(static_load, dtype=float) / kt
    s = np.asarray(deflection_std, dtype=float)
    mean = np.asarray(mean_force, dtype=float) / kt
    alpha = _alpha((c + mean) / s)
    cdf, tail, pdf = ndtr(alpha), ndtr(-alpha), _pdf(alpha)
    m = s * alpha - c
    second = m * m * cdf + 2.0 * m * s * pdf + s * s * (cdf - alpha * pdf) + c * c * tail
    second = second - mean * mean  # about the mean F̄
    return {
        "equivalent_stiffness": kt * cdf,
        "mean_deflection": m,
        "lift_off": tail,
        "force_std": kt * np.sqrt(np.maximum(second, 0.0)),
        "alpha": alpha,
    }
