"""A road given by a measured profile: its measured spectrum drives the frequency domain, the
profile itself the time domain.

At speed v the profile's one-sided spatial PSD Gd(n) (m³, n in cycles/m) becomes the
one-sided temporal PSD ``G(f) = Gd(f/v) / v`` (m²/Hz) of the road under the wheel. The measured
spectrum is not rational, so the responses are integrals over frequency (quadrature), not
closed forms; between Welch bins it is interpolated as a piecewise power law, and outside the
band it resolves it is taken as zero (say so in any report: ``band``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError, check_positive
from .iso8608 import REFERENCE_SPATIAL_FREQUENCY, ISO8608Road
from .profile import RoadProfile
from .spectrum import ISO8608Fit, ProfileSpectrum, fit_iso8608, profile_psd

__all__ = ["MeasuredRoad"]

_GRID = 4000  # frequencies of the quadrature grid


@dataclass(frozen=True)
class MeasuredRoad:
    """A run at constant speed over a measured (or synthetic) profile.

    Parameters
    ----------
    profile : RoadProfile
        The road, m.
    speed : float, optional
        Vehicle speed v, m/s.
    segment_length : float, optional
        Welch segment length of the spectrum, m (see :func:`~.spectrum.profile_psd`).
    band : (float, float), optional
        Spatial frequencies of the measured spectrum used, cycles/m (default: all that the
        Welch estimate gives above zero, up to the Nyquist frequency).

    Examples
    --------
    >>> from suspension_tf.road.synthesis import synthetic_profile
    >>> road = MeasuredRoad(synthetic_profile(256e-6, 2000.0, seed=3), speed=20.0)
    >>> road.fit().road_class  # the ISO 8608 class of its spectrum
    'C'
    >>> iso = road.iso8608()  # the fitted ISO 8608 road (w = 2), one argument away
    """

    profile: RoadProfile
    speed: float = 20.0
    segment_length: float | None = None
    band: tuple | None = None
    spectrum: ProfileSpectrum = field(init=False, repr=False, compare=False)

    # what the engine reads of a road: a measured road is neither model nor convention of ISO 8608
    model = "measured"
    convention = "iso"
    cutoff = 0.0

    def __post_init__(self):
        if not isinstance(self.profile, RoadProfile):
            raise ParameterError(
                f"profile must be a RoadProfile, got {type(self.profile).__name__}"
            )
        object.__setattr__(self, "speed", check_positive("speed", self.speed, "m/s"))
        spectrum = profile_psd(self.profile, segment_length=self.segment_length)
        object.__setattr__(self, "spectrum", spectrum)
        n = spectrum.spatial_frequency
        lo, hi = (n[1], n[-1]) if self.band is None else (float(b) for b in self.band)
        if not (0.0 < lo < hi):
            raise ParameterError(f"band must be 0 < low < high cycles/m, got {self.band!r}")
        object.__setattr__(self, "band", (float(lo), float(hi)))

    # --- spectra -------------------------------------------------------------------------------
    def spatial_psd(self, spatial_frequency):
        """The measured Gd(n), m³ (one-sided, spatial), at n in cycles/m; 0 outside the band.

        Between Welch bins, a piecewise power law (linear in log-log).
        """
        n = np.asarray(spatial_frequency, dtype=float)
        sn, sg = self.spectrum.spatial_frequency[1:], self.spectrum.psd[1:]
        positive = sg > 0.0
        sn, sg = sn[positive], sg[positive]
        lo, hi = self.band
        inside = (n >= max(lo, sn[0])) & (n <= min(hi, sn[-1]))
        out = np.zeros(n.shape)
        out[inside] = np.exp(np.interp(np.log(n[inside]), np.log(sn), np.log(sg)))
        return out

    def temporal_psd(self, frequency):
        """One-sided temporal displacement PSD G(f) = Gd(f/v)/v under the wheel, m²/Hz."""
        f = np.asarray(frequency, dtype=float)
        return self.spatial_psd(f / self.speed) / self.speed

    def quadrature_grid(self):
        """(f in Hz, weights in Hz, G(f) in m²/Hz): the grid the responses are integrated on.

        Log-spaced over the band (at speed v), trapezoidal weights: the response spectra are
        smooth on it, the measured spectrum is a piecewise power law between its bins.
        """
        lo, hi = self.band
        f = np.geomspace(lo * self.speed, hi * self.speed, _GRID)
        w = np.empty_like(f)
        df = np.diff(f)
        w[0], w[-1] = 0.5 * df[0], 0.5 * df[-1]
        w[1:-1] = 0.5 * (df[:-1] + df[1:])
        return f, w, self.temporal_psd(f)

    @property
    def displacement_variance(self) -> float:
        """Variance of the road displacement over the band, m² (the integral of Gd)."""
        _, w, g = self.quadrature_grid()
        return float(np.sum(w * g))

    # --- the idealisation beside it -------------------------------------------------------------
    def fit(self, **kwargs) -> ISO8608Fit:
        """The ISO 8608 fit of the profile's spectrum (see :func:`~.spectrum.fit_iso8608`)."""
        return fit_iso8608(self.spectrum, **kwargs)

    def iso8608(self, **kwargs) -> ISO8608Road:
        """The ISO 8608 road fitted to this profile (w fixed at 2, as the classes take it)."""
        fit = self.fit(waviness=2.0)
        return ISO8608Road(roughness=fit.roughness, speed=self.speed, **kwargs)

    @property
    def velocity_intensity(self) -> float:
        """White-noise intensity W of the fitted ISO road's velocity, m²/s (a starting point)."""
        fit = self.fit(waviness=2.0)
        return 2.0 * math.pi**2 * fit.roughness * REFERENCE_SPATIAL_FREQUENCY**2 * self.speed

    @property
    def roughness_coefficient(self) -> float:
        """Gd(n0) of the fitted ISO road (w = 2), m³."""
        return self.fit(waviness=2.0).roughness

    def describe(self) -> str:
        """One line for reports."""
        name = self.profile.name or "a measured profile"
        lo, hi = self.band
        return (f"{name}: {self.profile.length:.4g} m at {self.profile.spacing:.4g} m spacing, "
                f"its measured spectrum over {lo:.3g}-{hi:.3g} cycles/m, at "
                f"{self.speed:g} m/s")  # fmt: skip
