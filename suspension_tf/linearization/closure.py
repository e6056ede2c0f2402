"""Closures of the statistical linearization: the paper's Gaussian one, and a fitted one.

``closure="gaussian"`` (the paper): the deflection velocity ż2 is taken Gaussian, so
``λ2 = sqrt(8/π) R σ`` and ``λ3 = sqrt(2/π) Ff/σ``.

``closure="fitted"`` (until the derived closure of :mod:`.quarter_car_closure` took the name,
also ``closure="non-gaussian"``): the least-squares
(equivalently, equal-dissipated-power) coefficients for the *actual* distribution of ż2,

* ``λ2 = c3 R σ`` with c3 = E|ż2|³/σ³, and ``λ3 = c1 Ff/σ`` with c1 = E|ż2|/σ;
* a mean damper force ``R a_v σ² + Ff a_f`` (a_v = E[ż2|ż2|]/σ², a_f = E[sign ż2]): the
  gas spring's asymmetry makes ż2 slightly skewed, and the mean deflection shifts to carry
  it;
* the damper force's residual ``e = F_d − λ ż2``, of variance ``(λσ)² (1/ρ² − 1)`` with ρ
  the correlation of the damper force with ż2. It carries no power on average (E[e ż2] = 0),
  so it leaves the velocity and deflection to the shape factors; the body acceleration takes
  it whole by the exact identity ``m2 z̈s = F``; the tire force and the Wk-weighted
  acceleration take its response as that of an independent force with the spectrum a
  Gaussian velocity's residual has (:mod:`suspension_tf.residual`).

On a white road the power balance ``E[F_d ż2] = kt W / 2`` is exact, so with the right c3 the
linear system has the right σ: the closure's whole job is the shape of the distribution. Here
the shape factors (c3, c1, ρ, a_v, a_f, and the deflection's skewness and kurtosis) are
low-order polynomials in three features of the paper's (Gaussian) solution, fitted by least
squares to Monte Carlo on a training grid, each factor's form (:data:`FORMS`) chosen by
leave-one-out error (``docs/make_closure_fit.py``; coefficients in
:mod:`suspension_tf.closure_coefficients`):

* u = ln κ, κ = (1/m1 + 1/m2) λ / ω_v: the damper's relaxation rate against the velocity's
  mean frequency ω_v = σ(d ż2/dt)/σ(ż2). Small κ: inertia dominates and ż2 is nearly
  Gaussian; large κ: the damper force follows the tire force quasi-statically and ż2 ~ sign
  × sqrt of a Gaussian, flatter (c3 → 1.21);
* φ = λ3/λ, the friction share: stick-slip piles ż2 up near zero (c3 up to 1.7);
* η = k2 σ_z2 / k1, the spring's asymmetry: the asymmetries (the velocity's, the friction's
  and the deflection's skewness) are odd in η, zero for a symmetric spring; the other factors
  are even in it.

The deflection's shape enters through the spring: its mean force and least-squares stiffness
``Cov(F, z)/σ²`` are taken under a Gram–Charlier density with the fitted skewness and
kurtosis (:class:`ShapedGasSpring`), which is why the closure takes the full gas law.

It is therefore semi-empirical: the structure is derived, the shape is fitted. The features
are checked against the box of the training data; outside it the result carries the validity
warning ``closure-extrapolated``. ``docs/validation.md`` gives its accuracy on the separate
validation grid beside the Gaussian closure's, and the other closures that were tried.
"""

from __future__ import annotations

import numpy as np

from ..errors import GasVolumeExhaustedError, ParameterError
from ..linear.closed_forms import deflection_variances, velocity_rate_variance
from .elements import Failure

__all__ = [
    "CLOSURES",
    "FEATURES",
    "FITTED_CLOSURES",
    "FORMS",
    "TARGETS",
    "ShapedCoulombFriction",
    "ShapedGasSpring",
    "ShapedOrificeDamper",
    "ShapedTaylorSpring",
    "candidate_forms",
    "design_matrix",
    "features",
    "features_of",
    "is_fitted",
    "shape_factors",
]

CLOSURES = ("gaussian", "non-gaussian", "fitted")
FITTED_CLOSURES = ("fitted",)
"""The names of the semi-empirical closure of this module. ``"non-gaussian"`` is the closure
derived from the moment equations (:mod:`.quarter_car_closure`, docs/theory.md, section 9);
until it was, it named this one."""
FEATURES = ("log_kappa", "friction_share", "spring_asymmetry")
TARGETS = {
    "abs_cube": "velocity_abs_cube",
    "abs_mean": "velocity_abs_mean",
    "force_correlation": "damper_correlation",
    "asym_velocity": "velocity_signed_square",
    "asym_friction": "friction_sign_mean",
    "asym_deflection": "deflection_skewness",
    "deflection_kurtosis": "deflection_kurtosis",
}
"""Shape factor → the key of :attr:`MonteCarloResult.moments` it is fitted to."""


