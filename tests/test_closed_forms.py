"""Eq. 31 and Eq. 33 re-derived with sympy, and checked against the numerical methods."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension_tf import (
    DimensionlessParameters,
    ISO8608Road,
    QuarterCar,
    car_variances,
    rms_lyapunov,
    rms_quadrature,
    white_road_damping,
    white_road_variances,
)
from suspension_tf.linear.quarter_car import RESPONSES

from .strategies import quarter_cars

xi, g, mu, wt, w_int, grav = sp.symbols("xi gamma mu omega_t W g", positive=True)
s = sp.Symbol("s")
D = s**4 + 2 * g * xi * wt * (1 + mu) * s**3 + (1 + g**2 + mu * g**2) * wt**2 * s**2
D += 2 * g * xi * wt**3 * s + g**2 * wt**4


def _i4(num):
    """James table I4 for num/D (docs/reference.md)."""
    c = sp.Poly(num, s).all_coeffs()[::-1]
    c = c + [0] * (4 - len(c))
    d0, d1, d2, d3, d4 = sp.Poly(D, s).all_coeffs()[::-1]
    c0, c1, c2, c3 = c
    top = (
        c3**2 * (d0 * d1 * d2 - d0**2 * d3)
        + (c2**2 - 2 * c1 * c3) * d0 * d1 * d4
        + (c1**2 - 2 * c0 * c2) * d0 * d3 * d4
        + c0**2 * (d2 * d3 * d4 - d1 * d4**2)
    )
    return top / (2 * d0 * d4 * (d1 * d2 * d3 - d0 * d3**2 - d1**2 * d4))


# Velocity-input numerators: H(s)/s of Eq. 25–26
NUMS = {
    "body_acceleration": g * wt**3 * s * (2 * xi * s + g * wt),
    "suspension_deflection": wt**2 * s,
    "suspension_velocity": wt**2 * s**2,
    "tire_deflection": s**3 + 2 * g * xi * wt * (1 + mu) * s**2 + g**2 * wt**2 * (1 + mu) * s,
}
NUMS["relative_dynamic_load"] = wt**2 / ((1 + mu) * grav) * NUMS["tire_deflection"]


def _sympy_variances():
    return {name: sp.simplify(w_int * _i4(sp.expand(num))) for name, num in NUMS.items()}


def test_closed_forms_equal_sympy_derivation():
    derived = _sympy_variances()
    vals = {xi: 0.37, g: 0.23, mu: 6.5, wt: 48.0, w_int: 0.013, grav: 9.80665}
    got = white_road_variances(DimensionlessParameters(0.37, 0.23, 6.5, 48.0), 0.013, 9.80665)
    for name in RESPONSES:
        assert got[name] == pytest.approx(float(derived[name].subs(vals)), rel=1e-13)


def test_paper_eq31_first_three_forms_hold_in_paper_convention():
    """The paper's σ² = ∫_{-∞}^{∞} |H|² S0/ω² dω is W · I with W = 2π S0."""
    s0 = sp.Symbol("S0", positive=True)
    derived = {k: v.subs(w_int, 2 * sp.pi * s0) for k, v in _sympy_variances().items()}
    paper_acc = sp.pi * s0 * wt**3 * (2 * g * xi / mu + (1 + 1 / mu) * g**3 / (2 * xi))
    paper_vel = sp.pi * s0 * wt / (2 * mu * xi * g)
    paper_defl = sp.pi * s0 * (1 + mu) / (2 * mu * g * xi * wt)
    assert sp.simplify(derived["body_acceleration"] - paper_acc) == 0
    assert sp.simplify(derived["suspension_velocity"] - paper_vel) == 0
    assert sp.simplify(derived["suspension_deflection"] - paper_defl) == 0
    # and in physical terms: σ_ż2² = π S0 kt / λ, σ_z2² = π S0 (m1 + m2) / λ
    m1 = sp.Symbol("m1", positive=True)
    lam = 2 * xi * mu * m1 * g * wt
    assert sp.simplify(paper_vel - sp.pi * s0 * m1 * wt**2 / lam) == 0
    assert sp.simplify(paper_defl - sp.pi * s0 * (m1 + mu * m1) / lam) == 0


