"""linearization.quasi_moment: the Gram–Charlier (quasi-moment-neglect) closure.

References are independent of the closure: Duffing's stationary density, known exactly from
its Fokker–Planck equation (p ∝ exp(−(2c/g²)(ẋ²/2 + k x²/2 + k ε x⁴/4)), integrated here by
the trapezoid rule on a fine line), and the Lyapunov covariance of a linear system
(scipy.linalg.solve_continuous_lyapunov).
"""

import numpy as np
import pytest
import scipy.linalg

from suspension_tf.errors import ConvergenceError, ParameterError
from suspension_tf.linearization import quasi_moment as qm
from suspension_tf.linearization.quasi_moment import (
    quasi_moment_closure,
    quasi_moment_exponents,
)

from . import quasi_moment_reference as reference

C, K, EPS, G = 0.4, 1.0, 1.0, 1.0
DUFFING = (np.array([[0.0, 1.0], [-K, -C]]), np.array([[0.0], [-K * EPS]]),
           lambda x: x[:, :1] ** 3, np.array([[0.0], [G]]))  # fmt: skip


def _duffing_variance():
    x = np.linspace(-8.0, 8.0, 40001)
    p = np.exp(-(2.0 * C / G**2) * (K * x**2 / 2.0 + K * EPS * x**4 / 4.0))
    return float(np.sum(x**2 * p) / np.sum(p))


def test_duffing_displacement_variance_converges_with_the_order():
    exact = _duffing_variance()
    errors = {}
    for order in (2, 4, 6, 8):
        res = quasi_moment_closure(*DUFFING, order=order)
        errors[order] = abs(res.covariance[0, 0] / exact - 1.0)
        # the moment equations of the series' own monomials hold at the solution
        assert res.moment_residual < 1e-10, order
    assert errors[2] > 0.07  # the Gaussian closure: 0.5 against 0.542
    assert errors[8] < 5e-4  # within 0.05 %, where the issue asks 0.5 %
    assert errors[8] < errors[6] < errors[4] < errors[2]
    # the velocity is exactly Gaussian with variance g²/(2c) (the energy's canonical density)
    res = quasi_moment_closure(*DUFFING, order=8)
    assert res.covariance[1, 1] == pytest.approx(G**2 / (2.0 * C), rel=1e-9)
    assert abs(res.covariance[0, 1]) < 1e-10


def test_order_two_is_the_gaussian_closure():
    """The series of degree 2 re-centred to its fixed point is the Gaussian closure:
    σ² = g² / (2 c k (1 + 3 ε σ²)) for Duffing."""
    res = quasi_moment_closure(*DUFFING, order=2)
    s2 = res.covariance[0, 0]
    assert s2 == pytest.approx(G**2 / (2.0 * C * K * (1.0 + 3.0 * EPS * s2)), rel=1e-9)


def test_a_linear_force_gives_the_lyapunov_gaussian():
    """Three states, the force linear in the first two and the third on Gauss–Hermite nodes:
    every quasi-moment vanishes and the covariance is Lyapunov's."""
    a = np.array([[0.0, 1.0, 0.0], [-2.0, -0.3, 1.0], [0.0, 0.0, -1.5]])
    b = np.array([[0.0], [-1.0], [0.0]])
    gains = np.array([0.7, 0.2, 0.0])
    g = np.array([[0.0], [0.3], [1.0]])
    res = quasi_moment_closure(a, b, lambda x: x @ gains[:, None], g, order=6,
                               grid_states=2, nodes=61)  # fmt: skip
    p = scipy.linalg.solve_continuous_lyapunov(a + b @ gains[None, :], -g @ g.T)
    assert np.allclose(res.covariance, p, rtol=0, atol=1e-10 * np.max(np.abs(p)))
    assert np.max(np.abs(res.coefficients)) < 1e-9
    assert np.allclose(res.force_regression[:, 0], gains, atol=1e-9)


