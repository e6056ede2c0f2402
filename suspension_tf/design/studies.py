"""The paper's parameter studies (Section VI, Figs. 8–15) as data.

* :func:`friction_share` — Fig. 8: the share λ3/λ of Coulomb friction in the equivalent
  damping against road roughness, for several friction forces or loads.
* :func:`stiffness_study` — Fig. 9: the equivalent stiffness against road roughness for
  several loads.
* :func:`design_chart` — Figs. 10–15: the RMS responses (relative dynamic tire load, body
  acceleration, suspension deflection, and the ISO 2631-1 weighted acceleration beside them)
  against the damping ratio ξe and the frequency ratio γ, for the values of Table 1.

Figs. 8 and 9 here are the fixed point of the physical strut (Table 2), so λ, k and ξe are
consistent with each other. The paper instead evaluates λ3/λ at a fixed ξe = 0.3, γ = 0.2
(errata E20); :func:`friction_share` with ``closed_loop=False`` reproduces that shortcut.
Each study has a plot function in :mod:`suspension_tf.plots`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..linear.closed_forms import SQRT_2_OVER_PI, SQRT_8_OVER_PI
from ..linearization.batch import BatchResult, linearize_batch
from ..linearization.evaluation import SUSPENSION_FIELDS
from ..model.suspension import HydropneumaticSuspension
from ..road.iso8608 import REFERENCE_SPATIAL_FREQUENCY, ROAD_CLASSES, ISO8608Road

__all__ = [
    "TABLE_1",
    "DesignChart",
    "FrictionShare",
    "StiffnessStudy",
    "design_chart",
    "friction_share",
    "stiffness_study",
]

TABLE_1 = {
    "frequency_ratio": (0.1, 0.2, 0.3, 0.4),
    "damping_ratio": (0.1, 0.2, 0.3, 0.4),
    "mass_ratio": (6.0, 10.0, 14.0, 18.0),
    "tire_frequency": 60.0,
    "speed": tuple(v / 3.6 for v in (25.0, 40.0, 55.0, 70.0)),
}
"""The paper's Table 1: four values each of γ, ξe, μ and v (m/s; printed in km/h), ωt in rad/s.
Where one is held fixed, its second row is used (γ = 0.2, ξe = 0.2, μ = 10, v = 40 km/h)."""

DEFAULT_ROUGHNESS = np.geomspace(ROAD_CLASSES["A"] / 2, ROAD_CLASSES["E"] * 2, 41)
"""ISO 8608 roughness Gd(n0) from the lower edge of class A to the upper edge of E, m³."""


def _paper_road_coefficient(roughness, speed):
    """The paper's S0 = 2π Gd(n0) n0² v (Eq. 29), m²·rad/s."""
    return 2.0 * math.pi * np.asarray(roughness) * REFERENCE_SPATIAL_FREQUENCY**2 * speed


@dataclass(frozen=True)
class FrictionShare:
    """Fig. 8: λ3/λ against roughness; one curve per value of ``parameter``.

    Attributes
    ----------
    roughness : ndarray, shape (n,)
        Gd(n0), m³ (one-sided spatial PSD at n0 = 0.1 cycles/m).
    paper_road_coefficient : ndarray, shape (n,)
        The paper's S0 = 2π Gd(n0) n0² v at the study's speed, m²·rad/s.
    parameter : str
        ``"friction_force"`` (N) or ``"sprung_mass"`` (kg).
    values : ndarray, shape (m,)
    share : ndarray, shape (m, n)
        λ3 / (λ2 + λ3), dimensionless (NaN where the linearization has no solution).
    batch : BatchResult or None
        The fixed points (closed loop).
    """

    roughness: np.ndarray
    paper_road_coefficient: np.ndarray
    parameter: str
    values: np.ndarray
    share: np.ndarray
    batch: BatchResult | None = None


def _suspension(suspension):
    if suspension is None:
        return HydropneumaticSuspension.paper()
    if not isinstance(suspension, HydropneumaticSuspension):
        raise ParameterError(
            f"suspension must be a HydropneumaticSuspension, got {type(suspension).__name__}"
        )
    return suspension


def _values(name, values):
    """A non-empty 1-D array of finite numbers, or a ParameterError naming ``name``."""
    try:
        arr = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be numbers, got {values!r}") from None
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name} must be a non-empty list of finite numbers, got {values!r}")
    return arr