def test_paper_eq31_tire_load_as_printed_is_off_by_2_over_xi():
    s0 = sp.Symbol("S0", positive=True)
    derived = _sympy_variances()["relative_dynamic_load"].subs(w_int, 2 * sp.pi * s0)
    bracket = (
        1 / (2 * g * xi * (1 + mu) ** 2)
        + g**3 * (1 + mu) / (2 * xi)
        - g / (xi * (1 + mu))
        + 2 * g * xi
    )
    printed = 2 * sp.pi * s0 * wt**3 / (mu * grav**2 * xi) * bracket
    corrected = sp.pi * s0 * wt**3 / (mu * grav**2) * bracket
    assert sp.simplify(printed / derived - 2 / xi) == 0
    assert sp.simplify(corrected - derived) == 0


@settings(max_examples=100)
@given(quarter_cars())
def test_closed_forms_equal_lyapunov(car):
    road = ISO8608Road("C", speed=17.0, model="white")
    var = white_road_variances(car.dimensionless, road.velocity_intensity, car.gravity)
    lyap = rms_lyapunov(car, road)
    for name in RESPONSES:
        assert math.sqrt(var[name]) == pytest.approx(lyap[name], rel=1e-10)


def test_eq33_damping_closed_form():
    r, kt, w = 1.7e5, 7.8e5, 0.02
    lam = white_road_damping(r, 0.0, kt, w)
    assert lam == pytest.approx((4 * r**2 * w * kt / math.pi) ** (1 / 3), rel=1e-14)
    # the paper's form with W = 2π S0: λ = (8 R² kt S0)^(1/3), tire stiffness, not k1
    s0 = w / (2 * math.pi)
    assert lam == pytest.approx((8 * r**2 * kt * s0) ** (1 / 3), rel=1e-14)
    # with friction: λ = sqrt(8/π) R σ + sqrt(2/π) Ff / σ, σ² = W kt / (2 λ)
    ff = 800.0
    lam = white_road_damping(r, ff, kt, w)
    sig = math.sqrt(w * kt / (2 * lam))
    assert lam == pytest.approx(
        math.sqrt(8 / math.pi) * r * sig + math.sqrt(2 / math.pi) * ff / sig, rel=1e-13
    )
    # friction alone: λ = 4 Ff² / (π W kt)
    assert white_road_damping(0.0, ff, kt, w) == pytest.approx(4 * ff**2 / (math.pi * w * kt))


def test_velocity_variance_does_not_depend_on_stiffness():
    """Why Eq. 33 closes on λ alone: σ_ż2² = W kt / (2λ) for every k (white road)."""
    road = ISO8608Road("C", model="white")
    for k in (5e4, 2e5, 8e5):
        car = QuarterCar(
            sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5, stiffness=k, damping=3e4
        )
        v = rms_lyapunov(car, road)["suspension_velocity"] ** 2
        assert v == pytest.approx(road.velocity_intensity * 7.8e5 / (2 * 3e4), rel=1e-12)


def test_eq32_equivalent_damping_in_paper_terms():
    """Eq. 32 (corrected, paper convention): λ2 = 2R sqrt(S0 ωt/(μ ξ γ)) and
    λ3 = 0.798 Ff sqrt(2 μ ξ γ / (π S0 ωt)) — the printed '2R' in λ3 is spurious (E14)."""
    r, ff = 1.7e5, 500.0
    p = DimensionlessParameters(0.3, 0.2, 5.0, 60.0)
    road = ISO8608Road("C", speed=20.0, model="white", convention="paper")
    s0 = road.paper_road_coefficient
    sigma_v = math.sqrt(white_road_variances(p, road.velocity_intensity, 9.80665)[
        "suspension_velocity"])  # fmt: skip
    xi, gam, mu, wt = p.damping_ratio, p.frequency_ratio, p.mass_ratio, p.tire_frequency
    from suspension_tf.linearization.elements import CoulombFriction, OrificeDamper

    one, sv = np.array([0]), np.array([sigma_v])
    lam2 = float(OrificeDamper([r]).damping(one, sv)[0][0])  # Eq. 8, the package's
    lam3 = float(CoulombFriction([ff]).damping(one, sv)[0][0])  # Eq. 15
    assert lam2 == pytest.approx(2 * r * math.sqrt(s0 * wt / (mu * xi * gam)), rel=1e-13)
    assert lam3 == pytest.approx(
        math.sqrt(2 / math.pi) * ff * math.sqrt(2 * mu * xi * gam / (math.pi * s0 * wt)), rel=1e-13
    )
    printed = 0.798 * ff * 2 * r * math.sqrt(mu * xi * gam / (s0 * wt))
    assert printed / lam3 > 1e4  # the printed form is not even dimensionally a damping