def check_closure(closure):
    if not isinstance(closure, str) or closure not in CLOSURES:
        raise ParameterError(f"closure must be one of {CLOSURES}, got {closure!r}")
    return closure


def check_closure_order(closure_order, closure):
    """``closure_order`` after checking it: None (the derived closure's own order, 8 continued
    to the grid-led 14 where 8 has not settled), or an even int in [2, 10] with
    ``closure="non-gaussian"`` (2 is the Gaussian closure with the gas law; above 10 the
    full series has too many quasi-moments to solve in seconds).

    Examples
    --------
    >>> check_closure_order(6, "non-gaussian"), check_closure_order(None, "gaussian")
    (6, None)
    """
    if closure_order is None:
        return None
    if check_closure(closure) != "non-gaussian":
        raise ParameterError(
            f"closure_order = {closure_order!r} applies to closure='non-gaussian' (the series' "
            f"order), not to closure={closure!r}"
        )
    if (
        not isinstance(closure_order, (int, np.integer))
        or isinstance(closure_order, bool)
        or closure_order < 2
        or closure_order % 2
        or closure_order > 10
    ):
        raise ParameterError(
            f"closure_order must be an even int in [2, 10] (the series' order; default 8), "
            f"got {closure_order!r}"
        )
    return int(closure_order)


def is_fitted(closure) -> bool:
    """Whether ``closure`` names this module's fitted closure (after :func:`check_closure`).

    Examples
    --------
    >>> is_fitted("fitted"), is_fitted("non-gaussian"), is_fitted("gaussian")
    (True, False, False)
    """
    return check_closure(closure) in FITTED_CLOSURES


def default_spring(spring, closure, simulated=None):
    """The spring a closure uses when none is named (``simulated``: the spring of the Monte
    Carlo it is shown beside, "exact" or "taylor", which the derived closure follows).

    The Gaussian closure is the paper's method, with its Taylor spring. The other two take the
    full gas law: the fitted one models the deflection's skewness and kurtosis, which the
    two-term Taylor series cannot carry (its cubic term is missing), and with the Taylor spring
    its tire-load error on the validation grid is larger (docs/validation.md); the derived one
    closes the model whose spring it is given, the gas law by default, or with ``"taylor"``
    the car with the paper's two-term Taylor spring (``simulate(..., spring="taylor")``).
    """
    if spring is not None:
        return spring
    if check_closure(closure) == "non-gaussian" and simulated == "taylor":
        return "taylor"  # the same car as the Monte Carlo's
    return "taylor" if check_closure(closure) == "gaussian" else "gaussian"


def features(m1, m2, kt, k, lam, lam3, k1, k2, intensity, cutoff):
    """The closure's features of an equivalent linear car on its road (arrays)."""
    var_z, var_v = deflection_variances(m1, m2, kt, k, lam, intensity, cutoff)
    omega_v = np.sqrt(velocity_rate_variance(m1, m2, kt, k, lam, intensity, cutoff) / var_v)
    kappa = (1.0 / m1 + 1.0 / m2) * lam / omega_v
    return {
        "log_kappa": np.log(kappa),
        "friction_share": lam3 / lam,
        "spring_asymmetry": k2 * np.sqrt(var_z) / k1,
    }


def features_of(cols, model="filtered", convention="iso", cutoff=0.011):
    """:func:`features` of the rows of a :class:`~suspension_tf.BatchResult`'s columns."""
    from ..road.iso8608 import road_arrays

    w, a = road_arrays(cols, model, convention, cutoff)
    n, m2, g = cols["polytropic_index"], cols["sprung_mass"], cols["gravity"]
    ratio = cols["piston_area"] / cols["gas_volume"]
    k1 = m2 * g * n * ratio
    k2 = m2 * g * n * (n + 1.0) / 2.0 * ratio * ratio
    return features(cols["unsprung_mass"], m2, cols["tire_stiffness"],
                    cols["equivalent_stiffness"], cols["equivalent_damping"],
                    cols["friction_equivalent_damping"], k1, k2, w, a)  # fmt: skip


