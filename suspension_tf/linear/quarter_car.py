"""The equivalent linear quarter car of Eq. 24 and its transfer functions (Eq. 25–26)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from ..errors import ParameterError, check_nonnegative, check_positive
from ..model.suspension import STANDARD_GRAVITY
from .spectra import response_psd, rms
from .transfer import (
    DISPLACEMENT_OUTPUTS,
    RESPONSES,
    DimensionlessParameters,
    transfer_polynomials,
)

__all__ = [
    "DISPLACEMENT_OUTPUTS",
    "RESPONSES",
    "DimensionlessParameters",
    "QuarterCar",
    "transfer_polynomials",
]


@dataclass(frozen=True)
class QuarterCar:
    """Linear two-degree-of-freedom quarter car (Eq. 24).

    ``m1 z̈u + λ(żu - żs) + kt zu + k(zu - zs) = kt zr`` and
    ``m2 z̈s - λ(żu - żs) - k(zu - zs) = 0``.

    Parameters
    ----------
    sprung_mass : float
        m2, kg.
    unsprung_mass : float
        m1, kg.
    tire_stiffness : float
        kt, N/m.
    stiffness : float
        Suspension stiffness k, N/m.
    damping : float
        Suspension viscous damping λ, N·s/m.
    gravity : float, optional
        g, m/s², used only to normalise the dynamic tire load by (m1 + m2) g.
    tire_damping : float, optional
        Tire damping ct, N·s/m (0: the paper's tire). The tire force is then
        ``kt z1 + ct ż1``; ``relative_dynamic_load`` stays its elastic part ``kt z1 / ((m1 +
        m2) g)``, because on a road whose velocity is white (both ISO models) the damping part
        has no finite variance. The closed forms and the James route have no tire damping
        (they refuse it); Lyapunov and quadrature take it.

    Examples
    --------
    >>> car = QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
    ...                  stiffness=2.7e5, damping=3.0e4)
    >>> round(car.dimensionless.frequency_ratio, 4)
    0.2631
    """

    sprung_mass: float
    unsprung_mass: float
    tire_stiffness: float
    stiffness: float
    damping: float
    gravity: float = STANDARD_GRAVITY
    tire_damping: float = 0.0

    def __post_init__(self):
        object.__setattr__(
            self, "tire_damping", check_nonnegative("tire_damping", self.tire_damping, "N·s/m")
        )
        for name, unit in (
            ("sprung_mass", "kg"),
            ("unsprung_mass", "kg"),
            ("tire_stiffness", "N/m"),
            ("stiffness", "N/m"),
            ("damping", "N·s/m"),
            ("gravity", "m/s²"),
        ):
            object.__setattr__(self, name, check_positive(name, getattr(self, name), unit))

    # --- parameter forms -----------------------------------------------------------------------
    @classmethod
    def from_dimensionless(
        cls,
        damping_ratio: float,
        frequency_ratio: float,
        mass_ratio: float,
        tire_frequency: float,
        unsprung_mass: float = 1.0,
        gravity: float = STANDARD_GRAVITY,
    ) -> QuarterCar:
        """Build from (ξe, γ, μ, ωt) and a mass scale.

        No response depends on the mass scale ``unsprung_mass`` (kg): the five responses are
        functions of (ξe, γ, μ, ωt) alone.

        Examples
        --------
        >>> car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0, unsprung_mass=650.0)
        >>> round(car.stiffness)
        468000
        """
        p = DimensionlessParameters(damping_ratio, frequency_ratio, mass_ratio, tire_frequency)
        m1 = check_positive("unsprung_mass", unsprung_mass, "kg")
        m2 = p.mass_ratio * m1
        w0 = p.body_frequency
        return cls(
            sprung_mass=m2,
            unsprung_mass=m1,
            tire_stiffness=m1 * p.tire_frequency**2,
            stiffness=m2 * w0**2,
            damping=2.0 * p.damping_ratio * m2 * w0,
            gravity=gravity,
        )

    @property
    def dimensionless(self) -> DimensionlessParameters:
        """(ξe, γ, μ, ωt) of Section V."""
        w0 = math.sqrt(self.stiffness / self.sprung_mass)
        wt = math.sqrt(self.tire_stiffness / self.unsprung_mass)
        return DimensionlessParameters(
            damping_ratio=self.damping / (2.0 * self.sprung_mass * w0),
            frequency_ratio=w0 / wt,
            mass_ratio=self.sprung_mass / self.unsprung_mass,
            tire_frequency=wt,
        )

    # --- state space ---------------------------------------------------------------------------
    def _symbols(self):
        """The paper's (m1, m2, kt, k, λ) of Eq. 24."""
        return (
            self.unsprung_mass,
            self.sprung_mass,
            self.tire_stiffness,
            self.stiffness,
            self.damping,
        )

    def velocity_matrices(self):
        """(A, B, C) with road *velocity* input and the five responses as outputs.

        States: tire deflection z1 = zr - zu (m), suspension deflection z2 = zu - zs (m),
        unsprung and sprung velocities (m/s). This realisation has no integrator, so it is
        asymptotically stable and its Lyapunov equation is solvable even for a white road
        velocity. Plain numpy arrays, for inner loops.
        """
        m1, m2, kt, k, lam = self._symbols()
        ct = self.tire_damping
        a = np.array(
            [
                [0.0, 0.0, -1.0, 0.0],
                [0.0, 0.0, 1.0, -1.0],
                [kt / m1, -k / m1, -(lam + ct) / m1 if ct else -lam / m1, lam / m1],
                [0.0, k / m2, lam / m2, -lam / m2],
            ]
        )
        b = np.array([[1.0], [0.0], [ct / m1], [0.0]])  # ct ż1 = ct (żr - żu)
        c = np.array(
            [
                [0.0, k / m2, lam / m2, -lam / m2],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, -1.0],
                [1.0, 0.0, 0.0, 0.0],
                [kt / ((m1 + m2) * self.gravity), 0.0, 0.0, 0.0],
            ]
        )
        return a, b, c

    def state_space(self, input: str = "road_displacement") -> control.StateSpace:
        """Eq. 24 as a python-control system with named signals.

        Parameters
        ----------
        input : {"road_displacement", "road_velocity"}, optional
            ``"road_displacement"`` (m): states zu, zs, żu, żs, and outputs the five responses
            plus the two absolute displacements. ``"road_velocity"`` (m/s): states z1, z2, żu,
            żs (see :meth:`velocity_matrices`), outputs the five responses.

        Returns
        -------
        control.StateSpace

        Examples
        --------
        >>> car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0)
        >>> car.state_space().output_labels[0]
        'body_acceleration'
        """
        if input == "road_velocity":
            a, b, c = self.velocity_matrices()
            return control.ss(
                a,
                b,
                c,
                np.zeros((len(RESPONSES), 1)),
                inputs=["road_velocity"],
                outputs=list(RESPONSES),
                states=[
                    "tire_deflection",
                    "suspension_deflection",
                    "unsprung_velocity",
                    "sprung_velocity",
                ],
                name="quarter_car",
            )
        if input != "road_displacement":
            raise ParameterError(
                f"input must be 'road_displacement' or 'road_velocity', got {input!r}"
            )
        if self.tire_damping:
            raise ParameterError(
                "with tire damping the road displacement drives the car through its derivative "
                "(ct żr): use input='road_velocity'"
            )
        m1, m2, kt, k, lam = self._symbols()
        a = np.array(
            [
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
                [-(kt + k) / m1, k / m1, -lam / m1, lam / m1],
                [k / m2, -k / m2, lam / m2, -lam / m2],
            ]
        )
        b = np.array([[0.0], [0.0], [kt / m1], [0.0]])
        load = kt / ((m1 + m2) * self.gravity)
        c = np.array(
            [
                [k / m2, -k / m2, lam / m2, -lam / m2],
                [1.0, -1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, -1.0],
                [-1.0, 0.0, 0.0, 0.0],
                [-load, 0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
            ]
        )
        d = np.array([[0.0], [0.0], [0.0], [1.0], [load], [0.0], [0.0]])
        return control.ss(
            a,
            b,
            c,
            d,
            inputs=["road_displacement"],
            outputs=list(RESPONSES + DISPLACEMENT_OUTPUTS),
            states=[
                "unsprung_displacement",
                "sprung_displacement",
                "unsprung_velocity",
                "sprung_velocity",
            ],
            name="quarter_car",
        )

    def transfer_functions(self) -> dict[str, control.TransferFunction]:
        """Eq. 25–26: transfer functions from road displacement (m) to each output.

        Returns
        -------
        dict of control.TransferFunction
            Keys: the five responses and ``unsprung_displacement``, ``sprung_displacement``.

        Examples
        --------
        >>> tfs = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0).transfer_functions()
        >>> round(abs(complex(tfs["sprung_displacement"](0.0))), 12)  # the body follows
        1.0
        """
        if self.tire_damping:  # from the road-velocity realisation, times s
            vel = self.state_space("road_velocity")
            s = control.tf([1.0, 0.0], [1.0])
            return {
                name: control.tf(
                    control.ss2tf(vel[i, 0]) * s,
                    inputs="road_displacement",
                    outputs=name,
                    name=name,
                )
                for i, name in enumerate(RESPONSES)
            }
        polys = transfer_polynomials(self.dimensionless, self.gravity)
        den = polys.pop("denominator")
        return {
            name: control.tf(
                np.trim_zeros(num, "f"), den, inputs="road_displacement", outputs=name, name=name
            )
            for name, num in polys.items()
        }

    def modes(self) -> tuple:
        """The two modes of the coupled system, body first: (natural frequency Hz, damping
        ratio) each.

        From the poles p of Eq. 24 (roots of D(s)): a complex pair gives ``|p|/(2π)`` and
        ``-Re p/|p|``; two real poles r1, r2 (an overdamped mode) give ``sqrt(r1 r2)/(2π)``
        and ``(r1 + r2)/(2 sqrt(r1 r2))``. These differ from the uncoupled frequencies
        sqrt(k/m2) and sqrt(kt/m1).

        Examples
        --------
        >>> car = QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
        ...                  stiffness=2.7e5, damping=3.0e4)
        >>> [(round(f, 2), round(z, 2)) for f, z in car.modes()]
        [(1.37, 0.32), (5.85, 0.68)]
        """
        a, _, _ = self.velocity_matrices()
        poles = np.linalg.eigvals(a)
        pairs = [p for p in poles if p.imag > 0]
        real = sorted(-p.real for p in poles if p.imag == 0)
        out = [(float(abs(p) / (2 * math.pi)), float(-p.real / abs(p))) for p in pairs]
        for r1, r2 in zip(real[::2], real[1::2]):
            wn = math.sqrt(r1 * r2)
            out.append((float(wn / (2 * math.pi)), float((r1 + r2) / (2 * wn))))
        return tuple(sorted(out))

    # --- responses (thin wrappers over the spectra module) --------------------------------
    def psd(self, road, frequencies):
        """One-sided response PSDs per Hz on a frequency grid (Eq. 30, ISO convention).

        See :func:`suspension_tf.spectra.response_psd`.
        """
        return response_psd(self, road, frequencies)

    def rms(self, road, method: str = "lyapunov", weighted: bool = False) -> dict[str, float]:
        """RMS of each of the five responses on ``road`` (SI units; load dimensionless).

        Parameters
        ----------
        road : ISO8608Road
        method : {"lyapunov", "james", "quadrature"}, optional
            Lyapunov equation of the road-augmented system, James/Åström integral of the
            rational spectrum, or adaptive quadrature of the PSD.
        weighted : bool, optional
            Add ``weighted_body_acceleration``, the ISO 2631-1 Wk-weighted RMS (m/s²).

        Examples
        --------
        >>> from suspension_tf import ISO8608Road
        >>> car = QuarterCar.from_dimensionless(0.3, 0.2, 5.0, 60.0, unsprung_mass=650.0)
        >>> r = car.rms(ISO8608Road("C"))
        >>> sorted(r) == sorted(RESPONSES)
        True
        """
        return rms(self, road, method=method, weighted=weighted)