OU_BESIDE_DUFFING = (np.array([[0.0, 1.0, 0.0], [-K, -C, 0.5], [0.0, 0.0, -2.0]]),
                     np.array([[0.0], [-K * EPS], [0.0]]), lambda x: x[:, :1] ** 3,
                     np.array([[0.0, 0.0], [G, 0.0], [0.0, 1.0]]))  # fmt: skip


def _friction_beside_an_ou_state():
    """Linear spring, Coulomb friction (a jump on the grid line ẋ = 0) and an OU state."""
    a = np.array([[0.0, 1.0, 0.0], [-1.0, -0.2, 0.6], [0.0, 0.0, -1.5]])
    b = np.array([[0.0], [-1.0], [0.0]])
    g = np.array([[0.0, 0.0], [0.8, 0.0], [0.0, 1.0]])
    return a, b, lambda x: 0.3 * np.sign(x[:, 1:2]), g


@pytest.mark.parametrize("system", [OU_BESIDE_DUFFING, _friction_beside_an_ou_state()],
                         ids=["cubic spring", "friction"])  # fmt: skip
def test_the_hermite_algebra_matches_brute_force_quadrature(system):
    """The exact Hermite algebra against the series' first implementation
    (tests/quasi_moment_reference.py: every expectation a sum over the full tensor of nodes,
    monomial test functions, Gauss–Hermite nodes in the third state). A grid of ±10 standard
    deviations makes the trapezoid rule's truncation of the polynomial terms negligible; the
    friction's jump then sits on the same grid line in both."""
    kw = dict(order=6, grid_states=2, nodes=101, width=10.0, tol=1e-12)

    def ident(m, c):  # E[ẋ] = 0 and E[x ẋ] = 0 exactly
        m, c = m.copy(), c.copy()
        m[1] = c[0, 1] = c[1, 0] = 0.0
        return m, c

    res = quasi_moment_closure(*system, identities=ident, **kw)
    ref = reference.quasi_moment_closure(*system, identities=ident, hermite_nodes=5, **kw)
    scale = np.max(np.abs(ref.covariance))
    assert np.allclose(res.covariance, ref.covariance, rtol=0, atol=1e-9 * scale)
    assert np.allclose(res.coefficients, ref.coefficients, rtol=0, atol=1e-8)
    assert np.allclose(res.force_regression, ref.force_regression, rtol=1e-8, atol=1e-10)
    assert np.allclose(res.force_mean, ref.force_mean, rtol=0, atol=1e-10)
    assert np.allclose(res.force_second_moment, ref.force_second_moment, rtol=1e-8)
    assert res.negative_mass == pytest.approx(ref.negative_mass, rel=1e-6, abs=1e-12)


def test_the_lead_degree_matches_brute_force_quadrature():
    """Two Hermite states beside Duffing's oscillator, the first carried to degree 4 (at most 2
    in the second, up to total degree order − 2: ``lead_degree``): the exact Hermite algebra
    against the brute-force reference, whose exponent set is built on its own from that rule.
    The extension is there (terms of degree 3 and 4 in the first Hermite state) and changes
    the answer; the second state stays at degree 2."""
    a = np.array([[0.0, 1.0, 0.0, 0.0], [-K, -C, 0.5, 0.3], [0.0, 0.0, -2.0, 0.0],
                  [0.0, 0.4, 0.0, -1.0]])  # fmt: skip
    b = np.array([[0.0], [-K * EPS], [0.0], [0.0]])
    g = np.array([[0.0, 0.0], [G, 0.0], [0.0, 1.0], [0.0, 0.5]])
    system = (a, b, lambda x: x[:, :1] ** 3, g)
    kw = dict(order=6, grid_states=2, nodes=61, width=9.0, tol=1e-12)
    res = quasi_moment_closure(*system, lead_degree=4, **kw)
    ref = reference.quasi_moment_closure(*system, hermite_nodes=5, lead_degree=4, **kw)
    assert res.exponents == ref.exponents
    assert max(al[2] for al in res.exponents) == 4 and max(al[3] for al in res.exponents) == 2
    scale = np.max(np.abs(ref.covariance))
    assert np.allclose(res.covariance, ref.covariance, rtol=0, atol=1e-9 * scale)
    assert np.allclose(res.coefficients, ref.coefficients, rtol=0, atol=1e-8)
    assert np.allclose(res.force_regression, ref.force_regression, rtol=1e-8, atol=1e-10)
    plain = quasi_moment_closure(*system, **kw)
    assert len(plain.exponents) < len(res.exponents)
    assert not np.allclose(plain.covariance, res.covariance, rtol=1e-6, atol=0)


