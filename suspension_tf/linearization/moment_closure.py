"""Maximum-entropy moment closure of a small nonlinear stochastic system: derived, not fitted.

The system is the Itô diffusion ``dx = (A x + B f(x)) dt + G dW`` (d states, W a standard
Wiener process of any dimension, f any force law, smooth or not, evaluated on arrays). Its
stationary density makes every moment equation hold,

    E[𝓛 φ] = 0,   𝓛 φ = ∇φ · (A x + B f(x)) + ½ tr(G Gᵀ ∇²φ),

for test functions φ. The closure takes the density of maximum entropy among those with given
moments of order ≤ N: the exponential family ``p_λ(x) ∝ exp(−Σ λ_α x^α)`` over the monomials
of degree 1 … N, and chooses λ so that the moment equations of those same monomials hold: as
many equations as unknowns, no constant fitted to anything. With N = 2 it is the Gaussian
closure (Gaussian statistical linearization); a linear system's solution has every λ of
degree above 2 zero; where the true stationary density is an exponential of a polynomial of
degree ≤ N (an oscillator with a polynomial potential and linear damping under white noise,
Duffing's among them) the closure finds it exactly. See docs/theory.md, section 9.

Expectations are integrals over a tensor grid (the trapezoidal rule, spectrally accurate for
densities this smooth and this fast-decaying) in coordinates standardized by a reference
Gaussian, so the method is for small d (the grid has ``nodes**d`` points). A larger system
whose forces depend on a few states only (the quarter car: the strut on the deflection and its
velocity) puts those states first, on the grid (``grid_states``), and integrates the others by
Gauss–Hermite quadrature in the reference's conditional coordinates: there the density is a
Gaussian times the exponential of a low-degree polynomial, which a few nodes per state
integrate closely (exactly, for the linear system's Gaussian). ``𝓛 φ`` does not
depend on λ, so it is evaluated once on the grid, and Newton's method with the exact Jacobian
(derivatives of exponential-family expectations are covariances) costs a few matrix products
per iteration.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ..errors import ConvergenceError, ParameterError

__all__ = ["MomentClosureResult", "maximum_entropy_closure", "monomials"]

MAX_POINTS = 2_000_000
"""Most quadrature points a closure may use (memory: a few arrays of points × monomials)."""


def monomials(dim: int, order: int) -> list:
    """Exponent tuples α of the monomials x^α of degree 1 … ``order`` in ``dim`` variables,
    by degree then lexicographically (descending).

    Examples
    --------
    >>> monomials(2, 2)
    [(1, 0), (0, 1), (2, 0), (1, 1), (0, 2)]
    """
    out = []
    for degree in range(1, order + 1):
        out += sorted((a for a in itertools.product(range(degree + 1), repeat=dim)
                       if sum(a) == degree), reverse=True)  # fmt: skip
    return out


@dataclass(frozen=True)
class MomentClosureResult:
    """The closed stationary statistics of the system.

    Attributes
    ----------
    mean : ndarray (d,)
        E[x], in the units of the states.
    covariance : ndarray (d, d)
        Cov(x).
    exponents : list of tuple
        The monomials α of the density's exponent, in standardized coordinates z (below).
    coefficients : ndarray
        Their λ_α: ``p(z) ∝ exp(−Σ λ_α z^α)``.
    origin, scale : ndarray
        The standardization: x = origin + scale @ z.
    moment_residual : float
        Largest |E[𝓛 z^α]| over the closure's own equations, in standardized units (the
        drift of a unit-variance moment per unit time of the system).
    edge_mass : float
        Largest density on the edge of the grid relative to its peak (the truncation).
    iterations : int
        Newton iterations.
    force_mean, force_regression, force_second_moment : ndarray
        E[f] (m,), the least-squares regression C = Cov(x)⁻¹ E[(x − E x) (f − E f)ᵀ] (d, m)
        of the force on every state (the full equivalent linearization, f ≈ E f + Cᵀ (x − E x)),
        and E[f fᵀ] (m, m).
    """

    mean: np.ndarray
    covariance: np.ndarray
    exponents: list
    coefficients: np.ndarray
    origin: np.ndarray
    scale: np.ndarray
    moment_residual: float
    edge_mass: float
    iterations: int
    force_mean: np.ndarray
    force_regression: np.ndarray
    force_second_moment: np.ndarray
    _grid: tuple = field(default=None, repr=False, compare=False)

    def expect(self, g):
        """E[g(x)] under the closed density; g maps an (n, d) array of states to (n,) or (n, k).

        Examples
        --------
        >>> import numpy as np
        >>> a, g = np.array([[-1.0]]), np.array([[1.0]])
        >>> r = maximum_entropy_closure(a, np.zeros((1, 1)), lambda x: 0.0 * x, g, order=2)
        >>> round(float(r.expect(lambda x: x[:, 0] ** 2)), 10)  # σ² = g²/(2·1)
        0.5
        """
        x, w = self._grid
        return np.tensordot(w, np.asarray(g(x), dtype=float), axes=(0, 0))


def maximum_entropy_closure(
    drift_matrix, force_matrix, force, diffusion, *, order: int = 4, reference=None,
    nodes: int | None = None, width: float = 8.0, tol: float = 1e-12, max_iter: int = 60,
    grid_states: int | None = None, hermite_nodes: int = 5, exponents=None,
    edge_tolerance: float | None = None,
) -> MomentClosureResult:  # fmt: skip
    """Stationary statistics of ``dx = (A x + B f(x)) dt + G dW`` by the maximum-entropy closure.

    Parameters
    ----------
    drift_matrix : array_like (d, d)
        A, 1/s (per unit time of the system).
    force_matrix : array_like (d, m)
        B: how each component of f enters each state's rate.
    force : callable
        f: an (n, d) array of states to an (n, m) (or (n,) when m = 1) array of forces.
    diffusion : array_like (d, w)
        G: the state's response to w independent unit-intensity white noises
        (``E[ξ(t) ξ(t+τ)ᵀ] = I δ(τ)``).
    order : int, optional
        N, even, ≥ 2: the highest degree of the density's exponent (2: the Gaussian closure).
    reference : (mean, covariance), optional
        The Gaussian that standardizes the grid (default: the Gaussian closure's, solved first).
    nodes : int, optional
        Grid points per state (default: 161 for d = 1 or 2, 41 for d = 3).
    width : float, optional
        Half-width of the grid in reference standard deviations.
    tol : float, optional
        Newton's tolerance on the moment residual.
    max_iter : int, optional
        Newton iterations allowed.
    grid_states : int, optional
        How many leading states go on the trapezoid grid (1 to 3; default: all, which allows
        at most 3 states). The other states are integrated by Gauss–Hermite quadrature; put
        the states the force depends on first.
    hermite_nodes : int, optional
        Gauss–Hermite nodes per state beyond ``grid_states`` (2 to 12).
    exponents : list of tuple, optional
        The monomials α of the exponent (and of the moment equations), a subset of
        :func:`monomials` ``(d, order)`` that holds every monomial of degree ≤ 2 (default: all).
    edge_tolerance : float, optional
        Largest density on the grid's edge, relative to its peak, that counts as confined
        (default :func:`edge_limit` of ``width``).

    Returns
    -------
    MomentClosureResult

    Raises
    ------
    ParameterError
        Shapes, an odd or small ``order``, more than 3 states, a non-finite force.
    ConvergenceError
        Newton's method did not bring the moment equations below ``tol``, or the density
        reaches the edge of the grid (no confined solution in the family).

    Examples
    --------
    Duffing's oscillator ẍ + c ẋ + k (x + ε x³) = g ξ(t), whose stationary density
    ∝ exp(−(2c/g²)(ẋ²/2 + k x²/2 + k ε x⁴/4)) is in the family of order 4:

    >>> import numpy as np
    >>> c, k, eps, g = 0.4, 1.0, 1.0, 1.0
    >>> a = np.array([[0.0, 1.0], [-k, -c]])
    >>> r = maximum_entropy_closure(a, np.array([[0.0], [-k * eps]]), lambda x: x[:, :1] ** 3,
    ...                             np.array([[0.0], [g]]))
    >>> r.moment_residual < 1e-10
    True
    """
    a, b, g, nodes, grid_states = _checked(drift_matrix, force_matrix, diffusion, order, nodes,
                                           width, grid_states, hermite_nodes)  # fmt: skip
    alphas = _exponents(exponents, a.shape[0], order)
    if reference is None:
        if order == 2:
            reference = _lyapunov_reference(a, g)
        else:
            gauss = maximum_entropy_closure(a, b, force, g, order=2, nodes=nodes, width=width,
                                            tol=tol, max_iter=max_iter, grid_states=grid_states,
                                            hermite_nodes=hermite_nodes)  # fmt: skip
            reference = (gauss.mean, gauss.covariance)
    origin, cov = (np.asarray(v, dtype=float) for v in reference)
    try:
        scale = np.linalg.cholesky(cov)
    except np.linalg.LinAlgError:
        raise ParameterError(
            "reference: the covariance must be positive definite (every state random); a state "
            "that no noise reaches has no stationary density to close"
        ) from None
    grid = _Grid(a, b, force, g, alphas, origin, scale, nodes, width, grid_states, hermite_nodes)
    lam, iterations, residual = grid.solve(tol, max_iter)
    w = grid.weights(lam)
    edge = grid.edge_mass(lam)
    if edge > (edge_limit(width) if edge_tolerance is None else edge_tolerance):
        raise ConvergenceError(
            f"the closed density reaches the edge of its grid (relative density {edge:.1e} at "
            f"{width:g} reference standard deviations): no confined solution of order {order}"
        )
    return _result(grid, lam, w, iterations, residual, edge)


def _exponents(exponents, d, order):
    full = monomials(d, order)
    if exponents is None:
        return full
    chosen = [tuple(int(k) for k in al) for al in exponents]
    unknown = [al for al in chosen if al not in full]
    if unknown:
        raise ParameterError(f"exponents must be monomials of degree 1 to {order} in {d} states, "
                             f"got {unknown[:3]}")  # fmt: skip
    missing = [al for al in full if sum(al) <= 2 and al not in chosen]
    if missing:
        raise ParameterError(f"exponents must hold every monomial of degree <= 2 (the Gaussian "
                             f"part), missing {missing[:3]}")  # fmt: skip
    return [al for al in full if al in chosen]


def edge_limit(width):
    """The largest density on the grid's edge, relative to its peak, of a confined solution:
    a thousand times a Gaussian's at that many standard deviations, within [1e-12, 1e-6].

    Examples
    --------
    >>> f"{edge_limit(8.0):.1e}", f"{edge_limit(7.0):.1e}", f"{edge_limit(4.0):.0e}"
    ('1.3e-11', '2.3e-08', '1e-06')
    """
    return min(1e-6, max(1e-12, 1e3 * math.exp(-0.5 * width**2)))


def _checked(drift_matrix, force_matrix, diffusion, order, nodes, width, grid_states,
             hermite_nodes):  # fmt: skip
    """A, B, G, the node count and the grid states, or a ParameterError that names the input."""
    a = _matrix("drift_matrix", drift_matrix)
    d = a.shape[0]
    if a.shape != (d, d):
        raise ParameterError(f"drift_matrix must be square, got shape {a.shape}")
    if grid_states is None:
        if not 1 <= d <= 3:
            raise ParameterError(f"the maximum-entropy closure integrates on a grid: 1 to 3 "
                                 f"states, got {d} (name grid_states for more)")  # fmt: skip
        grid_states = d
    if not (isinstance(grid_states, int) and 1 <= grid_states <= min(d, 3)):
        raise ParameterError(f"grid_states must be an integer from 1 to {min(d, 3)}, got "
                             f"{grid_states!r}")  # fmt: skip
    if not (isinstance(hermite_nodes, int) and 2 <= hermite_nodes <= 12):
        raise ParameterError(f"hermite_nodes must be an integer from 2 to 12, got "
                             f"{hermite_nodes!r}")  # fmt: skip
    b = _matrix("force_matrix", force_matrix)
    g = _matrix("diffusion", diffusion)
    if b.shape[0] != d or g.shape[0] != d:
        raise ParameterError(f"force_matrix and diffusion need {d} rows (one per state), got "
                             f"{b.shape[0]} and {g.shape[0]}")  # fmt: skip
    if not (isinstance(order, int) and order >= 2 and order % 2 == 0):
        raise ParameterError(f"order must be an even integer >= 2, got {order!r}")
    nodes = (161 if grid_states <= 2 else 41) if nodes is None else nodes
    if not (isinstance(nodes, int) and nodes >= 11):
        raise ParameterError(
            f"nodes must be an integer >= 11 (grid points per state), got {nodes!r}"
        )
    points = nodes**grid_states * hermite_nodes ** (d - grid_states)
    if points > MAX_POINTS:
        raise ParameterError(
            f"nodes = {nodes} on {grid_states} grid states and hermite_nodes = {hermite_nodes} on "
            f"{d - grid_states} others make {points:.3g} quadrature points, above {MAX_POINTS:.0e}"
        )
    if not (np.isfinite(width) and width >= 4.0):
        raise ParameterError(f"width must be >= 4 (reference standard deviations), got {width!r}")
    return a, b, g, nodes, grid_states


def _matrix(name, value):
    m = np.atleast_2d(np.asarray(value, dtype=float))
    if not np.all(np.isfinite(m)):
        raise ParameterError(f"{name} must be finite, got {value!r}")
    return m


def _lyapunov_reference(a, g):
    """The linear part's stationary Gaussian (zero mean): A P + P Aᵀ + G Gᵀ = 0; a Gaussian
    closure's first guess. An unstable A gives the unit covariance as a neutral start."""
    if np.all(np.linalg.eigvals(a).real < 0.0):
        p = scipy.linalg.solve_continuous_lyapunov(a, -g @ g.T)
        return np.zeros(a.shape[0]), 0.5 * (p + p.T)
    return np.zeros(a.shape[0]), np.eye(a.shape[0])


class _Grid:
    """The closure in standardized coordinates z (x = origin + S z, S lower triangular): the
    first ``k`` coordinates on a trapezoid tensor grid, the rest at Gauss–Hermite nodes."""

    def __init__(self, a, b, force, g, alphas, origin, s, nodes, width, k, hermite, basis=True):
        d = a.shape[0]
        axis = np.linspace(-width, width, nodes)
        gh, ghw = np.polynomial.hermite_e.hermegauss(hermite)
        axes = [axis] * k + [gh] * (d - k)
        z = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, d)
        # the Hermite weights carry exp(−z²/2) of their states; the density's exponent carries
        # it too, so it is taken back out of the base weight
        w = np.ones(1)
        for wj in [np.ones(nodes)] * k + [ghw] * (d - k):
            w = np.multiply.outer(w, wj).ravel()
        self.log_base = np.log(w) + 0.5 * np.sum(z[:, k:] ** 2, axis=1)
        x = origin + z @ s.T
        f = np.asarray(force(x), dtype=float).reshape(len(x), -1)
        if f.shape[1] != b.shape[1]:
            raise ParameterError(f"force returns {f.shape[1]} components, force_matrix has "
                                 f"{b.shape[1]} columns")  # fmt: skip
        if not np.all(np.isfinite(f)):
            raise ParameterError(
                "force is not finite on the grid: the density would reach a state where the "
                "force law is undefined (narrow the grid: width)"
            )
        s_inv = np.linalg.inv(s)
        drift = (x @ a.T + f @ b.T) @ s_inv.T  # ż in z coordinates, at every node
        diff = s_inv @ g @ g.T @ s_inv.T
        self.alphas = alphas
        order = max(sum(al) for al in alphas)
        self.z, self.x, self.f = z, x, f
        self.s, self.origin, self.d = s, origin, d
        self.edge = np.any(np.abs(z[:, :k]) >= width * (1.0 - 1e-12), axis=1)
        powers = np.ones((order + 1, len(z), d))
        for j in range(1, order + 1):
            powers[j] = powers[j - 1] * z
        if basis:  # z^α per node (the exponential family's; a Hermite series has its own)
            self.basis = np.column_stack([_power(powers, al) for al in self.alphas])
        self.generator = np.vstack([_generator(powers, drift, diff, al) for al in self.alphas])

    def weights(self, lam):
        e = self.log_base - self.basis @ lam
        w = np.exp(e - e.max())
        return w / w.sum()

    def edge_mass(self, lam):
        if not np.any(self.edge):
            return 0.0
        e = self.log_base - self.basis @ lam
        return float(np.exp(e[self.edge].max() - e.max()))

    def residual(self, lam):
        return self.generator @ self.weights(lam)

    def gaussian_start(self):
        """λ of the standard Gaussian in z (λ of z_i² = ½, the rest 0)."""
        lam = np.zeros(len(self.alphas))
        for j, al in enumerate(self.alphas):
            if sum(al) == 2 and max(al) == 2:
                lam[j] = 0.5
        return lam

    def newton(self, lam, tol, max_iter):
        """Newton on λ, halving steps that do not lower the residual: (λ, iterations,
        residual), or a ConvergenceError that says why."""
        r = self.residual(lam)
        for it in range(1, max_iter + 1):
            w = self.weights(lam)
            mean_basis = w @ self.basis
            jac = -(self.generator * w) @ self.basis + np.outer(r, mean_basis)
            step = np.linalg.lstsq(jac, -r, rcond=None)[0]
            norm = np.max(np.abs(r))
            t = 1.0
            while t > 1e-6:
                trial = lam + t * step
                rt = self.residual(trial)
                if np.all(np.isfinite(rt)) and np.max(np.abs(rt)) < norm:
                    break
                t *= 0.5
            else:
                raise ConvergenceError(
                    f"the maximum-entropy closure stalled at a moment residual of {norm:.2e} "
                    f"after {it} iterations (no step lowers it)"
                )
            lam, r = trial, rt
            if np.max(np.abs(r)) < tol:
                return lam, it, float(np.max(np.abs(r)))
        raise ConvergenceError(
            f"the maximum-entropy closure did not converge in {max_iter} iterations (moment "
            f"residual {np.max(np.abs(r)):.2e}, tolerance {tol:g})"
        )

    def solve(self, tol, max_iter):
        """Newton from the standard Gaussian."""
        return self.newton(self.gaussian_start(), tol, max_iter)


