"""Reference-free tables of the quasi-moment series: its Hermite algebra, exact and precomputed.

The series of :mod:`~suspension_tf.linearization.quasi_moment` lives in the standardized
coordinates z = (u, y) of a reference Gaussian: u the ``k`` grid states (those the force
depends on), y the others. Its density is φ(z) Σ_β c̃_β ψ_β(z), with ψ_β = He_β / √β! the
normalized (probabilists') Hermite polynomials, orthonormal under φ. Everything the closure
integrates is a product of two of them, times the force or not:

- the generator of ψ_α under a linear drift and constant diffusion is again a short sum of
  ψ's (∂ψ_n = √n ψ_(n−1), z ψ_n = √(n+1) ψ_(n+1) + √n ψ_(n−1)), whose integral against ψ_β is
  its coefficient: an exact, sparse matrix;
- the force's terms E_φ[ψ_β ψ_a f(u)] factor into E[ψ_βy ψ_ay] = δ (the other states, exact)
  and a grid integral of ψ_βu ψ_au f(u), which the product rule ψ_p ψ_q = Σ_s l(p, q, s)
  ψ_(p+q−2s) turns into a fixed linear map of the force's Hermite moments E[f ψ_r(u)].

None of it depends on the reference Gaussian, the design or the road: a table is built once
per (states, grid states, order, degree in y, nodes, width) and reused by every reference move
and every design (``tables``, cached).
"""

from __future__ import annotations

import functools
import math

import numpy as np
import scipy.sparse

from .grid_rule import panel_rule, uniform_rule

__all__ = ["SeriesTables", "hermite_table", "product_coefficients", "tables"]


def hermite_table(t, degree: int) -> np.ndarray:
    """ψ_r(t) = He_r(t) / √r! for r = 0 … ``degree``, shape (degree + 1, len(t)).

    Examples
    --------
    >>> import numpy as np
    >>> round(float(hermite_table(np.array([2.0]), 2)[2, 0]), 12)  # (2² − 1) / √2!
    2.12132034356
    """
    t = np.asarray(t, dtype=float)
    out = np.empty((degree + 1, t.size))
    out[0] = 1.0
    if degree >= 1:
        out[1] = t
    for r in range(1, degree):  # He_(r+1) = t He_r − r He_(r−1), normalized
        out[r + 1] = (t * out[r] - math.sqrt(r) * out[r - 1]) / math.sqrt(r + 1)
    return out


def product_coefficients(p: int, q: int) -> list:
    """ψ_p ψ_q = Σ (coefficient · ψ_r) as [(r, coefficient)]: the product (linearization)
    formula He_p He_q = Σ_s C(p, s) C(q, s) s! He_(p+q−2s), normalized.

    Examples
    --------
    >>> [(r, round(c, 12)) for r, c in product_coefficients(1, 1)]  # t² = √2 ψ_2 + 1
    [(2, 1.414213562373), (0, 1.0)]
    """
    out = []
    for s in range(min(p, q) + 1):
        r = p + q - 2 * s
        coef = math.comb(p, s) * math.comb(q, s) * math.factorial(s)
        coef *= math.sqrt(math.factorial(r) / (math.factorial(p) * math.factorial(q)))
        out.append((r, coef))
    return out


def _kept(y, degree, order, hermite_degree, lead_degree):
    """Whether a term of y-part ``y`` and total ``degree`` is in the series: degree ≤
    ``hermite_degree`` in the Hermite states y, or up to ``lead_degree`` there with at most
    ``hermite_degree`` of it outside the first of them, in the terms of total degree ≤ order − 2
    (a downward-closed set either way)."""
    if sum(y) <= hermite_degree:
        return True
    return (lead_degree is not None and sum(y) <= lead_degree
            and sum(y[1:]) <= hermite_degree and degree <= order - 2)  # fmt: skip