@pytest.mark.parametrize("lead_degree", [None, 4])
def test_the_moment_equations_hold_by_quadrature_at_the_solution(lead_degree):
    """E[𝓛 z^α] recomputed at the solution by quadrature over the full nodes of ``expect``
    (grid × Gauss–Hermite, exact in the third state for these degrees: the series' degree 4
    there with ``lead_degree``, times a test function's generator of degree 5), for every
    monomial of the series' set: zero to 1e-10 of the size of its own terms, E[|𝓛 z^α|]."""
    a, b, f, g = OU_BESIDE_DUFFING
    res = quasi_moment_closure(a, b, f, g, order=6, grid_states=2, nodes=101, width=10.0,
                               lead_degree=lead_degree)  # fmt: skip
    assert max(al[2] for al in res.exponents) == (lead_degree or 2)
    s_inv, m = np.linalg.inv(res.scale), res.origin
    diff = s_inv @ g @ g.T @ s_inv.T

    def generator(alpha, x):
        z = (x - m) @ s_inv.T
        zdot = (x @ a.T + f(x) @ b.T) @ s_inv.T
        out = np.zeros(len(x))
        for j in range(3):
            lo = list(alpha)
            if not lo[j]:
                continue
            lo[j] -= 1
            out += alpha[j] * np.prod(z ** np.array(lo), axis=1) * zdot[:, j]
            for i in range(3):
                lo2 = list(lo)
                if lo2[i]:
                    lo2[i] -= 1
                    out += 0.5 * diff[j, i] * alpha[j] * lo[i] * np.prod(z ** np.array(lo2), axis=1)
        return out

    for al in res.exponents:
        value = float(res.expect(lambda x, al=al: generator(al, x)))
        size = float(res.expect(lambda x, al=al: np.abs(generator(al, x))))
        assert abs(value) < 1e-10 * size, al


def test_a_force_on_states_beyond_the_grid_is_refused():
    a, b, _, g = OU_BESIDE_DUFFING
    with pytest.raises(ParameterError, match="force depends on states beyond grid_states = 2"):
        quasi_moment_closure(a, b, lambda x: x[:, 2:3] ** 3, g, order=4, grid_states=2)


def test_exponents_keep_low_degree_in_the_hermite_states():
    betas = quasi_moment_exponents(4, 6, 2, 2)
    assert all(sum(be[2:]) <= 2 and 1 <= sum(be) <= 6 for be in betas)
    assert (0, 0, 1, 1) in betas and (1, 0, 2, 0) in betas and (0, 0, 3, 0) not in betas


# an oscillator on a bump stop: x'' + c x' + x + kb (x − s)₊ = g ξ, whose force has a kink
C_STOP, KB, STOP = 0.4, 5.0, 1.0
ON_A_STOP = (np.array([[0.0, 1.0], [-1.0, -C_STOP]]), np.array([[0.0], [-1.0]]),
             lambda x: KB * np.maximum(x[:, :1] - STOP, 0.0), np.array([[0.0], [G]]))  # fmt: skip


def _on_a_stop_exact():
    """Mean, variance and P(x > s) of its exact density ∝ exp(−(2c/g²)(ẋ²/2 + U(x)))."""
    x = np.linspace(-10.0, 10.0, 200001)
    p = np.exp(-(2.0 * C_STOP / G**2) * (x**2 / 2.0 + KB * np.maximum(x - STOP, 0.0) ** 2 / 2.0))
    p /= p.sum()
    m = float(x @ p)
    return m, float((x - m) ** 2 @ p), float(p[x > STOP].sum())