# --- the filtered road: car_variances --------------------------------------------------------
roads_any = st.builds(
    ISO8608Road,
    road_class=st.sampled_from("ABCDEF"),
    speed=st.floats(2.0, 40.0),
    model=st.sampled_from(["white", "filtered"]),
    cutoff=st.floats(0.005, 0.05),
)


def _cf(car, road):
    return car_variances(
        car.unsprung_mass,
        car.sprung_mass,
        car.tire_stiffness,
        car.stiffness,
        car.damping,
        road.velocity_intensity,
        road.cutoff_angular_frequency,
        car.gravity,
    )


@settings(max_examples=150)
@given(quarter_cars(), roads_any)
def test_car_variances_equal_quadrature_and_lyapunov(car, road):
    """Independent references: adaptive quadrature of the PSD, and the Lyapunov equation."""
    var = _cf(car, road)
    quad = rms_quadrature(car, road)
    lyap = rms_lyapunov(car, road)
    for name in RESPONSES:
        assert math.sqrt(var[name]) == pytest.approx(quad[name], rel=1e-9)
        assert math.sqrt(var[name]) == pytest.approx(lyap[name], rel=1e-9)


@pytest.mark.parametrize("model", ["filtered", "white"])
@pytest.mark.parametrize("case", range(3))
def test_car_variances_equal_octave_covar(model, case):
    from .test_spectra import OCTAVE_CASES, _octave_reference

    m2, m1, kt, k, c, gd, v, n00 = OCTAVE_CASES[case]
    road = ISO8608Road(roughness=gd, speed=v, model=model, cutoff=n00)
    car = QuarterCar(sprung_mass=m2, unsprung_mass=m1, tire_stiffness=kt, stiffness=k, damping=c)
    var = _cf(car, road)
    for name, ref in zip(RESPONSES, _octave_reference()[(model, case)]):
        assert math.sqrt(var[name]) == pytest.approx(ref, rel=1e-12)


def test_car_variances_lose_no_digits_over_extreme_parameters():
    """Every term of the forms is positive: float64 agrees with 40-digit arithmetic to 1e-13
    over 12 decades of each parameter (where the Lyapunov solver drifts by up to 1e-7)."""
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 40
    rng = np.random.default_rng(42)
    worst = 0.0
    for _ in range(300):
        m1, m2 = 10 ** rng.uniform(-1, 4, 2)
        kt, k = 10 ** rng.uniform(2, 8, 2)
        lam = 10 ** rng.uniform(0, 6)
        w, a = 10 ** rng.uniform(-6, 0), rng.choice([0.0, 10 ** rng.uniform(-2, 1)])
        got = car_variances(m1, m2, kt, k, lam, w, a, 9.81)
        exact = car_variances(*(mpmath.mpf(float(x)) for x in (m1, m2, kt, k, lam, w, a)),
                              mpmath.mpf(9.81))  # fmt: skip
        for name in RESPONSES:
            worst = max(worst, abs(float(got[name] / exact[name]) - 1.0))
    assert worst < 1e-13


def test_white_road_forms_are_the_limit_of_the_filtered_ones():
    args = (650.0, 3250.0, 7.8e5, 2.7e5, 3.0e4, 0.013)
    white = car_variances(*args, 0.0, 9.81)
    near = car_variances(*args, 1e-9, 9.81)
    # the general form evaluated at a = 0 (the white branch is a shortcut of it)
    general = car_variances(*args, np.array([0.0]), 9.81)
    for name in RESPONSES:
        assert near[name] == pytest.approx(white[name], rel=1e-8)
        assert float(general[name][0]) == pytest.approx(white[name], rel=1e-14)


def test_white_road_damping_vectorised_equals_scalar_roots():
    r = np.array([1.7e5, 0.0, 5e4, 1e6])
    ff = np.array([0.0, 800.0, 300.0, 20.0])
    lam = white_road_damping(r, ff, 7.8e5, 0.02)
    for i in range(4):
        c = math.sqrt(0.02 * 7.8e5 / 2)
        alpha, beta = math.sqrt(8 / math.pi) * r[i] * c, math.sqrt(2 / math.pi) * ff[i] / c
        roots = np.roots([1.0, -beta, 0.0, -alpha])
        u = max(x.real for x in roots if abs(x.imag) < 1e-9 and x.real > 0)
        assert lam[i] == pytest.approx(u * u, rel=1e-13)
