"""Synthetic road profiles of a given ISO 8608 spectrum (for tests, examples and checks)."""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from .iso8608 import REFERENCE_SPATIAL_FREQUENCY
from .profile import RoadProfile

__all__ = ["synthetic_profile"]


def synthetic_profile(roughness: float, length: float, spacing: float = 0.25,
                      waviness: float = 2.0, band=(0.011, 2.83), seed=None,
                      name: str = "") -> RoadProfile:  # fmt: skip
    """A Gaussian random profile with the spectrum Gd(n0) (n/n0)^-w over ``band``, m.

    Each spatial frequency n_k = k/L of the band gets independent Gaussian cosine and sine
    amplitudes of variance Gd(n_k) Δn (ISO 8608's method of harmonic superposition with
    random amplitudes), summed by an inverse FFT; outside the band the spectrum is zero.

    Parameters
    ----------
    roughness : float
        Gd(n0) at n0 = 0.1 cycles/m, m³.
    length, spacing : float
        Profile length and spacing, m.
    waviness : float, optional
        w (2 for ISO 8608's classes).
    band : (float, float), optional
        Spatial frequencies present, cycles/m.
    seed : int, optional
        Seed of ``numpy.random.default_rng``.

    Examples
    --------
    >>> p = synthetic_profile(256e-6, length=100.0, seed=0)
    >>> p.spacing, p.distance.size
    (0.25, 400)
    """
    g0 = float(roughness)
    if not (math.isfinite(g0) and g0 > 0.0):
        raise ParameterError(f"roughness must be a positive PSD level in m³, got {roughness!r}")
    length, spacing = float(length), float(spacing)
    if not (math.isfinite(spacing) and spacing > 0.0 and math.isfinite(length)
            and length >= 2.0 * spacing):  # fmt: skip
        raise ParameterError(
            f"length and spacing must be positive with length >= 2 spacing (m), got "
            f"{length!r} and {spacing!r}"
        )
    n_samples = round(length / spacing)
    if n_samples > 5e8:
        raise ParameterError(
            f"a profile of {n_samples:.3g} samples needs {8 * n_samples / 1e9:.3g} GB: "
            "use a coarser spacing or a shorter length"
        )
    total = n_samples * spacing
    k = np.arange(n_samples // 2 + 1)
    n = k / total
    dn = 1.0 / total
    lo, hi = band
    inside = (n >= lo) & (n <= hi) & (k > 0) & (k < n_samples / 2)
    var = np.zeros(n.size)
    var[inside] = g0 * (n[inside] / REFERENCE_SPATIAL_FREQUENCY) ** (-float(waviness)) * dn
    rng = np.random.default_rng(seed)
    a = rng.standard_normal(n.size) * np.sqrt(var)
    b = rng.standard_normal(n.size) * np.sqrt(var)
    spectrum = 0.5 * n_samples * (a - 1j * b)
    y = np.fft.irfft(spectrum, n=n_samples)
    x = spacing * np.arange(n_samples)
    return RoadProfile(x, y, name or f"synthetic Gd(n0) = {g0:.4g} m^3, w = {waviness:g}")