def test_breaks_at_a_kink_make_the_grid_integrals_converged_at_41_nodes():
    """Split at the stop, the rule integrates the kink to high order: 41 nodes give the
    321-node answer to 1e-9, where the uniform trapezoid rule is second order across it (its
    mean still moves by 0.4 % from 81 to 321 nodes). The converged series is within 0.5 % of
    the exact density's mean and variance (the truncation at order 8)."""

    def solve(nodes, breaks):
        return quasi_moment_closure(*ON_A_STOP, order=8, nodes=nodes, width=7.0, breaks=breaks)

    split = [solve(n, [[STOP], []]) for n in (41, 321)]
    assert split[0].mean[0] == pytest.approx(split[1].mean[0], rel=1e-9)
    assert split[0].covariance[0, 0] == pytest.approx(split[1].covariance[0, 0], rel=1e-9)
    uniform = [solve(n, None) for n in (41, 81, 321)]
    assert abs(uniform[0].mean[0] / split[1].mean[0] - 1.0) > 5e-3
    assert abs(uniform[1].mean[0] / uniform[2].mean[0] - 1.0) > 2e-3
    mean, var, _ = _on_a_stop_exact()
    assert split[0].mean[0] == pytest.approx(mean, rel=5e-3)
    assert split[0].covariance[0, 0] == pytest.approx(var, rel=5e-3)


def test_expect_linear_integrates_a_jump_exactly():
    """P(x > s) by the closed form along x agrees with the grid split at s (to the grid's
    truncation at 7 σ), not with the uniform grid, and is near the exact density's."""
    res = quasi_moment_closure(*ON_A_STOP, order=8, nodes=41, width=7.0, breaks=[[STOP], []])
    above = res.expect_linear([1.0, 0.0], lambda z: (z > STOP).astype(float), [STOP])
    assert above == pytest.approx(res.expect_grid(lambda x: (x[:, 0] > STOP).astype(float)),
                                  rel=1e-7)  # fmt: skip
    coarse = quasi_moment_closure(*ON_A_STOP, order=8, nodes=41, width=7.0)
    uniform = coarse.expect_grid(lambda x: (x[:, 0] > STOP).astype(float))
    assert abs(uniform / above - 1.0) > 0.02
    assert above == pytest.approx(_on_a_stop_exact()[2], rel=0.06)
    # smooth functions of an oblique combination: the series' own second moment, and its
    # fourth and fifth by the grid (which sees the quasi-moments of degree 4 and 5; its
    # truncation at 7 σ leaves 1e-8)
    ell = np.array([-0.6, 0.8])  # against x, whose density is skewed (the velocity is not)
    second = res.expect_linear(ell, lambda z: z**2)
    assert second == pytest.approx(ell @ res.covariance @ ell + (ell @ res.mean) ** 2, rel=1e-12)
    for power in (4, 5):
        grid = res.expect_grid(lambda x, p=power: (x @ ell) ** p)
        assert res.expect_linear(ell, lambda z, p=power: z**p) == pytest.approx(grid, rel=1e-6)


def _stop_on_a_combination():
    """The oscillator on a stop that engages at x − y / 2 = s, y an OU state that drives it:
    the kink oblique to the grid of all three states."""
    a = np.array([[0.0, 1.0, 0.0], [-1.0, -C_STOP, 0.6], [0.0, 0.0, -1.5]])
    ell = np.array([1.0, 0.0, -0.5])

    def force(x):
        return KB * np.maximum(x[:, :3] @ ell - STOP, 0.0)[:, None]

    ridge = (ell, lambda z: KB * np.maximum(z - STOP, 0.0), [STOP])
    return (a, np.array([[0.0], [-1.0], [0.0]]), force, np.array([[0.0, 0.0], [G, 0.0],
                                                                  [0.0, 1.0]])), ridge  # fmt: skip


