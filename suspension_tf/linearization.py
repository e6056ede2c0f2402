"""Statistical (equivalent) linearization of the hydropneumatic quarter car, Eq. 7–24.

Each nonlinear force is replaced by its mean-square-optimal Gaussian equivalent:

* orifice damping ``R ż2|ż2|`` → ``λ2 ż2`` with ``λ2 = sqrt(8/π) R σ_ż2`` (Eq. 8);
* Coulomb friction ``Ff sign(ż2)`` → ``λ3 ż2`` with ``λ3 = sqrt(2/π) Ff / σ_ż2`` (Eq. 15;
  the energy balance of Eq. 10–14 gives the same coefficient as least squares);
* gas spring → ``k (z2 - m_z2)`` around a mean deflection ``m_z2`` fixed by ``E[F_k] = 0``
  (the static load is already carried by ``p0 A = m2 g``):

  - ``spring="taylor"`` (the paper): ``F_k ≈ k1 z2 + k2 z2²`` (Eq. 18) gives
    ``k = sqrt(k1² - 4 k2² σ_z2²)`` and ``m_z2 = (k - k1) / (2 k2)`` (Eq. 22);
  - ``spring="gaussian"`` (beyond the paper): the full gas law, ``k = E[F_k'(z2)]`` and
    ``E[F_k(z2)] = 0`` for ``z2 ~ N(m_z2, σ_z2²)``, by Gauss–Hermite quadrature.

The variances come from the linear system of Eq. 24 on the road, so (λ, k) is a fixed point,
solved here by Newton's method on (log λ, log k) with a finite-difference Jacobian and
backtracking.

Gas-volume limit (``spring="gaussian"``): ``F_k`` is infinite at ``A z2 = V0`` and its
singularity ``(V0 - A z2)^-n`` with n > 1 is not integrable, so the true Gaussian expectation
of the gas law diverges for every σ > 0: an "exact" Gaussian linearization must leave the
far tail out. We use an N-node Gauss–Hermite rule (default 20 nodes, reaching 7.62 σ) and
require every node to lie inside the gas volume; the Gaussian probability beyond the limit,
which the rule leaves out, is reported as ``gas_limit_probability``. If a node reaches the
limit, :class:`GasVolumeExhaustedError` is raised.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from .closed_forms import SQRT_2_OVER_PI, SQRT_8_OVER_PI, white_road_damping
from .errors import (
    ConvergenceError,
    GasVolumeExhaustedError,
    NoRealSolutionError,
    ParameterError,
    UnstableSystemError,
)
from .parameters import HydropneumaticSuspension
from .quarter_car import QuarterCar
from .road import ISO8608Road
from .spectra import rms_lyapunov

__all__ = ["LinearizationResult", "linearize"]

SPRINGS = ("taylor", "gaussian")


@dataclass(frozen=True)
class LinearizationResult:
    """The equivalent linear suspension found by :func:`linearize`.

    Attributes
    ----------
    suspension : HydropneumaticSuspension
    road : ISO8608Road
    spring : str
        ``"taylor"`` or ``"gaussian"``.
    equivalent_damping : float
        λ = λ2 + λ3, N·s/m.
    hydraulic_equivalent_damping : float
        λ2 from the orifice, N·s/m.
    friction_equivalent_damping : float
        λ3 from Coulomb friction, N·s/m.
    equivalent_stiffness : float
        k, N/m.
    mean_deflection : float
        m_z2, m (negative: the strut rides extended, Section VI).
    deflection_std, velocity_std : float
        σ_z2 (m) and σ_ż2 (m/s) of the equivalent linear system.
    rms : dict
        RMS of the five responses (m/s², m, m/s, m, dimensionless), Lyapunov method.
    car : QuarterCar
        The equivalent linear quarter car (Eq. 24).
    iterations : int
        Newton iterations taken.
    residual : float
        Largest relative mismatch of (λ, k) with their equations at the returned point.
    converged : bool
    history : tuple
        ``(λ, k, residual)`` of each iterate.
    gas_limit_probability : float
        Gaussian probability that z2 exceeds the gas-volume limit V0/A.
    """

    suspension: HydropneumaticSuspension
    road: ISO8608Road
    spring: str
    equivalent_damping: float
    hydraulic_equivalent_damping: float
    friction_equivalent_damping: float
    equivalent_stiffness: float
    mean_deflection: float
    deflection_std: float
    velocity_std: float
    rms: dict
    car: QuarterCar
    iterations: int
    residual: float
    converged: bool
    history: tuple = field(repr=False, default=())
    gas_limit_probability: float = 0.0

    @property
    def system(self):
        """The equivalent linear system (Eq. 24) as a named ``control.StateSpace``."""
        return self.car.state_space()

    @property
    def damping_ratio(self) -> float:
        """ξe = λ / (2 m2 ω0), dimensionless."""
        return self.car.dimensionless.damping_ratio

    @property
    def frequency_ratio(self) -> float:
        """γ = ω0 / ωt, dimensionless."""
        return self.car.dimensionless.frequency_ratio

    @property
    def mass_ratio(self) -> float:
        """μ = m2 / m1, dimensionless."""
        return self.car.dimensionless.mass_ratio

    @property
    def body_frequency(self) -> float:
        """ω0 = sqrt(k / m2), rad/s."""
        return math.sqrt(self.equivalent_stiffness / self.suspension.sprung_mass)

    def as_dict(self) -> dict:
        """Plain SI numbers, the keys of ``suspension-tf analyze --json``."""
        return {
            "equivalent_damping": self.equivalent_damping,
            "equivalent_stiffness": self.equivalent_stiffness,
            "mean_deflection": self.mean_deflection,
            "damping_ratio": self.damping_ratio,
            "frequency_ratio": self.frequency_ratio,
            "mass_ratio": self.mass_ratio,
            "iterations": self.iterations,
            "converged": self.converged,
            "residual": self.residual,
            "rms": dict(self.rms),
        }


class _Model:
    """The fixed-point map (λ, k) → (λ', k'), with the pieces precomputed once."""

    def __init__(self, susp: HydropneumaticSuspension, road: ISO8608Road, spring: str, nodes: int):
        self.s = susp
        self.road = road
        self.spring = spring
        self.k1, self.k2, _ = susp.taylor_coefficients
        self.limit = susp.gas_limit_deflection
        self.weight = susp.sprung_mass * susp.gravity
        x, w = np.polynomial.hermite_e.hermegauss(nodes)
        self.x, self.w = x, w / w.sum()
        af, bf, cf, df = road.velocity_filter_matrices()
        self.nf = af.shape[0]
        n = self.nf + 4
        self.a = np.zeros((n, n))
        self.a[: self.nf, : self.nf] = af
        self.b = np.zeros((n, 1))
        self.b[: self.nf] = bf
        self.b[self.nf, 0] = df[0, 0]  # road velocity drives ż1 = v_r - żu
        self.cf = cf

    def stds(self, lam, k):
        """σ_z2 (m) and σ_ż2 (m/s) of the Eq. 24 system on the road."""
        s, nf = self.s, self.nf
        m1, m2, kt = s.unsprung_mass, s.sprung_mass, s.tire_stiffness
        a = self.a
        # velocity-input realisation (QuarterCar.velocity_matrices), written in place
        a[nf:, nf:] = (
            (0.0, 0.0, -1.0, 0.0),
            (0.0, 0.0, 1.0, -1.0),
            (kt / m1, -k / m1, -lam / m1, lam / m1),
            (0.0, k / m2, lam / m2, -lam / m2),
        )
        if nf:
            a[nf, :nf] = self.cf[0]
        q = self.b @ self.b.T
        p = scipy.linalg.solve_continuous_lyapunov(a, -q)
        var_z2 = p[nf + 1, nf + 1]
        var_v = p[nf + 2, nf + 2] + p[nf + 3, nf + 3] - 2.0 * p[nf + 2, nf + 3]
        if not (var_z2 > 0.0 and var_v > 0.0) or not math.isfinite(var_z2 + var_v):
            raise UnstableSystemError(f"no stationary response at λ={lam:.6g}, k={k:.6g}")
        return math.sqrt(var_z2), math.sqrt(var_v)

    def damping(self, sigma_v):
        """(λ2, λ3) of Eq. 8 and Eq. 15, N·s/m."""
        return (
            SQRT_8_OVER_PI * self.s.hydraulic_damping * sigma_v,
            SQRT_2_OVER_PI * self.s.friction_force / sigma_v,
        )

    def spring_equivalent(self, sigma):
        """(k, m_z2) of the spring for a deflection std σ (m)."""
        if self.spring == "taylor":
            disc = self.k1**2 - 4.0 * self.k2**2 * sigma**2
            if disc <= 0.0:
                raise NoRealSolutionError(
                    f"the Taylor spring's equivalent stiffness sqrt(k1^2 - 4 k2^2 sigma^2) is "
                    f"imaginary: suspension deflection std {sigma:.4g} m exceeds "
                    f"k1/(2 k2) = {self.k1 / (2 * self.k2):.4g} m; the road is too rough for "
                    f"this suspension"
                )
            k = math.sqrt(disc)
            return k, (k - self.k1) / (2.0 * self.k2)
        return self._gaussian_spring(sigma)

    def _gaussian_spring(self, sigma):
        n, lim, x, w = self.s.polytropic_index, self.limit, self.x, self.w
        reach = x[-1] * sigma
        # E[(1 - z/L)^-n] = 1 with z = m + σ ξ; solve for m by Newton on its logarithm
        m = -self.k2 * sigma**2 / self.k1
        for _ in range(60):
            r = 1.0 - (m + sigma * x) / lim
            if m + reach >= lim:
                raise GasVolumeExhaustedError(
                    f"suspension deflection reaches the gas-volume limit V0/A = {lim:.4g} m: "
                    f"mean {m:.4g} m + {x[-1]:.3g} x std {sigma:.4g} m; the road is too rough "
                    f"for this gas volume"
                )
            e0 = w @ r**-n
            e1 = w @ r ** (-n - 1.0)
            step = math.log(e0) / (n * e1 / (lim * e0))
            m -= step
            if abs(step) <= 1e-15 * lim:
                break
        if m + reach >= lim:
            raise GasVolumeExhaustedError(
                f"suspension deflection reaches the gas-volume limit V0/A = {lim:.4g} m: "
                f"mean {m:.4g} m + {x[-1]:.3g} x std {sigma:.4g} m"
            )
        r = 1.0 - (m + sigma * x) / lim
        k = self.weight * n / lim * (w @ r ** (-n - 1.0))
        return k, m

    def step(self, lam, k):
        """One application of the map, with the intermediate quantities."""
        sz, sv = self.stds(lam, k)
        l2, l3 = self.damping(sv)
        k_new, m = self.spring_equivalent(sz)
        return l2 + l3, k_new, (l2, l3, m, sz, sv)


def _check_choice(name, value, choices):
    if value not in choices:
        raise ParameterError(f"{name} must be one of {choices}, got {value!r}")


def linearize(
    suspension: HydropneumaticSuspension,
    road: ISO8608Road | None = None,
    spring: str = "taylor",
    *,
    tol: float = 1e-10,
    max_iter: int = 50,
    quadrature_nodes: int = 20,
) -> LinearizationResult:
    """Equivalent linear suspension of ``suspension`` on ``road`` (the paper's method).

    Parameters
    ----------
    suspension : HydropneumaticSuspension
    road : ISO8608Road, optional
        Defaults to ``ISO8608Road("C", speed=20.0)`` (filtered model, ISO convention).
    spring : {"taylor", "gaussian"}, optional
        Two-term Taylor gas spring (the paper) or the full gas law linearized in the Gaussian
        sense.
    tol : float, optional
        Relative tolerance on λ and k (the returned point satisfies its equations to it).
    max_iter : int, optional
        Newton iterations allowed.
    quadrature_nodes : int, optional
        Gauss–Hermite nodes for ``spring="gaussian"``.

    Returns
    -------
    LinearizationResult

    Raises
    ------
    NoRealSolutionError
        Taylor spring: the deflection std exceeds k1/(2 k2).
    GasVolumeExhaustedError
        Gaussian spring: the quadrature reaches the gas-volume limit.
    ConvergenceError
        Newton's method did not reach ``tol`` in ``max_iter`` iterations.

    Examples
    --------
    >>> import suspension_tf as st
    >>> res = st.linearize(st.HydropneumaticSuspension.paper(), st.ISO8608Road("C"))
    >>> res.converged, res.residual < 1e-10
    (True, True)
    >>> round(res.damping_ratio, 2), round(res.rms["body_acceleration"], 2)  # -, m/s²
    (0.51, 1.25)
    """
    if road is None:
        road = ISO8608Road("C", speed=20.0)
    if not isinstance(suspension, HydropneumaticSuspension):
        raise ParameterError(
            f"suspension must be a HydropneumaticSuspension, got {type(suspension).__name__}"
        )
    if not isinstance(road, ISO8608Road):
        raise ParameterError(f"road must be an ISO8608Road, got {type(road).__name__}")
    _check_choice("spring", spring, SPRINGS)
    if not (isinstance(quadrature_nodes, int) and 2 <= quadrature_nodes <= 200):
        raise ParameterError(
            f"quadrature_nodes must be an int in [2, 200], got {quadrature_nodes!r}"
        )
    if not (tol > 0 and math.isfinite(tol)):
        raise ParameterError(f"tol must be finite and > 0, got {tol!r}")

    model = _Model(suspension, road, spring, quadrature_nodes)
    # Start from the white-road closed form: exact for λ there, and close for a filtered road.
    lam = white_road_damping(
        suspension.hydraulic_damping,
        suspension.friction_force,
        suspension.tire_stiffness,
        road.velocity_intensity,
    )
    k = model.k1
    x = np.log([lam, k])

    def residual(xv):
        lam_, k_ = np.exp(xv)
        lam_new, k_new, extra = model.step(lam_, k_)
        return np.log([lam_new, k_new]) - xv, extra

    history = []
    f, extra = residual(x)
    converged = False
    iterations = 0
    for iterations in range(1, max_iter + 1):
        err = float(np.max(np.abs(np.expm1(f))))
        history.append((float(np.exp(x[0])), float(np.exp(x[1])), err))
        if err <= tol:
            converged = True
            iterations -= 1
            break
        jac = np.empty((2, 2))
        h = 1e-7
        for j in range(2):
            xp = x.copy()
            xp[j] += h
            try:
                jac[:, j] = (residual(xp)[0] - f) / h
            except (NoRealSolutionError, GasVolumeExhaustedError):
                xp[j] -= 2 * h
                jac[:, j] = (f - residual(xp)[0]) / h
        try:
            dx = -np.linalg.solve(jac, f)
        except np.linalg.LinAlgError:
            dx = f  # plain fixed-point step
        # backtrack until the map can be evaluated and the residual does not grow
        t = 1.0
        while True:
            try:
                f_new, extra_new = residual(x + t * dx)
                if np.max(np.abs(f_new)) <= np.max(np.abs(f)) or t < 1e-3:
                    break
            except (NoRealSolutionError, GasVolumeExhaustedError, UnstableSystemError):
                if t < 1e-3:
                    raise
            t *= 0.5
        x, f, extra = x + t * dx, f_new, extra_new
    if not converged:
        raise ConvergenceError(
            f"statistical linearization did not converge in {max_iter} iterations "
            f"(relative residual {history[-1][2]:.3g} > tol {tol:.3g})",
            history=tuple(history),
        )

    lam, k = (float(v) for v in np.exp(x))
    l2, l3, m, sz, sv = extra
    # Report the map's residual at the point returned, not at the previous iterate.
    lam_new, k_new, _ = model.step(lam, k)
    res = max(abs(lam_new / lam - 1.0), abs(k_new / k - 1.0))
    car = QuarterCar(
        sprung_mass=suspension.sprung_mass,
        unsprung_mass=suspension.unsprung_mass,
        tire_stiffness=suspension.tire_stiffness,
        stiffness=k,
        damping=lam,
        gravity=suspension.gravity,
    )
    tail = 0.5 * math.erfc((suspension.gas_limit_deflection - m) / (sz * math.sqrt(2.0)))
    return LinearizationResult(
        suspension=suspension,
        road=road,
        spring=spring,
        equivalent_damping=lam,
        hydraulic_equivalent_damping=l2,
        friction_equivalent_damping=l3,
        equivalent_stiffness=k,
        mean_deflection=m,
        deflection_std=sz,
        velocity_std=sv,
        rms=rms_lyapunov(car, road),
        car=car,
        iterations=iterations,
        residual=res,
        converged=True,
        history=tuple(history),
        gas_limit_probability=tail,
    )
