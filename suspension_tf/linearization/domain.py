"""Where the linearization has been validated: the development grid's box in dimensionless
features, and the check that warns outside it (``outside-validated-domain``).

The box is that of the 33 designs of ``docs/validation_grid.json`` (the development grid of
``docs/validation.md``), on which both closures' accuracy is documented; ``docs/validation.md``
also measures them on a separate test grid, mostly outside it. A test keeps these numbers equal
to the grid's (``tests/test_domain.py``). The features:

* ``mass_ratio`` m2/m1;
* ``frequency_ratio`` sqrt(k/m2) / sqrt(kt/m1), the equivalent body mode against the tire's;
* ``damping_ratio`` λ / (2 sqrt(k m2)) of the equivalent car;
* ``friction_share`` λ3/λ, the friction's part of the equivalent damping;
* ``gas_use`` (|m_z2| + 3 σ_z2) / (V0/A), how far the strokes reach into the gas volume;
* ``tire_load`` the RMS relative dynamic tire load.
"""

from __future__ import annotations

import numpy as np

__all__ = ["VALIDATED_DOMAIN", "domain_features", "outside_domain"]

VALIDATED_DOMAIN = {
    "mass_ratio": (3.1321, 7.9627),
    "frequency_ratio": (0.18211, 0.35856),
    "damping_ratio": (0.26977, 1.738),
    "friction_share": (0.0, 0.55759),
    "gas_use": (0.043585, 0.70312),
    "tire_load": (0.047758, 0.74446),
}
"""(low, high) of each feature over the development grid (5 significant digits)."""

_MARGIN = 0.05  # of each feature's span: the grid's own edge designs are inside


def domain_features(mass_ratio, frequency_ratio, damping_ratio, hydraulic_damping,
                    friction_damping, mean_deflection, deflection_std, gas_limit,
                    relative_dynamic_load) -> dict:  # fmt: skip
    """The features of the module docstring from a result's columns (arrays or scalars)."""
    total = np.asarray(hydraulic_damping) + np.asarray(friction_damping)
    with np.errstate(invalid="ignore", divide="ignore"):
        return {
            "mass_ratio": np.asarray(mass_ratio, dtype=float),
            "frequency_ratio": np.asarray(frequency_ratio, dtype=float),
            "damping_ratio": np.asarray(damping_ratio, dtype=float),
            "friction_share": np.asarray(friction_damping) / total,
            "gas_use": (np.abs(mean_deflection) + 3.0 * np.asarray(deflection_std)) / gas_limit,
            "tire_load": np.asarray(relative_dynamic_load, dtype=float),
        }


def outside_domain(features: dict):
    """Boolean array: the designs with a feature outside the validated box (NaN: not)."""
    out = None
    for name, (lo, hi) in VALIDATED_DOMAIN.items():
        x = np.asarray(features[name], dtype=float)
        span = hi - lo
        with np.errstate(invalid="ignore"):
            bad = (x < lo - _MARGIN * span) | (x > hi + _MARGIN * span)
        out = bad if out is None else out | bad
    return out


def describe_outside(features: dict) -> str:
    """The features of one design (scalars) outside the box, with their value and range."""
    parts = []
    for name, (lo, hi) in VALIDATED_DOMAIN.items():
        x = float(features[name])
        span = hi - lo
        if x < lo - _MARGIN * span or x > hi + _MARGIN * span:
            parts.append(f"{name} = {x:.3g} (validated {lo:.3g}–{hi:.3g})")
    return "; ".join(parts)
