"""Force elements: their Gaussian equivalents against independent references."""

import math

import mpmath
import numpy as np
import pytest
import scipy.integrate

from suspension_tf import GasVolumeExhaustedError, HydropneumaticSuspension, NoRealSolutionError
from suspension_tf.linearization.elements import (
    CoulombFriction,
    GaussianGasSpring,
    OrificeDamper,
    TaylorGasSpring,
)

PAPER = HydropneumaticSuspension.paper()
K1, K2, K3 = PAPER.taylor_coefficients
ONE = np.array([0])


def _taylor():
    return TaylorGasSpring([K1], [K2], [PAPER.gas_volume], [PAPER.piston_area], [1.4])


def _gauss(nodes=20):
    weight = PAPER.sprung_mass * 9.80665
    return GaussianGasSpring(
        [1.4], [PAPER.gas_limit_deflection], [weight], [K1], [K2], [PAPER.gas_volume],
        [PAPER.piston_area], nodes,
    )  # fmt: skip


@pytest.mark.parametrize("sigma", [1e-9, 1e-6, 1e-3, 0.03, 0.067])
@pytest.mark.parametrize("load", [0.0, -150.0, 800.0])
def test_taylor_mean_and_stiffness_to_full_precision(sigma, load):
    """The root of k2 m² + k1 m + k2 σ² = load through m = 0, in 40-digit arithmetic."""
    mpmath.mp.dps = 40
    k1, k2, s, f = (mpmath.mpf(x) for x in (K1, K2, sigma, load))
    disc = k1**2 - 4 * k2 * (k2 * s**2 - f)
    m_ref = (mpmath.sqrt(disc) - k1) / (2 * k2)
    m, k, fails = _taylor().solve_mean(ONE, np.array([sigma]), np.array([load]))
    assert not fails
    assert m[0] == pytest.approx(float(m_ref), rel=1e-14, abs=0)
    assert k[0] == pytest.approx(float(mpmath.sqrt(disc)), rel=4e-15)  # a few ulps
    # E[F] at that mean is the load; its derivative in m is the stiffness
    spring = _taylor()
    assert spring.mean_force(ONE, m, np.array([sigma]))[0] == pytest.approx(
        load, abs=1e-9 * K1 * max(sigma, 1e-3)
    )
    assert spring.stiffness(ONE, m, np.array([sigma]))[0] == pytest.approx(k[0], rel=1e-14)


def test_taylor_beyond_its_limit_fails_with_the_numbers():
    limit = K1 / (2 * K2)
    assert limit == pytest.approx(PAPER.gas_volume / (2.4 * PAPER.piston_area), rel=1e-14)
    _, _, fails = _taylor().solve_mean(ONE, np.array([1.01 * limit]), np.array([0.0]))
    assert len(fails) == 1 and fails[0].error is NoRealSolutionError and fails[0].mask[0]
    text = fails[0].message(0)
    assert f"{limit:.4g} m" in text and "V0 = 0.002 m^3" in text and "A = 0.0123 m^2" in text


def _gauss_expect(fun, m, sigma, nodes):
    """The same N-node Gauss–Hermite rule, summed in 40-digit arithmetic."""
    x, w = np.polynomial.hermite_e.hermegauss(nodes)
    w = w / w.sum()
    return mpmath.fsum(mpmath.mpf(wi) * fun(mpmath.mpf(m) + mpmath.mpf(sigma) * mpmath.mpf(xi))
                       for xi, wi in zip(x, w))  # fmt: skip


@pytest.mark.parametrize("sigma", [1e-6, 1e-3, 1e-2, 2e-2])
def test_gaussian_spring_mean_force_vanishes_to_full_precision(sigma):
    mpmath.mp.dps = 40
    lim, n, weight = PAPER.gas_limit_deflection, mpmath.mpf(1.4), PAPER.sprung_mass * 9.80665

    def force(z):
        return weight * ((1 - z / mpmath.mpf(lim)) ** (-n) - 1)

    m, k, fails = _gauss().solve_mean(ONE, np.array([sigma]), np.zeros(1))
    assert not fails
    # the expected force at the returned mean, in units of k σ: zero to rounding
    residual = _gauss_expect(force, float(m[0]), sigma, 20) / (K1 * sigma)
    assert abs(float(residual)) < 1e-13
    # small σ: m → -k2 σ²/k1 (1 + O(σ²/L²)); the log form of E[r^-n] lost these digits
    assert m[0] / (-K2 * sigma**2 / K1) - 1 == pytest.approx(
        0.0, abs=50 * (sigma / lim) ** 2 + 1e-12
    )
    dforce = lambda z: weight * n / lim * (1 - z / mpmath.mpf(lim)) ** (-n - 1)  # noqa: E731
    assert k[0] == pytest.approx(float(_gauss_expect(dforce, float(m[0]), sigma, 20)), rel=1e-13)


def test_gaussian_spring_rule_against_adaptive_quadrature():
    """Where the tail beyond the gas limit is negligible, the rule is the Gaussian expectation."""
    sigma = 0.01
    m, k, _ = _gauss().solve_mean(ONE, np.array([sigma]), np.zeros(1))

    def pdf(z):
        return math.exp(-0.5 * ((z - m[0]) / sigma) ** 2) / (sigma * math.sqrt(2 * math.pi))

    lo, hi = m[0] - 12 * sigma, m[0] + 12 * sigma
    ek = scipy.integrate.quad(lambda z: PAPER.spring_stiffness(z) * pdf(z), lo, hi,
                              epsabs=0, epsrel=1e-13, limit=200)[0]  # fmt: skip
    assert k[0] == pytest.approx(ek, rel=1e-10)


def test_gaussian_spring_leaving_the_gas_volume_fails_without_a_diverged_iterate():
    _, _, fails = _gauss().solve_mean(ONE, np.array([0.03]), np.zeros(1))
    assert fails and fails[0].error is GasVolumeExhaustedError
    text = fails[0].message(0)
    assert "gas volume V0 = 0.002 m^3 is too small" in text
    assert f"{-K2 * 0.03**2 / K1:.3g} m" in text  # the Taylor estimate of the mean, not an iterate


def test_velocity_elements_by_quadrature():
    sigma = np.array([0.05, 0.2])

    def expect(f, s):
        return scipy.integrate.quad(lambda v: f(v) * math.exp(-0.5 * (v / s) ** 2)
                                    / (s * math.sqrt(2 * math.pi)), -12 * s, 12 * s,
                                    points=[0.0], epsabs=0, epsrel=1e-13)[0]  # fmt: skip

    lam, mean = OrificeDamper([1.7e5, 1.7e5]).damping(np.array([0, 1]), sigma)
    for j, s in enumerate(sigma):
        # E[v F(v)]/σ² with F = R v|v|
        assert lam[j] == pytest.approx(expect(lambda v: v * 1.7e5 * v * abs(v), s) / s**2, 1e-11)
    assert mean is None
    lam, _ = CoulombFriction([500.0, 500.0]).damping(np.array([0, 1]), sigma)
    for j, s in enumerate(sigma):
        assert lam[j] == pytest.approx(expect(lambda v: v * 500.0 * np.sign(v), s) / s**2, 1e-11)