def test_a_ridge_force_is_integrated_exactly_along_its_combination():
    """The stop's terms in the moment equations by Stein's identity along x − y / 2: the same
    answer at 27 and 61 nodes to 1e-10, which the grid's rule (second order across the oblique
    kink) approaches as its nodes grow: 2e-4 away at 27 nodes, 6e-7 at 61."""
    system, ridge = _stop_on_a_combination()
    kw = dict(order=6, width=7.0, grid_states=3)
    exact = [quasi_moment_closure(*system, nodes=n, ridges=[ridge], **kw) for n in (27, 61)]
    assert exact[0].mean[0] == pytest.approx(exact[1].mean[0], rel=1e-10)
    assert np.allclose(exact[0].covariance, exact[1].covariance, rtol=1e-10, atol=1e-14)
    grid = [quasi_moment_closure(*system, nodes=n, **kw) for n in (27, 61)]
    errors = [abs(r.mean[0] / exact[1].mean[0] - 1.0) for r in grid]
    assert errors[0] > 1e-4 and errors[1] < 1e-5


def test_bad_breaks_and_combinations_are_named():
    with pytest.raises(ParameterError, match="breaks must give 2 sequences"):
        quasi_moment_closure(*ON_A_STOP, order=4, breaks=[[STOP]])
    with pytest.raises(ParameterError, match="breaks must give 2 sequences"):
        quasi_moment_closure(*ON_A_STOP, order=4, breaks=[[np.nan], []])
    system, ridge = _stop_on_a_combination()
    with pytest.raises(ParameterError, match="ridges must give 1 entries"):
        quasi_moment_closure(*system, order=4, ridges=[ridge, None])
    with pytest.raises(ParameterError, match=r"ridges\[0\]'s combination must have 3"):
        quasi_moment_closure(*system, order=4, grid_states=2, ridges=[ridge])
    res = quasi_moment_closure(*OU_BESIDE_DUFFING, order=4, grid_states=2)
    with pytest.raises(ParameterError, match="zero beyond the"):
        res.expect_linear(np.ones(res.mean.size), lambda z: z)


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="order must be an integer >= 2, got 1"):
        quasi_moment_closure(*DUFFING, order=1)
    with pytest.raises(ParameterError, match="hermite_degree must be an integer from 0 to"):
        quasi_moment_closure(*DUFFING, order=4, hermite_degree=5)
    with pytest.raises(ParameterError, match="lead_degree must be None or an integer >= "
                                             "hermite_degree = 2, got 1"):  # fmt: skip
        quasi_moment_closure(*DUFFING, order=4, lead_degree=1)
    with pytest.raises(ConvergenceError, match="did not settle in 1 moves"):
        quasi_moment_closure(*DUFFING, order=4, max_iter=1)


def test_the_grid_led_series_holds_its_moment_equations_and_the_linear_identity():
    """The grid-led series (``base``): with a linear force every quasi-moment vanishes and the
    covariance is Lyapunov's. Duffing's oscillator beside an independent OU state (the exact
    displacement variance is Duffing's, from its Fokker–Planck density): led to order 8 from
    base 4, the series gives it within 0.05 %, as the full order-8 series does with more
    terms, where its base order misses by 2 %; its moment equations hold at the solution. A
    base at or above the order is refused."""
    a = np.array([[0.0, 1.0, 0.0], [-2.0, -0.3, 1.0], [0.0, 0.0, -1.5]])
    b = np.array([[0.0], [-1.0], [0.0]])
    gains = np.array([0.7, 0.2, 0.0])
    g = np.array([[0.0], [0.3], [1.0]])
    res = quasi_moment_closure(a, b, lambda x: x @ gains[:, None], g, order=8, base=4,
                               grid_states=2, nodes=61)  # fmt: skip
    p = scipy.linalg.solve_continuous_lyapunov(a + b @ gains[None, :], -g @ g.T)
    assert np.allclose(res.covariance, p, rtol=0, atol=1e-10 * np.max(np.abs(p)))
    assert np.max(np.abs(res.coefficients)) < 1e-9
    beside = (np.array([[0.0, 1.0, 0.0], [-K, -C, 0.0], [0.0, 0.0, -2.0]]),
              np.array([[0.0], [-K * EPS], [0.0]]), lambda x: x[:, :1] ** 3,
              np.array([[0.0, 0.0], [G, 0.0], [0.0, 1.0]]))  # fmt: skip
    exact = _duffing_variance()
    four = quasi_moment_closure(*beside, order=4, grid_states=2)
    full = quasi_moment_closure(*beside, order=8, grid_states=2)
    led = quasi_moment_closure(*beside, order=8, base=4, grid_states=2)
    assert led.moment_residual < 1e-10 and len(led.exponents) < len(full.exponents)
    assert max(sum(be) for be in led.exponents if be[2]) == 6  # one Hermite factor: 8 − 2
    assert abs(four.covariance[0, 0] / exact - 1.0) > 0.02
    assert abs(led.covariance[0, 0] / exact - 1.0) < 5e-4
    assert abs(full.covariance[0, 0] / exact - 1.0) < 5e-4
    with pytest.raises(ParameterError, match=r"base must be an int in \[2, order\)"):
        quasi_moment_closure(*beside, order=6, base=6, grid_states=2)


