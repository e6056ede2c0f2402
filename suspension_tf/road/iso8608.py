"""ISO 8608 random road profiles as spectra and as shaping filters.

Conventions
-----------
ISO 8608 states road roughness as a **one-sided spatial displacement PSD** ``Gd(n)`` in m³
(m² per cycle/m), ``Gd(n) = Gd(n0) (n/n0)**-2`` with ``n0 = 0.1`` cycles/m. Driven at speed
``v`` (m/s), the temporal one-sided PSD per Hz is ``G(f) = Gd(f/v)/v = Gd(n0) n0**2 v / f**2``
(m²/Hz) and per rad/s ``G(ω) = G(f)/(2π)`` (m²·s/rad). The variance of any signal is the
integral of its one-sided PSD over ``[0, ∞)``.

Two excitation models are offered:

``"white"``
    the road *velocity* is white noise (Eq. 28 of the paper): the ISO line itself, whose
    displacement has unbounded variance (a Brownian motion).
``"filtered"`` (default)
    the road displacement is first-order filtered white noise (Eq. 34),
    ``Gd(n) = Gd(n0) n0**2 / (n**2 + n00**2)``, with the low cut-off ``n00`` (cycles/m).

``convention="paper"`` reproduces the paper's figures: it integrates the one-sided level over
``(-∞, ∞)`` (Eq. 31), which doubles every variance (errata E11).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from ..errors import ParameterError, check_positive
from .coherence import Coherence, coherence_model

__all__ = [
    "REFERENCE_SPATIAL_FREQUENCY",
    "ROAD_CLASSES",
    "ISO8608Road",
]

REFERENCE_SPATIAL_FREQUENCY = 0.1
"""ISO 8608 reference spatial frequency n0, cycles/m (the paper's 0.01 is a misprint)."""

ROAD_CLASSES = {
    "A": 16e-6,
    "B": 64e-6,
    "C": 256e-6,
    "D": 1024e-6,
    "E": 4096e-6,
    "F": 16384e-6,
    "G": 65536e-6,
    "H": 262144e-6,
}
"""Geometric-mean roughness Gd(n0) of each ISO 8608 class, m³ (one-sided, spatial)."""

_MODELS = ("filtered", "white")
_CONVENTIONS = ("iso", "paper")


@dataclass(frozen=True)
class ISO8608Road:
    """A straight run at constant speed over an ISO 8608 random road.

    Parameters
    ----------
    road_class : str, optional
        ISO 8608 class ``"A"`` … ``"H"``, taken at its geometric-mean roughness. Defaults to
        ``"C"`` unless ``roughness`` is given.
    speed : float, optional
        Vehicle speed v, m/s.
    roughness : float, optional
        Explicit roughness Gd(n0) at n0 = 0.1 cycles/m, m³ (one-sided spatial PSD), instead of a
        class.
    model : {"filtered", "white"}, optional
        Excitation model: first-order filtered noise (Eq. 34) or white road velocity (Eq. 28).
    cutoff : float, optional
        Low cut-off spatial frequency n00 of the filtered model, cycles/m.
    convention : {"iso", "paper"}, optional
        ``"iso"``: ISO 8608's one-sided PSD. ``"paper"``: twice the ISO level, as the paper's
        Eq. 31 effectively uses.
    coherence : str or tuple, optional
        How alike the left and right tracks are (a vehicle on two tracks; see
        :mod:`~suspension_tf.road.coherence`): ``"loehe-zehelein"`` (default: the class's
        preset, uncorrelated for F–H), ``"identical"``, ``"uncorrelated"`` or the parameters
        ``(omega_p, p, a[, w])``. The coherence is the normalised cross-spectrum, not its square.

    Examples
    --------
    >>> road = ISO8608Road("C", speed=20.0)
    >>> road.roughness_coefficient
    0.000256
    >>> round(float(road.temporal_psd(1.0)), 9)  # m²/Hz, one-sided, at 1 Hz
    4.8836e-05
    """

    road_class: str | None = None
    speed: float = 20.0
    roughness: float | None = None
    model: str = "filtered"
    cutoff: float = 0.011
    convention: str = "iso"
    coherence: object = "loehe-zehelein"

    def __post_init__(self):
        if self.road_class is not None and self.roughness is not None:
            raise ParameterError(
                f"give road_class or roughness, not both (got road_class={self.road_class!r}, "
                f"roughness={self.roughness!r})"
            )
        if self.roughness is None:
            cls = "C" if self.road_class is None else self.road_class
            key = str(cls).strip().upper()
            if key not in ROAD_CLASSES:
                raise ParameterError(
                    f"road_class must be one of {', '.join(ROAD_CLASSES)}, got {cls!r}"
                )
            object.__setattr__(self, "road_class", key)
        else:
            check_positive("roughness", self.roughness, "m³")
            object.__setattr__(self, "roughness", float(self.roughness))
        object.__setattr__(self, "speed", check_positive("speed", self.speed, "m/s"))
        object.__setattr__(self, "cutoff", check_positive("cutoff", self.cutoff, "cycles/m"))
        if self.model not in _MODELS:
            raise ParameterError(f"model must be one of {_MODELS}, got {self.model!r}")
        if self.convention not in _CONVENTIONS:
            raise ParameterError(
                f"convention must be one of {_CONVENTIONS}, got {self.convention!r}"
            )
        if isinstance(self.coherence, list):
            object.__setattr__(self, "coherence", tuple(self.coherence))
        coherence_model(self.coherence, self.nearest_class)  # checks it

    @property
    def nearest_class(self) -> str:
        """The ISO 8608 class of the road (the nearest geometric mean for a given roughness)."""
        if self.roughness is None:
            return self.road_class
        g = self.roughness
        return min(ROAD_CLASSES, key=lambda c: abs(math.log(g / ROAD_CLASSES[c])))

    @property
    def track_coherence(self) -> Coherence:
        """The left/right :class:`~suspension_tf.road.coherence.Coherence` of this road."""
        return coherence_model(self.coherence, self.nearest_class)

    # --- levels --------------------------------------------------------------------------------
    @property
    def roughness_coefficient(self) -> float:
        """Gd(n0) at n0 = 0.1 cycles/m, m³ (one-sided spatial displacement PSD)."""
        return ROAD_CLASSES[self.road_class] if self.roughness is None else self.roughness

    @property
    def convention_factor(self) -> float:
        """1 for ISO 8608's one-sided PSD, 2 for the paper's convention."""
        return 1.0 if self.convention == "iso" else 2.0

    @property
    def paper_road_coefficient(self) -> float:
        """The paper's S0 = 2π Gd(n0) n0² v (Eq. 29), m²·rad/s; G(ω) = S0/ω² per rad/s."""
        n0 = REFERENCE_SPATIAL_FREQUENCY
        return 2.0 * math.pi * self.roughness_coefficient * n0**2 * self.speed

    @property
    def velocity_intensity(self) -> float:
        """Intensity W of the white road velocity, m²/s (``E[v(t)v(t+τ)] = W δ(τ)``).

        One-sided per Hz the road velocity PSD is ``(2πf)² G(f) = 4π² Gd(n0) n0² v``, and the
        intensity is half of that: ``W = 2π² Gd(n0) n0² v`` (times 2 in the paper's convention).
        """
        n0 = REFERENCE_SPATIAL_FREQUENCY
        return (
            2.0 * math.pi**2 * self.roughness_coefficient * n0**2 * self.speed
        ) * self.convention_factor

    @property
    def cutoff_angular_frequency(self) -> float:
        """Pole a = 2π n00 v of the filtered model, rad/s (0 for the white model)."""
        return 2.0 * math.pi * self.cutoff * self.speed if self.model == "filtered" else 0.0

    @property
    def displacement_variance(self) -> float:
        """Variance of the road displacement, m²: ``π Gd(n0) n0² / (2 n00)``; inf if white."""
        if self.model == "white":
            return math.inf
        n0 = REFERENCE_SPATIAL_FREQUENCY
        return (
            math.pi * self.roughness_coefficient * n0**2 / (2.0 * self.cutoff)
        ) * self.convention_factor

    # --- spectra -------------------------------------------------------------------------------
    def spatial_psd(self, spatial_frequency):
        """One-sided spatial displacement PSD Gd(n), m³, at n in cycles/m.

        Examples
        --------
        >>> float(ISO8608Road("C", model="white").spatial_psd(0.1))
        0.000256
        """
        n = np.asarray(spatial_frequency, dtype=float)
        n0 = REFERENCE_SPATIAL_FREQUENCY
        gd = self.roughness_coefficient * n0**2
        with np.errstate(divide="ignore"):
            if self.model == "white":
                psd = gd / n**2
            else:
                psd = gd / (n**2 + self.cutoff**2)
        return psd * self.convention_factor

    def temporal_psd(self, frequency):
        """One-sided temporal displacement PSD G(f) of the road under the wheel, m²/Hz.

        Parameters
        ----------
        frequency : array_like
            Temporal frequency f, Hz (f = n v).
        """
        f = np.asarray(frequency, dtype=float)
        return self.spatial_psd(f / self.speed) / self.speed

    def temporal_psd_angular(self, angular_frequency):
        """One-sided temporal displacement PSD G(ω) per rad/s, m²·s/rad: ``G(f)/(2π)``."""
        w = np.asarray(angular_frequency, dtype=float)
        return self.temporal_psd(w / (2.0 * math.pi)) / (2.0 * math.pi)

    def velocity_psd(self, frequency):
        """One-sided temporal PSD of the road velocity, (m/s)²/Hz: ``(2πf)² G(f)``.

        Written without the ``1/f²`` singularity of the displacement PSD, so it is finite at 0.
        """
        f = np.asarray(frequency, dtype=float)
        w = 2.0 * math.pi * f
        a = self.cutoff_angular_frequency
        if not a:
            return np.full_like(f, 2.0 * self.velocity_intensity)
        with np.errstate(over="ignore", divide="ignore"):
            ratio = np.where(w > 0.0, a / np.where(w > 0.0, w, 1.0), np.inf)
            # w²/(w² + a²) as 1/(1 + (a/w)²): no overflow for a large cutoff or speed
            return 2.0 * self.velocity_intensity / (1.0 + ratio * ratio)

    # --- shaping filters -----------------------------------------------------------------------
    def velocity_filter_matrices(self):
        """State-space (A, B, C, D) from unit-intensity white noise w to the road velocity.

        Filtered model (Eq. 34, corrected): ``ż_r = -a z_r + b w`` with ``a = 2π n00 v`` and
        ``b = sqrt(W)``; the velocity output is ``-a z_r + b w``. White model: no state,
        ``ż_r = sqrt(W) w``.
        """
        b = math.sqrt(self.velocity_intensity)
        if self.model == "white":
            return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.array([[b]])
        a = self.cutoff_angular_frequency
        return np.array([[-a]]), np.array([[b]]), np.array([[-a]]), np.array([[b]])

    def shaping_filter(self) -> control.StateSpace:
        """python-control system from unit-intensity white noise to the road.

        Input ``white_noise`` (intensity 1, i.e. ``E[w(t)w(t+τ)] = δ(τ)``); state and first
        output ``road_displacement`` (m), second output ``road_velocity`` (m/s). For the white
        model the state is an integrator (the displacement is a Brownian motion).

        Examples
        --------
        >>> sys = ISO8608Road("C").shaping_filter()
        >>> sys.output_labels
        ['road_displacement', 'road_velocity']
        """
        b = math.sqrt(self.velocity_intensity)
        a = self.cutoff_angular_frequency
        return control.ss(
            [[-a]],
            [[b]],
            [[1.0], [-a]],
            [[0.0], [b]],
            inputs=["white_noise"],
            outputs=["road_displacement", "road_velocity"],
            states=["road_displacement"],
            name="iso8608_road",
        )

    def describe(self) -> str:
        """One line naming the road, its model and its PSD convention."""
        what = f"class {self.road_class}" if self.roughness is None else "explicit roughness"
        conv = (
            "ISO 8608 one-sided PSD"
            if self.convention == "iso"
            else "paper convention (2x ISO one-sided)"
        )
        return (
            f"{what}, Gd(n0)={self.roughness_coefficient:.4g} m^3 at n0=0.1 cycles/m, "
            f"v={self.speed:.4g} m/s ({3.6 * self.speed:.4g} km/h), {self.model} model"
            + (f" (n00={self.cutoff:g} cycles/m)" if self.model == "filtered" else "")
            + f", {conv}"
        )


def road_arrays(flat, model, convention, cutoff):
    """Road-velocity intensity W (m²/s) and filter pole a (rad/s) of arrays of roads.

    ``flat`` holds equal-length arrays ``roughness`` (Gd(n0), m³) and ``speed`` (m/s); ``model``,
    ``convention`` and ``cutoff`` (cycles/m) are as for :class:`ISO8608Road`. The arrays are what
    the batched linearization evaluates; :attr:`ISO8608Road.velocity_intensity` is the scalar form.
    """
    n0 = REFERENCE_SPATIAL_FREQUENCY
    factor = 1.0 if convention == "iso" else 2.0
    intensity = 2.0 * math.pi**2 * flat["roughness"] * n0**2 * flat["speed"] * factor
    if model == "filtered":
        a = 2.0 * math.pi * cutoff * flat["speed"]
    else:  # white; or a measured road, whose fitted ISO W gives only the starting damping
        a = np.zeros_like(intensity)
    return intensity, a
