"""The spectrum of a measured profile, its ISO 8608 fit and class, and synthetic profiles.

Convention throughout: Gd(n) is the **one-sided spatial displacement PSD**, m³ (m² per
cycle/m), of the spatial frequency n in **cycles/m**, as ISO 8608 reports it; its integral
over n from 0 to ∞ is the profile's variance (m²).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.signal
import scipy.stats

from ..errors import ParameterError, SuspensionTFWarning
from .iso8608 import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES
from .sampling import checked_samples, is_regular, regular_samples

__all__ = [
    "ISO8608_BAND",
    "ISO8608Fit",
    "ProfileSpectrum",
    "fit_iso8608",
    "profile_psd",
    "road_class_of",
]

ISO8608_BAND = (0.011, 2.83)
"""The spatial frequencies ISO 8608 fits over, cycles/m."""


def road_class_of(roughness: float) -> str:
    """The ISO 8608 class (A–H) of a roughness Gd(n0) in m³, from the class limits.

    Each class spans a factor 4 around its geometric mean (``ROAD_CLASSES``): A below
    32e-6 m³, B 32e-6 to 128e-6, ..., H above 131072e-6.

    Examples
    --------
    >>> road_class_of(256e-6), road_class_of(31e-6), road_class_of(1.0)
    ('C', 'A', 'H')
    """
    g = float(roughness)
    if not (math.isfinite(g) and g > 0.0):
        raise ParameterError(f"roughness must be a positive PSD level in m³, got {roughness!r}")
    for letter, mean in ROAD_CLASSES.items():
        if g < 2.0 * mean:
            return letter
    return "H"


@dataclass(frozen=True)
class ProfileSpectrum:
    """A profile's one-sided spatial displacement PSD.

    Attributes
    ----------
    spatial_frequency : ndarray
        n, cycles/m (from 0 to the Nyquist frequency 1/(2 spacing)).
    psd : ndarray
        Gd(n), m³ (one-sided, spatial: m² per cycle/m).
    segment_length : float
        Welch segment length, m (the resolution is 1/segment_length cycles/m).
    spacing : float
        Sample spacing of the (regular) profile analysed, m.
    interpolated : bool
        True when an irregular profile was interpolated onto that regular spacing.
    length : float
        The profile's length, m.
    """

    spatial_frequency: np.ndarray
    psd: np.ndarray
    segment_length: float
    spacing: float
    interpolated: bool
    length: float

    @property
    def resolved_band(self) -> tuple[float, float]:
        """The band the estimate resolves within ISO 8608's, cycles/m: from three Welch bins
        (the lowest ones carry the detrending and the window) to 60 % of the Nyquist
        frequency (above it, what the profilometer's anti-alias filter and the interpolation
        between samples leave)."""
        lo = max(ISO8608_BAND[0], 3.0 / self.segment_length)
        hi = min(ISO8608_BAND[1], 0.3 / self.spacing)
        return lo, hi


def profile_psd(profile, segment_length: float | None = None,
                detrend: str = "linear", window: str = "hann") -> ProfileSpectrum:  # fmt: skip
    """One-sided spatial displacement PSD Gd(n) of a profile by Welch's method, m³.

    Parameters
    ----------
    profile : RoadProfile
        Regular spacing, or irregular (then interpolated linearly onto its median spacing,
        with a :class:`~suspension_tf.SuspensionTFWarning` that says so).
    segment_length : float, optional
        Welch segment length, m; default a quarter of the profile (so that 7 half-overlapping
        segments are averaged), at most 300 m (resolution 1/300 cycles/m).
    detrend : {"linear", "constant"}, optional
        Detrending of each segment.
    window : str, optional
        Window of each segment (scipy.signal.get_window).

    Returns
    -------
    ProfileSpectrum

    Examples
    --------
    >>> from suspension_tf.road.synthesis import synthetic_profile
    >>> p = synthetic_profile(256e-6, length=1000.0, spacing=0.25, seed=1)
    >>> s = profile_psd(p)
    >>> s.segment_length, round(float(s.spatial_frequency[1]), 4)  # m, cycles/m
    (250.0, 0.004)
    """
    if not (hasattr(profile, "distance") and hasattr(profile, "elevation")):
        raise ParameterError(f"profile must be a RoadProfile, got {type(profile).__name__}")
    x, y = checked_samples(profile.distance, profile.elevation)
    interpolated = not is_regular(x)
    x, y = regular_samples(x, y)
    h = float(x[1] - x[0])
    length = float(x[-1] - x[0])
    if interpolated:
        warnings.warn(
            SuspensionTFWarning(
                f"the profile's spacing is irregular: its PSD is estimated on the profile "
                f"interpolated linearly to a regular spacing of {h:.4g} m"
            ),
            stacklevel=2,
        )
    if segment_length is None:
        segment_length = min(0.25 * length, 300.0)
    seg = float(segment_length)
    nper = round(seg / h)
    if not (math.isfinite(seg) and seg > 0.0) or nper < 16:
        raise ParameterError(
            f"segment_length must span at least 16 samples of {h:.4g} m, got {segment_length!r}"
        )
    if nper > y.size:
        raise ParameterError(
            f"segment_length = {seg:g} m is longer than the profile ({length:g} m)"
        )
    n, gd = scipy.signal.welch(y, fs=1.0 / h, window=window, nperseg=nper,
                               noverlap=nper // 2, detrend=detrend, scaling="density")  # fmt: skip
    return ProfileSpectrum(n, gd, nper * h, h, interpolated, length)


@dataclass(frozen=True)
class ISO8608Fit:
    """The ISO 8608 fit Gd(n) = Gd(n0) (n/n0)^-w of a profile's spectrum.

    Attributes
    ----------
    roughness : float
        Gd(n0) at n0 = 0.1 cycles/m, m³.
    waviness : float
        w, dimensionless (ISO 8608's classes take w = 2); below and above n0 for the two-slope
        fit: ``waviness_low`` and ``waviness_high``.
    road_class : str
        The class (A–H) of ``roughness``.
    band : (float, float)
        Spatial frequencies fitted over, cycles/m.
    centres, band_psd : ndarray
        The octave bands' geometric centres (cycles/m) and mean Gd in each (m³): the points
        fitted.
    roughness_interval, waviness_interval : (float, float)
        95 % confidence intervals of the fit (least squares on the band averages).
    r_squared : float
        Fraction of the variance of log Gd over the bands that the fit explains.
    waviness_low, waviness_high : float or None
        The two-slope fit's w below and above n0 (None unless asked for).
    """

    roughness: float
    waviness: float
    road_class: str
    band: tuple
    centres: np.ndarray
    band_psd: np.ndarray
    roughness_interval: tuple
    waviness_interval: tuple
    r_squared: float
    waviness_low: float | None = None
    waviness_high: float | None = None

    def psd(self, spatial_frequency):
        """The fitted Gd(n), m³, at n in cycles/m."""
        n = np.asarray(spatial_frequency, dtype=float) / REFERENCE_SPATIAL_FREQUENCY
        if self.waviness_low is None:
            return self.roughness * n ** (-self.waviness)
        return self.roughness * np.where(n <= 1.0, n ** (-self.waviness_low),
                                         n ** (-self.waviness_high))  # fmt: skip


def octave_bands(band):
    """Octave bands centred on n0 2^k (cycles/m) lying wholly inside ``band``: (lo, centre, hi)."""
    n0 = REFERENCE_SPATIAL_FREQUENCY
    lo, hi = band
    k = np.arange(math.floor(math.log2(lo / n0)) - 1, math.ceil(math.log2(hi / n0)) + 2)
    centres = n0 * 2.0 ** k.astype(float)
    edges_lo, edges_hi = centres / math.sqrt(2.0), centres * math.sqrt(2.0)
    keep = (edges_lo >= lo * (1 - 1e-12)) & (edges_hi <= hi * (1 + 1e-12))
    return edges_lo[keep], centres[keep], edges_hi[keep]


def fit_iso8608(spectrum: ProfileSpectrum, band=None, waviness: float | None = None,
                two_slope: bool = False) -> ISO8608Fit:  # fmt: skip
    """Fit ISO 8608's Gd(n0) (n/n0)^-w to a profile's spectrum, and give its class.

    As ISO 8608 recommends: the PSD is averaged over octave bands (centres n0 2^k, k integer)
    and log Gd is fitted by least squares against log(n/n0) at the bands' geometric centres.

    Parameters
    ----------
    spectrum : ProfileSpectrum
    band : (float, float), optional
        Spatial frequencies to fit over, cycles/m; default the band the spectrum resolves
        within ISO 8608's 0.011–2.83 cycles/m.
    waviness : float, optional
        Fix w (ISO 8608's classes take 2) and fit only Gd(n0).
    two_slope : bool, optional
        Also fit separate slopes below and above n0 (with a common Gd(n0)).

    Returns
    -------
    ISO8608Fit

    Examples
    --------
    >>> from suspension_tf.road.synthesis import synthetic_profile
    >>> p = synthetic_profile(256e-6, length=2000.0, spacing=0.25, seed=2)
    >>> fit = p.fit_iso8608()
    >>> fit.road_class, abs(fit.waviness - 2.0) < 0.1
    ('C', True)
    """
    if not isinstance(spectrum, ProfileSpectrum):
        raise ParameterError(f"spectrum must be a ProfileSpectrum, got {type(spectrum).__name__}")
    band = spectrum.resolved_band if band is None else tuple(float(b) for b in band)
    lo_e, centres, hi_e = octave_bands(band)
    n, gd = spectrum.spatial_frequency, spectrum.psd
    means, kept, bins = [], [], []
    for a, c, b in zip(lo_e, centres, hi_e):
        sel = (n >= a) & (n < b)
        if sel.sum() >= 1:
            means.append(float(np.mean(gd[sel])))
            kept.append(c)
            bins.append(int(sel.sum()))
    need = 1 if waviness is not None else (3 if two_slope else 2)
    if len(kept) < need + 1:
        raise ParameterError(
            f"the band {band[0]:.4g}-{band[1]:.4g} cycles/m holds {len(kept)} whole octave "
            f"band(s) of the spectrum; the fit needs at least {need + 1}: use a longer profile "
            "(or a longer segment_length) or a wider band"
        )
    centres, means = np.array(kept), np.array(means)
    xlog = np.log10(centres / REFERENCE_SPATIAL_FREQUENCY)
    ylog = np.log10(means)
    # a band's mean of M Welch bins has a log variance ~ 1/M: weight each band by its bins
    weight = np.array(bins, dtype=float)
    g0, w, g_ci, w_ci, r2 = _line_fit(xlog, ylog, weight, waviness)
    lowhigh = (None, None)
    if two_slope:
        lowhigh = _two_slope(xlog, ylog, weight)
    return ISO8608Fit(g0, w, road_class_of(g0), band, centres, means, g_ci, w_ci, r2,
                      *lowhigh)  # fmt: skip


def _line_fit(xlog, ylog, weight, waviness):
    """log10 Gd = log10 Gd(n0) - w log10(n/n0) by weighted least squares, 95 % intervals."""
    m = xlog.size
    sw = np.sqrt(weight)
    if waviness is None:
        design = np.column_stack([np.ones(m), -xlog])
    else:
        design = np.ones((m, 1))
        ylog = ylog + float(waviness) * xlog
    coef, *_ = np.linalg.lstsq(design * sw[:, None], ylog * sw, rcond=None)
    resid = ylog - design @ coef
    dof = m - design.shape[1]
    s2 = float(weight @ resid**2) / dof if dof > 0 else 0.0
    cov = s2 * np.linalg.inv((design * weight[:, None]).T @ design)
    t = float(scipy.stats.t.ppf(0.975, dof)) if dof > 0 else math.inf
    mean = float(weight @ ylog / weight.sum())
    ss_tot = float(weight @ (ylog - mean) ** 2)
    r2 = 1.0 - float(weight @ resid**2) / ss_tot if ss_tot > 0 else 1.0
    c = float(coef[0])
    se_c = math.sqrt(cov[0, 0])
    g_ci = (10.0 ** (c - t * se_c), 10.0 ** (c + t * se_c))
    if waviness is not None:
        w = float(waviness)
        return 10.0**c, w, g_ci, (w, w), r2
    w, se_w = float(coef[1]), math.sqrt(cov[1, 1])
    return 10.0**c, w, g_ci, (w - t * se_w, w + t * se_w), r2


def _two_slope(xlog, ylog, weight):
    """ISO 8608's two-slope fit: slopes w1 (n <= n0) and w2 (n > n0), a common Gd(n0)."""
    below = xlog <= 0.0
    if below.sum() < 1 or (~below).sum() < 1:
        raise ParameterError("the two-slope fit needs octave bands both below and above n0")
    design = np.column_stack([np.ones(xlog.size), -xlog * below, -xlog * ~below])
    sw = np.sqrt(weight)
    coef, *_ = np.linalg.lstsq(design * sw[:, None], ylog * sw, rcond=None)
    return float(coef[1]), float(coef[2])
