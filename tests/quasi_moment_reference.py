"""A brute-force reference for the quasi-moment series (tests only).

This is the series' first implementation (suspension_tf 0.x, before the exact Hermite
algebra): every expectation is a quadrature over the full tensor of nodes (a trapezoid grid on
the grid states, Gauss–Hermite nodes on the others), the test functions are the monomials
z^α, 𝓛 z^α and He_β are evaluated at every node. It shares no code with
``suspension_tf.linearization.quasi_moment`` beyond the node layout of ``moment_closure``,
so the two agree only if the Hermite algebra (the products, the derivatives, the exact
Gaussian integrals in the other states) is right.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.polynomial import hermite_e

from suspension_tf.errors import ConvergenceError, ParameterError
from suspension_tf.linearization.moment_closure import (
    MomentClosureResult,
    _checked,
    _Grid,
    _lyapunov_reference,
    monomials,
)


@dataclass(frozen=True)
class QuasiMomentResult(MomentClosureResult):
    negative_mass: float = 0.0
    moment_scale: float = 0.0


def quasi_moment_exponents(dim: int, order: int, grid_states: int, hermite_degree: int,
                           lead_degree: int | None = None) -> list:  # fmt: skip
    """Degree ≤ hermite_degree in the Hermite states; with lead_degree, also up to lead_degree
    there (≤ hermite_degree beyond the first of them) in the terms of degree ≤ order − 2."""

    def kept(al):
        y = al[grid_states:]
        if sum(y) <= hermite_degree:
            return True
        return (lead_degree is not None and sum(y) <= lead_degree
                and sum(y[1:]) <= hermite_degree and sum(al) <= order - 2)  # fmt: skip

    return [al for al in monomials(dim, order) if kept(al)]


def quasi_moment_closure(
    drift_matrix, force_matrix, force, diffusion, *, order: int = 8, reference=None,
    nodes: int | None = None, width: float = 8.0, grid_states: int | None = None,
    hermite_nodes: int = 3, hermite_degree: int = 2, tol: float = 1e-9, max_iter: int = 30,
    identities=None, lead_degree: int | None = None,
) -> QuasiMomentResult:  # fmt: skip
    a, b, g, nodes, grid_states = _checked(drift_matrix, force_matrix, diffusion, 2, nodes,
                                           width, grid_states, hermite_nodes)  # fmt: skip
    d = a.shape[0]
    if not (isinstance(order, int) and order >= 2):
        raise ParameterError(f"order must be an integer >= 2, got {order!r}")
    if not (isinstance(hermite_degree, int) and 0 <= hermite_degree <= order):
        raise ParameterError(f"hermite_degree must be an integer from 0 to order = {order}, got "
                             f"{hermite_degree!r}")  # fmt: skip
    betas = quasi_moment_exponents(d, order, grid_states, hermite_degree, lead_degree)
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
    top = max(max(be) for be in betas)
    table = [hermite_e.hermeval(z, [0.0] * k + [1.0]) for k in range(top + 1)]  # (n, d) each
    out = np.ones((len(z), len(betas)))
    for j, be in enumerate(betas):
        for i, k in enumerate(be):
            if k:
                out[:, j] *= table[k][:, i]
    return out


def _solve(grid, betas):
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
