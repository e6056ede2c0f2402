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

import concurrent.futures
import math
import os

import numpy as np
import scipy.fft

from ..errors import ParameterError
from .iso8608 import ISO8608Road

__all__ = ["track_ensemble", "track_profiles"]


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
    parts, n = _spectrum(road, length, spacing, tracks, track_width)
    return _realise(parts, n, np.random.default_rng(rng))


def track_ensemble(road: ISO8608Road, length: float, spacing: float, rngs, tracks: int = 1,
                   track_width: float | None = None, samples: int | None = None,
                   workers: int | None = None) -> np.ndarray:  # fmt: skip
    """One realisation of the tracks per generator in ``rngs``: (runs, tracks, samples).

    Realisation r is exactly ``track_profiles(road, length, spacing, tracks, track_width,
    rngs[r])`` (its first ``samples`` samples): the spectrum is computed once and the runs are
    synthesised on ``workers`` threads (numpy's generators and scipy's FFT release the GIL),
    so the numbers do not depend on the threads.

    Parameters
    ----------
    road, length, spacing, tracks, track_width
        As in :func:`track_profiles` (m).
    rngs : sequence of numpy.random.Generator, int or SeedSequence
        One per run.
    samples : int, optional
        Keep the first ``samples`` samples of each (all by default).
    workers : int, optional
        Threads (default: the CPU count, at most one per run).

    Examples
    --------
    >>> z = track_ensemble(ISO8608Road("C"), 200.0, 0.05, [1, 2, 3], tracks=2, track_width=1.5)
    >>> z.shape
    (3, 2, 4000)
    >>> bool(np.array_equal(z[1], track_profiles(ISO8608Road("C"), 200.0, 0.05, 2, 1.5, rng=2)))
    True
    """
    parts, n = _spectrum(road, length, spacing, tracks, track_width)
    samples = n if samples is None else min(int(samples), n)
    out = np.empty((len(rngs), tracks, samples))

    def fill(r):
        out[r] = _realise(parts, n, np.random.default_rng(rngs[r]))[:, :samples]

    workers = min(len(rngs), os.cpu_count() or 1) if workers is None else int(workers)
    if workers <= 1 or len(rngs) <= 1:
        for r in range(len(rngs)):
            fill(r)
    else:
        with concurrent.futures.ThreadPoolExecutor(workers) as pool:
            list(pool.map(fill, range(len(rngs))))
    return out


def _spectrum(road, length, spacing, tracks, track_width):
    """The standard deviations of the synthesis' amplitudes: one track's, or the symmetric
    and antisymmetric parts' of two; and the number of samples."""
    if road.model != "filtered":
        raise ParameterError("track_profiles needs the filtered road model (a finite variance)")
    if tracks not in (1, 2):
        raise ParameterError(f"tracks must be 1 or 2, got {tracks!r}")
    n = int(scipy.fft.next_fast_len(max(4, math.ceil(length / spacing)), real=True))
    k = np.arange(n // 2 + 1)
    total = n * spacing
    freq = k / total  # cycles/m
    var = road.spatial_psd(freq) / total  # Gd(n_k) Δn
    var[0] = 0.0
    if n % 2 == 0:
        var[-1] = 0.0  # the Nyquist bin has no sine part: leave it out
    if tracks == 1:
        return (np.sqrt(var),), n
    coh = road.track_coherence(2.0 * math.pi * freq, 1.0 if track_width is None else track_width)
    if road.track_coherence.kind == "parametric" and track_width is None:
        raise ParameterError("track_width: needed for a partial left/right coherence (m)")
    return (np.sqrt(0.5 * (1.0 + coh) * var), np.sqrt(0.5 * (1.0 - coh) * var)), n


def _realise(parts, n, rng):
    waves = [_synthesise(rng, sd, n) for sd in parts]  # in order: symmetric, then antisymmetric
    if len(waves) == 1:
        return waves[0][None, :]
    sym, anti = waves
    return np.vstack([sym + anti, sym - anti])


def _synthesise(rng, sd, n):
    a = rng.standard_normal(sd.size) * sd
    b = rng.standard_normal(sd.size) * sd
    return scipy.fft.irfft(0.5 * n * (a - 1j * b), n=n)
