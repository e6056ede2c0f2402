"""linearization.moment_closure: the maximum-entropy closure against exact stationary densities.

References are independent of the closure: the Fokker–Planck stationary densities of a
Duffing oscillator, p(x, v) ∝ exp(−(2c/g²)(v²/2 + k x²/2 + k ε x⁴/4)), and of a first-order
system dx = −h(x) dt + g dW, p(x) ∝ exp(−(2/g²) ∫h), integrated by scipy.integrate.quad; the
Gaussian closure's closed form for Duffing (3 ε k σ⁴ + k σ² = g²/(2c)); and the Lyapunov
equation for a linear system.
"""

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as hs
from scipy.integrate import quad

from suspension_tf import ConvergenceError, ParameterError
from suspension_tf.linearization.moment_closure import maximum_entropy_closure, monomials


def _duffing(c, k, eps, g, order=4):
    a = np.array([[0.0, 1.0], [-k, -c]])
    b = np.array([[0.0], [-k * eps]])
    return maximum_entropy_closure(a, b, lambda x: x[:, :1] ** 3, np.array([[0.0], [g]]),
                                   order=order)  # fmt: skip


def _duffing_exact(c, k, eps, g):
    beta = 2.0 * c / g**2

    def density(x):
        return np.exp(-beta * k * (x**2 / 2.0 + eps * x**4 / 4.0))

    norm = quad(density, -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0]
    return quad(lambda x: x**2 * density(x), -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0] / norm


def _duffing_gaussian(c, k, eps, g):
    q = g**2 / (2.0 * c)  # 3 ε k σ⁴ + k σ² − q = 0
    return (-k + np.sqrt(k**2 + 12.0 * eps * k * q)) / (6.0 * eps * k)


@settings(max_examples=12, deadline=None)
@given(c=hs.floats(0.05, 2.0), k=hs.floats(0.2, 5.0), strength=hs.floats(0.05, 20.0),
       g=hs.floats(0.2, 3.0))  # fmt: skip
def test_duffing_variance_is_exact_where_gaussian_linearization_misses(c, k, strength, g):
    """ε σ0² (the cubic's share at the linear variance σ0² = g²/(2ck)) from 0.05 to 20."""
    eps = strength * 2.0 * c * k / g**2
    res = _duffing(c, k, eps, g)
    exact = _duffing_exact(c, k, eps, g)
    assert res.covariance[0, 0] == pytest.approx(exact, rel=1e-8)
    assert res.covariance[1, 1] == pytest.approx(g**2 / (2.0 * c), rel=1e-8)  # v is Gaussian
    assert res.moment_residual < 1e-10
    gauss = _duffing_gaussian(c, k, eps, g)
    assert abs(gauss / exact - 1.0) > 0.005  # the Gaussian closure misses by more than 0.5 %


def test_order_two_is_the_gaussian_closure():
    for eps in (0.3, 3.0):
        res = _duffing(0.4, 1.0, eps, 1.0, order=2)
        assert res.covariance[0, 0] == pytest.approx(_duffing_gaussian(0.4, 1.0, eps, 1.0),
                                                     rel=1e-12)  # fmt: skip
        assert res.moment_residual < 1e-12


def test_a_linear_system_closes_to_its_lyapunov_gaussian():
    """Three states (a mass on a spring and a first-order filter feeding it): every exponent
    coefficient above degree 2 vanishes and the covariance is Lyapunov's."""
    a = np.array([[-0.7, 0.0, 0.0], [0.0, 0.0, 1.0], [2.0, -3.0, -0.5]])
    g = np.array([[1.2], [0.0], [0.0]])
    b = np.array([[0.0], [0.0], [-1.0]])
    res = maximum_entropy_closure(a, b, lambda x: 0.8 * x[:, 2:3], g, order=4)
    lin = a + b @ np.array([[0.0, 0.0, 0.8]])
    p = scipy.linalg.solve_continuous_lyapunov(lin, -g @ g.T)
    assert np.allclose(res.covariance, p, rtol=0, atol=1e-9 * np.abs(p).max())
    high = [lam for al, lam in zip(res.exponents, res.coefficients) if sum(al) > 2]
    assert np.max(np.abs(high)) < 1e-9
    assert res.moment_residual < 1e-10


