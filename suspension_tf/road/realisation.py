"""Random road realisations in time: exact discretisations and ISO 8608 sums of sinusoids.

White-noise intensity: in Eq. 34 the road is driven by a white noise ``W(t)``. Here the
driving noise ``w(t)`` always has **unit intensity**, ``E[w(t) w(t+τ)] = δ(τ)`` (two-sided
PSD 1/(2π) per rad/s, one-sided PSD 2 per Hz), and the gain ``sqrt(W)`` with
``W = ISO8608Road.velocity_intensity`` (m²/s) carries the road level. The paper's form
``2π n0 sqrt(Gd v) w`` is the same road with a noise of one-sided PSD 1 per Hz (errata E16).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

from ..errors import ParameterError, check_positive
from .iso8608 import ISO8608Road

__all__ = ["RoadTimeHistory", "road_profile", "road_step_parameters", "sinusoid_profile"]


@dataclass(frozen=True)
class RoadTimeHistory:
    """A sampled road under the wheel.

    Attributes
    ----------
    time : ndarray
        Sample times, s.
    displacement : ndarray
        Road displacement zr, m.
    dt : float
        Sample interval, s.
    description : str
    """

    time: np.ndarray
    displacement: np.ndarray
    dt: float
    description: str = ""

    @property
    def velocity(self):
        """Road velocity by forward differences, m/s (length n - 1)."""
        return np.diff(self.displacement) / self.dt


def road_step_parameters(road: ISO8608Road, dt: float) -> tuple[float, float]:
    """Exact one-step recursion ``zr[k+1] = phi zr[k] + s ξ[k]``, ξ standard normal.

    Filtered model: the Ornstein–Uhlenbeck process of Eq. 34 sampled exactly,
    ``phi = exp(-a dt)``, ``s² = W (1 - phi²) / (2a)``. White model: the Brownian motion
    ``zr = ∫ sqrt(W) w dt``, ``phi = 1``, ``s² = W dt``.

    Returns
    -------
    (phi, s) : tuple of float
        Dimensionless, m.
    """
    dt = check_positive("dt", dt, "s")
    w = road.velocity_intensity
    if road.model == "white":
        return 1.0, math.sqrt(w * dt)
    a = road.cutoff_angular_frequency
    phi = math.exp(-a * dt)
    return phi, math.sqrt(w * -math.expm1(-2.0 * a * dt) / (2.0 * a))


def _samples(duration, dt):
    duration = check_positive("duration", duration, "s")
    dt = check_positive("dt", dt, "s")
    n = duration / dt
    if n > _MAX_SAMPLES:
        raise ParameterError(
            f"duration {duration:g} s at dt = {dt:g} s is {n:.3g} samples, which would need "
            f"{8 * n / 1e9:.3g} GB: use a larger dt or a shorter duration (at most "
            f"{_MAX_SAMPLES:.0e} samples)"
        )
    n = round(n)
    if n < 2:
        raise ParameterError(f"duration {duration} s must span at least 2 steps of dt = {dt} s")
    return n, dt


_MAX_SAMPLES = 5e8


def _rng(seed):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"seed must be a non-negative int, got {seed!r}")
    return np.random.default_rng(int(seed))


def road_profile(road: ISO8608Road, duration: float, dt: float, seed: int = 0) -> RoadTimeHistory:
    """A realisation of ``road``'s excitation model, sampled exactly (not by Euler steps).

    The filtered model is Eq. 34, ``ż_r = -2π n00 v z_r + sqrt(W) w(t)``. Here the white noise
    ``w(t)`` (the paper's ``W(t)``) has unit intensity, ``E[w(t) w(t+τ)] = δ(τ)``, and
    ``W = 2π² Gd(n0) n0² v`` (m²/s) is :attr:`ISO8608Road.velocity_intensity`; the recursion of
    :func:`road_step_parameters` samples it exactly. The filtered model starts from its
    stationary distribution; the white model (a Brownian motion, not stationary) starts at 0.

    Parameters
    ----------
    road : ISO8608Road
    duration : float
        Length, s.
    dt : float
        Sample interval, s.
    seed : int, optional
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    RoadTimeHistory

    Examples
    --------
    >>> from suspension_tf import ISO8608Road
    >>> prof = road_profile(ISO8608Road("C"), duration=10.0, dt=0.01, seed=1)
    >>> prof.displacement.shape
    (1000,)
    """
    n, dt = _samples(duration, dt)
    rng = _rng(seed)
    phi, s = road_step_parameters(road, dt)
    xi = rng.standard_normal(n)
    z = np.empty(n)
    z[0] = 0.0 if road.model == "white" else math.sqrt(road.displacement_variance) * xi[0]
    # z[k] = phi z[k-1] + s xi[k]: a first-order recursion, done by scipy's IIR filter
    z[1:] = lfilter([s], [1.0, -phi], xi[1:], zi=[phi * z[0]])[0]
    return RoadTimeHistory(np.arange(n) * dt, z, dt, road.describe())


def sinusoid_profile(
    road: ISO8608Road,
    duration: float,
    dt: float,
    band: tuple[float, float] = (0.011, 2.83),
    seed: int = 0,
) -> RoadTimeHistory:
    """ISO 8608 sum of sinusoids over a spatial band (ISO 8608 Annex C style).

    ``zr(t) = Σ sqrt(2 G(f_m) Δf) cos(2π f_m t + φ_m)`` with one sinusoid per frequency bin
    ``f_m = m Δf``, ``Δf = 1/duration`` (so the profile does not repeat within ``duration``),
    over the temporal band ``v·band``; G is the road's one-sided temporal PSD (either model)
    and φ_m is uniform on [0, 2π). Its one-sided PSD equals G(f) in the band. Synthesised by an
    inverse FFT.

    Parameters
    ----------
    road : ISO8608Road
    duration, dt : float
        Length and sample interval, s.
    band : (float, float), optional
        Spatial band (n_lo, n_hi), cycles/m; the default is ISO 8608's 0.011–2.83 cycles/m.
        ``v n_hi`` must be below the Nyquist frequency 1/(2 dt).
    seed : int, optional

    Returns
    -------
    RoadTimeHistory

    Examples
    --------
    >>> from suspension_tf import ISO8608Road
    >>> prof = sinusoid_profile(ISO8608Road("C"), duration=20.0, dt=0.005, seed=1)
    >>> prof.displacement.size
    4000
    """
    n, dt = _samples(duration, dt)
    lo, hi = (float(b) for b in band)
    if not (0.0 < lo < hi and math.isfinite(hi)):
        raise ParameterError(f"band must be 0 < n_lo < n_hi (cycles/m), got {band!r}")
    nyquist = 0.5 / dt
    if road.speed * hi >= nyquist:
        raise ParameterError(
            f"band upper edge {hi} cycles/m at {road.speed} m/s is {road.speed * hi:.4g} Hz, at "
            f"or above the Nyquist frequency {nyquist:.4g} Hz of dt = {dt} s: it would alias; "
            f"lower the band or dt"
        )
    rng = _rng(seed)
    df = 1.0 / (n * dt)
    m = np.arange(n // 2 + 1)
    f = m * df
    inside = (f >= road.speed * lo) & (f <= road.speed * hi)
    amp = np.zeros(m.size)
    amp[inside] = np.sqrt(2.0 * road.temporal_psd(f[inside]) * df)
    phase = rng.uniform(0.0, 2.0 * math.pi, m.size)
    # irfft: x[k] = (1/n) Σ X[m] e^{2πimk/n} with Hermitian doubling, so X[m] = n A e^{iφ} / 2
    z = np.fft.irfft(0.5 * n * amp * np.exp(1j * phase), n)
    return RoadTimeHistory(np.arange(n) * dt, z, dt, f"{road.describe()}; sinusoids {lo}-{hi} c/m")
