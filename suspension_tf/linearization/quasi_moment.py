"""Quasi-moment-neglect closure of a small nonlinear stochastic system: derived, not fitted.

The system is the Itô diffusion ``dx = (A x + B f(x)) dt + G dW`` of
:mod:`~suspension_tf.linearization.moment_closure`. Its stationary density is written as a
Gram–Charlier series about a reference Gaussian N(m, S Sᵀ), in the standardized state
z = S⁻¹ (x − m),

    p(z) = φ(z) [1 + Σ_β c_β He_β(z)],

φ the standard normal density and He_β the multivariate (probabilists') Hermite polynomials
over a set of multi-indices β of degree 1 … N; c_β = E[He_β(z)] / β! are the density's
quasi-moments, and every quasi-moment outside the set is neglected (set to zero). The
moment equations E[𝓛 ψ_α] = 0 of the test functions ψ_α = He_α / √α! of the same set (the
span of the monomials z^α) are then *linear* in c,

    Σ_β c_β E_φ[He_β 𝓛 ψ_α] = −E_φ[𝓛 ψ_α],

one linear solve: no Newton iteration, nothing to stall, and the density is normalized
whatever c is. The reference is then moved to the solution's mean and covariance and the
solve repeated, until it stops moving (the first- and second-order quasi-moments then vanish:
the reference is the density's own Gaussian part). Nothing is fitted: with a linear force the
fixed point is the Lyapunov Gaussian (every c zero), which is Gaussian linearization; on
Duffing's oscillator the variance converges to the exact one as N grows (docs/theory.md,
section 9). The truncated series can be negative in places; its moments are those of a
linear functional that makes the equations hold, and ``negative_mass`` says how much of it
is below zero.

The force may depend only on the leading ``grid_states`` states u; the others, y, enter the
series with degree at most ``hermite_degree``. Every integral is then exact Hermite algebra
except the force's: E_φ[ψ_β 𝓛 ψ_α] of the linear drift is a sparse matrix of coefficients,
the y-part of each force term is a Kronecker delta, and what remains is the force's Hermite
moments E[f ψ_r(u)] on a grid in u: the trapezoid rule, split into Gauss–Legendre panels at
the force's kinks and jumps where the caller names them (``breaks``: a bump stop's contact,
friction's jump), high order on either side (:mod:`.grid_rule`). The tables of that algebra do not
depend on the reference, so a move of the reference costs one evaluation of the force on the
grid, a few small contractions and one linear solve (:mod:`.hermite_tables`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ..errors import ConvergenceError, ParameterError
from .grid_rule import panel_rule
from .hermite_tables import hermite_table, tables
from .moment_closure import MAX_POINTS, MomentClosureResult, _lyapunov_reference, _matrix

__all__ = ["QuasiMomentResult", "quasi_moment_closure", "quasi_moment_exponents"]

CONTRACTION = 0.9
"""A reference move longer than this share of the last one is taken as not contracting: the
next moves are shortened (halved, down to :data:`MIN_STEP` of the full move). A fixed point of
the full map is one of every shortened one, so only the path to it changes; where the full map
overshoots (its moves alternate and do not shrink) the shortened map contracts."""

MIN_STEP = 0.125
"""The shortest reference move, as a share of the full one."""

ROUND_OFF_UNITS = 2.0
"""Refinement on a nearby factorization that stalls within this many units of the residual's
round-off (:func:`_round_off`) keeps its solution. A fresh factorization's own residual lay
at 0.25-0.85 of one unit on the grid-led series (1902 unknowns, test design 44) and at 1.5 on
a random matrix of 400 (``tests/test_quasi_moment.py``), while refinement there reached
0.2-1.0."""

EXPECT_NODES = 5
"""Gauss–Hermite nodes per non-grid state in :meth:`QuasiMomentResult.expect` (exact for the
series, of degree ≤ 2 there, times a function of degree ≤ 7 in those states)."""


@dataclass(frozen=True)
class QuasiMomentResult(MomentClosureResult):
    """A :class:`MomentClosureResult` whose ``coefficients`` are the quasi-moments c_β of the
    ``exponents`` β (p(z) = φ(z) [1 + Σ c_β He_β(z)] in the standardized coordinates z).

    ``moment_residual`` is the largest |E[𝓛 ψ_α]| at the solution, for the normalized Hermite
    test functions ψ_α of the series' own multi-indices; ``edge_mass`` the largest weight of
    the grid marginal on the grid's boundary, relative to its largest.

    Attributes
    ----------
    moment_scale : float
        Largest |E[𝓛 ψ_α]| under the last reference Gaussian alone: the imbalance the series
        corrects, against which ``moment_residual`` is round-off (a relative 1e-10 or less).
    """

    moment_scale: float = 0.0
    _series: object = field(default=None, repr=False, compare=False)

    def expect(self, g):
        """E[g(x)] under the series: the grid in the grid states, :data:`EXPECT_NODES`
        Gauss–Hermite nodes in the others. g maps an (n, d) array of states to (n,) or (n, k).

        Examples
        --------
        >>> import numpy as np
        >>> a = np.array([[0.0, 1.0], [-1.0, -0.4]])
        >>> r = quasi_moment_closure(a, np.array([[0.0], [-1.0]]), lambda x: x[:, :1] ** 3,
        ...                          np.array([[0.0], [1.0]]), order=4)
        >>> bool(np.isclose(r.expect(lambda x: x[:, 0] ** 2), r.covariance[0, 0]))
        True
        """
        x, w = self._full_nodes
        return np.tensordot(w, np.asarray(g(x), dtype=float), axes=(0, 0))

    def expect_grid(self, g):
        """E[g(x)] for a g of the grid states only, on the grid alone (the other states are
        integrated out exactly; g sees them as NaN, and a g that reads them is refused)."""
        sol = self._series
        x = sol.grid_states_only()
        out = np.tensordot(sol.marginal[()], np.asarray(g(x), dtype=float), axes=(0, 0))
        if not np.all(np.isfinite(out)):
            raise ParameterError("expect_grid: the function reads states beyond the grid states")
        return out

    def expect_linear(self, combination, g, breaks=()):
        """E[g(ℓ·x)] for a g of one linear combination ℓ·x of the grid states, exactly for the
        series: with ℓ·x = μ + σ v (v standard normal under the reference) and â the
        combination's direction in the grid coordinates u, Stein's identity reduces the
        Hermite moments of g to a 1D integral (:meth:`.SeriesTables.ridge_moments`), done on
        Gauss–Legendre panels split at ``breaks`` (values of ℓ·x where g has a kink or a jump).

        Parameters
        ----------
        combination : (d,) array_like
            ℓ, zero beyond the grid states.
        g : callable
            Maps an array of values of ℓ·x to an array of the same shape.
        breaks : sequence of float, optional
            Where g is not smooth, in the units of ℓ·x.

        Examples
        --------
        >>> import numpy as np
        >>> a = np.array([[0.0, 1.0], [-1.0, -0.4]])
        >>> r = quasi_moment_closure(a, np.array([[0.0], [-1.0]]), lambda x: x[:, :1] ** 3,
        ...                          np.array([[0.0], [1.0]]), order=4)
        >>> bool(np.isclose(r.expect_linear([1.0, 0.0], lambda v: v**2), r.covariance[0, 0]))
        True
        """
        sol = self._series
        tab, k = sol.tab, sol.tab.k
        ell = np.asarray(combination, dtype=float).ravel()
        if ell.shape != (tab.d,) or np.any(ell[k:] != 0.0):
            raise ParameterError(f"combination must have {tab.d} entries, zero beyond the "
                                 f"{k} grid states, got {combination!r}")  # fmt: skip
        if not np.any(ell):
            return float(np.asarray(g(np.zeros(1)), dtype=float)[0])
        moments = _ridge_moments(tab, ell, g, breaks, sol.mean, sol.s)  # E[ψ_r(u) g]
        out = 0.0
        for be, j in tab.col.items():
            if not any(be[k:]):  # a Hermite factor in the other states integrates to zero
                out += (1.0 if j == 0 else sol.c[j - 1]) * moments[be[:k]]
        return float(out)

    @functools.cached_property
    def _full_nodes(self):
        return self._series.full_nodes(EXPECT_NODES)

    @functools.cached_property
    def negative_mass(self) -> float:
        """∫ max(−p, 0) (on the nodes of :meth:`expect`): the part of the truncated series
        below zero (0 for a density)."""
        w = self._full_nodes[1]
        return float(-np.sum(w[w < 0.0]))


def quasi_moment_exponents(dim: int, order: int, grid_states: int, hermite_degree: int,
                           lead_degree: int | None = None) -> list:  # fmt: skip
    """The multi-indices β of the series: degree 1 … ``order``, at most ``hermite_degree`` in
    the states beyond the first ``grid_states`` (with ``lead_degree``, also the terms of
    :func:`quasi_moment_closure`'s extension), by degree.

    Examples
    --------
    >>> quasi_moment_exponents(3, 2, 2, 1)
    [(1, 0, 0), (0, 1, 0), (0, 0, 1), (2, 0, 0), (1, 1, 0), (1, 0, 1), (0, 2, 0), (0, 1, 1)]
    >>> [be for be in quasi_moment_exponents(3, 5, 2, 2, lead_degree=3) if be[2] > 2]
    [(0, 0, 3)]
    """
    return list(tables(dim, grid_states, order, hermite_degree, 11, 4.0, lead_degree).betas)


def quasi_moment_closure(
    drift_matrix, force_matrix, force, diffusion, *, order: int = 8, reference=None,
    nodes: int | None = None, width: float = 8.0, grid_states: int | None = None,
    hermite_degree: int = 2, lead_degree: int | None = None, tol: float = 1e-9,
    max_iter: int = 30, identities=None, breaks=None, ridges=None, base: int | None = None,
) -> QuasiMomentResult:  # fmt: skip
    """Stationary statistics of ``dx = (A x + B f(x)) dt + G dW`` by quasi-moment neglect.

    Parameters
    ----------
    drift_matrix, force_matrix, force, diffusion
        A (d, d) in 1/s, B (d, m), f (an (n, d) array of states to (n, m) forces, depending
        on the first ``grid_states`` states only) and G (d, w), as for
        :func:`~suspension_tf.linearization.maximum_entropy_closure`.
    order : int, optional
        N ≥ 2: the highest degree of the series (2: the Gaussian closure).
    reference : (mean, covariance), optional
        The first reference Gaussian (default: the linear part's Lyapunov solution).
    nodes : int, optional
        Nodes per grid state (default: 161 for one or two grid states, 41 for three).
    width : float, optional
        Half-width of the grid in reference standard deviations (≥ 4): the force's integrals
        are truncated there, the rest is exact.
    grid_states : int, optional
        How many leading states go on the grid (1 to 3; default all, at most 3): those the
        force depends on.
    hermite_degree : int, optional
        Highest degree of the series in the other states (0 to ``order``).
    lead_degree : int, optional
        Also keep the terms of degree ``hermite_degree`` + 1 … ``lead_degree`` in the other
        states, with at most ``hermite_degree`` of it outside the first of them, up to total
        degree ``order`` − 2 (≥ ``hermite_degree``; default None: none). The first
        other state is then carried further from Gaussian than the rest, at a fraction of the
        cost of raising ``hermite_degree`` (the quarter car's tire deflection:
        docs/theory.md, section 9).
    tol : float, optional
        The fixed point's tolerance: the largest move of the reference's mean, in its own
        standard deviations, and of its standard deviations, relative.
    max_iter : int, optional
        Reference moves allowed (a move that does not contract halves the next ones, down to
        :data:`MIN_STEP` of the full move).
    identities : callable, optional
        ``(mean, covariance) -> (mean, covariance)`` applied to each new reference: moments
        that hold exactly in every stationary state (such as E[ż] = 0 for a position z), made
        exact to the last bit so that a jump of the force stays on a grid line.
    breaks : sequence of sequences of float, optional
        Per grid state, its values (in its own units) where the force has a kink or a jump:
        that state's rule is then split there into Gauss–Legendre panels, high order where
        the uniform trapezoid rule is second order (:mod:`.grid_rule`). Honoured for a state
        that is a function of its own grid coordinate alone (the first; another when the
        reference makes it uncorrelated with the grid states before it, as an identity can),
        elsewhere the uniform rule stays.
    ridges : sequence, optional
        Per force column, None or ``(combination, g, breaks)``: the column is g(ℓ·x), a
        function of one linear combination ℓ (zero beyond the grid states) with kinks or jumps
        at ``breaks`` (values of ℓ·x). Its terms in the moment equations are then integrated
        exactly, by Stein's identity along ℓ (:meth:`.SeriesTables.ridge_moments`), where a
        kink oblique to the grid would leave the grid's rule second order; ``force`` must
        still return the column (the result's force statistics are the grid's).
    base : int, optional
        With ``order`` above it, the grid-led series: every term of the series of order
        ``base``, and up to ``order`` − 2 j the terms with j ≤ ``hermite_degree`` of their
        degree in the other states, so that the series goes furthest in the grid states, where
        the force acts (docs/theory.md, section 9). Default None: the terms of degree ≤
        ``order`` with at most ``hermite_degree`` in the other states.

    Returns
    -------
    QuasiMomentResult

    Raises
    ------
    ParameterError
        Shapes, a small ``order``, ``hermite_degree`` or ``lead_degree`` out of range, a
        non-finite force, a force that depends on states beyond the grid.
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
    a, b, g, k = _checked(drift_matrix, force_matrix, diffusion, grid_states, order,
                          hermite_degree, lead_degree)  # fmt: skip
    nodes = _checked_grid(nodes, k, width)
    breaks = _checked_breaks(breaks, k)
    ridges = _checked_ridges(ridges, b.shape[1], a.shape[0], k)
    if base is not None and not (isinstance(base, int) and 2 <= base < order):
        raise ParameterError(f"base must be an int in [2, order) = [2, {order}), got {base!r}")
    tab = tables(a.shape[0], k, order, hermite_degree, nodes, float(width), lead_degree, base)
    mean, cov = _lyapunov_reference(a, g) if reference is None else reference
    mean, cov = np.array(mean, dtype=float), np.array(cov, dtype=float)
    lu = None  # the last factorization: the next reference's matrix is close to it
    step, last = 1.0, np.inf
    for it in range(1, max_iter + 1):
        if identities is not None:
            mean, cov = identities(mean, cov)
        s = _cholesky(cov)
        sol = _Solution(tab, a, b, force, g, mean, s, check=it == 1, lu=lu, breaks=breaks,
                        ridges=ridges)  # fmt: skip
        lu = sol.lu
        new_mean, new_cov = sol.moments()
        sd, new_sd = np.sqrt(np.diag(cov)), np.sqrt(np.abs(np.diag(new_cov)))
        move = max(np.max(np.abs(np.linalg.solve(s, new_mean - mean))),
                   np.max(np.abs(new_sd / sd - 1.0)))  # fmt: skip
        if move < tol:
            return sol.result(it)
        if move > CONTRACTION * last:  # not contracting: a shorter step to the same fixed point
            step = max(0.5 * step, MIN_STEP)
        last = move
        mean, cov = mean + step * (new_mean - mean), cov + step * (new_cov - cov)
    raise ConvergenceError(
        f"the quasi-moment closure's reference did not settle in {max_iter} moves (last move "
        f"{move:.1e} standard deviations, tolerance {tol:g})"
    )


def _checked(drift_matrix, force_matrix, diffusion, grid_states, order, hermite_degree,
             lead_degree=None):  # fmt: skip
    a = _matrix("drift_matrix", drift_matrix)
    d = a.shape[0]
    if a.shape != (d, d):
        raise ParameterError(f"drift_matrix must be square, got shape {a.shape}")
    b, g = _matrix("force_matrix", force_matrix), _matrix("diffusion", diffusion)
    if b.shape[0] != d or g.shape[0] != d:
        raise ParameterError(f"force_matrix and diffusion need {d} rows (one per state), got "
                             f"{b.shape[0]} and {g.shape[0]}")  # fmt: skip
    k = min(d, 3) if grid_states is None else grid_states
    if not (isinstance(k, int) and 1 <= k <= min(d, 3)):
        raise ParameterError(f"grid_states must be an integer from 1 to {min(d, 3)}, got "
                             f"{grid_states!r}")  # fmt: skip
    if not (isinstance(order, int) and order >= 2):
        raise ParameterError(f"order must be an integer >= 2, got {order!r}")
    if not (isinstance(hermite_degree, int) and 0 <= hermite_degree <= order):
        raise ParameterError(f"hermite_degree must be an integer from 0 to order = {order}, got "
                             f"{hermite_degree!r}")  # fmt: skip
    if lead_degree is not None and not (isinstance(lead_degree, int)
                                        and lead_degree >= hermite_degree):  # fmt: skip
        raise ParameterError(f"lead_degree must be None or an integer >= hermite_degree = "
                             f"{hermite_degree}, got {lead_degree!r}")  # fmt: skip
    return a, b, g, k


def _checked_grid(nodes, k, width):
    nodes = (161 if k <= 2 else 41) if nodes is None else nodes
    if not (isinstance(nodes, int) and nodes >= 11):
        raise ParameterError(f"nodes must be an integer >= 11 (grid points per state), got "
                             f"{nodes!r}")  # fmt: skip
    if nodes**k > MAX_POINTS:
        raise ParameterError(f"nodes = {nodes} on {k} grid states make {nodes**k:.3g} grid "
                             f"points, above {MAX_POINTS:.0e}")  # fmt: skip
    if not (np.isfinite(width) and width >= 4.0):
        raise ParameterError(f"width must be >= 4 (reference standard deviations), got {width!r}")
    return nodes


def _checked_breaks(breaks, k):
    if breaks is None:
        return None
    out = [np.asarray(b, dtype=float).ravel() for b in breaks]
    if len(out) != k or not all(np.all(np.isfinite(b)) for b in out):
        raise ParameterError(f"breaks must give {k} sequences of finite values (one per grid "
                             f"state), got {breaks!r}")  # fmt: skip
    return out


def _checked_ridges(ridges, m, d, k):
    if ridges is None:
        return None
    if len(ridges) != m:
        raise ParameterError(f"ridges must give {m} entries (one per force column), got "
                             f"{len(ridges)}")  # fmt: skip
    out = []
    for j, ridge in enumerate(ridges):
        if ridge is None:
            out.append(None)
            continue
        ell, g, breaks = ridge
        ell = np.asarray(ell, dtype=float).ravel()
        if ell.shape != (d,) or np.any(ell[k:] != 0.0) or not np.any(ell[:k]):
            raise ParameterError(
                f"ridges[{j}]'s combination must have {d} entries, not all zero, zero beyond "
                f"the {k} grid states, got {ridge[0]!r}"
            )
        out.append((ell, g, [float(x) for x in np.ravel(breaks)]))
    return out


def _standardized_breaks(breaks, mean, s, k):
    """The breaks in each grid coordinate, where the state is that coordinate's alone."""
    if breaks is None:
        return None
    return [(b - mean[i]) / s[i, i] if not np.any(s[i, :i]) else () for i, b in enumerate(breaks)]


def _cholesky(cov):
    try:
        return np.linalg.cholesky(0.5 * (cov + cov.T))
    except np.linalg.LinAlgError:
        raise ConvergenceError(
            "the quasi-moment closure's covariance is not positive definite: the truncated "
            "series has no stationary solution of this order (lower the order)"
        ) from None


class _Solution:
    """The series solved about one reference N(m, S Sᵀ): c̃ (normalized: c̃_β = c_β √β!)."""

    def __init__(self, tab, a, b, force, g, mean, s, check=False, lu=None, breaks=None,
                 ridges=None):  # fmt: skip
        self.tab, self.mean, self.s = tab, mean, s
        d, k = tab.d, tab.k
        self.rules = tab.state_rules(_standardized_breaks(breaks, mean, s, k))
        axes = [t for t, _, _ in self.rules]
        u = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, k)
        self.u = u
        x = mean + u @ s[:, :k].T  # the other states at z = 0: the force must not see them
        self.f = _force(force, x, b.shape[1], s, k if check else None)
        s_inv = scipy.linalg.solve_triangular(s, np.eye(d), lower=True)
        gains = s_inv @ b
        products = tab.grid_products(self.f, self.rules, _ridge_products(tab, ridges, mean, s))
        full = tab.matrix(s_inv @ a @ s, s_inv @ (a @ mean), s_inv @ g @ g.T @ s_inv.T, gains,
                          products)  # fmt: skip
        mat, rhs = full[:, 1:], -full[:, 0]
        self.scale = float(np.max(np.abs(rhs)))
        c = None if lu is None else _refined(lu, mat, rhs, 1e-12 * self.scale)
        if c is None:  # no factorization yet, or the last one is too far from this matrix
            lu = scipy.linalg.lu_factor(mat, check_finite=False)
            if not np.all(np.isfinite(lu[0])) or np.min(np.abs(np.diag(lu[0]))) == 0.0:
                raise ConvergenceError(
                    "the quasi-moment closure's moment equations are singular at this order"
                )
            c = scipy.linalg.lu_solve(lu, rhs)
            c -= scipy.linalg.lu_solve(lu, mat @ c - rhs)  # one refinement: round-off
        self.lu = lu
        self.c = c
        self.residual = float(np.max(np.abs(mat @ c - rhs)))

    def _coef(self, beta):
        j = self.tab.col.get(beta)
        return 0.0 if j is None or j == 0 else self.c[j - 1]

    def moments(self):
        """Mean and covariance of x, exactly from the quasi-moments of degree 1 and 2."""
        d = self.tab.d
        ez, ezz = np.zeros(d), np.eye(d)
        for i in range(d):
            e = [0] * d
            e[i] = 1
            ez[i] = self._coef(tuple(e))
            for j in range(i, d):
                e2 = [0] * d
                e2[i] += 1
                e2[j] += 1
                v = self._coef(tuple(e2)) * (math.sqrt(2.0) if i == j else 1.0)
                ezz[i, j] += v
                if j != i:
                    ezz[j, i] += v
        cov = self.s @ (ezz - np.outer(ez, ez)) @ self.s.T
        return self.mean + self.s @ ez, 0.5 * (cov + cov.T)

    @functools.cached_property
    def marginal(self):
        """{y multi-index γ: ω_γ(u)}: the weights on the grid of E[ψ_γ(y) g(u)] = Σ ω_γ g, for
        every γ of the series' degree in y (γ = () short for the zero: the grid marginal)."""
        tab, k = self.tab, self.tab.k
        out = {be[k:]: np.zeros(len(tab.ub)) for be in tab.col}
        index = {b: i for i, b in enumerate(tab.ub)}
        for be, j in tab.col.items():
            out[be[k:]][index[be[:k]]] = 1.0 if j == 0 else self.c[j - 1]
        w = functools.reduce(np.multiply.outer, [w for _, w, _ in self.rules]).ravel()
        out = {gam: w * tab.grid_tensor(v, self.rules) for gam, v in out.items()}
        out[()] = out[(0,) * (tab.d - k)]
        return out

    def grid_states_only(self):
        x = np.full((len(self.u), self.tab.d), np.nan)
        x[:, : self.tab.k] = self.mean[: self.tab.k] + self.u @ self.s[: self.tab.k, : self.tab.k].T
        return x

    def full_nodes(self, n):
        """(x, w) on the grid × n Gauss–Hermite nodes per other state: the series' weights."""
        tab, r = self.tab, self.tab.d - self.tab.k
        gh, ghw = np.polynomial.hermite_e.hermegauss(n)
        idx = [i.ravel() for i in np.meshgrid(*[np.arange(n)] * r, indexing="ij")]
        y = np.stack([gh[i] for i in idx], axis=-1) if r else np.zeros((1, 0))
        yw = np.prod([ghw[i] / ghw.sum() for i in idx], axis=0) if r else np.ones(1)
        table = hermite_table(gh, tab.order)
        w = np.zeros((len(self.u), len(y)))
        for gam, om in self.marginal.items():
            if gam != () or not r:
                psi = np.prod([table[g][i] for g, i in zip(gam, idx)], axis=0) if r else 1.0
                w += np.outer(om, psi * yw)
        z = np.concatenate([np.repeat(self.u, len(y), axis=0), np.tile(y, (len(self.u), 1))],
                           axis=1)  # fmt: skip
        return self.mean + z @ self.s.T, w.ravel()

    def result(self, iterations):
        tab, k, s = self.tab, self.tab.k, self.s
        mean, cov = self.moments()
        om = self.marginal
        f = self.f
        fm = om[()] @ f
        ezf = np.zeros((tab.d, f.shape[1]))
        ezf[:k] = (self.u * om[()][:, None]).T @ f
        for i in range(k, tab.d):
            e = [0] * (tab.d - k)
            e[i - k] = 1
            ezf[i] = om[tuple(e)] @ f if tuple(e) in om else 0.0
        ez = np.linalg.solve(s, mean - self.mean)
        cross = s @ (ezf - np.outer(ez, fm))
        edge = np.abs(om[()][_edge([len(t) for t, _, _ in self.rules]).ravel()])
        return QuasiMomentResult(
            mean=mean, covariance=cov, exponents=list(tab.betas), coefficients=self.c / tab.norms,
            origin=self.mean, scale=s, moment_residual=self.residual,
            edge_mass=float(np.max(edge, initial=0.0) / np.max(np.abs(om[()]))),
            iterations=iterations, force_mean=fm, force_regression=np.linalg.solve(cov, cross),
            force_second_moment=(f * om[()][:, None]).T @ f, moment_scale=self.scale,
            _series=self,
        )  # fmt: skip


def _ridge_moments(tab, ell, g, breaks, mean, s):
    """E_φ[ψ_r(u) g(ℓ·x)] for every r < 2N per grid state, exactly: the 1D moments of g along
    ℓ·x = μ + σ v on Gauss–Legendre panels split at ``breaks`` (301 nodes on ± 12 σ: at least
    16 a panel, and the degree k (2N − 1) of the highest ψ in v), then Stein's identity."""
    k = tab.k
    a = s[:k, :k].T @ ell[:k]
    sd, mu = float(np.linalg.norm(a)), float(ell @ mean)
    rule = panel_rule(301, 12.0, [(b - mu) / sd for b in breaks])
    values = np.asarray(g(mu + sd * rule.axis), dtype=float)
    line = hermite_table(rule.axis, k * (2 * tab.order - 1)) @ (rule.weights * values)
    return tab.ridge_moments(a / sd, line)


def _ridge_products(tab, ridges, mean, s):
    """Per force column, the exact Hermite moments of a ridge column (None for the others)."""
    if ridges is None:
        return None
    return [None if r is None else _ridge_moments(tab, *r, mean, s) for r in ridges]


def _edge(shape):
    """The grid's boundary nodes (first and last node of any state), as a boolean array."""
    edge = np.zeros(shape, dtype=bool)
    for i in range(len(shape)):
        index = [slice(None)] * len(shape)
        index[i] = [0, -1]
        edge[tuple(index)] = True
    return edge


def _refined(lu, mat, rhs, target):
    """Solve mat c = rhs by iterative refinement on the factorization of a nearby matrix, or
    None if its contraction would not reach ``target`` (largest residual) within
    :func:`_refinement_budget` steps (then the caller factorizes mat itself). Where it stalls
    at the residual's round-off (:func:`_round_off`), above the target, the solution is as good
    as a fresh factorization's and is kept: at the grid-led series' 1902 unknowns the round-off
    lies above 1e-12 of the imbalance, and a move that refinement had solved was then
    factorized anew (every move of order 14 on test design 44)."""
    budget = _refinement_budget(len(rhs))
    c = scipy.linalg.lu_solve(lu, rhs, check_finite=False)
    last = np.inf
    for used in range(budget):
        r = mat @ c - rhs
        norm = float(np.max(np.abs(r)))
        if norm <= target:
            return c
        ratio = norm / last  # 0 at the first step: nothing to judge by yet
        if ratio >= 1.0 or (
            ratio > 0.0 and used + math.log(norm / target) / -math.log(ratio) > budget
        ):  # the round-off (a pass over |mat|) only here, where it is needed
            return c if norm <= ROUND_OFF_UNITS * _round_off(mat, c, rhs) else None
        last = norm
        c -= scipy.linalg.lu_solve(lu, r, check_finite=False)
    return None


def _round_off(mat, c, rhs):
    """The residual's round-off: ε max(|mat| |c| + |rhs|), a componentwise backward error of
    one unit in the last place (Oettli–Prager), the scale below which mat c − rhs is noise."""
    return float(np.finfo(float).eps * np.max(np.abs(mat) @ np.abs(c) + np.abs(rhs)))


def _refinement_budget(n):
    """Refinement steps worth one factorization of n unknowns: a step (a product and two
    triangular solves, O(n²)) against the factorization's O(n³). On one core a factorization
    of the series' sizes (656, 1146, 1902 unknowns) cost some 30-50 steps
    (``benchmarks/bench_core.py``, ``refinement``); the budget stays below that."""
    return max(8, n // 64)


def _force(force, x, m, s, check_k):
    f = np.asarray(force(x), dtype=float).reshape(len(x), -1)
    if f.shape[1] != m:
        raise ParameterError(f"force returns {f.shape[1]} components, force_matrix has {m} "
                             "columns")  # fmt: skip
    if not np.all(np.isfinite(f)):
        raise ParameterError(
            "force is not finite on the grid: the density would reach a state where the "
            "force law is undefined (narrow the grid: width)"
        )
    if check_k is not None and check_k < x.shape[1]:
        moved = x + s[:, check_k:].sum(axis=1)  # one standard step in every other state
        if not np.allclose(np.asarray(force(moved), dtype=float).reshape(len(x), -1), f,
                           rtol=1e-12, atol=0.0):  # fmt: skip
            raise ParameterError(
                f"force depends on states beyond grid_states = {check_k}: put those states "
                "first, on the grid"
            )
    return f