@pytest.mark.parametrize("contraction", [0.05, 0.2, 0.5])
def test_refinement_on_a_nearby_factorization_stops_when_it_would_outrun_its_budget(
    monkeypatch, contraction
):
    """The last reference's factorization L U of M0 = M (1 + ρ) solves M c = r by refinement,
    each step contracting the residual by ρ / (1 + ρ): within the budget of refinement steps a
    factorization is worth (20 for 1280 unknowns) it reaches round-off (the old rule, eight
    steps and each at most a quarter of the last, refused a contraction of 0.2); where it
    would need more (0.5: some 40 steps) it gives up within its first steps, so the caller
    factorizes M at the cost of a few products only."""
    n = 1280
    rng = np.random.default_rng(1)
    mat = rng.standard_normal((n, n)) / np.sqrt(n) + 3.0 * np.eye(n)
    rho = contraction / (1.0 - contraction)
    lu = scipy.linalg.lu_factor(mat * (1.0 + rho))
    rhs = rng.standard_normal(n)
    target = 1e-12 * np.max(np.abs(rhs))
    solves = []
    real = scipy.linalg.lu_solve
    monkeypatch.setattr(scipy.linalg, "lu_solve", lambda *a, **k: solves.append(1) or real(*a, **k))
    assert qm._refinement_budget(n) == 20
    c = qm._refined(lu, mat, rhs, target)
    if contraction < 0.3:
        assert np.max(np.abs(mat @ c - rhs)) <= target
        assert len(solves) <= qm._refinement_budget(n) + 1
    else:
        assert c is None
        assert len(solves) <= 3


def test_refinement_stops_at_the_residuals_round_off_where_the_target_lies_below_it():
    """A residual cannot be computed below ε max(|M| |c| + |r|) (Oettli–Prager): where the
    solution's terms cancel, as in the grid-led series' moment equations (1902 unknowns, the
    round-off some 8e-10 against a target of 1.3e-10), refinement on a nearby factorization
    stalls there. It must then return the refined solution, as accurate as a fresh
    factorization's, instead of giving up and costing a factorization on every reference move.
    """
    n = 400
    rng = np.random.default_rng(3)
    mat = 1e3 * (rng.standard_normal((n, n)) / np.sqrt(n) + 3.0 * np.eye(n))
    exact = 1e3 * rng.standard_normal(n)
    rhs = mat @ exact
    floor = qm.ROUND_OFF_UNITS * qm._round_off(mat, exact, rhs)
    fresh = scipy.linalg.lu_solve(scipy.linalg.lu_factor(mat), rhs)
    assert np.max(np.abs(mat @ fresh - rhs)) <= floor  # no solve does better
    c = qm._refined(scipy.linalg.lu_factor(mat * 1.001), mat, rhs, 0.1 * floor)
    assert c is not None
    assert np.max(np.abs(mat @ c - rhs)) <= floor
    assert np.max(np.abs(c - exact)) <= 10.0 * max(np.max(np.abs(fresh - exact)), 1e-12)