def _power(powers, alpha):
    """z^α at every node from the table powers[k] = z**k."""
    out = np.ones(powers.shape[1])
    for j, k in enumerate(alpha):
        if k:
            out = out * powers[k][:, j]
    return out


def _generator(powers, drift, diff, alpha):
    """𝓛 z^α at every node: Σ_j α_j z^(α−e_j) ż_j + ½ Σ_jk D_jk ∂_j ∂_k z^α."""
    d = len(alpha)
    out = np.zeros(powers.shape[1])
    for j in range(d):
        if alpha[j]:
            lower = list(alpha)
            lower[j] -= 1
            out += alpha[j] * _power(powers, lower) * drift[:, j]
    for j in range(d):
        for k in range(d):
            lower = list(alpha)
            coef = lower[j]
            lower[j] -= 1
            if coef == 0:
                continue
            coef *= lower[k]
            lower[k] -= 1
            if coef == 0 or diff[j, k] == 0.0:
                continue
            out += 0.5 * diff[j, k] * coef * _power(powers, lower)
    return out


def _result(grid, lam, w, iterations, residual, edge):
    x, f = grid.x, grid.f
    mean = w @ x
    xc = x - mean
    cov = (xc * w[:, None]).T @ xc
    fm = w @ f
    cross = (xc * w[:, None]).T @ (f - fm)  # E[(x − Ex)(f − Ef)ᵀ]
    return MomentClosureResult(
        mean=mean, covariance=cov, exponents=list(grid.alphas), coefficients=lam,
        origin=grid.origin, scale=grid.s, moment_residual=residual, edge_mass=edge,
        iterations=iterations, force_mean=fm, force_regression=np.linalg.solve(cov, cross),
        force_second_moment=(f * w[:, None]).T @ f, _grid=(x, w),
    )  # fmt: skip