FORMS = {
    "quadratic": "1, u, φ, u², φ², uφ",
    "quadratic+eta2": "1, u, φ, u², φ², uφ and η²",
    "cubic": "1, u, φ, u², φ², uφ, u³, φ³, u²φ, uφ²",
    "cubic+eta2*linear": "1, u, φ, u², φ², uφ, u³, φ³, u²φ, uφ² and η² × (1, u, φ)",
    "eta*quadratic": "η × (1, u, φ, u², φ², uφ)",
    "eta*quadratic+eta3": "η × (1, u, φ, u², φ², uφ) and η³",
    "eta*linear+eta3*quadratic": "η × (1, u, φ) and η³ × (1, u, φ, u², φ², uφ)",
}
"""The regressor sets a shape factor can take; the fit picks one per factor by leave-one-out."""


def design_matrix(feats, form):
    """The regressors of a shape factor of the given ``form`` (a key of :data:`FORMS`).

    The asymmetries are odd in the spring's asymmetry η (z → −z flips the sign of k2 and of
    every odd moment), so their forms have no term without η.
    """
    u, phi = feats["log_kappa"], feats["friction_share"]
    one = np.ones_like(u)
    quad = [one, u, phi, u * u, phi * phi, u * phi]
    cubic = [*quad, u**3, phi**3, u * u * phi, u * phi * phi]
    if form == "quadratic":
        cols = quad
    elif form == "quadratic+eta2":
        cols = [*quad, feats["spring_asymmetry"] ** 2]
    elif form == "cubic":
        cols = cubic
    elif form == "cubic+eta2*linear":
        eta2 = feats["spring_asymmetry"] ** 2
        cols = [*cubic, eta2, eta2 * u, eta2 * phi]
    elif form == "eta*quadratic":
        eta = feats["spring_asymmetry"]
        cols = [eta * c for c in quad]
    elif form == "eta*quadratic+eta3":
        eta = feats["spring_asymmetry"]
        cols = [eta * c for c in quad] + [eta**3]
    elif form == "eta*linear+eta3*quadratic":
        eta = feats["spring_asymmetry"]
        cols = [eta * c for c in quad[:3]] + [eta**3 * c for c in quad]
    else:
        raise ValueError(f"unknown form {form!r}")
    return np.column_stack(cols)


def candidate_forms(target):
    """The forms a shape factor may take: the asymmetries' are odd in η, the others even."""
    if target.startswith("asym"):
        return ("eta*quadratic", "eta*quadratic+eta3", "eta*linear+eta3*quadratic")
    return ("quadratic", "quadratic+eta2", "cubic", "cubic+eta2*linear")


def shape_factors(feats):
    """The fitted shape factors at ``feats``, and a mask of rows outside the training box."""
    from .closure_coefficients import COEFFICIENTS, FEATURE_RANGES, FORMS_CHOSEN

    # row sums, not a BLAS product: a row then does not depend on how many rows there are
    out = {
        name: (design_matrix(feats, FORMS_CHOSEN[name]) * np.asarray(COEFFICIENTS[name])).sum(1)
        for name in TARGETS
    }
    outside = np.zeros(np.shape(feats["log_kappa"]), dtype=bool)
    for name, (lo, hi) in FEATURE_RANGES.items():
        span = hi - lo
        x = feats[name]
        outside |= (x < lo - 0.05 * span) | (x > hi + 0.05 * span)
    # keep the factors physical where a fit would extrapolate past them
    out["abs_cube"] = np.clip(out["abs_cube"], 1.2, 2.2)
    out["abs_mean"] = np.clip(out["abs_mean"], 0.6, 0.95)
    out["force_correlation"] = np.clip(out["force_correlation"], 0.5, 1.0)
    out["asym_deflection"] = np.clip(out["asym_deflection"], -1.0, 1.0)
    out["deflection_kurtosis"] = np.clip(out["deflection_kurtosis"], 2.2, 4.0)
    return out, outside


class ShapedOrificeDamper:
    """``R ż2|ż2|`` for a non-Gaussian ż2: ``λ2 = c3 R σ`` and mean force ``R a_v σ²``."""

    def __init__(self, coefficient, abs_cube, asymmetry):
        self.coefficient = np.atleast_1d(np.asarray(coefficient, dtype=float))
        self.abs_cube = np.atleast_1d(np.asarray(abs_cube, dtype=float))
        self.asymmetry = np.atleast_1d(np.asarray(asymmetry, dtype=float))

    def damping(self, idx, sigma_v):
        r = self.coefficient[idx]
        return self.abs_cube[idx] * r * sigma_v, r * self.asymmetry[idx] * sigma_v * sigma_v


