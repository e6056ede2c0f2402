"""Realisations of a road's one or two tracks in space, for vehicles that read them axle by axle.

Each track is a stationary Gaussian profile with the road's one-sided spatial PSD Gd(n) (m³;
the filtered model, Eq. 34) sampled every ``spacing`` m, synthesised by harmonic superposition
with random Gaussian amplitudes (ISO 8608's method): frequency n_k = k/L gets cosine and sine
amplitudes of variance Gd(n_k) Δn. Two tracks with coherence c(Ω) (the normalised
cross-spectrum) are built from independent symmetric and antisymmetric parts of variances
(1 + c) Gd Δn / 2 and (1 − c) Gd Δn / 2: left = s + a, right = s − a, so that each track has
Gd and their cross-spectrum is c Gd. Between samples a profile is linear, and every axle reads
that same piecewise-linear profile at its own place: the rear exactly delayed.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.fft

from ..errors import ParameterError
from .iso8608 import ISO8608Road

__all__ = ["track_profiles"]


def track_profiles(road: ISO8608Road, length: float, spacing: float, tracks: int = 1,
                   track_width: float | None = None, rng=None) -> np.ndarray:  # fmt: skip
    """Elevations (m) of one or two tracks at s = 0, h, 2h, … < ``length``: (tracks, samples).

    Parameters
    ----------
    road : ISO8608Road
        Filtered model; its ``coherence`` relates the two tracks.
    length, spacing : float
        Profile length and sample spacing h, m (one period of the synthesis).
    tracks : {1, 2}
    track_width : float, optional
        Distance between the two tracks, m (needed with a partial coherence).
    rng : numpy.random.Generator or int, optional

    Examples
    --------
    >>> z = track_profiles(ISO8608Road("C"), 200.0, 0.05, tracks=2, track_width=1.5, rng=0)
    >>> z.shape
    (2, 4000)
    """
    if road.model != "filtered":
        raise ParameterError("track_profiles needs the filtered road model (a finite variance)")
    if tracks not in (1, 2):
        raise ParameterError(f"tracks must be 1 or 2, got {tracks!r}")
    n = int(scipy.fft.next_fast_len(max(4, math.ceil(length / spacing)), real=True))
    rng = np.random.default_rng(rng)
    k = np.arange(n // 2 + 1)
    total = n * spacing
    freq = k / total  # cycles/m
    var = road.spatial_psd(freq) / total  # Gd(n_k) Δn
    var[0] = 0.0
    if n % 2 == 0:
        var[-1] = 0.0  # the Nyquist bin has no sine part: leave it out
    if tracks == 1:
        return _synthesise(rng, var, n)[None, :]
    coh = road.track_coherence(2.0 * math.pi * freq, 1.0 if track_width is None else track_width)
    if road.track_coherence.kind == "parametric" and track_width is None:
        raise ParameterError("track_width: needed for a partial left/right coherence (m)")
    sym = _synthesise(rng, 0.5 * (1.0 + coh) * var, n)
    anti = _synthesise(rng, 0.5 * (1.0 - coh) * var, n)
    return np.vstack([sym + anti, sym - anti])


def _synthesise(rng, var, n):
    a = rng.standard_normal(var.size) * np.sqrt(var)
    b = rng.standard_normal(var.size) * np.sqrt(var)
    return scipy.fft.irfft(0.5 * n * (a - 1j * b), n=n)
