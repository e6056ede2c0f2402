import math

import numpy as np
import pytest
import scipy.integrate
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension_tf import (
    ConvergenceError,
    GasVolumeExhaustedError,
    HydropneumaticSuspension,
    ISO8608Road,
    LinearizationError,
    NoRealSolutionError,
    ParameterError,
    linearize,
    rms_james,
    white_road_damping,
)
from suspension_tf.linear.metrics import RMS_NAMES
from suspension_tf.linear.quarter_car import RESPONSES

SQ8PI, SQ2PI = math.sqrt(8 / math.pi), math.sqrt(2 / math.pi)


def _check_fixed_point(res, tol=1e-10):
    """Re-evaluate Eq. 8, 15, 16 and 22 at the returned point with the James route."""
    s = res.suspension
    r = rms_james(res.car, res.road)
    sv, sz = r["suspension_velocity"], r["suspension_deflection"]
    lam = SQ8PI * s.hydraulic_damping * sv + SQ2PI * s.friction_force / sv
    assert res.equivalent_damping == pytest.approx(lam, rel=tol)
    if res.spring == "taylor":
        k1, k2, _ = s.taylor_coefficients
        k = math.sqrt(k1**2 - 4 * k2**2 * sz**2)
        assert res.equivalent_stiffness == pytest.approx(k, rel=tol)
        assert res.mean_deflection == pytest.approx((k - k1) / (2 * k2), rel=1e-8)
        # E[k1 z + k2 z²] = 0 for z ~ N(m, σ²): the spring carries no mean force
        m = res.mean_deflection
        assert k1 * m + k2 * (sz**2 + m**2) == pytest.approx(0.0, abs=1e-9 * k1 * sz)
    # res.rms is the Lyapunov route; it agrees with James to the 1e-8 of test_spectra
    for name in RESPONSES:
        assert res.rms[name] == pytest.approx(r[name], rel=1e-8)


@pytest.mark.parametrize("spring", ["taylor", "gaussian"])
@pytest.mark.parametrize("model", ["filtered", "white"])
@pytest.mark.parametrize("friction", [0.0, 500.0])
def test_fixed_point_satisfies_its_equations(spring, model, friction):
    susp = HydropneumaticSuspension.paper(friction_force=friction)
    res = linearize(susp, ISO8608Road("C", speed=20.0, model=model), spring=spring)
    assert res.converged and res.residual <= 1e-10
    _check_fixed_point(res)
    assert res.equivalent_damping == pytest.approx(
        res.hydraulic_equivalent_damping + res.friction_equivalent_damping
    )
    assert res.mean_deflection < 0  # the strut rides extended (Section VI)
    assert len(res.history) == res.iterations + 1


def _gaussian_moments(susp, m, sigma):
    """E[F_k], E[F_k'] for z ~ N(m, σ²) by adaptive quadrature over ±12σ (limit is far)."""
    lo, hi = m - 12 * sigma, m + 12 * sigma
    assert hi < susp.gas_limit_deflection

    def pdf(z):
        return math.exp(-0.5 * ((z - m) / sigma) ** 2) / (sigma * math.sqrt(2 * math.pi))

    # E[F_k] is ~0 at the solution: ask for an absolute accuracy on the force scale k1 σ
    ef = scipy.integrate.quad(
        lambda z: susp.spring_force(z) * pdf(z),
        lo,
        hi,
        epsabs=1e-13 * susp.linear_stiffness * sigma,
        epsrel=1e-13,
        limit=200,
    )[0]
    ek = scipy.integrate.quad(
        lambda z: susp.spring_stiffness(z) * pdf(z), lo, hi, epsabs=0, epsrel=1e-13, limit=200
    )[0]
    return ef, ek


@pytest.mark.parametrize("model", ["filtered", "white"])
def test_gaussian_spring_against_adaptive_quadrature(model):
    susp = HydropneumaticSuspension.paper()
    res = linearize(susp, ISO8608Road("C", model=model), spring="gaussian")
    _check_fixed_point(res)
    sz = rms_james(res.car, res.road)["suspension_deflection"]
    ef, ek = _gaussian_moments(susp, res.mean_deflection, sz)
    assert ef == pytest.approx(0.0, abs=1e-10 * susp.linear_stiffness * sz)
    assert res.equivalent_stiffness == pytest.approx(ek, rel=1e-10)
    assert res.gas_limit_probability < 1e-50


