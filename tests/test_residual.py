"""The damper residual's response: Hermite coefficients, Mehler's sum, and the residue formula
against a direct time-domain integral."""

import itertools
import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.special
import scipy.stats

import suspension_tf as st
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linear.spectra import augmented_matrices
from suspension_tf.linearization.residual import ORDERS, hermite_coefficients, residual_responses


def _normal_expectation(f):
    return scipy.integrate.quad(lambda x: f(x) * scipy.stats.norm.pdf(x), -np.inf, 0,
                                epsabs=0, epsrel=1e-12)[0] + scipy.integrate.quad(
        lambda x: f(x) * scipy.stats.norm.pdf(x), 0, np.inf, epsabs=0, epsrel=1e-12)[0]  # fmt: skip


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 7, 9])
def test_hermite_coefficients_equal_quadrature(n):
    he = np.polynomial.hermite_e.HermiteE.basis(n)
    a = _normal_expectation(lambda x: x * abs(x) * he(x)) / math.factorial(n)
    b = _normal_expectation(lambda x: np.sign(x) * he(x)) / math.factorial(n)
    an, bn = hermite_coefficients(n)
    assert an == pytest.approx(a, rel=1e-9, abs=1e-13)
    assert bn == pytest.approx(b, rel=1e-9, abs=1e-13)


def test_mehler_sums_are_the_second_moments():
    # Σ_n n! c_n d_n = E[f g] for f, g with Hermite coefficients c_n, d_n (Parseval): the
    # residual's variance R_e(0) = Σ_{n ≥ 3} n! e_n² is the variance left after λ σ = e_1
    def a(n):
        return hermite_coefficients(n)[0]

    def b(n):
        return hermite_coefficients(n)[1]

    odd = range(1, 42, 2)
    assert sum(math.factorial(n) * a(n) ** 2 for n in odd) == pytest.approx(3, rel=1e-4)  # Eξ⁴
    # sign ξ: n! b_n² = (2/π) ((n-2)!!)² / n! decays like n^-3/2; summed in logs to 2e5 with
    # the tail ≈ N t_N, it is E[sign² ξ] = 1
    n = np.arange(3, 200_001, 2)
    log_dfact = np.cumsum(np.log(np.concatenate([[1.0], n[:-1].astype(float)])))  # (n-2)!!
    terms = 2 / math.pi * np.exp(2 * log_dfact - scipy.special.gammaln(n + 1.0))
    assert terms[:5] == pytest.approx([math.factorial(k) * b(k) ** 2 for k in (3, 5, 7, 9, 11)],
                                      rel=1e-12)  # fmt: skip
    total = 2 / math.pi + terms.sum() + n[-1] * terms[-1]
    assert total == pytest.approx(1.0, rel=1e-5)


def _tire_variance_direct(car, road, r, ff):
    """Tire-deflection variance per unit residual variance, by ∫ R_e(τ) h(τ) dτ in time."""
    a, b, c = augmented_matrices(car, road)
    nf = a.shape[0] - 4
    p = scipy.linalg.solve_continuous_lyapunov(a, -b @ b.T)
    cv = np.zeros(a.shape[0])
    cv[nf + 2], cv[nf + 3] = 1.0, -1.0
    bf = np.zeros(a.shape[0])
    bf[nf + 2], bf[nf + 3] = -1.0 / car.unsprung_mass, 1.0 / car.sprung_mass
    cz = c[RESPONSES.index("tire_deflection")]
    q = scipy.linalg.solve_continuous_lyapunov(a, -np.outer(bf, bf))  # ∫ g gᵀ: the gramian
    var_v = cv @ p @ cv
    sigma = math.sqrt(var_v)
    weights = []
    for n in ORDERS:
        an, bn = hermite_coefficients(n)
        weights.append((n, math.factorial(n) * (r * var_v * an + ff * bn) ** 2))
    r0 = sum(w for _, w in weights)

    def integrand(tau):
        e = scipy.linalg.expm(a * tau)
        rho = cv @ e @ p @ cv / var_v
        h = cz @ e @ q @ cz  # ∫ g(t + τ) g(t) dt
        return sum(w * rho**n for n, w in weights) / r0 * h

    slow = 1.0 / np.min(np.abs(np.linalg.eigvals(a).real))
    total = 0.0
    edges = np.concatenate([[0.0], np.geomspace(1e-3, 40 * slow, 60)])
    for lo, hi in itertools.pairwise(edges):
        total += scipy.integrate.quad(integrand, lo, hi, epsabs=0, epsrel=1e-10)[0]
    assert sigma > 0
    return 2.0 * total


@pytest.mark.parametrize("friction, road_model", [(0.0, "filtered"), (400.0, "filtered"),
                                                  (200.0, "white")])  # fmt: skip
def test_tire_response_equals_time_domain_integral(friction, road_model):
    s = st.HydropneumaticSuspension.paper(friction_force=friction)
    road = st.ISO8608Road("C", speed=20.0, model=road_model)
    res = st.linearize(s, road)
    car = res.car
    intensity = road.velocity_intensity
    cutoff = road.cutoff_angular_frequency
    tire, weighted = residual_responses(
        np.array([car.unsprung_mass]), np.array([car.sprung_mass]),
        np.array([car.tire_stiffness]), np.array([car.stiffness]), np.array([car.damping]),
        np.array([intensity]), np.array([cutoff]), np.array([s.hydraulic_damping]),
        np.array([friction]), filtered=road_model == "filtered",
    )  # fmt: skip
    direct = _tire_variance_direct(car, road, s.hydraulic_damping, friction)
    assert float(tire[0]) == pytest.approx(direct, rel=1e-6)
    assert float(weighted[0]) > 0


def test_closure_adds_the_residual_to_the_tire():
    paper = st.HydropneumaticSuspension.paper()
    ng = st.linearize(paper, closure="non-gaussian")
    own = {**ng.car.rms(ng.road), **ng.car.rms(ng.road, weighted=True)}
    for name in ("tire_deflection", "relative_dynamic_load", "weighted_body_acceleration"):
        assert ng.rms[name] > 1.002 * own[name], name
