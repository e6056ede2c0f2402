"""Coherence of the left and right tracks of a road: how alike the two wheel paths are.

Here the coherence is the **normalised cross-spectral density** of the two tracks (not its
square, the "magnitude-squared coherence" of signal processing):
``coh(Ω) = S_LR(Ω) / sqrt(S_LL(Ω) S_RR(Ω))``, Ω the spatial angular frequency in rad/m. Both
tracks have the road's spectrum S, so ``S_LR(Ω) = coh(Ω) S(Ω)``; it is real (the road has no
preferred side) and lies in [0, 1].

The parametric model of Löhe & Zehelein (2005), as Project Chrono's ``RandomSurfaceTerrain``
uses it, for tracks a distance B apart (m)::

    coh(Ω) = (1 + (Ω B^a / Ω_p)^w)^(-p)

with presets per ISO 8608 class fitted to measured roads (Ω_p in rad, p and a dimensionless,
w = 2): A (8.5, 3.5, 1.0), B (5.3, 2.2, 1.0), C (3.0, 1.3, 1.0), D (1.6, 0.8, 1.0),
E (0.8, 0.5, 1.0). Classes F–H have no measurements; their preset is ``"uncorrelated"``.

Long waves are alike on both sides (coh → 1 as Ω → 0), short ones independent (coh → 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["COHERENCE_PRESETS", "Coherence", "coherence_model"]

COHERENCE_PRESETS = {
    "A": (8.5, 3.5, 1.0),
    "B": (5.3, 2.2, 1.0),
    "C": (3.0, 1.3, 1.0),
    "D": (1.6, 0.8, 1.0),
    "E": (0.8, 0.5, 1.0),
}
"""Löhe & Zehelein's (Ω_p in rad, p, a) per ISO 8608 class, with w = 2; F–H: uncorrelated."""

_KINDS = ("identical", "uncorrelated", "loehe-zehelein")


@dataclass(frozen=True)
class Coherence:
    """A left/right track coherence: ``"identical"`` (coh = 1), ``"uncorrelated"`` (coh = 0)
    or ``"parametric"`` ``(1 + (Ω B^a / Ω_p)^w)^(-p)``.

    Examples
    --------
    >>> c = coherence_model("loehe-zehelein", "C")
    >>> round(float(c(1.5, 2.0)), 4)  # Ω = 1.5 rad/m, tracks 2 m apart
    0.4061
    """

    kind: str
    omega_p: float = 0.0
    p: float = 0.0
    a: float = 1.0
    w: float = 2.0

    def __call__(self, spatial_angular_frequency, track_width):
        """coh at Ω (rad/m) for tracks ``track_width`` (m) apart, in [0, 1]."""
        omega = np.asarray(spatial_angular_frequency, dtype=float)
        if self.kind == "identical":
            return np.ones_like(omega)
        if self.kind == "uncorrelated":
            return np.zeros_like(omega)
        x = np.abs(omega) * float(track_width) ** self.a / self.omega_p
        return (1.0 + x**self.w) ** (-self.p)


def coherence_model(coherence, road_class: str | None) -> Coherence:
    """The :class:`Coherence` that ``ISO8608Road(coherence=...)`` names.

    Parameters
    ----------
    coherence : str or tuple
        ``"identical"``, ``"uncorrelated"``, ``"loehe-zehelein"`` (the preset of
        ``road_class``), or the model's parameters ``(omega_p, p, a)`` or
        ``(omega_p, p, a, w)`` (Ω_p in rad, the others dimensionless).
    road_class : str or None
        The road's ISO 8608 class (A–H), which picks the preset.
    """
    if isinstance(coherence, Coherence):
        return coherence
    if isinstance(coherence, str):
        if coherence not in _KINDS:
            raise ParameterError(
                f"coherence must be one of {', '.join(_KINDS)} or (omega_p, p, a[, w]), got "
                f"{coherence!r}"
            )
        if coherence != "loehe-zehelein":
            return Coherence(coherence)
        if road_class not in COHERENCE_PRESETS:
            return Coherence("uncorrelated")  # F–H: no measurements
        return Coherence("parametric", *COHERENCE_PRESETS[road_class])
    try:
        values = [float(v) for v in coherence]
    except (TypeError, ValueError):
        raise ParameterError(
            f"coherence must be a name or (omega_p, p, a[, w]), got {coherence!r}"
        ) from None
    if len(values) not in (3, 4) or not all(math.isfinite(v) and v > 0.0 for v in values):
        raise ParameterError(
            f"coherence parameters (omega_p, p, a[, w]) must be 3 or 4 positive numbers, got "
            f"{coherence!r}"
        )
    return Coherence("parametric", *values)
