"""Matching: the orifice and the gas volume that give a target damping ratio and frequency ratio.

:func:`match` inverts the statistical linearization. A target damping ratio ξe and frequency
ratio γ fix the equivalent linear car (λ = 2 ξe m2 ω0, k = m2 ω0², ω0 = γ ωt), hence its
deflection and velocity standard deviations on the road; the orifice coefficient R then follows
from λ = sqrt(8/π) R σv + sqrt(2/π) Ff/σv (Eq. 8, 15) and the gas volume V0 from the spring's
equivalent stiffness at σz (Eq. 22, or the full gas law). No iteration over the fixed point is
needed, and the re-linearized design lands on the target.
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
import scipy.optimize

from ..errors import (
    LinearizationError,
    ParameterError,
    SuspensionTFWarning,
    UnreachableTargetError,
    check_positive,
)
from ..linear.closed_forms import SQRT_2_OVER_PI, SQRT_8_OVER_PI, deflection_variances
from ..linearization.closure import check_closure, check_closure_order, default_spring
from ..linearization.elements import GaussianGasSpring
from ..linearization.quarter_car import _check_options, linearize
from ..model.suspension import HydropneumaticSuspension
from ..road.iso8608 import ISO8608Road

__all__ = ["match"]


def _number(name, value, unit=""):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number)):
        raise ParameterError(f"{name} must be a number, got {value!r}")
    return check_positive(name, value, unit)


# --- matching ------------------------------------------------------------------------------------
def match(
    suspension: HydropneumaticSuspension,
    road: ISO8608Road,
    *,
    damping_ratio: float,
    frequency_ratio: float,
    spring: str | None = None,
    quadrature_nodes: int = 20,
    closure: str = "gaussian",
    closure_order: int | None = None,
) -> HydropneumaticSuspension:
    """The suspension with ``hydraulic_damping`` and ``gas_volume`` set to hit (ξe, γ).

    Parameters
    ----------
    suspension : HydropneumaticSuspension
        Everything else (masses, tire, piston area, polytropic index, friction) is kept.
    road : ISO8608Road
        The linearization's road.
    damping_ratio : float
        Target ξe = λ / (2 m2 ω0), dimensionless.
    frequency_ratio : float
        Target γ = ω0 / ωt, dimensionless.
    spring : {"taylor", "gaussian"}, optional
        The spring model of the linearization that must hit the target (default: as for
        :func:`~suspension_tf.linearize` with this closure).
    quadrature_nodes : int, optional
        Gauss–Hermite nodes of the Gaussian spring.
    closure : {"gaussian", "fitted", "non-gaussian"}, optional
        The closure of the linearization that must hit the target. The Gaussian closure is
        inverted in closed form; for the non-Gaussian one that design is the start of Newton's
        method on (log R, log V0), each step a linearization with that closure.
    closure_order : int, optional
        ``closure="non-gaussian"``: the series' order, as for :func:`~suspension_tf.linearize`.
        A fixed order keeps Newton's residual smooth where the default would switch a trial
        design between order 8 and the grid-led series.

    Returns
    -------
    HydropneumaticSuspension
        Its :meth:`~HydropneumaticSuspension.orifice_area` gives the orifice of Eq. 5.

    Raises
    ------
    UnreachableTargetError
        If friction alone damps more than the target, or the gas spring cannot be that stiff
        at the road's deflection (the Taylor spring's maximum n² m2 g / (2 n (n+1) σz), the
        gas law's gas-volume limit); the message gives the numbers.

    Examples
    --------
    >>> import suspension_tf as st
    >>> road = st.ISO8608Road("C")
    >>> s = match(st.HydropneumaticSuspension.paper(), road, damping_ratio=0.3,
    ...           frequency_ratio=0.25)
    >>> res = st.linearize(s, road)
    >>> round(res.damping_ratio, 9), round(res.frequency_ratio, 9)
    (0.3, 0.25)
    """
    if not isinstance(suspension, HydropneumaticSuspension):
        raise ParameterError(
            f"suspension must be a HydropneumaticSuspension, got {type(suspension).__name__}"
        )
    if not isinstance(road, ISO8608Road):
        raise ParameterError(f"road must be an ISO8608Road, got {type(road).__name__}")
    if not suspension.is_paper_strut:
        raise ParameterError(
            "match inverts the paper's strut (one orifice coefficient R, no table, no bump "
            "stops); for this strut use optimize over its parameters"
        )
    check_closure(closure)
    closure_order = check_closure_order(closure_order, closure)
    spring = default_spring(spring, closure)
    _check_options(spring, 1e-10, 50, quadrature_nodes)
    xi = _number("damping_ratio", damping_ratio)
    gam = _number("frequency_ratio", frequency_ratio)
    design = _gaussian_match(suspension, road, xi, gam, spring, quadrature_nodes)
    if closure == "gaussian":
        return design
    return _closure_match(design, road, xi, gam, spring, closure, closure_order)


def _gaussian_match(s, road, xi, gam, spring, quadrature_nodes):
    """The closed-form inversion of the Gaussian closure (module docstring)."""
    m1, m2, kt = s.unsprung_mass, s.sprung_mass, s.tire_stiffness
    wt = math.sqrt(kt / m1)
    w0 = gam * wt
    k = m2 * w0 * w0
    lam = 2.0 * xi * m2 * w0
    with np.errstate(all="ignore"):
        var_z, var_v = deflection_variances(
            m1, m2, kt, k, lam, road.velocity_intensity, road.cutoff_angular_frequency
        )
    if not all(math.isfinite(v) and v > 0.0 for v in (k, lam, var_z, var_v)):
        raise UnreachableTargetError(
            f"damping_ratio {xi:g} and frequency_ratio {gam:g} give an equivalent car "
            f"(k = {k:.4g} N/m, lambda = {lam:.4g} N*s/m) whose deflection variances on this "
            f"road are not finite and positive in double precision: the targets (or the "
            f"masses and tire) are too far outside physical ranges"
        )
    sz, sv = math.sqrt(var_z), math.sqrt(var_v)
    friction = SQRT_2_OVER_PI * s.friction_force / sv
    if friction >= lam:
        raise UnreachableTargetError(
            f"damping_ratio {xi:g} is below what the Coulomb friction alone gives on this road: "
            f"Ff = {s.friction_force:g} N at a deflection velocity std {sv:.4g} m/s is an "
            f"equivalent damping sqrt(2/pi) Ff/sigma = {friction:.6g} N*s/m, the target needs "
            f"lambda = {lam:.6g} N*s/m in all (xi_e >= {xi * friction / lam:.4g} at gamma "
            f"{gam:g}); lower the friction or raise the target"
        )
    r = (lam - friction) / (SQRT_8_OVER_PI * sv)
    try:
        volume = _gas_volume(s, k, sz, spring, quadrature_nodes, gam)
    except UnreachableTargetError:
        raise
    except (ZeroDivisionError, OverflowError, ValueError) as exc:
        raise UnreachableTargetError(
            f"no gas volume gives frequency_ratio {gam:g} (k = {k:.4g} N/m at sigma = {sz:.4g} "
            f"m) for the static load m2 g = {s.sprung_mass * s.gravity:.4g} N: the inputs are "
            f"outside the range double precision can handle ({type(exc).__name__})"
        ) from None
    if not (math.isfinite(r) and r > 0.0 and math.isfinite(volume) and volume > 0.0):
        raise UnreachableTargetError(
            f"damping_ratio {xi:g} and frequency_ratio {gam:g} need an orifice coefficient "
            f"R = {r:.4g} N*s^2/m^2 and a gas volume V0 = {volume:.4g} m^3, which are not "
            f"finite positive numbers: the targets are too far outside physical ranges"
        )
    return dataclasses.replace(s, hydraulic_damping=r, gas_volume=volume)


def _closure_match(design, road, xi, gam, spring, closure, order=None, tol=1e-9, max_iter=30):
    """Newton on x = (log R, log V0) until the closure's linearization hits (ξe, γ)."""
    target = np.log([xi, gam])

    def residual(x):
        trial = dataclasses.replace(design, hydraulic_damping=math.exp(x[0]),
                                    gas_volume=math.exp(x[1]))  # fmt: skip
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SuspensionTFWarning)
            res = linearize(trial, road, spring=spring, closure=closure, closure_order=order)
        return np.log([res.damping_ratio, res.frequency_ratio]) - target

    x = np.log([design.hydraulic_damping, design.gas_volume])
    try:
        f = residual(x)
        for _ in range(max_iter):
            if np.max(np.abs(f)) < tol:
                return dataclasses.replace(design, hydraulic_damping=math.exp(x[0]),
                                           gas_volume=math.exp(x[1]))  # fmt: skip
            jac = np.empty((2, 2))
            for j in range(2):
                step = np.zeros(2)
                step[j] = 1e-6
                jac[:, j] = (residual(x + step) - f) / 1e-6
            x = x - np.linalg.solve(jac, f)
            f = residual(x)
    except (LinearizationError, np.linalg.LinAlgError) as exc:
        raise UnreachableTargetError(
            f"no design with closure={closure!r} reaches damping_ratio {xi:g} and "
            f"frequency_ratio {gam:g} from the Gaussian match: {exc}"
        ) from None
    raise UnreachableTargetError(
        f"Newton's method on (R, V0) for closure={closure!r} did not reach damping_ratio "
        f"{xi:g} and frequency_ratio {gam:g} in {max_iter} steps (relative miss "
        f"{float(np.max(np.abs(f))):.3g})"
    )


