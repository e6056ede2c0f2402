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

from .errors import ParameterError, check_positive
from .road import ISO8608Road

__all__ = ["RoadProfile", "road_profile", "road_step_parameters", "sinusoid_profile"]


@dataclass(frozen=True)
class RoadProfile:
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
    n = int(round(duration / dt))
    if n < 2:
        raise ParameterError(f"duration {duration} s must span at least 2 steps of dt = {dt} s")
    return n, dt


def _rng(seed):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"seed must be a non-negative int, got {seed!r}")
    return np.random.default_rng(int(seed))


def road_profile(road: ISO8608Road, duration: float, dt: float, seed: int = 0) -> RoadProfile:
    """A realisation of ``road``'s excitation model, sampled exactly (not by Euler steps).

    The filtered model starts from its stationary distribution; the white model (a Brownian
    motion, not stationary) starts at 0.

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
    RoadProfile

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
    return RoadProfile(np.arange(n) * dt, z, dt, road.describe())


def sinusoid_profile(
    road: ISO8608Road,
    duration: float,
    dt: float,
    band: tuple[float, float] = (0.011, 2.83),
    components: int | None = None,
    seed: int = 0,
) -> RoadProfile:
    """ISO 8608 sum of sinusoids over a spatial band (Annex C style).

    ``zr(x) = Σ sqrt(2 Gd(n_i) Δn) cos(2π n_i x + φ_i)`` with the ``n_i`` at the centres of
    equal bins of width Δn over ``band`` and φ_i uniform on [0, 2π); x = v t. Its one-sided PSD
    equals ``Gd(n)`` (the road's spatial PSD, for either model) averaged over each bin.

    Parameters
    ----------
    road : ISO8608Road
    duration, dt : float
        Length and sample interval, s.
    band : (float, float), optional
        Spatial band (n_lo, n_hi), cycles/m; the default is ISO 8608's 0.011–2.83 cycles/m.
    components : int, optional
        Number of sinusoids; by default enough that the profile does not repeat within
        ``duration`` (bin width ≤ 1/(v duration)).
    seed : int, optional

    Returns
    -------
    RoadProfile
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
    length = road.speed * n * dt
    if components is None:
        components = max(64, math.ceil((hi - lo) * length))
    if not isinstance(components, int) or components < 1:
        raise ParameterError(f"components must be a positive int, got {components!r}")
    rng = _rng(seed)
    dn = (hi - lo) / components
    centres = lo + dn * (np.arange(components) + 0.5)
    amp = np.sqrt(2.0 * road.spatial_psd(centres) * dn)
    phase = rng.uniform(0.0, 2.0 * math.pi, components)
    x = road.speed * np.arange(n) * dt
    z = np.zeros(n)
    for start in range(0, components, 256):  # bounded memory
        sl = slice(start, start + 256)
        z += (amp[sl, None] * np.cos(2 * math.pi * centres[sl, None] * x + phase[sl, None])).sum(0)
    return RoadProfile(np.arange(n) * dt, z, dt, f"{road.describe()}; sinusoids {lo}-{hi} c/m")
