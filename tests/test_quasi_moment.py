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
from suspension_tf.linearization.quasi_moment import (
    quasi_moment_closure,
    quasi_moment_exponents,
)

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


def test_three_hermite_nodes_are_exact_for_the_series_in_the_other_states():
    """An OU state beside Duffing, coupled linearly into it: the integrands are polynomials of
    degree ≤ 5 in it, so 3 and 7 Gauss–Hermite nodes agree to round-off."""
    a = np.array([[0.0, 1.0, 0.0], [-K, -C, 0.5], [0.0, 0.0, -2.0]])
    b = np.array([[0.0], [-K * EPS], [0.0]])
    g = np.array([[0.0, 0.0], [G, 0.0], [0.0, 1.0]])
    res = [quasi_moment_closure(a, b, lambda x: x[:, :1] ** 3, g, order=6, grid_states=2,
                                hermite_nodes=n) for n in (3, 7)]  # fmt: skip
    assert np.allclose(res[0].covariance, res[1].covariance, rtol=1e-10, atol=1e-14)


def test_exponents_keep_low_degree_in_the_hermite_states():
    betas = quasi_moment_exponents(4, 6, 2, 2)
    assert all(sum(be[2:]) <= 2 and 1 <= sum(be) <= 6 for be in betas)
    assert (0, 0, 1, 1) in betas and (1, 0, 2, 0) in betas and (0, 0, 3, 0) not in betas


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="order must be an integer >= 2, got 1"):
        quasi_moment_closure(*DUFFING, order=1)
    with pytest.raises(ParameterError, match="hermite_degree must be an integer from 0 to"):
        quasi_moment_closure(*DUFFING, order=4, hermite_degree=5)
    with pytest.raises(ConvergenceError, match="did not settle in 1 moves"):
        quasi_moment_closure(*DUFFING, order=4, max_iter=1)