def test_the_full_regression_reproduces_the_covariance_and_the_mean():
    """An asymmetric spring k (x + a x² + ε x³): the density
    ∝ exp(−(2c/g²)(v²/2 + k (x²/2 + a x³/3 + ε x⁴/4))) is in the family, its mean is not zero.
    With E[x̃ f̃ᵀ] = P C (the regression on every state) the covariance equation
    (A + B Cᵀ) P + P (A + B Cᵀ)ᵀ + G Gᵀ = 0 holds, and the mean equation A m + B E[f] = 0."""
    c, k, quad_coef, eps, g = 0.3, 1.5, 0.8, 2.0, 0.8
    a = np.array([[0.0, 1.0], [-k, -c]])
    b = np.array([[0.0, 0.0], [-k * quad_coef, -k * eps]])
    gg = np.array([[0.0], [g]])
    res = maximum_entropy_closure(a, b, lambda x: np.column_stack([x[:, 0] ** 2, x[:, 0] ** 3]),
                                  gg)  # fmt: skip
    beta = 2.0 * c / g**2

    def density(x):
        return np.exp(-beta * k * (x**2 / 2 + quad_coef * x**3 / 3 + eps * x**4 / 4))

    norm = quad(density, -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0]
    mean = quad(lambda x: x * density(x), -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0] / norm
    second = quad(lambda x: x**2 * density(x), -np.inf, np.inf, epsabs=0, epsrel=1e-13)[0] / norm
    assert mean < -0.05  # a real shift
    assert res.mean[0] == pytest.approx(mean, rel=1e-8)
    assert res.covariance[0, 0] == pytest.approx(second - mean**2, rel=1e-8)
    assert np.allclose(a @ res.mean + b @ res.force_mean, 0.0, atol=1e-10)
    p = scipy.linalg.solve_continuous_lyapunov(a + b @ res.force_regression.T, -gg @ gg.T)
    assert np.allclose(p, res.covariance, rtol=0, atol=1e-9 * np.abs(p).max())
    assert np.allclose(res.force_regression[1], 0.0, atol=1e-10)  # the forces ⟂ v
    moments = res.expect(lambda x: np.column_stack([x[:, 0] ** 4, x[:, 0] ** 6]))
    assert res.force_second_moment[0, 0] == pytest.approx(moments[0], rel=1e-12)
    assert res.force_second_moment[1, 1] == pytest.approx(moments[1], rel=1e-12)


def _first_order_exact(h, g=1.0, lim=8.0):
    def density(x):
        return np.exp(-2.0 / g**2 * quad(h, 0.0, x)[0])

    opts = dict(epsabs=0, epsrel=1e-11, limit=200, points=[0.0])
    norm = quad(density, -lim, lim, **opts)[0]
    return quad(lambda x: x**2 * density(x), -lim, lim, **opts)[0] / norm


def _first_order(h, order, g=1.0):
    return maximum_entropy_closure(np.array([[0.0]]), np.array([[-1.0]]), h, np.array([[g]]),
                                   order=order, nodes=801)  # fmt: skip


def _orifice(x):
    return x + 2.0 * x * np.abs(x)


def _friction(x):
    return x + 0.8 * np.tanh(x / 0.05)  # Coulomb friction, smoothed over |x| < 0.05


def _stop(x):
    return x + 6.0 * np.maximum(np.abs(x) - 0.8, 0.0) * np.sign(x)  # a bump stop at 0.8


@pytest.mark.parametrize("h, orders", [(_orifice, (4, 8)), (_friction, (6,)),
                                       (_stop, (4, 6))])  # fmt: skip
