"""Physical parameters of the nonlinear hydropneumatic quarter car (Zhang, Cao & Ruan 2018)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError, check_nonnegative, check_positive
from .damper_table import DamperTable

__all__ = ["PAPER_GAS_PRESSURE", "STANDARD_GRAVITY", "HydropneumaticSuspension"]

STANDARD_GRAVITY = 9.80665
"""Standard acceleration of gravity, m/s²."""

PAPER_GAS_PRESSURE = 5.0e6
"""Gas pressure printed in the paper's Table 2, Pa. Inconsistent with Eq. 6 (see errata E3)."""


@dataclass(frozen=True)
class HydropneumaticSuspension:
    """A quarter car with a hydropneumatic strut (Eq. 1–6 of the paper).

    The gas spring force, with suspension deflection ``z2 = zu - zs`` (m, positive in
    compression), is ``F_k = [(V0 / (V0 - A z2))**n - 1] * m2 * g`` (Eq. 6): the static load
    ``m2 g`` is carried by the equilibrium gas pressure ``p0 = m2 g / A``. The orifice gives a
    quadratic damping force ``R ż2 |ż2|`` and the seals a Coulomb friction ``Ff sign(ż2)``.

    Parameters
    ----------
    sprung_mass : float
        Sprung (body) mass m2, kg.
    unsprung_mass : float
        Unsprung (wheel) mass m1, kg.
    tire_stiffness : float
        Tire stiffness kt, N/m.
    piston_area : float
        Equivalent piston area A, m².
    gas_volume : float
        Gas volume at static equilibrium V0, m³.
    polytropic_index : float, optional
        Polytropic index n of the gas, dimensionless, > 1 (1.4: adiabatic nitrogen).
    hydraulic_damping : float, optional
        Quadratic orifice damping coefficient R, N·s²/m².
    friction_force : float, optional
        Coulomb friction force Ff, N (>= 0).
    gravity : float, optional
        Acceleration of gravity g, m/s².
    compression_damping, rebound_damping : float, optional
        Orifice coefficients Rc for ż2 > 0 (compression) and Rr for ż2 < 0 (rebound),
        N·s²/m²: the orifice force is ``Rc ż2²`` in compression and ``-Rr ż2²`` in rebound.
        Each defaults to ``hydraulic_damping`` (the paper's symmetric orifice).
    damper_table : DamperTable, optional
        A measured force–velocity curve, added to the orifice (set ``hydraulic_damping=0``
        for a strut whose whole damper is the table).
    bump_stop_compression, bump_stop_extension : float, optional
        Clearances sc and se from the static position to the compression and the extension
        stop, m (None: no stop on that side). The stop force is ``kb (z2 - sc)`` above sc and
        ``kb (z2 + se)`` below -se.
    bump_stop_stiffness : float, optional
        Stop stiffness kb, N/m (> 0 when a clearance is given).

    Examples
    --------
    >>> s = HydropneumaticSuspension.paper()
    >>> round(s.static_gas_pressure / 1e6, 3)  # MPa; the paper prints 5 MPa
    2.591
    """

    sprung_mass: float
    unsprung_mass: float
    tire_stiffness: float
    piston_area: float
    gas_volume: float
    polytropic_index: float = 1.4
    hydraulic_damping: float = 1.7e5
    friction_force: float = 0.0
    gravity: float = field(default=STANDARD_GRAVITY)
    compression_damping: float | None = None
    rebound_damping: float | None = None
    damper_table: DamperTable | None = None
    bump_stop_compression: float | None = None
    bump_stop_extension: float | None = None
    bump_stop_stiffness: float = 0.0

    def __post_init__(self):
        for name, unit in (
            ("sprung_mass", "kg"),
            ("unsprung_mass", "kg"),
            ("tire_stiffness", "N/m"),
            ("piston_area", "m²"),
            ("gas_volume", "m³"),
            ("gravity", "m/s²"),
        ):
            object.__setattr__(self, name, check_positive(name, getattr(self, name), unit))
        n = check_positive("polytropic_index", self.polytropic_index)
        if n <= 1.0:
            raise ParameterError(f"polytropic_index must be > 1 (1 is isothermal), got {n!r}")
        object.__setattr__(self, "polytropic_index", n)
        for name, unit in (("hydraulic_damping", "N·s²/m²"), ("friction_force", "N")):
            object.__setattr__(self, name, check_nonnegative(name, getattr(self, name), unit))
        optional = (("compression_damping", "N·s²/m²"), ("rebound_damping", "N·s²/m²"),
                    ("bump_stop_compression", "m"), ("bump_stop_extension", "m"))  # fmt: skip
        for name, unit in optional:
            if getattr(self, name) is not None:
                object.__setattr__(self, name, check_nonnegative(name, getattr(self, name), unit))
        kb = check_nonnegative("bump_stop_stiffness", self.bump_stop_stiffness, "N/m")
        object.__setattr__(self, "bump_stop_stiffness", kb)
        has_clearance = (
            self.bump_stop_compression is not None or self.bump_stop_extension is not None
        )
        if has_clearance and kb == 0.0:
            raise ParameterError(
                "bump_stop_stiffness must be > 0 N/m when a bump-stop clearance is given, got 0"
            )
        if kb > 0.0 and not has_clearance:
            raise ParameterError(
                f"bump_stop_stiffness = {kb!r} N/m needs a clearance: give bump_stop_compression "
                "and/or bump_stop_extension (m from the static position)"
            )
        if self.damper_table is not None and not isinstance(self.damper_table, DamperTable):
            raise ParameterError(
                f"damper_table must be a DamperTable, got {type(self.damper_table).__name__}"
            )
        if (self.compression_coefficient == 0.0 and self.rebound_coefficient == 0.0
                and self.friction_force == 0.0 and self.damper_table is None):  # fmt: skip
            raise ParameterError(
                "hydraulic_damping and friction_force are both 0: an undamped suspension has "
                "no stationary response to a random road; give one of them a value > 0"
            )

    @property
    def compression_coefficient(self) -> float:
        """Orifice coefficient in compression Rc, N·s²/m² (``hydraulic_damping`` unless set)."""
        c = self.compression_damping
        return self.hydraulic_damping if c is None else c

    @property
    def rebound_coefficient(self) -> float:
        """Orifice coefficient in rebound Rr, N·s²/m² (``hydraulic_damping`` unless set)."""
        r = self.rebound_damping
        return self.hydraulic_damping if r is None else r

    @property
    def is_paper_strut(self) -> bool:
        """True for the paper's strut: symmetric orifice, no table, no bump stops."""
        return (self.compression_coefficient == self.hydraulic_damping
                and self.rebound_coefficient == self.hydraulic_damping
                and self.damper_table is None and self.bump_stop_stiffness == 0.0)  # fmt: skip

    def bump_stop_force(self, deflection):
        """Force of the bump stops at ``deflection`` z2 (m), N (0 without stops)."""
        z = np.asarray(deflection, dtype=float)
        kb = self.bump_stop_stiffness
        out = np.zeros_like(z)
        if self.bump_stop_compression is not None:
            out = out + np.where(z > self.bump_stop_compression,
                                 kb * (z - self.bump_stop_compression), 0.0)  # fmt: skip
        if self.bump_stop_extension is not None:
            out = out + np.where(z < -self.bump_stop_extension,
                                 kb * (z + self.bump_stop_extension), 0.0)  # fmt: skip
        return out

    def damper_force(self, velocity):
        """Damper force at ``velocity`` ż2 (m/s): orifice, table and friction sign(ż2), N."""
        v = np.asarray(velocity, dtype=float)
        f = np.where(v > 0, self.compression_coefficient, self.rebound_coefficient) * v * np.abs(v)
        if self.damper_table is not None:
            f = f + self.damper_table.force_at(v)
        return f + self.friction_force * np.sign(v)

    @classmethod
    def paper(cls, **changes) -> HydropneumaticSuspension:
        """The heavy vehicle of the paper's Table 2, with R = 1.7e5 N·s²/m² and Ff = 0 N.

        Table 2 swaps the mass labels; here the sprung mass is 3250 kg and the unsprung
        650 kg (errata E2). Keyword arguments override single fields.

        Examples
        --------
        >>> HydropneumaticSuspension.paper(friction_force=500.0).friction_force
        500.0
        """
        values = dict(
            sprung_mass=3250.0,
            unsprung_mass=650.0,
            tire_stiffness=7.8e5,
            piston_area=0.0123,
            gas_volume=0.002,
            polytropic_index=1.4,
            hydraulic_damping=1.7e5,
            friction_force=0.0,
            gravity=STANDARD_GRAVITY,
        )
        values.update(changes)
        return cls(**values)

    @classmethod
    def from_orifice(
        cls,
        *,
        orifice_area: float,
        oil_density: float = 880.0,
        flow_coefficient: float = 0.65,
        **kwargs,
    ) -> HydropneumaticSuspension:
        """Build from the orifice geometry: ``R = (A / (Cd Ac))**2 * rho * A / 2`` (Eq. 5).

        Parameters
        ----------
        orifice_area : float
            Orifice cross-section Ac, m².
        oil_density : float, optional
            Oil density rho, kg/m³.
        flow_coefficient : float, optional
            Discharge coefficient Cd, dimensionless, in (0, 1].
        **kwargs
            The other fields of :class:`HydropneumaticSuspension` (without ``hydraulic_damping``).

        Examples
        --------
        >>> s = HydropneumaticSuspension.from_orifice(
        ...     orifice_area=1e-4, sprung_mass=3250.0, unsprung_mass=650.0,
        ...     tire_stiffness=7.8e5, piston_area=0.0123, gas_volume=0.002)
        >>> round(s.hydraulic_damping)
        193794
        """
        if "hydraulic_damping" in kwargs:
            raise ParameterError("from_orifice derives hydraulic_damping; do not pass it")
        ac = check_positive("orifice_area", orifice_area, "m²")
        rho = check_positive("oil_density", oil_density, "kg/m³")
        cd = check_positive("flow_coefficient", flow_coefficient)
        if cd > 1.0:
            raise ParameterError(f"flow_coefficient must be in (0, 1], got {cd!r}")
        area = check_positive("piston_area", kwargs.get("piston_area"), "m²")
        r = (area / (cd * ac)) ** 2 * rho * area / 2.0
        return cls(hydraulic_damping=r, **kwargs)

    def orifice_area(self, oil_density: float = 880.0, flow_coefficient: float = 0.65) -> float:
        """Orifice cross-section Ac that gives this ``hydraulic_damping`` (Eq. 5 inverted), m².

        ``Ac = (A / Cd) sqrt(ρ A / (2 R))``: the inverse of :meth:`from_orifice`, with the same
        default oil density (880 kg/m³) and discharge coefficient (0.65).

        Examples
        --------
        >>> s = HydropneumaticSuspension.paper()
        >>> s2 = HydropneumaticSuspension.from_orifice(orifice_area=s.orifice_area(),
        ...     sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
        ...     piston_area=0.0123, gas_volume=0.002)
        >>> round(s2.hydraulic_damping / s.hydraulic_damping, 12)
        1.0
        """
        rho = check_positive("oil_density", oil_density, "kg/m³")
        cd = check_positive("flow_coefficient", flow_coefficient)
        if cd > 1.0:
            raise ParameterError(f"flow_coefficient must be in (0, 1], got {cd!r}")
        if self.hydraulic_damping == 0.0:
            return float("inf")
        area = self.piston_area
        return area / cd * (rho * area / (2.0 * self.hydraulic_damping)) ** 0.5

    # --- derived quantities ------------------------------------------------------------------
    @property
    def static_gas_pressure(self) -> float:
        """Equilibrium gas pressure p0 = m2 g / A implied by Eq. 6, Pa."""
        return self.sprung_mass * self.gravity / self.piston_area

    @property
    def gas_limit_deflection(self) -> float:
        """Deflection V0 / A at which the gas volume is exhausted, m."""
        return self.gas_volume / self.piston_area

    @property
    def taylor_coefficients(self) -> tuple[float, float, float]:
        """Taylor coefficients (k1, k2, k3) of F_k at z2 = 0 (Eq. 17), in N/m, N/m², N/m³.

        ``k_j = m2 g (A/V0)**j * n (n+1) ... (n+j-1) / j!``; for n = 1.4 the factors are
        1.4, 1.68 and 1.904 (the paper rounds the last to 1.9).
        """
        n = self.polytropic_index
        w = self.sprung_mass * self.gravity
        a = self.piston_area / self.gas_volume
        return (w * n * a, w * n * (n + 1) / 2 * a**2, w * n * (n + 1) * (n + 2) / 6 * a**3)

    @property
    def linear_stiffness(self) -> float:
        """Small-deflection stiffness k1 = n m2 g A / V0 of the gas spring, N/m."""
        return self.taylor_coefficients[0]

    def spring_force(self, deflection):
        """Gas spring force F_k(z2) of Eq. 6, N; ``inf`` at or beyond the gas-volume limit.

        Parameters
        ----------
        deflection : array_like
            Suspension deflection z2 = zu - zs, m (positive in compression).

        Examples
        --------
        >>> float(HydropneumaticSuspension.paper().spring_force(0.0))
        0.0
        """
        z = np.asarray(deflection, dtype=float)
        ratio = 1.0 - z / self.gas_limit_deflection
        with np.errstate(divide="ignore", invalid="ignore"):
            f = (np.power(ratio, -self.polytropic_index) - 1.0) * self.sprung_mass * self.gravity
        return np.where(ratio > 0.0, f, np.inf)

    def spring_stiffness(self, deflection):
        """Tangent stiffness dF_k/dz2 of the gas spring, N/m; ``inf`` at the gas-volume limit."""
        z = np.asarray(deflection, dtype=float)
        ratio = 1.0 - z / self.gas_limit_deflection
        n = self.polytropic_index
        with np.errstate(divide="ignore", invalid="ignore"):
            k = n * self.sprung_mass * self.gravity / self.gas_limit_deflection
            k = k * np.power(ratio, -n - 1.0)
        return np.where(ratio > 0.0, k, np.inf)

    @property
    def paper_pressure_discrepancy(self) -> float:
        """Ratio of the paper's printed p0 = 5 MPa to the p0 = m2 g / A that Eq. 6 implies."""
        return PAPER_GAS_PRESSURE / self.static_gas_pressure