def _kept_led(y, degree, order, hermite_degree, lead_degree, base):
    """The grid-led series of ``order`` above ``base``: every term of the series of order
    ``base``, and the terms with j = Σy ≤ ``hermite_degree`` of degree up to order − 2 j (the
    degree falls by two with each Hermite factor; downward closed, as lowering an index lowers
    the degree by one and may raise the bound by two)."""
    if degree <= base and _kept(y, degree, base, hermite_degree, lead_degree):
        return True
    return sum(y) <= hermite_degree and degree <= order - 2 * sum(y)


def _lower(dim, degree):
    """Multi-indices of degree 0 … ``degree``, the zero first (each degree's in reverse
    lexicographic order)."""
    return [a for n in range(degree + 1) for a in _compositions(n, dim)]


def _compositions(n, dim):
    """The multi-indices of ``dim`` entries summing to n, in reverse lexicographic order."""
    if dim == 1:
        return [(n,)]
    return [
        (first, *rest) for first in range(n, -1, -1) for rest in _compositions(n - first, dim - 1)
    ]


class SeriesTables:
    """The index maps and fixed matrices of one series (see the module docstring).

    Attributes
    ----------
    betas : list of tuple
        The series' multi-indices β (degree 1 … order, at most ``hermite_degree`` in y, or
        ``lead_degree`` as :func:`_kept` says); the moment equations use the same set as test
        functions ψ_α.
    norms : ndarray
        √β! per β: c_β = c̃_β / √β! are the quasi-moments of p = φ [1 + Σ c_β He_β].
    axis, weights : ndarray
        The grid's nodes per state (in reference standard deviations) and the trapezoid
        weights h φ(t) on them (φ the standard normal density).
    """

    def __init__(self, d, k, order, hermite_degree, nodes, width, lead_degree=None,
                 base=None):  # fmt: skip
        self.d, self.k, self.order = d, k, order

        def kept(be):
            if base is not None and order > base:
                return _kept_led(be[k:], sum(be), order, hermite_degree, lead_degree, base)
            return _kept(be[k:], sum(be), order, hermite_degree, lead_degree)

        self.betas = [be for be in _lower(d, order)[1:] if kept(be)]
        cols = [(0,) * d, *self.betas]
        self.col = {be: j for j, be in enumerate(cols)}
        self.norms = np.array([math.sqrt(math.prod(math.factorial(n) for n in be))
                               for be in self.betas])  # fmt: skip
        self.width = width
        uniform = uniform_rule(nodes, width)
        self.axis, self.weights = uniform.axis, uniform.weights
        self.psi = hermite_table(self.axis, 2 * order)  # ψ_r on the axis, r ≤ 2N
        self.ua = _lower(k, max(order - 1, 0))  # u parts of α − e_j
        self.ub = _lower(k, order)  # u parts of the series' terms (with ψ_0)
        self._product_map()
        self._force_indices()
        self._drift_indices()

    # --- the grid integral E[ψ_a(u) ψ_b(u) f(u)] from the Hermite moments E[f ψ_r(u)]
    def _product_map(self):
        # E[ψ_a ψ_b f] = Σ_s Π_i l(a_i, b_i, s_i) E[ψ_(a+b−2s) f] (the 1D product rule
        # ψ_p ψ_q = Σ_s l(p, q, s) ψ_(p+q−2s) per grid state), contracted one state at a time:
        # stage i maps the moments' axis of state i, for each distinct prefix (a, b)[:i] of the
        # pairs, to the prefixes (a, b)[:i + 1]. One map over all pairs and every moment at
        # once held 6.2e6 terms at the grid-led series' order 14 (76 MB, 1.8 s to build, 15 ms
        # a product of two force columns); the stages hold 1.1e6 (15 MB, 0.16 s, 6 ms)
        k, top, n = self.k, 2 * self.order, self.order + 1
        c1 = np.zeros((n, n, n))
        for p in range(n):
            for q in range(n):
                for t, (_, c) in enumerate(product_coefficients(p, q)):
                    c1[p, q, t] = c
        ua = np.array(self.ua, dtype=np.intp).reshape(-1, k)
        ub = np.array(self.ub, dtype=np.intp).reshape(-1, k)
        ia, ib = (m.ravel() for m in np.meshgrid(np.arange(len(ua)), np.arange(len(ub)),
                                                 indexing="ij"))  # fmt: skip
        pairs = np.concatenate([ua[ia], ub[ib]], axis=1)  # (a_0 … a_(k−1), b_0 … b_(k−1))
        before = np.zeros(len(pairs), dtype=np.intp)  # each pair's prefix index at this stage
        count_before = 1
        self.stages = []
        for i in range(k):
            if i == k - 1:  # the last stage lands on the pairs themselves, in row order
                prefix, after = np.arange(len(pairs)), np.arange(len(pairs))
            else:
                key = pairs[:, np.r_[0 : i + 1, k : k + i + 1]] @ n ** np.arange(2 * i + 2)
                prefix, after = np.unique(key, return_index=True, return_inverse=True)[1:]
            p, q, src = ua[ia[prefix], i], ub[ib[prefix], i], before[prefix]
            count = np.minimum(p, q) + 1
            term = np.repeat(np.arange(count.size), count)
            s = np.arange(term.size) - np.repeat(np.cumsum(count) - count, count)
            p, q = p[term], q[term]
            self.stages.append(scipy.sparse.csr_matrix(
                (c1[p, q, s], (term, src[term] * top + (p + q - 2 * s))),
                shape=(count.size, count_before * top)))  # fmt: skip
            before, count_before = after, count.size

    def _pair_moments(self, moments):
        """E[ψ_a ψ_b f] for every (a, b) pair (rows a · len(ub) + b) and column of
        ``moments`` (top**k, m): the stages of :meth:`_product_map` in turn."""
        top = 2 * self.order
        t = moments.reshape(top, -1)  # state 0's degree leading, the other states' behind
        for i, stage in enumerate(self.stages):
            t = stage @ t  # (prefixes to state i, the later states' degrees × columns)
            if i < self.k - 1:
                t = t.reshape(-1, t.shape[1] // top)  # the next state's degree joins the rows
        return t

    def state_rules(self, breaks=None):
        """Per grid state, (nodes, weights, ψ_r at the nodes for r ≤ 2N): the uniform trapezoid
        rule, or where ``breaks[i]`` (points of state i in its standard deviations, where the
        force is not smooth) is not empty, Gauss–Legendre panels split there
        (:func:`~suspension_tf.linearization.grid_rule.panel_rule`)."""
        out = []
        for i in range(self.k):
            points = () if breaks is None else breaks[i]
            if len(points) == 0:
                out.append((self.axis, self.weights, self.psi))
            else:
                r = panel_rule(len(self.axis), self.width, points)
                out.append((r.axis, r.weights, hermite_table(r.axis, 2 * self.order)))
        return out

    def hermite_moments(self, f, rules=None):
        """E[f(u) ψ_r(u)] for every r < 2N per grid state, shape (2N,)·k, from the force at the
        nodes (nodes**k,): the grid's rule (``rules`` of :meth:`state_rules`; default the
        uniform trapezoid), one contraction per state."""
        rules = rules or self.state_rules()
        t = f.reshape([len(w) for _, w, _ in rules])
        for _, w, psi in rules:  # contract the leading node axis,
            t = np.tensordot(t, psi[: 2 * self.order] * w, axes=(0, 1))  # append the degree
        return t

    def grid_products(self, f, rules=None, exact=None):
        """E[ψ_a(u) ψ_b(u) f(u)] for a in ``ua``, b in ``ub`` and each column of f (nodes**k,
        m): shape (m, len(ua), len(ub)). ``exact``: per column, None (the grid's rule) or the
        Hermite moments to use instead (:meth:`ridge_moments`)."""
        rules = rules or self.state_rules()
        f = np.asarray(f, dtype=float).reshape(math.prod(len(w) for _, w, _ in rules), -1)
        moments = np.stack([
            (self.hermite_moments(col, rules) if exact is None or exact[j] is None
             else exact[j]).ravel() for j, col in enumerate(f.T)], axis=1)  # fmt: skip
        return self._pair_moments(moments).T.reshape(f.shape[1], len(self.ua), len(self.ub))

    def ridge_moments(self, direction, line_moments):
        """E[f ψ_r(u)] (r < 2N per grid state, shape (2N,)·k) of a ridge function
        f(u) = g(â·u), |â| = 1, from its 1D moments ``line_moments[n]`` = E[ψ_n(v) g(v)],
        n ≤ k (2N − 1), v standard normal: by Stein's identity E[He_r(u) g(â·u)] = â^r
        E[g^(|r|)] = â^r E[He_|r|(v) g(v)], so E[ψ_r f] = â^r √(|r|! / r!) E[ψ_|r| g]."""
        top = 2 * self.order
        r = np.indices((top,) * self.k).reshape(self.k, -1)
        total = r.sum(axis=0)
        log_fact = np.array([math.lgamma(n + 1.0) for n in range(self.k * top)])
        scale = np.exp(0.5 * (log_fact[total] - log_fact[r].sum(axis=0)))
        power = np.prod(np.asarray(direction, dtype=float)[:, None] ** r, axis=0)
        return (np.asarray(line_moments)[total] * power * scale).reshape((top,) * self.k)

    # --- where each term of the moment equations lands in the matrix [column ψ_0 | c̃]
    def _force_indices(self):
        """Per state j: the flat matrix positions (α, β), the flat positions in the grid
        products (a_u, β_u) and √α_j, for E[ψ_β ∂_j ψ_α f] = √α_j E[ψ_β ψ_(α−e_j) f]: the
        Kronecker delta in y pairs each α with every column β of y-part (α − e_j)_y."""
        k, ncol, nub = self.k, len(self.col), len(self.ub)
        ua = {a: i for i, a in enumerate(self.ua)}
        ub = {b: i for i, b in enumerate(self.ub)}
        by_y = {}
        for be, j in self.col.items():
            by_y.setdefault(be[k:], []).append((j, ub[be[:k]]))
        by_y = {y: np.array(v, dtype=np.intp).reshape(-1, 2) for y, v in by_y.items()}
        alphas = np.array(self.betas, dtype=np.intp).reshape(-1, self.d)
        self.force_index = []
        for j in range(self.d):
            flat, gflat, coef = [], [], []
            rows = np.flatnonzero(alphas[:, j])
            lowered = alphas[rows].copy()
            lowered[:, j] -= 1
            groups = {}
            for row, low in zip(rows, lowered):
                groups.setdefault(tuple(low[k:]), []).append((row, ua[tuple(low[:k])]))
            for y, members in groups.items():
                cols = by_y.get(y)
                if cols is None:
                    continue
                members = np.array(members, dtype=np.intp)
                flat.append((members[:, :1] * ncol + cols[:, 0]).ravel())
                gflat.append((members[:, 1:] * nub + cols[:, 1]).ravel())
                root = np.sqrt(alphas[members[:, 0], j].astype(float))
                coef.append(np.repeat(root, len(cols)))
            self.force_index.append(tuple(
                np.concatenate(x) if x else np.zeros(0, dtype=dt)
                for x, dt in ((flat, np.intp), (gflat, np.intp), (coef, float))))  # fmt: skip

    def _drift_indices(self):
        """Sparse entries of E[ψ_β 𝓛₀ ψ_α] for the linear drift C z + b and diffusion D:
        (flat position, parameter index into [C.ravel(), b, D.ravel()], coefficient)."""
        d, ncol = self.d, len(self.col)
        flat, param, coef = [], [], []

        def put(row, target, p, c):
            col = self.col.get(tuple(target))
            if col is not None and c != 0.0:  # targets outside the series are orthogonal to it
                flat.append(row * ncol + col)
                param.append(p)
                coef.append(c)

        for row, al in enumerate(self.betas):
            for j in range(d):
                if not al[j]:
                    continue
                sj = math.sqrt(al[j])
                a = list(al)
                a[j] -= 1
                put(row, a, d * d + j, sj)  # b_j ∂_j ψ_α
                for i in range(d):  # C_ji z_i ∂_j ψ_α
                    up = list(a)
                    up[i] += 1
                    put(row, up, j * d + i, sj * math.sqrt(a[i] + 1))
                    if a[i]:
                        down = list(a)
                        down[i] -= 1
                        put(row, down, j * d + i, sj * math.sqrt(a[i]))
                        # ½ D_ji ∂_i ∂_j ψ_α = ½ D_ji √α_j √a_i ψ_(a − e_i)
                        put(row, down, d * d + d + j * d + i, 0.5 * sj * math.sqrt(a[i]))
        self.drift_flat = np.array(flat, dtype=np.intp)
        self.drift_param = np.array(param, dtype=np.intp)
        self.drift_coef = np.array(coef)

    @functools.cached_property
    def assembly(self):
        """One sparse map from [C.ravel(), b, D.ravel(), G_0, …, G_(d−1)] (G_j the grid
        products weighted by the force gains of state j) to the flat matrix of equations."""
        n, ncol, d = len(self.betas), len(self.col), self.d
        size = len(self.ua) * len(self.ub)
        rows = [self.drift_flat] + [flat for flat, _, _ in self.force_index]
        cols = [self.drift_param] + [2 * d * d + d + j * size + g
                                     for j, (_, g, _) in enumerate(self.force_index)]  # fmt: skip
        vals = [self.drift_coef] + [coef for _, _, coef in self.force_index]
        return scipy.sparse.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
            shape=(n * ncol, 2 * d * d + d + d * size),
        )

    def matrix(self, c, b, diff, gains, products):
        """The moment equations E_p[𝓛 ψ_α] = M_full [1, c̃]: (len(betas), 1 + len(betas)).

        ``c``, ``b``, ``diff``: the drift's linear part, its constant and the diffusion in z;
        ``gains`` (d, m): S⁻¹ B; ``products`` (m, len(ua), len(ub)): the grid products of
        each force component."""
        weighted = np.tensordot(gains, products, axes=(1, 0))  # (d, ua, ub)
        v = np.concatenate([c.ravel(), b, diff.ravel(), weighted.ravel()])
        return (self.assembly @ v).reshape(len(self.betas), len(self.col))

    def grid_tensor(self, coefficients, rules=None):
        """Σ_b coefficients[b] ψ_b(u) at every node, for coefficients over ``ub``: one
        contraction per state of the (N+1)**k coefficient tensor."""
        k, top = self.k, self.order + 1
        t = np.zeros((top,) * k)
        for i, b in enumerate(self.ub):
            t[b] = coefficients[i]
        for _, _, psi in rules or self.state_rules():
            t = np.tensordot(t, psi[:top], axes=(0, 0))
        return t.ravel()


@functools.lru_cache(maxsize=16)
def tables(d, k, order, hermite_degree, nodes, width, lead_degree=None,
           base=None) -> SeriesTables:  # fmt: skip
    """The cached :class:`SeriesTables` of one layout (``base``: the grid-led series of
    :func:`_kept_led`, where ``order`` is above it).

    Examples
    --------
    >>> len(tables(2, 2, 4, 4, 21, 8.0).betas)  # degree 1 … 4 in two states
    14
    >>> led = tables(3, 2, 6, 2, 21, 8.0, base=4).betas  # z3 is the Hermite state
    >>> max(sum(b) for b in led if b[2] == 0), max(sum(b) for b in led if b[2] == 2)
    (6, 4)
    """
    return SeriesTables(d, k, order, hermite_degree, nodes, width, lead_degree, base)
