"""The International Roughness Index (ASTM E1926): the golden quarter car over a profile.

The golden car, per unit sprung mass: tire k1 = 653 s⁻², suspension k2 = 63.3 s⁻², damper
c = 6 s⁻¹, unsprung/sprung mass μ = 0.15, driven at 80 km/h. With sprung and unsprung
elevations zs, zu and the profile y (m):

    z̈s = -k2 (zs - zu) - c (żs - żu)
    μ z̈u = k2 (zs - zu) + c (żs - żu) - k1 (zu - y)

The IRI is the mean of the rectified slope |żs - żu| / V over the distance travelled, in m/km.

Exact for any spacing: the profile is linear between samples (its slope is constant on each
interval), so each interval has an exact transition in the car's modal coordinates,
``q' = λ q + b y`` with ``y = y_k + r_k t``: ``q_{k+1} = e^{λh} q_k + b (e^{λh} - 1)/λ y_k +
b ((e^{λh} - 1)/λ² - h/λ) r_k``. The standard's steps (ASTM E1926): a 250 mm moving average
where the spacing is shorter, the state started with both masses moving with the profile's
mean slope over its first 11 m, the rectified slope sampled at the end of each interval and
averaged (weighted by the interval's length; for a regular profile that is the standard's plain
mean), over the whole profile and over fixed segments of one run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.integrate

from ..errors import ParameterError
from .sampling import checked_samples

__all__ = ["GOLDEN_CAR", "IRIResult", "golden_car_matrices", "iri", "spectral_iri"]

GOLDEN_CAR = {"k1": 653.0, "k2": 63.3, "c": 6.0, "mu": 0.15, "speed": 80.0 / 3.6}
"""The golden quarter car of ASTM E1926: k1, k2 in s⁻², c in s⁻¹, μ, and its speed in m/s."""

MOVING_AVERAGE_BASE = 0.25
"""Base length of the standard's moving average, m (applied where the spacing is shorter)."""

INITIAL_LENGTH = 11.0
"""Length over which the standard's initial slope is taken, m (0.5 s at 80 km/h)."""

_BLOCK_DECAY = 200.0  # |Re λ| t spanned by one block of the scan: e^200 stays in range


def golden_car_matrices():
    """State space (A, B, C) of the golden car: x = (zs, żs, zu, żu), input y (m), output
    the relative velocity żs - żu (m/s)."""
    k1, k2, c, mu = (GOLDEN_CAR[k] for k in ("k1", "k2", "c", "mu"))
    a = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-k2, -c, k2, c],
                  [0.0, 0.0, 0.0, 1.0],
                  [k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu]])  # fmt: skip
    b = np.array([0.0, 0.0, 0.0, k1 / mu])
    c_out = np.array([0.0, 1.0, 0.0, -1.0])
    return a, b, c_out


@dataclass(frozen=True)
class IRIResult:
    """The IRI of a profile, whole and per segment.

    Attributes
    ----------
    iri : float
        Over the whole profile, m/km.
    segments : tuple of (float, float, float)
        ``(start, end, iri)`` of each fixed segment, m, m and m/km (empty without a segment
        length); the last segment may be shorter.
    length : float
        Distance averaged over, m.
    smoothed : bool
        Whether the 250 mm moving average was applied (spacing shorter than 0.25 m).
    """

    iri: float
    segments: tuple
    length: float
    smoothed: bool