def friction_share(
    suspension: HydropneumaticSuspension | None = None,
    *,
    roughness=None,
    friction_forces=(250.0, 500.0, 1000.0, 2000.0),
    sprung_masses=None,
    speed: float = 20.0,
    model: str = "white",
    convention: str = "iso",
    spring: str = "taylor",
    closed_loop: bool = True,
) -> FrictionShare:
    """Fig. 8: the share of Coulomb friction in the equivalent damping against roughness.

    Parameters
    ----------
    suspension : HydropneumaticSuspension, optional
        Default: the paper's Table 2 strut (R = 1.7e5 N·s²/m²).
    roughness : array_like, optional
        Gd(n0), m³; default :data:`DEFAULT_ROUGHNESS`.
    friction_forces : sequence of float, optional
        Ff, N: one curve each (Fig. 8a).
    sprung_masses : sequence of float, optional
        m2, kg: one curve each at the suspension's friction force instead (Fig. 8b).
    speed : float, optional
        v, m/s.
    model, convention, spring : str, optional
        As for :func:`~suspension_tf.linearize_batch`; the paper's Eq. 32 is the white road.
    closed_loop : bool, optional
        True: the fixed point of the strut. False: the paper's shortcut, σ_ż2 from Eq. 31 at
        ξe = 0.3, γ = 0.2, ωt = 60 rad/s whatever R and Ff are (white road only).

    Returns
    -------
    FrictionShare

    Examples
    --------
    >>> fs = friction_share(roughness=[64e-6, 1024e-6], friction_forces=[500.0])
    >>> bool(fs.share[0, 0] > fs.share[0, 1])  # rougher road, smaller share
    True
    """
    base = _suspension(suspension)
    rough = _values("roughness", DEFAULT_ROUGHNESS if roughness is None else roughness)
    if sprung_masses is not None:
        parameter, values = "sprung_mass", _values("sprung_masses", sprung_masses)
    else:
        parameter, values = "friction_force", _values("friction_forces", friction_forces)
    s0 = _paper_road_coefficient(rough, speed)
    if not closed_loop:
        if model != "white":
            raise ParameterError("closed_loop=False is the paper's white-road shortcut")
        road = ISO8608Road(roughness=1.0, speed=speed, model="white", convention=convention)
        xi, gam, wt = 0.3, 0.2, 60.0
        mu = base.sprung_mass / base.unsprung_mass
        mus = (
            values / base.unsprung_mass if parameter == "sprung_mass" else np.full_like(values, mu)
        )
        ffs = values if parameter == "friction_force" else np.full_like(values, base.friction_force)
        # Eq. 31: σ_ż2² = (W/2) ωt / (2 μ ξ γ) with W per unit roughness times Gd(n0)
        w = road.velocity_intensity * rough[None, :]
        sv = np.sqrt(w / 2.0 * wt / (2.0 * mus[:, None] * xi * gam))
        lam2 = SQRT_8_OVER_PI * base.hydraulic_damping * sv
        lam3 = SQRT_2_OVER_PI * ffs[:, None] / sv
        return FrictionShare(rough, s0, parameter, values, lam3 / (lam2 + lam3), None)
    grid = {parameter: values[:, None], "roughness": rough[None, :], "speed": speed}
    params = {f: getattr(base, f) for f in _FIELDS if f not in grid}
    res = linearize_batch(
        {**params, **grid}, model=model, convention=convention, spring=spring, progress=False
    )
    share = res.grid("friction_equivalent_damping") / res.grid("equivalent_damping")
    return FrictionShare(rough, s0, parameter, values, share, res)


_FIELDS = SUSPENSION_FIELDS


@dataclass(frozen=True)
class StiffnessStudy:
    """Fig. 9: equivalent stiffness k (N/m) against roughness, one curve per sprung mass.

    Attributes
    ----------
    roughness : ndarray, shape (n,)
        Gd(n0), m³.
    sprung_mass : ndarray, shape (m,)
        m2, kg.
    stiffness : ndarray, shape (m, n)
        k, N/m.
    linear_stiffness : ndarray, shape (m,)
        k1 = n m2 g A / V0, N/m (the σ → 0 limit).
    body_frequency : ndarray, shape (m, n)
        sqrt(k/m2) / (2π), Hz.
    batch : BatchResult
    """

    roughness: np.ndarray
    sprung_mass: np.ndarray
    stiffness: np.ndarray
    linear_stiffness: np.ndarray
    body_frequency: np.ndarray
    batch: BatchResult


