"""The responses of the linear quarter car and its transfer polynomials (Eq. 25–26).

The lowest piece of the linear layer: the names and units of the responses, the paper's
characteristic parameters (ξe, γ, μ, ωt) and the numerators and denominator of Eq. 25–26, on
which the spectra, the closed forms and the state-space car all build.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import check_positive
from ..model.suspension import STANDARD_GRAVITY

__all__ = [
    "DISPLACEMENT_OUTPUTS",
    "RESPONSES",
    "RESPONSE_UNITS",
    "DimensionlessParameters",
    "transfer_polynomials",
]

RESPONSES = (
    "body_acceleration",
    "suspension_deflection",
    "suspension_velocity",
    "tire_deflection",
    "relative_dynamic_load",
)
"""The five stationary responses: m/s², m, m/s, m and dimensionless (tire force / (m1+m2) g)."""

DISPLACEMENT_OUTPUTS = ("unsprung_displacement", "sprung_displacement")
"""Absolute displacements zu and zs, m (stationary only for a road of finite variance)."""

RESPONSE_UNITS = {
    "body_acceleration": "m/s²",
    "suspension_deflection": "m",
    "suspension_velocity": "m/s",
    "tire_deflection": "m",
    "relative_dynamic_load": "1",
    "unsprung_displacement": "m",
    "sprung_displacement": "m",
}


@dataclass(frozen=True)
class DimensionlessParameters:
    """The paper's characteristic parameters (Section V).

    Parameters
    ----------
    damping_ratio : float
        ξe = λ / (2 m2 ω0), dimensionless.
    frequency_ratio : float
        γ = ω0 / ωt with ω0 = sqrt(k/m2), dimensionless.
    mass_ratio : float
        μ = m2 / m1, dimensionless.
    tire_frequency : float
        ωt = sqrt(kt / m1), rad/s.
    """

    damping_ratio: float
    frequency_ratio: float
    mass_ratio: float
    tire_frequency: float

    def __post_init__(self):
        check_positive("damping_ratio", self.damping_ratio)
        check_positive("frequency_ratio", self.frequency_ratio)
        check_positive("mass_ratio", self.mass_ratio)
        check_positive("tire_frequency", self.tire_frequency, "rad/s")

    @property
    def body_frequency(self) -> float:
        """ω0 = γ ωt, rad/s."""
        return self.frequency_ratio * self.tire_frequency


def transfer_polynomials(p: DimensionlessParameters, gravity: float = STANDARD_GRAVITY):
    """Numerators and common denominator of Eq. 25–26 (road displacement input).

    Transcribes the paper's transfer functions in (ξe, γ, μ, ωt); they were re-derived from
    Eq. 24 (see ``tests/test_quarter_car.py``). Coefficients are in descending powers of s.

    Returns
    -------
    dict
        ``{name: numerator}`` for the five responses and the two displacements, and
        ``"denominator"``: D(s).
    """
    xi, g, mu, wt = p.damping_ratio, p.frequency_ratio, p.mass_ratio, p.tire_frequency
    # Eq. 25: D(S)
    den = np.array(
        [
            1.0,
            2 * g * xi * wt * (1 + mu),
            (1 + g**2 + mu * g**2) * wt**2,
            2 * g * xi * wt**3,
            g**2 * wt**4,
        ]
    )
    h_z1 = np.array([1.0, 2 * g * xi * wt * (1 + mu), g**2 * wt**2 * (1 + mu), 0.0, 0.0])
    h_zu = wt**2 * np.array([0.0, 0.0, 1.0, 2 * g * xi * wt, g**2 * wt**2])
    h_z2 = np.array([0.0, 0.0, wt**2, 0.0, 0.0])
    h_zs = g * wt**3 * np.array([0.0, 0.0, 0.0, 2 * xi, g * wt])
    h_acc = g * wt**3 * np.array([0.0, 2 * xi, g * wt, 0.0, 0.0])  # S² H_zs
    h_vel = np.array([0.0, wt**2, 0.0, 0.0, 0.0])  # S H_z2
    h_load = wt**2 / ((1 + mu) * gravity) * h_z1  # Eq. 26
    return {
        "body_acceleration": h_acc,
        "suspension_deflection": h_z2,
        "suspension_velocity": h_vel,
        "tire_deflection": h_z1,
        "relative_dynamic_load": h_load,
        "unsprung_displacement": h_zu,
        "sprung_displacement": h_zs,
        "denominator": den,
    }
