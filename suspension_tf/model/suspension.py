"""The nonlinear hydropneumatic quarter car: masses, tire and a :class:`~.strut.Strut`."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import ParameterError, check_nonnegative, check_positive
from .damper_table import DamperTable
from .strut import Strut, orifice_coefficient

TIRE_CONTACTS = ("bilateral", "unilateral")
"""The tire models: one that pulls the wheel down as well as pushing, one that only pushes."""

__all__ = ["PAPER_GAS_PRESSURE", "STANDARD_GRAVITY", "HydropneumaticSuspension"]

_STRUT_FIELDS = (
    "piston_area", "gas_volume", "polytropic_index", "hydraulic_damping", "friction_force",
    "compression_damping", "rebound_damping", "damper_table", "bump_stop_compression",
    "bump_stop_extension", "bump_stop_stiffness",
)  # fmt: skip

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
    tire_damping : float, optional
        Tire damping ct, N·s/m (0, the default: the paper's tire): the tire force is
        ``kt z1 + ct ż1``. The relative dynamic load stays the elastic part ``kt z1``.
    tire_contact : {"bilateral", "unilateral"}, optional
        ``"bilateral"`` (the paper's tire, the default) pulls the wheel down when the road
        falls away; ``"unilateral"`` can only push: the tire force kt z1 + (m1 + m2) g never
        goes below zero, and the wheel leaves the road (needs ``tire_damping=0``).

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
    tire_damping: float = 0.0
    tire_contact: str = "bilateral"

    strut: Strut = field(init=False, repr=False, compare=False)
    """The strut alone, built from this car's strut fields (its static load is ``m2 g``)."""

    def __post_init__(self):
        for name, unit in (
            ("sprung_mass", "kg"),
            ("unsprung_mass", "kg"),
            ("tire_stiffness", "N/m"),
        ):
            object.__setattr__(self, name, check_positive(name, getattr(self, name), unit))
        object.__setattr__(
            self, "tire_damping", check_nonnegative("tire_damping", self.tire_damping, "N·s/m")
        )
        if self.tire_contact not in TIRE_CONTACTS:
            raise ParameterError(
                f"tire_contact must be one of {', '.join(TIRE_CONTACTS)}, got {self.tire_contact!r}"
            )
        if self.tire_contact == "unilateral" and self.tire_damping > 0.0:
            raise ParameterError(
                f"tire_contact='unilateral' with tire_damping = {self.tire_damping:g} N·s/m: a "
                "unilateral tire is modelled undamped; give tire_damping=0"
            )
        strut = Strut(**{f: getattr(self, f) for f in _STRUT_FIELDS})
        object.__setattr__(self, "gravity", check_positive("gravity", self.gravity, "m/s²"))
        for f in _STRUT_FIELDS:  # the strut's validated values (floats) stand for the inputs
            object.__setattr__(self, f, getattr(strut, f))
        object.__setattr__(self, "strut", strut)

    @classmethod
    def from_strut(cls, strut: Strut, *, sprung_mass: float, unsprung_mass: float,
                   tire_stiffness: float, gravity: float = STANDARD_GRAVITY,
                   tire_contact: str = "bilateral"):  # fmt: skip
        """The quarter car of ``strut`` under a sprung mass m2 (kg), on a wheel m1 (kg), kt (N/m).

        Examples
        --------
        >>> car = HydropneumaticSuspension.from_strut(Strut.paper(), sprung_mass=3250.0,
        ...     unsprung_mass=650.0, tire_stiffness=7.8e5)
        >>> car == HydropneumaticSuspension.paper()
        True
        """
        if not isinstance(strut, Strut):
            raise ParameterError(f"strut must be a Strut, got {type(strut).__name__}")
        return cls(sprung_mass=sprung_mass, unsprung_mass=unsprung_mass,
                   tire_stiffness=tire_stiffness, gravity=gravity, tire_contact=tire_contact,
                   **{f: getattr(strut, f) for f in _STRUT_FIELDS})  # fmt: skip

    @property
    def static_load(self) -> float:
        """The strut's static load W = m2 g, N."""
        return self.sprung_mass * self.gravity

    @property
    def compression_coefficient(self) -> float:
        """Orifice coefficient in compression Rc, N·s²/m² (``hydraulic_damping`` unless set)."""
        return self.strut.compression_coefficient

    @property
    def rebound_coefficient(self) -> float:
        """Orifice coefficient in rebound Rr, N·s²/m² (``hydraulic_damping`` unless set)."""
        return self.strut.rebound_coefficient

    @property
    def is_paper_strut(self) -> bool:
        """True for the paper's strut: symmetric orifice, no table, no bump stops."""
        return self.strut.is_paper_strut

    def bump_stop_force(self, deflection):
        """Force of the bump stops at ``deflection`` z2 (m), N (0 without stops)."""
        return self.strut.bump_stop_force(deflection)

    def damper_force(self, velocity):
        """Damper force at ``velocity`` ż2 (m/s): orifice, table and friction sign(ż2), N."""
        return self.strut.damper_force(velocity)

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
        r = orifice_coefficient(area, ac, rho, cd)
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
        return self.strut.orifice_area(oil_density, flow_coefficient)

    # --- derived quantities ------------------------------------------------------------------
    @property
    def static_gas_pressure(self) -> float:
        """Equilibrium gas pressure p0 = m2 g / A implied by Eq. 6, Pa."""
        return self.sprung_mass * self.gravity / self.piston_area

    @property
    def gas_limit_deflection(self) -> float:
        """Deflection V0 / A at which the gas volume is exhausted, m."""
        return self.strut.gas_limit_deflection

    @property
    def taylor_coefficients(self) -> tuple[float, float, float]:
        """Taylor coefficients (k1, k2, k3) of F_k at z2 = 0 (Eq. 17), in N/m, N/m², N/m³.

        ``k_j = m2 g (A/V0)**j * n (n+1) ... (n+j-1) / j!``; for n = 1.4 the factors are
        1.4, 1.68 and 1.904 (the paper rounds the last to 1.9).
        """
        return self.strut.taylor_coefficients(self.sprung_mass * self.gravity)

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
        return self.strut.spring_force(deflection, self.static_load)

    def spring_stiffness(self, deflection):
        """Tangent stiffness dF_k/dz2 of the gas spring, N/m; ``inf`` at the gas-volume limit."""
        return self.strut.spring_stiffness(deflection, self.static_load)

    def terminal_velocity(self, deflection):
        """The strut's extension velocity in flight at ``deflection`` z2 (m), m/s (≤ 0).

        Where the tire is off the road the strut's whole force, the static load m2 g
        included, vanishes and the strut extends at this velocity
        (:meth:`~suspension_tf.model.strut.Strut.terminal_velocity`).

        Examples
        --------
        >>> round(float(HydropneumaticSuspension.paper().terminal_velocity(0.0)), 5)
        -0.43299
        """
        return self.strut.terminal_velocity(deflection, self.static_load)

    @property
    def paper_pressure_discrepancy(self) -> float:
        """Ratio of the paper's printed p0 = 5 MPa to the p0 = m2 g / A that Eq. 6 implies."""
        return PAPER_GAS_PRESSURE / self.static_gas_pressure