def test_gaussian_and_taylor_differ_by_the_cubic_term():
    """k_gauss - k_taylor ≈ 3 k3 σ² to leading order (the Taylor spring drops k3)."""
    susp = HydropneumaticSuspension.paper()
    road = ISO8608Road("C", model="white")
    t = linearize(susp, road, spring="taylor")
    g = linearize(susp, road, spring="gaussian")
    k3 = susp.taylor_coefficients[2]
    assert g.equivalent_stiffness - t.equivalent_stiffness == pytest.approx(
        3 * k3 * t.deflection_std**2, rel=0.05
    )


@pytest.mark.parametrize("convention", ["iso", "paper"])
@pytest.mark.parametrize("friction", [0.0, 700.0])
def test_white_model_equals_closed_form(convention, friction):
    susp = HydropneumaticSuspension.paper(friction_force=friction)
    road = ISO8608Road("C", model="white", convention=convention)
    res = linearize(susp, road)
    lam = white_road_damping(
        susp.hydraulic_damping, friction, susp.tire_stiffness, road.velocity_intensity
    )
    assert res.equivalent_damping == pytest.approx(lam, rel=1e-10)
    # Eq. 33 (corrected): k = sqrt(k1² - 4 k2² σ_z2²), σ_z2² = W (m1 + m2) / (2 λ)
    k1, k2, _ = susp.taylor_coefficients
    var = road.velocity_intensity * (susp.sprung_mass + susp.unsprung_mass) / (2 * lam)
    assert res.equivalent_stiffness == pytest.approx(math.sqrt(k1**2 - 4 * k2**2 * var), 1e-10)
    if friction == 0.0 and convention == "paper":
        s0 = road.paper_road_coefficient
        assert res.equivalent_damping == pytest.approx(
            (8 * susp.hydraulic_damping**2 * susp.tire_stiffness * s0) ** (1 / 3), rel=1e-10
        )


def test_plain_iteration_reaches_the_same_point():
    """Successive substitution (no Newton), written independently with the James route."""
    susp = HydropneumaticSuspension.paper(friction_force=300.0)
    road = ISO8608Road("D", speed=15.0)
    from suspension_tf import QuarterCar

    k1, k2, _ = susp.taylor_coefficients
    lam, k = 2e4, k1
    for _ in range(200):
        car = QuarterCar(
            sprung_mass=susp.sprung_mass,
            unsprung_mass=susp.unsprung_mass,
            tire_stiffness=susp.tire_stiffness,
            stiffness=k,
            damping=lam,
        )
        r = rms_james(car, road)
        sv, sz = r["suspension_velocity"], r["suspension_deflection"]
        lam_new = SQ8PI * susp.hydraulic_damping * sv + SQ2PI * susp.friction_force / sv
        k_new = math.sqrt(k1**2 - 4 * k2**2 * sz**2)
        if abs(lam_new / lam - 1) < 1e-14 and abs(k_new / k - 1) < 1e-14:
            break
        lam, k = lam_new, k_new
    res = linearize(susp, road)
    assert res.equivalent_damping == pytest.approx(lam, rel=1e-10)
    assert res.equivalent_stiffness == pytest.approx(k, rel=1e-10)


def test_result_fields_and_system():
    res = linearize(HydropneumaticSuspension.paper())
    assert res.road == ISO8608Road("C", speed=20.0)
    d = res.as_dict()
    for key in (
        "equivalent_damping",
        "equivalent_stiffness",
        "mean_deflection",
        "damping_ratio",
        "frequency_ratio",
        "mass_ratio",
        "iterations",
        "converged",
    ):
        assert key in d
    assert set(d["rms"]) == set(RMS_NAMES)
    assert res.system.output_labels[0] == "body_acceleration"
    assert res.mass_ratio == 5.0
    assert res.damping_ratio == pytest.approx(
        res.equivalent_damping / (2 * 3250 * math.sqrt(res.equivalent_stiffness / 3250))
    )
    assert res.body_frequency == pytest.approx(res.frequency_ratio * math.sqrt(7.8e5 / 650))


def test_too_rough_for_taylor_has_no_real_solution():
    with pytest.raises(
        NoRealSolutionError,
        match=r"imaginary.*exceeds the Taylor limit k1/\(2 k2\) = V0/\(\(n\+1\) A\) = 0.06775 m",
    ):
        linearize(HydropneumaticSuspension.paper(), ISO8608Road("H", model="white"))


