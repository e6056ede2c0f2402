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

The derived closure (``closure="non-gaussian"``) has its own, wider box, ``DERIVED_DOMAIN``
and ``DERIVED_INPUTS``: the designs of docs/derived-closure.md it was measured on.

The same grid in the vehicle's own inputs is ``VALIDATED_INPUTS``: heavy trucks with the
paper's piston, tire and gas (fields the grid did not vary have one value). The warning is
raised by the dimensionless box (a scaled design is the same problem) and names the inputs
that lie outside the grid's as well, so that the user sees how far from a truck the design is.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "DERIVED_DOMAIN",
    "DERIVED_INPUTS",
    "VALIDATED_DOMAIN",
    "VALIDATED_INPUTS",
    "boxes",
    "domain_features",
    "outside_domain",
]

VALIDATED_DOMAIN = {
    "mass_ratio": (3.1321, 7.9627),
    "frequency_ratio": (0.18211, 0.35856),
    "damping_ratio": (0.26977, 1.738),
    "friction_share": (0.0, 0.55759),
    "gas_use": (0.043585, 0.70312),
    "tire_load": (0.047758, 0.74446),
}
"""(low, high) of each feature over the development grid (5 significant digits)."""

VALIDATED_INPUTS = {
    "sprung_mass": (2315.0, 4185.3),
    "unsprung_mass": (461.11, 842.18),
    "tire_stiffness": (7.8e5, 7.8e5),
    "piston_area": (0.0123, 0.0123),
    "gas_volume": (0.0012089, 0.0029675),
    "polytropic_index": (1.4, 1.4),
    "hydraulic_damping": (85778.0, 3.331e5),
    "friction_force": (0.0, 988.87),
    "speed": (10.06, 29.562),
}
"""(low, high) of each input over the development grid, SI units (5 significant digits)."""

VALIDATED_ROAD_CLASSES = ("B", "C", "D", "E")
"""The ISO 8608 classes of the development grid."""

DERIVED_DOMAIN = {
    "mass_ratio": (2.6192, 15.665),
    "frequency_ratio": (0.07023, 0.36607),
    "damping_ratio": (0.26936, 2.2723),
    "friction_share": (0.0, 0.55759),
    "gas_use": (0.028172, 0.39389),
    "tire_load": (0.047771, 0.88738),
}
"""(low, high) of each feature over the designs the derived closure (``closure="non-gaussian"``)
is measured on in docs/derived-closure.md (development grid, the paper's truck with either tire,
test grid), from the Gaussian linearization with the gas law that it starts from; printed by
docs/make_derived_domain.py (5 significant digits)."""

DERIVED_INPUTS = {
    "sprung_mass": (365.85, 5842.8),
    "unsprung_mass": (35.849, 878.42),
    "tire_stiffness": (1.5354e05, 1.4918e06),
    "piston_area": (0.00057757, 0.0123),
    "gas_volume": (6.04e-05, 0.0062613),
    "compression_coefficient": (2547.2, 4.845e05),
    "rebound_coefficient": (7490.8, 8.9917e05),
    "friction_force": (0.0, 1224.3),
    "speed": (10.0, 30.0),
}
"""(low, high) of each input over the same designs, SI units (5 significant digits)."""

DERIVED_ROAD_CLASSES = ("B", "C", "D", "E")

BOXES = {
    "non-gaussian": (
        DERIVED_DOMAIN,
        DERIVED_INPUTS,
        DERIVED_ROAD_CLASSES,
        "docs/derived-closure.md",
    ),
}
"""Per closure: (features box, inputs box, road classes, the doc that measures it); a closure
not named here is measured on the development grid (docs/validation.md)."""


def boxes(closure="gaussian"):
    """(features box, inputs box, road classes, doc) of a closure's validated domain."""
    return BOXES.get(closure, (VALIDATED_DOMAIN, VALIDATED_INPUTS, VALIDATED_ROAD_CLASSES,
                               "docs/validation.md"))  # fmt: skip


_MARGIN = 0.05  # of each feature's span: the grid's own edge designs are inside
_UNITS = {"sprung_mass": "kg", "unsprung_mass": "kg", "tire_stiffness": "N/m",
          "piston_area": "m²", "gas_volume": "m³", "polytropic_index": "",
          "hydraulic_damping": "N·s²/m²", "friction_force": "N", "speed": "m/s",
          "compression_coefficient": "N·s²/m²", "rebound_coefficient": "N·s²/m²"}  # fmt: skip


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


def outside_domain(features: dict, closure: str = "gaussian"):
    """Boolean array: the designs with a feature outside the closure's validated box (NaN:
    not)."""
    out = None
    for name, (lo, hi) in boxes(closure)[0].items():
        x = np.asarray(features[name], dtype=float)
        span = hi - lo
        with np.errstate(invalid="ignore"):
            bad = (x < lo - _MARGIN * span) | (x > hi + _MARGIN * span)
        out = bad if out is None else out | bad
    return out


def describe_outside(features: dict, closure: str = "gaussian") -> str:
    """The features of one design (scalars) outside the closure's box, with their value and
    range."""
    parts = []
    for name, (lo, hi) in boxes(closure)[0].items():
        x = float(features[name])
        span = hi - lo
        if x < lo - _MARGIN * span or x > hi + _MARGIN * span:
            parts.append(f"{name} = {x:.3g} (validated {lo:.3g}–{hi:.3g})")
    return "; ".join(parts)


def describe_inputs_outside(values: dict, closure: str = "gaussian") -> str:
    """The inputs of one design (scalars, SI) outside the development grid's, with its range.

    Examples
    --------
    >>> describe_inputs_outside({"sprung_mass": 400.0, "speed": 20.0})
    'sprung_mass = 400 kg (grid 2.32e+03–4.19e+03 kg)'
    """
    _, box, classes, _ = boxes(closure)
    parts = []
    for name, (lo, hi) in box.items():
        if name not in values:
            continue
        x = float(values[name])
        tol = 5e-5 * max(abs(lo), abs(hi))  # the box's own 5 digits
        if x < lo - tol or x > hi + tol:
            unit = f" {_UNITS[name]}" if _UNITS[name] else ""
            grid = f"{lo:.3g}{unit} only" if lo == hi else f"{lo:.3g}–{hi:.3g}{unit}"
            parts.append(f"{name} = {x:.3g}{unit} (grid {grid})")
    cls = values.get("road_class")
    if isinstance(cls, str) and cls not in classes:
        parts.append(f"road_class = {cls} (grid {', '.join(classes)})")
    return "; ".join(parts)