def _gas_volume(s, k, sigma, spring, nodes, gam):
    """V0 (m³) whose spring has equivalent stiffness k at deflection std sigma."""
    n, weight, area = s.polytropic_index, s.sprung_mass * s.gravity, s.piston_area
    c2 = n * (n + 1.0) / 2.0
    # Taylor: k² = (n W u)² - 4 (c2 W u²)² σ², u = A/V0: a quadratic in y = u²
    big, small = (n * weight) ** 2, 4.0 * c2 * weight * sigma * k
    k_max = n * n * weight / (4.0 * c2 * sigma)
    if spring == "taylor":
        if big * big - small * small < 0.0:
            raise UnreachableTargetError(
                f"frequency_ratio {gam:g} needs an equivalent stiffness k = {k:.6g} N/m, above "
                f"the most the Taylor gas spring reaches at this road's deflection std "
                f"sigma = {sigma:.4g} m: n^2 m2 g / (2 n (n+1) sigma) = {k_max:.6g} N/m, at "
                f"V0 = {area * 2 * c2 * sigma * math.sqrt(2) / n:.4g} m^3"
            )
        # the root on the branch through k = k1 (the smaller y), without cancellation
        y = 2.0 * k * k / (big + math.sqrt(big * big - small * small))
        return area / math.sqrt(y)
    spring_of = _gaussian_stiffness(s, sigma, nodes)
    # k falls as V0 grows; the rule must stay inside the gas volume: L = V0/A > x_N σ + |m|
    x_n = float(np.polynomial.hermite_e.hermegauss(nodes)[0][-1])
    lo = area * x_n * sigma * (1.0 + 1e-9)
    k_lo = spring_of(lo)
    while k_lo is None:
        lo *= 1.001
        k_lo = spring_of(lo)
    if k > k_lo:
        raise UnreachableTargetError(
            f"frequency_ratio {gam:g} needs an equivalent stiffness k = {k:.6g} N/m; the full "
            f"gas law reaches at most {k_lo:.6g} N/m at this road's deflection std "
            f"sigma = {sigma:.4g} m before its Gauss-Hermite rule leaves the gas volume "
            f"(V0 = {lo:.4g} m^3, V0/A = {lo / area:.4g} m)"
        )
    # where k1 alone equals k (the gas law is stiffer there), but never below lo: on a rough
    # road the rule's limit lo can lie beyond it, and the gas law has no value below lo
    hi = max(n * weight * area / k, lo)
    for _ in range(64):
        k_hi = spring_of(hi)
        if k_hi is not None and k_hi <= k:
            break
        hi *= 2.0
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise UnreachableTargetError(
            f"frequency_ratio {gam:g}: no gas volume between {lo:.4g} and {hi:.4g} m^3 gives "
            f"the equivalent stiffness k = {k:.6g} N/m (inputs outside physical ranges)"
        )
    return scipy.optimize.brentq(lambda v: spring_of(v) - k, lo, hi, xtol=1e-15, rtol=1e-14)


def _gaussian_stiffness(s, sigma, nodes):
    n, weight, area = s.polytropic_index, s.sprung_mass * s.gravity, s.piston_area

    def stiffness(volume):
        ratio = area / volume
        k1, k2 = weight * n * ratio, weight * n * (n + 1.0) / 2.0 * ratio * ratio
        el = GaussianGasSpring([n], [volume / area], [weight], [k1], [k2], [volume], [area], nodes)
        _, k, fails = el.solve_mean(np.array([0]), np.array([sigma]), np.zeros(1))
        return None if fails else float(k[0])

    return stiffness