def test_non_polynomial_forces_beat_the_gaussian_closure(h, orders):
    """dx = −h(x) dt + g dW with a quadratic orifice, a Coulomb friction, a bump stop: their
    stationary densities ∝ exp(−(2/g²)∫h) are in no family of finite order. At every order
    with a confined solution the closure's variance is at least 3× closer than Gaussian's."""
    exact = _first_order_exact(h)
    gauss = abs(_first_order(h, 2).covariance[0, 0] / exact - 1.0)
    for order in orders:
        res = _first_order(h, order)
        assert res.moment_residual < 1e-10
        assert abs(res.covariance[0, 0] / exact - 1.0) < gauss / 3.0, order


def test_friction_has_no_confined_solution_of_order_four():
    """The friction's density has a cusp at 0 (exp(−1.6 |x|)); the quartic family cannot hold
    it, and the closure says so (docs/theory.md, section 9) instead of returning a number."""
    with pytest.raises(ConvergenceError, match="no confined solution of order 4"):
        _first_order(_friction, 4)


def test_monomials_count_and_order():
    assert len(monomials(3, 4)) == 3 + 6 + 10 + 15
    assert monomials(1, 3) == [(1,), (2,), (3,)]


def test_bad_input_names_the_parameter():
    a, b, g = np.array([[-1.0]]), np.array([[1.0]]), np.array([[1.0]])
    with pytest.raises(ParameterError, match="order must be an even integer >= 2, got 3"):
        maximum_entropy_closure(a, b, lambda x: 0 * x, g, order=3)
    with pytest.raises(ParameterError, match="1 to 3 states, got 4"):
        maximum_entropy_closure(-np.eye(4), np.zeros((4, 1)), lambda x: x[:, :1], np.eye(4))
    with pytest.raises(ParameterError, match="need 1 rows"):
        maximum_entropy_closure(a, np.zeros((2, 1)), lambda x: 0 * x, g)
    with pytest.raises(ParameterError, match="force is not finite"):
        maximum_entropy_closure(a, b, lambda x: 1.0 / (x - x), g)
    with pytest.raises(ParameterError, match="drift_matrix must be finite"):
        maximum_entropy_closure([[np.nan]], b, lambda x: 0 * x, g)
    with pytest.raises(ParameterError, match="nodes must be an integer >= 11"):
        maximum_entropy_closure(a, b, lambda x: 0 * x, g, nodes=5)
    with pytest.raises(ParameterError, match="width must be >= 4"):
        maximum_entropy_closure(a, b, lambda x: 0 * x, g, width=2.0)
    with pytest.raises(ParameterError, match="positive definite"):
        maximum_entropy_closure(-np.eye(2), np.zeros((2, 1)), lambda x: x[:, :1],
                                np.array([[1.0], [0.0]]))  # fmt: skip


def test_no_confined_solution_raises_its_own_error():
    """dx = (x − 0.1 x³)... with the cubic's sign reversed the system runs away: the family has
    no confined density and the closure says so instead of returning a number."""
    with pytest.raises(ConvergenceError):
        maximum_entropy_closure(np.array([[-1.0]]), np.array([[1.0]]), lambda x: x**3,
                                np.array([[1.0]]), order=4)  # fmt: skip


# --- mixed quadrature: a grid for the nonlinear states, Gauss–Hermite for the others ----------
def _quarter_car_linear(k=2.0e5, c=8.0e3, kt=7.8e5, m1=650.0, m2=3250.0, pole=0.5):
    """A linear quarter car with its road filter, states (z2, ż2, zt, żs, zr); its strut force
    k z2 + c ż2 enters as the force f (so that the closure has a force law to integrate)."""
    a = np.zeros((5, 5))
    a[0, 1], a[1, 2], a[2, 1], a[2, 3], a[2, 4], a[4, 4] = 1.0, kt / m1, -1.0, -1.0, -pole, -pole
    b = np.zeros((5, 1))
    b[1, 0], b[3, 0] = -(1.0 / m1 + 1.0 / m2), 1.0 / m2
    g = np.zeros((5, 1))
    g[2, 0] = g[4, 0] = 0.05
    return a, b, (lambda x: k * x[:, :1] + c * x[:, 1:2]), g, np.array([[k, c, 0.0, 0.0, 0.0]])