class ShapedCoulombFriction:
    """``Ff sign(ż2)`` for a non-Gaussian ż2: ``λ3 = c1 Ff / σ`` and mean force ``Ff a_f``."""

    def __init__(self, force, abs_mean, asymmetry):
        self.force = np.atleast_1d(np.asarray(force, dtype=float))
        self.abs_mean = np.atleast_1d(np.asarray(abs_mean, dtype=float))
        self.asymmetry = np.atleast_1d(np.asarray(asymmetry, dtype=float))

    def damping(self, idx, sigma_v):
        f = self.force[idx]
        return self.abs_mean[idx] * f / sigma_v, f * self.asymmetry[idx]


class ShapedTaylorSpring:
    """The Taylor spring ``k1 z + k2 z²`` for a skewed deflection (skewness s).

    Its mean force depends on the first two moments only, so the mean deflection is the
    Gaussian one; the least-squares stiffness ``Cov(F, z)/σ²`` gains ``k2 E[(z-m)³]/σ² = k2 s σ``.
    """

    def __init__(self, base, skewness):
        self.base = base
        self.skewness = np.atleast_1d(np.asarray(skewness, dtype=float))

    def solve_mean(self, idx, sigma, load):
        m, k, failures = self.base.solve_mean(idx, sigma, load)
        return m, k + self.base.k2[idx] * self.skewness[idx] * sigma, failures


class ShapedGasSpring:
    """The full gas law for a deflection of skewness s and excess kurtosis e.

    Expectations are taken under the Gram–Charlier density
    ``φ(x) [1 + s He3(x)/6 + e He4(x)/24]`` of x = (z − m)/σ, which keeps the mean and variance
    and has the given third and fourth moments: the Gauss–Hermite weights of the Gaussian
    spring times that bracket. The stiffness is the least-squares ``Cov(F, z)/σ²``.
    """

    def __init__(self, base, skewness, excess_kurtosis):
        self.base = base
        x = base.nodes
        he3, he4 = x**3 - 3.0 * x, x**4 - 6.0 * x**2 + 3.0
        s = np.atleast_1d(np.asarray(skewness, dtype=float))[:, None]
        e = np.atleast_1d(np.asarray(excess_kurtosis, dtype=float))[:, None]
        self.weights = base.weights[None, :] * (1.0 + s * he3 / 6.0 + e * he4 / 24.0)

    def _sums(self, idx, m, sigma):
        b = self.base
        n, lim = b.index[idx][:, None], b.limit[idx][:, None]
        u = (m[:, None] + sigma[:, None] * b.nodes[None, :]) / lim
        t = -n * np.log1p(-u)
        w = self.weights[idx]
        g = np.expm1(t)  # F / (m2 g)
        return (
            (g * w).sum(axis=1),
            (np.exp(t) / (1.0 - u) * w).sum(axis=1),
            (g * b.nodes[None, :] * w).sum(axis=1),
        )

    def solve_mean(self, idx, sigma, load):
        b = self.base
        n, lim, wgt = b.index[idx], b.limit[idx], b.weight[idx]
        m, _, failures = b.solve_mean(idx, sigma, load)  # the Gaussian root: a close start
        bad = failures[0].mask.copy() if failures else np.zeros(m.shape, dtype=bool)
        target = load / wgt if np.any(load) else np.zeros_like(sigma)
        reach = b.nodes[-1] * sigma
        # Newton per row, each stopping on its own (as the Gaussian spring does), so that a
        # row's result does not depend on the other rows of its batch
        todo = np.flatnonzero(~bad)
        last = np.full(m.size, np.inf)
        for _ in range(60):
            if todo.size == 0:
                break
            e0, e1, _ = self._sums(idx[todo], m[todo], sigma[todo])
            step = (e0 - target[todo]) / (n[todo] * e1 / lim[todo])
            m[todo] -= step
            size = np.abs(step)
            going = (size > 1e-13 * np.abs(m[todo])) & (size < 0.5 * last[todo])
            going &= m[todo] + reach[todo] < lim[todo]
            last[todo] = size
            todo = todo[going]
        new = (m + reach >= lim) & ~bad
        if new.any():
            failures = [*failures, Failure(new, GasVolumeExhaustedError, lambda j: (
                f"the gas volume V0 = {b.volume[idx][j]:.4g} m^3 is too small for this load "
                f"and road: the deflection std sigma = {sigma[j]:.4g} m puts the non-Gaussian "
                f"deflection's quadrature nodes beyond the gas-volume limit V0/A = "
                f"{lim[j]:.4g} m"))]  # fmt: skip
            bad |= new
        _, _, cov = self._sums(idx, np.where(bad, 0.0, m), np.where(bad, 0.0, sigma))
        k = wgt * cov / np.where(bad, 1.0, sigma)
        k = np.where(bad, 1.0, k)
        return m, k, failures