def iri(distance, elevation, segment_length: float | None = None,
        moving_average: bool = True) -> IRIResult:  # fmt: skip
    """International Roughness Index of a profile per ASTM E1926, m/km.

    Parameters
    ----------
    distance, elevation : array_like
        The profile, m (distances strictly increasing; regular or irregular spacing).
    segment_length : float, optional
        Also report the IRI of fixed segments of this length, m (20 m, 100 m, ...), from the
        same run: the car's state carries from one segment into the next.
    moving_average : bool, optional
        Apply the standard's 250 mm moving average where the spacing is shorter (default).

    Returns
    -------
    IRIResult

    Examples
    --------
    >>> import numpy as np
    >>> x = np.arange(0.0, 500.0, 0.25)
    >>> r = iri(x, 2e-3 * np.sin(2 * np.pi * x / 10.0), segment_length=100.0)
    >>> round(r.iri, 2), len(r.segments)  # m/km
    (1.01, 5)
    """
    x, y = checked_samples(distance, elevation)
    if segment_length is not None:
        segment_length = float(segment_length)
        if not (math.isfinite(segment_length) and segment_length > 0.0):
            raise ParameterError(
                f"segment_length must be a positive length in m, got {segment_length!r}"
            )
    origin = float(x[0])  # segments are counted from the profile's start
    x, y, smoothed = _smoothed(x, y, moving_average)
    if x[-1] - x[0] <= INITIAL_LENGTH:
        raise ParameterError(
            f"the IRI needs a profile longer than {INITIAL_LENGTH:g} m (its initialisation "
            f"takes the slope over the first 11 m), got {x[-1] - x[0]:.4g} m"
        )
    u = _relative_velocity(x, y)
    weight = np.diff(x)  # the sample at the end of each interval stands for it
    slope = np.abs(u[1:]) / GOLDEN_CAR["speed"]
    total = 1e3 * float(np.sum(slope * weight) / np.sum(weight))
    segments = ()
    if segment_length is not None:
        which = np.minimum(((x[1:] - origin) // segment_length).astype(np.int64),
                           math.ceil((x[-1] - origin) / segment_length) - 1)  # fmt: skip
        num = np.bincount(which, slope * weight)
        den = np.bincount(which, weight)
        segs = []
        for j in np.flatnonzero(den > 0):
            start = max(origin + j * segment_length, x[0])
            end = min(origin + (j + 1) * segment_length, x[-1])
            segs.append((float(start), float(end), 1e3 * float(num[j] / den[j])))
        segments = tuple(segs)
    return IRIResult(total, segments, float(x[-1] - x[0]), smoothed)


def _smoothed(x, y, moving_average):
    """The standard's 250 mm moving average where the spacing is shorter: (x, y, applied)."""
    step = np.diff(x)
    base = MOVING_AVERAGE_BASE
    if not moving_average or np.median(step) >= base:
        return x, y, False
    regular = np.all(np.abs(step - np.median(step)) <= 1e-6 * np.median(step))
    if regular:
        k = _box_points(float(np.median(step)))
        if k == 1:
            return x, y, False
        # the standard's k-point average, placed at the centre of its window
        ys = np.convolve(y, np.full(k, 1.0 / k), mode="valid")
        xs = 0.5 * (x[: x.size - k + 1] + x[k - 1 :])
        return xs, ys, True
    # irregular: the mean of the piecewise-linear profile over 250 mm, exactly. Where the
    # standard's k-point average spans 250 mm (k h = 0.25 m) the two differ by a relative
    # (π h/L)²/2 at wavelength L (3e-4 at L = 3 m, h = 25 mm)
    width = base
    keep = (x >= x[0] + 0.5 * width) & (x <= x[-1] - 0.5 * width)
    xs = x[keep]
    area = np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * step)])

    def integral(t):  # ∫ from x[0] to t of the piecewise-linear profile
        i = np.clip(np.searchsorted(x, t, side="right") - 1, 0, x.size - 2)
        s = t - x[i]
        slope = (y[i + 1] - y[i]) / step[i]
        return area[i] + y[i] * s + 0.5 * slope * s * s

    ys = (integral(xs + 0.5 * width) - integral(xs - 0.5 * width)) / width
    return xs, ys, True


def _box_points(spacing):
    """Points k of the standard's moving average at this spacing: 0.25 m / h rounded half up
    (the standard's NINT: 2.5 points at 0.1 m are 3), at least 1."""
    return max(1, math.floor(MOVING_AVERAGE_BASE / spacing + 0.5 + 1e-9))


def _relative_velocity(x, y):
    """żs - żu of the golden car at every sample (m/s), started per the standard."""
    a, b, c = golden_car_matrices()
    v = GOLDEN_CAR["speed"]
    lam, vec = np.linalg.eig(a)
    inv = np.linalg.inv(vec)
    bm, cm = inv @ b, c @ vec
    # both of the golden car's modes are underdamped: each conjugate pair contributes twice the
    # real part of one of its modes, so one mode of each pair is enough
    upper = lam.imag > 0.0
    lam, bm, cm, inv = lam[upper], bm[upper], 2.0 * cm[upper], inv[upper]
    y = y - y[0]  # the IRI does not see a constant offset; this keeps the states small
    t = (x - x[0]) / v
    h = np.diff(t)
    rate = np.diff(y) / h
    slope0 = float(np.interp(x[0] + INITIAL_LENGTH, x, y) / INITIAL_LENGTH)
    x0 = np.array([0.0, slope0 * v, 0.0, slope0 * v])  # both masses move with the profile
    q0 = inv @ x0
    zh = lam[None, :] * h[:, None]
    em1 = np.expm1(zh)
    g0 = em1 / lam
    g1 = (em1 - zh) / (lam * lam)  # (e^{λh} - 1)/λ² - h/λ
    drive = bm[None, :] * (g0 * y[:-1, None] + g1 * rate[:, None])
    q = _scan(lam, t, drive, q0)
    return np.real(q @ cm)


