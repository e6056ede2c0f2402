"""The hydropneumatic strut on its own: gas spring, orifice, damper table, friction, bump stops.

A strut does not know what it carries: its static load W (N) is an argument of the force laws,
not a field, so that one strut can stand at any corner of a vehicle. The gas spring is
charged for that load (static pressure p0 = W / A), which is what makes the vehicle stand level
at rest: ``F_k = [(V0 / (V0 - A z2))**n - 1] W`` (Eq. 6 with W = m2 g for the quarter car).
Deflection z2 (m) and velocity ż2 (m/s) are positive in compression.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, check_nonnegative, check_positive
from .damper_table import DamperTable

__all__ = ["STRUT_FIELD_UNITS", "Strut", "StrutArrays", "orifice_coefficient"]

STRUT_FIELD_UNITS = {
    "piston_area": "m²",
    "gas_volume": "m³",
    "polytropic_index": "1",
    "hydraulic_damping": "N·s²/m²",
    "friction_force": "N",
    "compression_damping": "N·s²/m²",
    "rebound_damping": "N·s²/m²",
    "bump_stop_compression": "m",
    "bump_stop_extension": "m",
    "bump_stop_stiffness": "N/m",
}
"""The numeric fields of a :class:`Strut` and their SI units (``damper_table`` is a table)."""


def orifice_coefficient(piston_area, orifice_area, oil_density=880.0, flow_coefficient=0.65):
    """The quadratic orifice coefficient of Eq. 5, R = (A / (Cd Ac))² ρ A / 2, N·s²/m².

    From Bernoulli's flow through an orifice of area Ac (m²) with discharge coefficient Cd, oil
    density ρ (kg/m³) and piston area A (m²). Arrays broadcast (a sweep over orifice areas).

    Examples
    --------
    >>> round(float(orifice_coefficient(0.0123, 1e-4)))  # N·s²/m²
    193794
    """
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        r = (np.asarray(piston_area) / (np.asarray(flow_coefficient) * np.asarray(orifice_area))
             ) ** 2 * np.asarray(oil_density) * np.asarray(piston_area) / 2.0  # fmt: skip
    if not np.all(np.isfinite(r)):
        raise ParameterError(
            f"the orifice coefficient (A / (Cd Ac))^2 rho A / 2 is not finite for piston area "
            f"{piston_area!r} m², orifice area {orifice_area!r} m², oil density {oil_density!r} "
            f"kg/m³ and flow coefficient {flow_coefficient!r}: Cd Ac is too small"
        )
    return r if np.ndim(r) else float(r)


def _validate(s) -> None:
    """Check and normalise the strut fields of ``s`` (a Strut or a HydropneumaticSuspension)."""
    for name, unit in (("piston_area", "m²"), ("gas_volume", "m³")):
        object.__setattr__(s, name, check_positive(name, getattr(s, name), unit))
    n = check_positive("polytropic_index", s.polytropic_index)
    if n <= 1.0:
        raise ParameterError(f"polytropic_index must be > 1 (1 is isothermal), got {n!r}")
    object.__setattr__(s, "polytropic_index", n)
    for name, unit in (("hydraulic_damping", "N·s²/m²"), ("friction_force", "N")):
        object.__setattr__(s, name, check_nonnegative(name, getattr(s, name), unit))
    for name in ("compression_damping", "rebound_damping", "bump_stop_compression",
                 "bump_stop_extension"):  # fmt: skip
        if getattr(s, name) is not None:
            value = check_nonnegative(name, getattr(s, name), STRUT_FIELD_UNITS[name])
            object.__setattr__(s, name, value)
    kb = check_nonnegative("bump_stop_stiffness", s.bump_stop_stiffness, "N/m")
    object.__setattr__(s, "bump_stop_stiffness", kb)
    has_clearance = s.bump_stop_compression is not None or s.bump_stop_extension is not None
    if has_clearance and kb == 0.0:
        raise ParameterError(
            "bump_stop_stiffness must be > 0 N/m when a bump-stop clearance is given, got 0"
        )
    if kb > 0.0 and not has_clearance:
        raise ParameterError(
            f"bump_stop_stiffness = {kb!r} N/m needs a clearance: give bump_stop_compression "
            "and/or bump_stop_extension (m from the static position)"
        )
    if s.damper_table is not None and not isinstance(s.damper_table, DamperTable):
        raise ParameterError(
            f"damper_table must be a DamperTable, got {type(s.damper_table).__name__}"
        )
    rc = s.hydraulic_damping if s.compression_damping is None else s.compression_damping
    rr = s.hydraulic_damping if s.rebound_damping is None else s.rebound_damping
    if rc == 0.0 and rr == 0.0 and s.friction_force == 0.0 and s.damper_table is None:
        raise ParameterError(
            "hydraulic_damping and friction_force are both 0: an undamped suspension has "
            "no stationary response to a random road; give one of them a value > 0"
        )


@dataclass(frozen=True)
class Strut:
    """A hydropneumatic strut: gas spring, orifice (or damper table), friction, bump stops.

    Parameters
    ----------
    piston_area : float
        Equivalent piston area A, m².
    gas_volume : float
        Gas volume at static equilibrium V0, m³.
    polytropic_index : float, optional
        Polytropic index n of the gas, dimensionless, > 1 (1.4: adiabatic nitrogen).
    hydraulic_damping : float, optional
        Quadratic orifice damping coefficient R, N·s²/m² (force ``R ż2 |ż2|``).
    friction_force : float, optional
        Coulomb friction force Ff, N (>= 0; force ``Ff sign(ż2)``).
    compression_damping, rebound_damping : float, optional
        Orifice coefficients Rc (ż2 > 0) and Rr (ż2 < 0), N·s²/m²; each defaults to
        ``hydraulic_damping``.
    damper_table : DamperTable, optional
        A measured force–velocity curve added to the orifice.
    bump_stop_compression, bump_stop_extension : float, optional
        Clearances sc, se from the static position to the stops, m (None: no stop there).
    bump_stop_stiffness : float, optional
        Stop stiffness kb, N/m (> 0 when a clearance is given).

    Examples
    --------
    >>> s = Strut.paper()
    >>> round(s.linear_stiffness(3250.0 * 9.80665))  # N/m, for the paper's static load
    274415
    >>> float(s.force(0.0, 0.0, static_load=1e4))  # N: no force beyond the static load at rest
    0.0
    """

    piston_area: float
    gas_volume: float
    polytropic_index: float = 1.4
    hydraulic_damping: float = 1.7e5
    friction_force: float = 0.0
    compression_damping: float | None = None
    rebound_damping: float | None = None
    damper_table: DamperTable | None = None
    bump_stop_compression: float | None = None
    bump_stop_extension: float | None = None
    bump_stop_stiffness: float = 0.0

    def __post_init__(self):
        _validate(self)

    @classmethod
    def paper(cls, **changes) -> Strut:
        """The strut of the paper's Table 2: A = 0.0123 m², V0 = 2 L, n = 1.4, R = 1.7e5 N·s²/m².

        Examples
        --------
        >>> Strut.paper(friction_force=500.0).friction_force
        500.0
        """
        values = dict(piston_area=0.0123, gas_volume=0.002, polytropic_index=1.4,
                      hydraulic_damping=1.7e5, friction_force=0.0)  # fmt: skip
        values.update(changes)
        return cls(**values)

    # --- the orifice ---------------------------------------------------------------------------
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

    def damper_force(self, velocity):
        """Damper force at ``velocity`` ż2 (m/s): orifice, table and friction sign(ż2), N."""
        v = np.asarray(velocity, dtype=float)
        f = np.where(v > 0, self.compression_coefficient, self.rebound_coefficient) * v * np.abs(v)
        if self.damper_table is not None:
            f = f + self.damper_table.force_at(v)
        return f + self.friction_force * np.sign(v)

    # --- the gas spring and the stops ----------------------------------------------------------
    @property
    def gas_limit_deflection(self) -> float:
        """Deflection V0 / A at which the gas volume is exhausted, m."""
        return self.gas_volume / self.piston_area

    def static_gas_pressure(self, static_load: float) -> float:
        """Equilibrium gas pressure p0 = W / A for the static load W (N), Pa."""
        return static_load / self.piston_area

    def taylor_coefficients(self, static_load: float) -> tuple[float, float, float]:
        """Taylor coefficients (k1, k2, k3) of F_k at z2 = 0 (Eq. 17), N/m, N/m², N/m³.

        ``k_j = W (A/V0)**j * n (n+1) ... (n+j-1) / j!`` for the static load W (N).
        """
        n = self.polytropic_index
        w = static_load
        a = self.piston_area / self.gas_volume
        return (w * n * a, w * n * (n + 1) / 2 * a**2, w * n * (n + 1) * (n + 2) / 6 * a**3)

    def linear_stiffness(self, static_load: float) -> float:
        """Small-deflection stiffness k1 = n W A / V0 of the gas spring, N/m."""
        return self.taylor_coefficients(static_load)[0]

    def spring_force(self, deflection, static_load):
        """Gas spring force F_k(z2) of Eq. 6 for static load W (N), N; inf at the gas limit."""
        z = np.asarray(deflection, dtype=float)
        ratio = 1.0 - z / self.gas_limit_deflection
        with np.errstate(divide="ignore", invalid="ignore"):
            f = (np.power(ratio, -self.polytropic_index) - 1.0) * static_load
        return np.where(ratio > 0.0, f, np.inf)

    def spring_stiffness(self, deflection, static_load):
        """Tangent stiffness dF_k/dz2 for static load W (N), N/m; inf at the gas limit."""
        z = np.asarray(deflection, dtype=float)
        ratio = 1.0 - z / self.gas_limit_deflection
        n = self.polytropic_index
        with np.errstate(divide="ignore", invalid="ignore"):
            k = n * static_load / self.gas_limit_deflection
            k = k * np.power(ratio, -n - 1.0)
        return np.where(ratio > 0.0, k, np.inf)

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

    def force(self, deflection, velocity, static_load):
        """Whole strut force beyond the static load, N: spring + stops + damper + friction.

        Parameters
        ----------
        deflection : array_like
            z2, m (positive in compression).
        velocity : array_like
            ż2, m/s.
        static_load : float
            The load W the strut carries at rest, N (``m2 g`` on the quarter car).
        """
        return (self.spring_force(deflection, static_load) + self.bump_stop_force(deflection)
                + self.damper_force(velocity))  # fmt: skip

    def terminal_velocity(self, deflection, static_load):
        """The extension velocity at which the strut's whole force vanishes, m/s (≤ 0).

        Off the road the tire carries nothing: both masses fall freely and the strut's whole
        force, the static load W included, relaxes to zero within the orifice's time constant,
        so the strut extends at the velocity v_t(z2) < 0 where its gas spring and stops are
        balanced by the damper (docs/theory.md, section 9). Found by bisection, the force
        rising with the velocity; 0 (to the bisection's resolution) where the force at rest is
        already at or below zero, and ``-inf`` where no extension velocity up to 1024 m/s
        balances it (at or beyond the gas limit, or a damper without rebound force).

        Parameters
        ----------
        deflection : array_like
            z2, m (positive in compression).
        static_load : float
            The load W the strut carries at rest, N.

        Examples
        --------
        >>> strut = Strut(piston_area=0.0123, gas_volume=0.002, hydraulic_damping=1.7e5)
        >>> round(float(strut.terminal_velocity(0.0, 3250.0 * 9.80665)), 5)
        -0.43299
        """
        z = np.asarray(deflection, dtype=float)
        lo, hi = np.full(z.shape, -1.0), np.zeros(z.shape)

        def unloaded(v):  # the whole force (static load included) below zero
            return self.force(z, v, static_load) < -static_load

        for _ in range(10):  # widen the bracket: 1, 2, 4, ... 1024 m/s
            lo = np.where(unloaded(lo), lo, 2.0 * lo)
        found = unloaded(lo)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            below = unloaded(mid)
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
        out = np.where(found, 0.5 * (lo + hi), -np.inf)
        return out if out.ndim else float(out)

    def orifice_area(self, oil_density: float = 880.0, flow_coefficient: float = 0.65) -> float:
        """Orifice cross-section Ac that gives ``hydraulic_damping`` (Eq. 5 inverted), m².

        ``Ac = (A / Cd) sqrt(ρ A / (2 R))`` for oil density ρ (kg/m³) and discharge
        coefficient Cd in (0, 1]; inf for R = 0.
        """
        rho = check_positive("oil_density", oil_density, "kg/m³")
        cd = check_positive("flow_coefficient", flow_coefficient)
        if cd > 1.0:
            raise ParameterError(f"flow_coefficient must be in (0, 1], got {cd!r}")
        if self.hydraulic_damping == 0.0:
            return float("inf")
        area = self.piston_area
        return area / cd * (rho * area / (2.0 * self.hydraulic_damping)) ** 0.5


@dataclass(frozen=True)
class StrutArrays:
    """Many struts at once: each numeric field of :class:`Strut` as an equal-length array.

    The batched linearization's view of a strut (one entry per design). A missing clearance is
    ``inf`` and no stops is a stiffness of 0; the damper table, if any, is shared by all.
    ``compression_damping`` and ``rebound_damping`` are None when no design sets them (the
    paper's symmetric orifice), and so are the three bump-stop arrays when no design has stops.
    """

    piston_area: np.ndarray
    gas_volume: np.ndarray
    polytropic_index: np.ndarray
    hydraulic_damping: np.ndarray
    friction_force: np.ndarray
    compression_damping: np.ndarray | None = None
    rebound_damping: np.ndarray | None = None
    bump_stop_compression: np.ndarray | None = None
    bump_stop_extension: np.ndarray | None = None
    bump_stop_stiffness: np.ndarray | None = None
    damper_table: DamperTable | None = None

    @classmethod
    def from_columns(cls, columns, damper_table=None) -> StrutArrays:
        """From a mapping of field names to arrays (extra keys, such as masses, are ignored)."""
        names = [f for f in STRUT_FIELD_UNITS if f in columns]
        return cls(**{f: columns[f] for f in names}, damper_table=damper_table)

    @classmethod
    def of(cls, strut: Strut) -> StrutArrays:
        """One strut as arrays of length 1 (the scalar call's batch of one)."""
        inf = np.inf
        one = lambda v: np.array([float(v)])  # noqa: E731
        stops = strut.bump_stop_stiffness > 0.0
        return cls(
            piston_area=one(strut.piston_area), gas_volume=one(strut.gas_volume),
            polytropic_index=one(strut.polytropic_index),
            hydraulic_damping=one(strut.hydraulic_damping),
            friction_force=one(strut.friction_force),
            compression_damping=one(strut.compression_coefficient),
            rebound_damping=one(strut.rebound_coefficient),
            bump_stop_compression=one(inf if strut.bump_stop_compression is None
                                      else strut.bump_stop_compression) if stops else None,
            bump_stop_extension=one(inf if strut.bump_stop_extension is None
                                    else strut.bump_stop_extension) if stops else None,
            bump_stop_stiffness=one(strut.bump_stop_stiffness) if stops else None,
            damper_table=strut.damper_table,
        )  # fmt: skip