def test_too_rough_for_gas_volume():
    with pytest.raises(GasVolumeExhaustedError, match=r"gas-volume limit V0/A = 0\.1626 m"):
        linearize(HydropneumaticSuspension.paper(), ISO8608Road("F"), spring="gaussian")


def test_no_convergence_raises_with_history_and_a_hint():
    with pytest.raises(ConvergenceError, match="did not converge in 1 iterations") as info:
        linearize(HydropneumaticSuspension.paper(), ISO8608Road("C"), max_iter=1, tol=1e-300)
    assert len(info.value.history) == 1
    assert "raise max_iter, or loosen tol" in str(info.value)
    sticky = HydropneumaticSuspension.paper(friction_force=1e6)
    with pytest.raises(ConvergenceError, match=r"Ff = 1e\+06 N is at or above the static load"):
        linearize(sticky, ISO8608Road("C"), max_iter=1, tol=1e-300)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(spring="cubic"), "spring must be one of"),
        (dict(quadrature_nodes=1), "quadrature_nodes"),
        (dict(tol=-1.0), "tol"),
    ],
)
def test_bad_arguments(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        linearize(HydropneumaticSuspension.paper(), ISO8608Road(), **kwargs)
    with pytest.raises(ParameterError, match="suspension must be"):
        linearize("paper")


@st.composite
def suspensions(draw):
    """Road vehicles: mass ratio 2-15, tire mode 30-120 rad/s, seal friction <= 5% of m2 g."""
    m2 = draw(st.floats(200.0, 8000.0))
    m1 = m2 / draw(st.floats(2.0, 15.0))
    return HydropneumaticSuspension(
        sprung_mass=m2,
        unsprung_mass=m1,
        tire_stiffness=m1 * draw(st.floats(30.0, 120.0)) ** 2,
        piston_area=draw(st.floats(2e-3, 3e-2)),
        gas_volume=draw(st.floats(5e-4, 1e-2)),
        polytropic_index=draw(st.floats(1.05, 1.67)),
        hydraulic_damping=draw(st.floats(1e3, 1e6)),
        friction_force=draw(st.floats(0.0, 0.05)) * m2 * 9.80665,
    )


def _check_failure(exc, susp, spring):
    """The error this spring can raise, with numbers that show why."""
    import re

    text = str(exc)
    pattern = r"(std sigma|V0/A|k1/\(2 k2\) = V0/\(\(n\+1\) A\)) = (-?[0-9.e+-]+) m\b"
    numbers = {k.removeprefix("std "): float(v) for k, v in re.findall(pattern, text)}
    if spring == "taylor":
        assert isinstance(exc, NoRealSolutionError), text
        limit = numbers["k1/(2 k2) = V0/((n+1) A)"]
        k1, k2, _ = susp.taylor_coefficients
        assert limit == pytest.approx(k1 / (2 * k2), rel=1e-3)
        assert numbers["sigma"] > limit  # the std it quotes is beyond the limit it quotes
    else:
        assert isinstance(exc, GasVolumeExhaustedError), text
        assert numbers["V0/A"] == pytest.approx(susp.gas_limit_deflection, rel=1e-3)
        # the 20-node rule reaches 7.62 sigma: that, and the mean, left the gas volume
        assert 7.62 * numbers["sigma"] > 0.9 * numbers["V0/A"]


@settings(max_examples=60)
@given(
    suspensions(),
    st.sampled_from("ABCDE"),
    st.floats(3.0, 35.0),
    st.sampled_from(["filtered", "white"]),
    st.sampled_from(["taylor", "gaussian"]),
)
def test_linearize_solves_or_says_why(susp, road_class, speed, model, spring):
    road = ISO8608Road(road_class, speed=speed, model=model)
    try:
        res = linearize(susp, road, spring=spring)
    except LinearizationError as exc:
        _check_failure(exc, susp, spring)
        return
    assert res.converged and res.residual <= 1e-10
    assert all(np.isfinite(v) and v > 0 for v in res.rms.values())
    _check_fixed_point(res, tol=1e-9)


def _gauss_expect(fun, sigma):
    pdf = lambda v: math.exp(-0.5 * (v / sigma) ** 2) / (sigma * math.sqrt(2 * math.pi))  # noqa: E731
    return sum(
        scipy.integrate.quad(lambda v: fun(v) * pdf(v), lo, hi, epsabs=0, epsrel=1e-13)[0]
        for lo, hi in ((-12 * sigma, 0.0), (0.0, 12 * sigma))
    )


def test_equivalent_damping_coefficients_by_quadrature():
    """Eq. 8 (least squares) for R v|v| and Ff sign(v), and Eq. 13–15 (energy balance)."""
    from suspension_tf.linear.closed_forms import SQRT_2_OVER_PI, SQRT_8_OVER_PI

    r, ff, sigma = 1.7e5, 500.0, 0.11
    quad_r = _gauss_expect(lambda v: v * r * v * abs(v), sigma) / sigma**2
    assert quad_r == pytest.approx(SQRT_8_OVER_PI * r * sigma, rel=1e-11)
    # the paper's form of Eq. 8: 4 R σ / sqrt(2π), by quadrature too
    assert quad_r == pytest.approx(4 * r * sigma / math.sqrt(2 * math.pi), rel=1e-11)
    quad_f = _gauss_expect(lambda v: v * ff * math.copysign(1.0, v), sigma) / sigma**2
    assert quad_f == pytest.approx(SQRT_2_OVER_PI * ff / sigma, rel=1e-11)
    # Eq. 13: E|v| = 0.798 σ (the paper rounds); energy balance λ3 σ² = Ff E|v|: the same λ3
    e_abs = _gauss_expect(abs, sigma)
    assert e_abs / sigma == pytest.approx(0.798, abs=5e-4)
    assert ff * e_abs / sigma**2 == pytest.approx(quad_f, rel=1e-11)
    # λ1 = E[F] = 0 for both odd forces
    assert _gauss_expect(lambda v: r * v * abs(v), sigma) == pytest.approx(0.0, abs=1e-9)


def test_taylor_mean_and_stiffness_eq20_eq22_by_sympy():
    k1, k2, s2 = sp.symbols("k1 k2 sigma2", positive=True)
    z = sp.Symbol("z")
    mz = sp.Symbol("m_z", real=True)
    # Gaussian moments: E[z] = m, E[z²] = σ² + m²; k0 = E[F], k = E[F'] (Eq. 20)
    f = k1 * z + k2 * z**2
    k0 = k1 * mz + k2 * (s2 + mz**2)
    k = sp.diff(f, z).subs(z, mz)  # E[k1 + 2 k2 z] = k1 + 2 k2 m
    roots = sp.solve(sp.Eq(k0, 0), mz)
    near_zero = next(r for r in roots if sp.limit(r, s2, 0) == 0)
    assert sp.simplify(k.subs(mz, near_zero) - sp.sqrt(k1**2 - 4 * k2**2 * s2)) == 0
    assert sp.simplify(near_zero - (sp.sqrt(k1**2 - 4 * k2**2 * s2) - k1) / (2 * k2)) == 0


def test_truncation_flips_the_sign_of_the_stiffness_change():
    """Errata E21: k = E[F'] for the gas law rises with σ; the two-term Taylor series falls."""
    z, s, m = sp.symbols("z sigma m", real=True)
    u, w, n = sp.symbols("u W n", positive=True)
    k = [w * u**j * sp.rf(n, j) / sp.factorial(j) for j in range(1, 5)]  # k1..k4
    force = sum(kj * z ** (j + 1) for j, kj in enumerate(k))
    # moments of the standard normal ξ, with z = m + σ ξ
    moments = {0: 1, 1: 0, 2: 1, 3: 0, 4: 3, 5: 0}
    xi = sp.Symbol("xi")

    def expect(expr):
        poly = sp.Poly(sp.expand(expr.subs(z, m + s * xi)), xi)
        return sum(c * moments[e[0]] for e, c in zip(poly.monoms(), poly.coeffs()))

    mean = sp.solve(sp.series(expect(force).subs(m, -k[1] * s**2 / k[0] + sp.Symbol("d") * s**4),
                              s, 0, 5).removeO(), sp.Symbol("d"))  # fmt: skip
    assert mean  # m = -k2 σ²/k1 + O(σ⁴) solves E[F] = 0 to order σ⁴
    stiffness = expect(sp.diff(force, z)).subs(m, -k[1] * s**2 / k[0])
    slope = sp.simplify(sp.series(stiffness, s, 0, 3).removeO().coeff(s, 2))
    assert sp.simplify(slope - w * u**3 * n * (n + 1) / 2) == 0  # > 0: the gas law stiffens
    taylor = sp.sqrt(k[0] ** 2 - 4 * k[1] ** 2 * s**2)
    t_slope = sp.simplify(sp.series(taylor, s, 0, 3).removeO().coeff(s, 2))
    assert sp.simplify(t_slope + w * u**3 * n * (n + 1) ** 2 / 2) == 0  # < 0: Taylor softens
    # and numerically, over roughness, on the paper's strut
    susp = HydropneumaticSuspension.paper()
    rough = [16e-6, 256e-6, 1024e-6, 4096e-6]
    kt = [linearize(susp, ISO8608Road(roughness=g), spring="taylor").equivalent_stiffness
          for g in rough]  # fmt: skip
    kg = [linearize(susp, ISO8608Road(roughness=g), spring="gaussian").equivalent_stiffness
          for g in rough]  # fmt: skip
    assert all(np.diff(kt) < 0) and kt[0] < susp.linear_stiffness
    assert all(np.diff(kg) > 0) and kg[0] > susp.linear_stiffness


@pytest.mark.parametrize(
    "road, spring",
    [(ISO8608Road("H", model="white"), "taylor"), (ISO8608Road("F"), "gaussian"),
     (ISO8608Road("E", speed=35.0), "gaussian")],
)  # fmt: skip
def test_failures_quote_numbers_that_show_why(road, spring):
    susp = HydropneumaticSuspension.paper()
    with pytest.raises(LinearizationError) as info:
        linearize(susp, road, spring=spring)
    _check_failure(info.value, susp, spring)


def test_a_convergence_failure_without_a_history_raises_its_own_error():
    """The engine keeps no iterates unless asked (the batch, and the derived closure's
    reference): a design that runs out of iterations still raises ConvergenceError, with an
    empty history, not a TypeError."""
    from suspension_tf.linearization.evaluation import design_columns
    from suspension_tf.linearization.fixed_point import build_problem, solve
    from suspension_tf.road.iso8608 import road_arrays

    s, road = HydropneumaticSuspension.paper(), ISO8608Road("C", speed=20.0)
    flat = design_columns(s, road)
    intensity, cutoff = road_arrays(flat, road.model, road.convention, road.cutoff)
    sol = solve(build_problem(flat, intensity, cutoff, "gaussian"), tol=1e-10, max_iter=1)
    assert sol.history is None and sol.error[0] is ConvergenceError
    with pytest.raises(ConvergenceError, match="did not converge in 1 iterations") as got:
        sol.raise_for(0)
    assert got.value.history == ()


def test_jupyter_shows_the_equivalent_car_its_rms_and_its_warnings():
    """IPython's pretty printer (what a notebook cell shows) gives a short summary in SI
    units, built from the result's own fields; ``repr`` still has every field."""
    from IPython.lib.pretty import pretty

    res = linearize(HydropneumaticSuspension.paper(), ISO8608Road("C"))
    text = pretty(res)
    head = "LinearizationResult (gaussian closure, taylor spring; converged, 2 iterations)"
    assert text.splitlines()[0] == head
    assert f"{res.equivalent_stiffness:.4g} N/m" in text and "N*s/m" in text
    for name in RMS_NAMES:
        line = next(row for row in text.splitlines() if row.split()[:1] == [name])
        assert f"{res.rms[name]:.4g}" in line
    assert "m/s^2" in next(r for r in text.splitlines() if "body_acceleration" in r)
    assert text.endswith("warnings: none") and len(text) < len(repr(res)) / 1.5
    assert "history=" not in repr(res) and "equivalent_damping=" in repr(res)
    with pytest.warns(Warning):
        rough = linearize(HydropneumaticSuspension.paper(tire_contact="unilateral"),
                          ISO8608Road("E"), closure="non-gaussian")  # fmt: skip
    text = pretty(rough)
    assert "the series of order 8" in text.splitlines()[0]
    assert f"lift_off_fraction {rough.lift_off_fraction:.4g}" in text
    assert text.endswith("warnings: " + ", ".join(w.code for w in rough.warnings))
