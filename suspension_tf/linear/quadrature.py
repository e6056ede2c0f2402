"""Responses of arrays of linear quarter cars to a road given as a tabulated spectrum.

A measured road's spectrum is not rational, so there is no closed form and no Lyapunov
equation: each variance is ``∫ |H(j2πf)|² G(f) df`` over a frequency grid (f in Hz, G the
one-sided temporal displacement PSD of the road in m²/Hz, trapezoidal weights in Hz). With
``c(s) = λ s + k`` and ``D(s) = (m1 s² + kt)(m2 s² + c) + c m2 s²`` (Eq. 24), the transfer
functions from the road displacement are ``zs = kt c / D``, ``zu = kt (m2 s² + c) / D``, so
``z2 = zu - zs = kt m2 s² / D`` and ``z1 = zr - zu = (m1 s² (m2 s² + c) + c m2 s²) / D``.
"""

from __future__ import annotations

import math

import numpy as np

from .weighting import frequency_weighting

__all__ = ["tabulated_deflection_variances", "tabulated_rms"]


def _responses(m1, m2, kt, k, lam, f):
    """Transfer functions (designs × frequencies) of z2, s z2, s² zs and z1 from the road."""
    s = 2j * math.pi * np.asarray(f, dtype=float)[None, :]
    m1, m2, kt, k, lam = (np.asarray(v, dtype=float)[:, None] for v in (m1, m2, kt, k, lam))
    c = lam * s + k
    s2 = s * s
    d = (m1 * s2 + kt) * (m2 * s2 + c) + c * m2 * s2
    z2 = kt * m2 * s2 / d
    return {
        "suspension_deflection": z2,
        "suspension_velocity": s * z2,
        "body_acceleration": kt * c * s2 / d,
        "tire_deflection": (m1 * s2 * (m2 * s2 + c) + c * m2 * s2) / d,
    }


def tabulated_deflection_variances(m1, m2, kt, k, lam, grid):
    """Variances of the suspension deflection (m²) and its velocity (m²/s²), arrays.

    ``grid`` is ``(f, weights, G)``: frequencies (Hz), quadrature weights (Hz) and the road's
    one-sided temporal displacement PSD (m²/Hz) on them.
    """
    f, w, g = grid
    h = _responses(m1, m2, kt, k, lam, f)
    wg = (w * g)[None, :]
    var_z = np.sum(np.abs(h["suspension_deflection"]) ** 2 * wg, axis=1)
    var_v = np.sum(np.abs(h["suspension_velocity"]) ** 2 * wg, axis=1)
    return var_z, var_v


def tabulated_rms(m1, m2, kt, k, lam, gravity, grid):
    """RMS of the responses of :data:`~suspension_tf.linear.metrics.RMS_NAMES` (m/s², m, m/s,
    m, 1, m/s²) of arrays of cars on a tabulated road spectrum.

    Examples
    --------
    >>> import numpy as np
    >>> from suspension_tf import ISO8608Road
    >>> road = ISO8608Road("C", model="white")
    >>> f = np.geomspace(1e-3, 1e3, 20001); w = np.gradient(f)
    >>> r = tabulated_rms([650.0], [3250.0], [7.8e5], [2.7e5], [3e4], [9.81],
    ...                   (f, w, road.temporal_psd(f)))
    >>> round(float(r["body_acceleration"][0]), 3)  # m/s²
    1.254
    """
    f, w, g = grid
    h = _responses(m1, m2, kt, k, lam, f)
    wg = (w * g)[None, :]
    out = {name: np.sqrt(np.sum(np.abs(v) ** 2 * wg, axis=1)) for name, v in h.items()}
    load = np.asarray(kt, dtype=float) / ((np.asarray(m1) + np.asarray(m2)) * np.asarray(gravity))
    out["relative_dynamic_load"] = load * out["tire_deflection"]
    wk = np.abs(frequency_weighting(f, "k"))[None, :] ** 2
    out["weighted_body_acceleration"] = np.sqrt(
        np.sum(np.abs(h["body_acceleration"]) ** 2 * wk * wg, axis=1)
    )
    return out