def _scan(lam, t, drive, q0):
    """Every q_k of q_{k+1} = e^{λ h_k} q_k + drive_k, mode by mode, block by block.

    In a block starting at s, ``q_k = e^{λ(t_k - t_s)} (q_s + Σ_{m<k} e^{-λ(t_{m+1} - t_s)}
    drive_m)``: a cumulative sum, with blocks short enough that e^{|Re λ| (t - t_s)} stays in
    range.
    """
    n = t.size
    q = np.empty((n, lam.size), dtype=complex)
    q[0] = q0
    rate = float(np.max(-lam.real))
    span = _BLOCK_DECAY / rate if rate > 0 else math.inf
    s = 0
    while s < n - 1:
        e = int(np.searchsorted(t, t[s] + span, side="right"))
        e = min(max(e, s + 2), n)
        dt = t[s + 1 : e] - t[s]
        grow = np.exp(-lam[None, :] * dt[:, None])
        acc = np.cumsum(drive[s : e - 1] * grow, axis=0)
        q[s + 1 : e] = (q[s][None, :] + acc) / grow
        s = e - 1
    return q


def spectral_iri(spatial_psd, moving_average: bool = True, band=(1e-4, 100.0),
                 spacing: float | None = None) -> float:  # fmt: skip
    """The IRI expected on a Gaussian road of a given spectrum, m/km.

    For a Gaussian profile the rectified slope is Gaussian too, so its mean is √(2/π) times
    its standard deviation: ``IRI = 1000 √(2/π) σ_u / V`` with ``σ_u² = ∫ |H_u(j2πnV)|² Gd(n)
    |M(n)|² dn``, H_u the golden car's transfer function from the profile to żs - żu and M the
    250 mm moving average's (``sin(πnb)/(πnb)``).

    Parameters
    ----------
    spatial_psd : callable or ISO8608Road
        One-sided spatial displacement PSD Gd(n), m³, of n in cycles/m.
    moving_average : bool, optional
        Include the 250 mm moving average (as for a profile sampled finer than 0.25 m).
    band : (float, float), optional
        Spatial frequencies of the road's spectrum, cycles/m (zero outside).
    spacing : float, optional
        The IRI of the road *sampled* at this spacing (m), as :func:`iri` computes it: the
        samples' spectrum is the road's folded about multiples of 1/h, smoothed by the
        standard's k-point average (gain ``sin(kπnh)/(k sin(πnh))``) and the linear
        interpolation between samples (gain ``(sin(πnh)/(πnh))²``). At 0.25 m this is some
        4 % below the continuous road's IRI.

    Examples
    --------
    >>> from suspension_tf import ISO8608Road
    >>> round(spectral_iri(ISO8608Road("C")), 2)  # m/km
    8.67
    """
    psd = spatial_psd.spatial_psd if hasattr(spatial_psd, "spatial_psd") else spatial_psd
    lo, hi = (float(v) for v in band)
    if not (0.0 < lo < hi and math.isfinite(hi)):
        raise ParameterError(f"band must be 0 < low < high cycles/m, got {band!r}")
    a, b, c = golden_car_matrices()
    v = GOLDEN_CAR["speed"]
    eye = np.eye(4)
    base = MOVING_AVERAGE_BASE

    def road(n):
        return float(psd(n)) if lo <= n <= hi else 0.0

    if spacing is None:
        seen, top = road, hi

        def smoothing(n):
            arg = math.pi * n * base
            return (math.sin(arg) / arg) ** 2 if moving_average else 1.0
    else:
        h = float(spacing)
        if not (math.isfinite(h) and h > 0.0):
            raise ParameterError(f"spacing must be a positive length in m, got {spacing!r}")
        k = _box_points(h) if moving_average and h < base else 1
        top = 40.0 / h  # the interpolation's images fall off as (πnh)^-4

        def seen(n):  # the samples' spectrum: the road folded about multiples of 1/h
            m = math.floor(n * h + 0.5)
            return sum(road(abs(n - j / h)) for j in range(m - 8, m + 9))

        def smoothing(n):
            arg = math.pi * n * h
            if arg == 0.0:
                return 1.0
            box = math.sin(k * arg) / (k * math.sin(arg)) if k > 1 else 1.0
            return box**2 * (math.sin(arg) / arg) ** 4

    def integrand(log_n):
        n = math.exp(log_n)
        s = 2j * math.pi * n * v
        gain = c @ np.linalg.solve(s * eye - a, b)
        return float(abs(gain) ** 2 * smoothing(n) * seen(n)) * n

    points = None
    if spacing is not None:
        points = [
            math.log(j / float(spacing)) for j in range(1, 40) if lo < j / float(spacing) < top
        ]
    var, _ = scipy.integrate.quad(integrand, math.log(lo), math.log(top), limit=2000,
                                  epsrel=1e-10, points=points)  # fmt: skip
    return 1e3 * math.sqrt(2.0 / math.pi) * math.sqrt(var) / v