def test_mixed_quadrature_closes_a_linear_five_state_car_to_lyapunov():
    a, b, f, g, c = _quarter_car_linear()
    p = scipy.linalg.solve_continuous_lyapunov(a + b @ c, -g @ g.T)
    # a reference 30 % too wide with a shifted mean: Newton has to find the Gaussian itself (the
    # moment equations of a linear system fix every moment of degree <= 4, so any solution on
    # the nodes has the exact ones; with 4 or 5 Hermite nodes per state the lattice is too
    # coarse for the family to reach them from this far)
    scale = np.sqrt(np.diag(p))
    ref = (0.2 * scale, 1.69 * p)
    res = maximum_entropy_closure(a, b, f, g, order=4, grid_states=2, nodes=31, hermite_nodes=6,
                                  reference=ref)  # fmt: skip
    assert np.allclose(res.covariance, p, rtol=0, atol=1e-9 * np.abs(np.diag(p)).max())
    assert np.allclose(res.mean, 0.0, atol=1e-9 * scale.max())
    # (Hermite nodes integrate a Gaussian other than the reference only approximately, so the
    # solution's exponent carries small higher terms that make the moments on the nodes exact:
    # the moments are asserted, not the exponent)
    assert res.moment_residual < 1e-10
    np.testing.assert_allclose(res.force_regression[:, 0], c[0], rtol=1e-7, atol=1e-6)


def test_duffing_beside_an_independent_filter_on_hermite_nodes():
    """Duffing (x, v) on the grid and an Ornstein–Uhlenbeck state on Gauss–Hermite nodes: the
    oscillator's variance stays the exact density's, the filter's stays g²/2a."""
    c, k, eps, g = 0.4, 1.0, 1.0, 1.0
    a = np.array([[0.0, 1.0, 0.0], [-k, -c, 0.0], [0.0, 0.0, -0.7]])
    b = np.array([[0.0], [-k * eps], [0.0]])
    gg = np.array([[0.0, 0.0], [g, 0.0], [0.0, 0.9]])
    res = maximum_entropy_closure(a, b, lambda x: x[:, :1] ** 3, gg, order=4, grid_states=2,
                                  nodes=81, hermite_nodes=6)  # fmt: skip
    assert res.covariance[0, 0] == pytest.approx(_duffing_exact(c, k, eps, g), rel=1e-7)
    assert res.covariance[2, 2] == pytest.approx(0.81 / 1.4, rel=1e-9)
    assert abs(res.covariance[0, 2]) < 1e-9


def test_exponents_and_grid_states_are_checked_by_name():
    a, b, f, g, _ = _quarter_car_linear()
    with pytest.raises(ParameterError, match="1 to 3 states, got 5"):
        maximum_entropy_closure(a, b, f, g)
    with pytest.raises(ParameterError, match="grid_states must be an integer from 1 to 3"):
        maximum_entropy_closure(a, b, f, g, grid_states=4)
    with pytest.raises(ParameterError, match="hermite_nodes must be an integer from 2 to 12"):
        maximum_entropy_closure(a, b, f, g, grid_states=2, hermite_nodes=1)
    with pytest.raises(ParameterError, match="quadrature points"):
        maximum_entropy_closure(a, b, f, g, grid_states=3, nodes=201, hermite_nodes=12)
    with pytest.raises(ParameterError, match="every monomial of degree <= 2"):
        maximum_entropy_closure(a, b, f, g, grid_states=2, nodes=21, exponents=[(1, 0, 0, 0, 0)])
    with pytest.raises(ParameterError, match="exponents must be monomials"):
        maximum_entropy_closure(a, b, f, g, grid_states=2, nodes=21, exponents=[(5, 0, 0, 0, 0)])