def stiffness_study(
    suspension: HydropneumaticSuspension | None = None,
    *,
    roughness=None,
    sprung_masses=(2000.0, 3250.0, 4500.0, 6000.0),
    speed: float = 20.0,
    model: str = "white",
    convention: str = "iso",
    spring: str = "taylor",
) -> StiffnessStudy:
    """Fig. 9: the equivalent stiffness against road roughness, for several loads.

    The paper's parameters (A = 0.0123 m², V0 = 0.002 m³, m1 = 650 kg) are the defaults;
    its Eq. 33 is the white road, the default model here.

    Examples
    --------
    >>> st_ = stiffness_study(roughness=[64e-6, 1024e-6], sprung_masses=[3250.0])
    >>> bool(st_.stiffness[0, 1] < st_.stiffness[0, 0] < st_.linear_stiffness[0])  # Taylor
    True
    """
    base = HydropneumaticSuspension.paper() if suspension is None else suspension
    rough = np.asarray(DEFAULT_ROUGHNESS if roughness is None else roughness, dtype=float)
    masses = np.asarray(sprung_masses, dtype=float)
    grid = {"sprung_mass": masses[:, None], "roughness": rough[None, :], "speed": speed}
    params = {f: getattr(base, f) for f in _FIELDS if f not in grid}
    res = linearize_batch(
        {**params, **grid}, model=model, convention=convention, spring=spring, progress=False
    )
    k = res.grid("equivalent_stiffness")
    k1 = base.polytropic_index * masses * base.gravity * base.piston_area / base.gas_volume
    return StiffnessStudy(rough, masses, k, k1, np.sqrt(k / masses[:, None]) / (2 * math.pi), res)


@dataclass(frozen=True)
class DesignChart:
    """Figs. 10–15: RMS responses on a (ξe, γ, μ) grid.

    Attributes
    ----------
    damping_ratio, frequency_ratio, mass_ratio : ndarray
        The grid axes (a,), (b,), (c,).
    tire_frequency : float
        ωt, rad/s.
    road : ISO8608Road
    rms : dict of ndarray, each (a, b, c)
        ``relative_dynamic_load`` (1), ``body_acceleration`` (m/s²),
        ``suspension_deflection`` (m), ``suspension_velocity`` (m/s), ``tire_deflection``
        (m) and ``weighted_body_acceleration`` (m/s², ISO 2631-1 Wk).
    """

    damping_ratio: np.ndarray
    frequency_ratio: np.ndarray
    mass_ratio: np.ndarray
    tire_frequency: float
    road: ISO8608Road
    rms: dict

    def curve(self, response, against, **fixed):
        """(x, y): ``response`` against ``against`` with the other two ratios at ``fixed``
        (the nearest grid values; default the second row of Table 1)."""
        axes = {
            "damping_ratio": self.damping_ratio,
            "frequency_ratio": self.frequency_ratio,
            "mass_ratio": self.mass_ratio,
        }
        if against not in axes:
            raise ParameterError(f"against must be one of {tuple(axes)}, got {against!r}")
        defaults = {"damping_ratio": 0.2, "frequency_ratio": 0.2, "mass_ratio": 10.0}
        index = []
        for name, ax in axes.items():
            if name == against:
                index.append(slice(None))
            else:
                value = fixed.get(name, defaults[name])
                index.append(int(np.argmin(np.abs(ax - value))))
        return axes[against], self.rms[response][tuple(index)]

    def minimum(self, response, against, **fixed):
        """Where ``response`` is smallest along ``against`` (grid resolution), and its value."""
        x, y = self.curve(response, against, **fixed)
        i = int(np.nanargmin(y))
        return float(x[i]), float(y[i])


def design_chart(
    road: ISO8608Road | None = None,
    *,
    damping_ratio=None,
    frequency_ratio=None,
    mass_ratio=TABLE_1["mass_ratio"],
    tire_frequency: float = TABLE_1["tire_frequency"],
) -> DesignChart:
    """Figs. 10–15: the RMS responses of the linear car over ξe, γ and μ, in closed form.

    Parameters
    ----------
    road : ISO8608Road, optional
        Default: class C at 40 km/h (Table 1's second speed), filtered model, ISO PSD.
    damping_ratio, frequency_ratio : array_like, optional
        Grids; default 0.05…1.0 (ξe) and 0.05…0.5 (γ), with Table 1's values on them.
    mass_ratio : array_like, optional
        μ; Table 1's four values by default.
    tire_frequency : float, optional
        ωt, rad/s.

    Examples
    --------
    >>> chart = design_chart()
    >>> xi, _ = chart.minimum("relative_dynamic_load", "damping_ratio", frequency_ratio=0.2)
    >>> 0.3 <= xi <= 0.5
    True
    """
    from ..linear.spectra import batch_rms

    road = ISO8608Road("C", speed=TABLE_1["speed"][1]) if road is None else road
    xi = np.asarray(np.linspace(0.05, 1.0, 96) if damping_ratio is None else damping_ratio, float)
    gam = np.asarray(
        np.linspace(0.05, 0.5, 91) if frequency_ratio is None else frequency_ratio, float
    )
    mu = np.asarray(mass_ratio, dtype=float)
    rms = batch_rms(
        road,
        damping_ratio=xi[:, None, None],
        frequency_ratio=gam[None, :, None],
        mass_ratio=mu[None, None, :],
        tire_frequency=tire_frequency,
        weighted=True,
    )
    return DesignChart(xi, gam, mu, float(tire_frequency), road, rms)
