"""Quasi-moment-neglect closure of a small nonlinear stochastic system: derived, not fitted.

The system is the Itô diffusion ``dx = (A x + B f(x)) dt + G dW`` of
:mod:`~suspension_tf.linearization.moment_closure`. Its stationary density is written as a
Gram–Charlier series about a reference Gaussian N(m, S Sᵀ), in the standardized state
z = S⁻¹ (x − m),

    p(z) = φ(z) [1 + Σ_β c_β He_β(z)],

φ the standard normal density and He_β the multivariate (probabilists') Hermite polynomials
over a set of multi-indices β of degree 1 … N; c_β = E[He_β(z)] / β! are the density's
quasi-moments, and every quasi-moment outside the set is neglected (set to zero). The
moment equations E[𝓛 z^α] = 0 of the monomials of the same set are then *linear* in c,

    Σ_β c_β E_φ[He_β 𝓛 z^α] = −E_φ[𝓛 z^α],

one linear solve: no Newton iteration, nothing to stall, and the density is normalized
whatever c is. The reference is then moved to the solution's mean and covariance and the
solve repeated, until it stops moving (the first- and second-order quasi-moments then vanish:
the reference is the density's own Gaussian part). Nothing is fitted: with a linear force the
fixed point is the Lyapunov Gaussian (every c zero), which is Gaussian linearization; on
Duffing's oscillator the variance converges to the exact one as N grows (docs/theory.md,
section 9). The truncated series can be negative in places; its moments are those of a
linear functional that makes the equations hold, and ``negative_mass`` says how much of it
is below zero.

States beyond ``grid_states`` (those the force does not depend on) enter the series with
degree at most ``hermite_degree``; every integrand is then a polynomial of low degree in them
times their Gaussian weight, which ``hermite_nodes`` Gauss–Hermite nodes integrate exactly
(3 nodes are exact to degree 5: enough for ``hermite_degree`` 2 and a drift linear in them).
The leading states go on a trapezoid grid weighted by φ, which handles forces that are not
smooth (friction's jump, the orifice's and the tire clip's kinks).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.polynomial import hermite_e

from ..errors import ConvergenceError, ParameterError
from .moment_closure import MomentClosureResult, _checked, _Grid, _lyapunov_reference, monomials

__all__ = ["QuasiMomentResult", "quasi_moment_closure", "quasi_moment_exponents"]


@dataclass(frozen=True)
class QuasiMomentResult(MomentClosureResult):
    """A :class:`MomentClosureResult` whose ``coefficients`` are the quasi-moments c_β of the
    ``exponents`` β (p(z) = φ(z) [1 + Σ c_β He_β(z)] in the standardized coordinates z).

    Attributes
    ----------
    negative_mass : float
        ∫ max(−p, 0): the part of the truncated series below zero (0 for a density).
    moment_scale : float
        Largest |E[𝓛 z^α]| under the last reference Gaussian alone: the imbalance the series
        corrects, against which ``moment_residual`` is round-off (a relative 1e-10 or less).
    """

    negative_mass: float = 0.0
    moment_scale: float = 0.0


def quasi_moment_exponents(dim: int, order: int, grid_states: int, hermite_degree: int) -> list:
    """The multi-indices β of the series: degree 1 … ``order``, at most ``hermite_degree`` in
    the states beyond the first ``grid_states``.

    Examples
    --------
    >>> quasi_moment_exponents(3, 2, 2, 1)
    [(1, 0, 0), (0, 1, 0), (0, 0, 1), (2, 0, 0), (1, 1, 0), (1, 0, 1), (0, 2, 0), (0, 1, 1)]
    """
    return [al for al in monomials(dim, order) if sum(al[grid_states:]) <= hermite_degree]


def quasi_moment_closure(
    drift_matrix, force_matrix, force, diffusion, *, order: int = 8, reference=None,
    nodes: int | None = None, width: float = 8.0, grid_states: int | None = None,
    hermite_nodes: int = 3, hermite_degree: int = 2, tol: float = 1e-9, max_iter: int = 30,
    identities=None,
) -> QuasiMomentResult:  # fmt: skip
    """Stationary statistics of ``dx = (A x + B f(x)) dt + G dW`` by quasi-moment neglect.

    Parameters
    ----------
    drift_matrix, force_matrix, force, diffusion
        A (d, d) in 1/s, B (d, m), f (an (n, d) array of states to (n, m) forces) and G (d, w)
        as for :func:`~suspension_tf.linearization.maximum_entropy_closure`.
    order : int, optional
        N ≥ 2: the highest degree of the series (2: the Gaussian closure).
    reference : (mean, covariance), optional
        The first reference Gaussian (default: the linear part's Lyapunov solution).
    nodes : int, optional
        Trapezoid nodes per grid state (default: 161 for one or two grid states, 41 for three).
    width : float, optional
        Half-width of the grid in reference standard deviations (≥ 4).
    grid_states : int, optional
        How many leading states go on the grid (1 to 3; default all, at most 3): those the
        force depends on.
    hermite_nodes : int, optional
        Gauss–Hermite nodes per other state (2 to 12).
    hermite_degree : int, optional
        Highest degree of the series in the other states (0 to ``order``).
    tol : float, optional
        The fixed point's tolerance: the largest move of the reference's mean, in its own
        standard deviations, and of its standard deviations, relative.
    max_iter : int, optional
        Reference moves allowed.
    identities : callable, optional
        ``(mean, covariance) -> (mean, covariance)`` applied to each new reference: moments
        that hold exactly in every stationary state (such as E[ż] = 0 for a position z), made
        exact to the last bit so that a jump of the force stays on a grid line.

    Returns
    -------
    QuasiMomentResult

    Raises
    ------
    ParameterError
        Shapes, a small ``order``, ``hermite_degree`` out of range, a non-finite force.
    ConvergenceError
        The linear system is singular, the solution's covariance is not positive definite,
        or the reference did not settle in ``max_iter`` moves.

    Examples
    --------
    Duffing's oscillator ẍ + c ẋ + k (x + ε x³) = g ξ(t) (exact variance 0.54216, Gaussian
    closure 0.50000):

    >>> import numpy as np
    >>> a = np.array([[0.0, 1.0], [-1.0, -0.4]])
    >>> r = quasi_moment_closure(a, np.array([[0.0], [-1.0]]), lambda x: x[:, :1] ** 3,
    ...                          np.array([[0.0], [1.0]]))
    >>> round(float(r.covariance[0, 0]), 4)
    0.5421
    """
    a, b, g, nodes, grid_states = _checked(drift_matrix, force_matrix, diffusion, 2, nodes,
                                           width, grid_states, hermite_nodes)  # fmt: skip
    d = a.shape[0]
    if not (isinstance(order, int) and order >= 2):
        raise ParameterError(f"order must be an integer >= 2, got {order!r}")
    if not (isinstance(hermite_degree, int) and 0 <= hermite_degree <= order):
        raise ParameterError(f"hermite_degree must be an integer from 0 to order = {order}, got "
                             f"{hermite_degree!r}")  # fmt: skip
    betas = quasi_moment_exponents(d, order, grid_states, hermite_degree)
    if reference is None:
        reference = _lyapunov_reference(a, g)
    mean, cov = (np.asarray(v, dtype=float) for v in reference)
    for it in range(1, max_iter + 1):
        if identities is not None:
            mean, cov = identities(mean, cov)
        s = _cholesky(cov)
        grid = _Grid(a, b, force, g, betas, mean, s, nodes, width, grid_states, hermite_nodes,
                     basis=False)  # fmt: skip
        c, w, scale = _solve(grid, betas)
        new_mean, new_cov = _moments(grid.x, w)
        sd, new_sd = np.sqrt(np.diag(cov)), np.sqrt(np.abs(np.diag(new_cov)))
        move = max(np.max(np.abs(np.linalg.solve(s, new_mean - mean))),
                   np.max(np.abs(new_sd / sd - 1.0)))  # fmt: skip
        if move < tol:
            return _result(grid, betas, c, w, it, mean, s, scale)
        mean, cov = new_mean, new_cov
    raise ConvergenceError(
        f"the quasi-moment closure's reference did not settle in {max_iter} moves (last move "
        f"{move:.1e} standard deviations, tolerance {tol:g})"
    )


def _cholesky(cov):
    try:
        return np.linalg.cholesky(0.5 * (cov + cov.T))
    except np.linalg.LinAlgError:
        raise ConvergenceError(
            "the quasi-moment closure's covariance is not positive definite: the truncated "
            "series has no stationary solution of this order (lower the order)"
        ) from None


def _hermite(z, betas):
    """He_β(z) at every node, (n, len(betas))."""
    top = max(max(be) for be in betas)
    table = [hermite_e.hermeval(z, [0.0] * k + [1.0]) for k in range(top + 1)]  # (n, d) each
    out = np.ones((len(z), len(betas)))
    for j, be in enumerate(betas):
        for i, k in enumerate(be):
            if k:
                out[:, j] *= table[k][:, i]
    return out


def _solve(grid, betas):
    """The quasi-moments c and the signed node weights w of p = φ (1 + Σ c He)."""
    w0 = np.exp(grid.log_base - 0.5 * np.sum(grid.z**2, axis=1))
    w0 /= w0.sum()
    he = _hermite(grid.z, betas)
    gw = grid.generator * w0
    mat, rhs = gw @ he, -gw.sum(axis=1)
    lu = scipy.linalg.lu_factor(mat, check_finite=False)
    if not np.all(np.isfinite(lu[0])) or np.min(np.abs(np.diag(lu[0]))) == 0.0:
        raise ConvergenceError(
            "the quasi-moment closure's moment equations are singular at this order"
        )
    c = scipy.linalg.lu_solve(lu, rhs)
    c -= scipy.linalg.lu_solve(lu, mat @ c - rhs)  # one refinement: the equations to round-off
    return c, w0 * (1.0 + he @ c), float(np.max(np.abs(rhs)))


def _moments(x, w):
    mean = w @ x
    xc = x - mean
    return mean, (xc * w[:, None]).T @ xc


def _result(grid, betas, c, w, iterations, origin, s, scale):
    x, f = grid.x, grid.f
    mean, cov = _moments(x, w)
    fm = w @ f
    cross = (x - mean).T @ ((f - fm) * w[:, None])
    return QuasiMomentResult(
        mean=mean, covariance=cov, exponents=list(betas), coefficients=c, origin=origin,
        scale=s, moment_residual=float(np.max(np.abs(grid.generator @ w))),
        edge_mass=float(np.max(np.abs(w[grid.edge]), initial=0.0) / np.max(np.abs(w))),
        iterations=iterations, force_mean=fm, force_regression=np.linalg.solve(cov, cross),
        force_second_moment=(f * w[:, None]).T @ f, _grid=(x, w),
        negative_mass=float(-np.sum(w[w < 0.0])), moment_scale=scale,
    )  # fmt: skip
