"""The non-Gaussian closure: its derived parts against independent integrals, its API and errors."""

import json
import math
import pathlib
import warnings

import numpy as np
import pytest
import scipy.integrate
import scipy.stats

import suspension_tf as st
from suspension_tf.cli import main
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linearization import derived_closure
from suspension_tf.linearization.closure import (
    CLOSURES,
    FORMS,
    TARGETS,
    ShapedGasSpring,
    ShapedTaylorSpring,
    candidate_forms,
    check_closure,
    default_spring,
    design_matrix,
    is_fitted,
    shape_factors,
)
from suspension_tf.linearization.elements import GaussianGasSpring, TaylorGasSpring
from suspension_tf.simulation import simulate

PAPER = st.HydropneumaticSuspension.paper()
N, LIMIT, WEIGHT = 1.4, PAPER.gas_volume / PAPER.piston_area, PAPER.sprung_mass * 9.81
K1 = WEIGHT * N / LIMIT
K2 = WEIGHT * N * (N + 1) / 2 / LIMIT**2
ROOT = pathlib.Path(__file__).resolve().parents[1]


def gas_force(z):
    return WEIGHT * ((1 - z / LIMIT) ** -N - 1)


def gram_charlier(x, s, e):
    he3, he4 = x**3 - 3 * x, x**4 - 6 * x**2 + 3
    return scipy.stats.norm.pdf(x) * (1 + s * he3 / 6 + e * he4 / 24)


# --- the closure's options ---------------------------------------------------------------------
@pytest.mark.parametrize("bad", ["Gaussian", "non_gaussian", "", None, 1, True])
def test_unknown_closure_is_named(bad):
    with pytest.raises(st.ParameterError, match="closure must be one of"):
        check_closure(bad)
    with pytest.raises(st.ParameterError, match="closure"):
        st.linearize(PAPER, closure=bad)
    with pytest.raises(st.ParameterError, match="closure"):
        st.linearize_batch({"speed": [20.0]}, closure=bad)


def test_each_closure_takes_its_default_spring():
    assert CLOSURES == ("gaussian", "non-gaussian", "fitted")
    assert default_spring(None, "gaussian") == "taylor"
    assert default_spring(None, "non-gaussian") == "gaussian"
    assert default_spring(None, "fitted") == "gaussian"
    assert default_spring("taylor", "fitted") == "taylor"
    assert default_spring("taylor", "non-gaussian") == "taylor"  # the Taylor car, closed
    assert st.linearize(PAPER, spring="taylor", closure="non-gaussian").spring == "taylor"
    assert st.linearize(PAPER).spring == "taylor"
    assert st.linearize(PAPER, closure="non-gaussian").spring == "gaussian"


def test_gaussian_closure_is_the_papers_method_unchanged():
    # the default call and the explicit Gaussian closure are the same computation
    a = st.linearize(PAPER)
    b = st.linearize(PAPER, spring="taylor", closure="gaussian")
    assert a.equivalent_damping == b.equivalent_damping
    assert a.rms == b.rms
    # λ = sqrt(8/π) R σ + sqrt(2/π) Ff/σ at the fixed point (Eq. 19 with Eq. 20)
    s = st.HydropneumaticSuspension.paper(friction_force=300.0)
    r = st.linearize(s)
    sv = r.rms["suspension_velocity"]
    lam = math.sqrt(8 / math.pi) * s.hydraulic_damping * sv + math.sqrt(2 / math.pi) * 300 / sv
    assert r.equivalent_damping == pytest.approx(lam, rel=1e-9)


# --- the shaped elements against direct integrals ----------------------------------------------
def test_taylor_stiffness_of_a_skewed_deflection_is_the_covariance():
    # Cov(k1 z + k2 z², z)/σ² for a skewed law (a shifted gamma): k1 + 2 k2 m + k2 s σ
    shape, sigma, m = 9.0, 0.02, -0.003
    law = scipy.stats.gamma(shape, loc=m - sigma * math.sqrt(shape), scale=sigma / math.sqrt(shape))
    skew = float(law.stats(moments="s"))
    force = lambda z: K1 * z + K2 * z * z  # noqa: E731
    cov = scipy.integrate.quad(lambda z: force(z) * (z - m) * law.pdf(z), *law.support(),
                               epsabs=0, epsrel=1e-12)[0]  # fmt: skip
    base = TaylorGasSpring(K1, K2, PAPER.gas_volume, PAPER.piston_area, N)
    spring = ShapedTaylorSpring(base, skew)
    idx, sig = np.array([0]), np.array([sigma])
    m_taylor, k, _ = spring.solve_mean(idx, sig, np.array([0.0]))
    m0, k0, _ = base.solve_mean(idx, sig, np.array([0.0]))
    assert m_taylor == m0  # the mean force needs only two moments
    # the same formula at the gamma's own mean m
    assert K1 + 2 * K2 * m + K2 * skew * sigma == pytest.approx(cov / sigma**2, rel=1e-10)
    assert k[0] - k0[0] == pytest.approx(K2 * skew * sigma, rel=1e-12)


@pytest.mark.parametrize("s, e", [(0.0, 0.0), (-0.3, -0.2), (0.2, 0.5)])
def test_gas_spring_under_gram_charlier_equals_quadrature(s, e):
    sigma = 0.015  # the 20-node rule reaches 7.6 σ: inside L = V0/A = 0.163 m
    base = GaussianGasSpring(N, LIMIT, WEIGHT, K1, K2, PAPER.gas_volume, PAPER.piston_area, 20)
    spring = ShapedGasSpring(base, s, e)
    idx = np.array([0])
    m, k, failures = spring.solve_mean(idx, np.array([sigma]), np.array([0.0]))
    assert not failures
    m, k = float(m[0]), float(k[0])

    def expect(f):
        # to 8 σ (the rule reaches 7.6 σ; the exact expectation diverges at the gas limit)
        return scipy.integrate.quad(lambda x: f(x) * gram_charlier(x, s, e), -12, 8,
                                    epsabs=0, epsrel=1e-13, limit=200)[0]  # fmt: skip

    mean_force = expect(lambda x: gas_force(m + sigma * x))
    cov = expect(lambda x: gas_force(m + sigma * x) * x) / sigma
    assert abs(mean_force) < 1e-9 * WEIGHT
    assert k == pytest.approx(cov, rel=1e-9)
    if s == e == 0.0:  # no shape: the Gaussian spring's root and E[F'] (Stein's lemma)
        m0, k0, _ = base.solve_mean(idx, np.array([sigma]), np.array([0.0]))
        assert m == pytest.approx(float(m0[0]), rel=1e-10)
        assert k == pytest.approx(float(k0[0]), rel=1e-9)


def test_gram_charlier_keeps_mean_and_variance():
    x, w = np.polynomial.hermite_e.hermegauss(20)
    w = w / w.sum()
    for s, e in [(-0.4, -0.3), (0.3, 0.6)]:
        g = w * (1 + s * (x**3 - 3 * x) / 6 + e * (x**4 - 6 * x**2 + 3) / 24)
        moments = [float(g @ x**p) for p in range(5)]
        assert moments == pytest.approx([1, 0, 1, s, 3 + e], abs=1e-12)


# --- the fitted shape --------------------------------------------------------------------------
def test_asymmetries_are_odd_in_the_spring_asymmetry():
    rng = np.random.default_rng(3)
    feats = {"log_kappa": rng.uniform(-0.3, 1.4, 50), "friction_share": rng.uniform(0, 0.8, 50),
             "spring_asymmetry": rng.uniform(0.01, 0.15, 50)}  # fmt: skip
    flipped = {**feats, "spring_asymmetry": -feats["spring_asymmetry"]}
    for target in TARGETS:
        for form in candidate_forms(target):
            assert form in FORMS
            a, b = design_matrix(feats, form), design_matrix(flipped, form)
            if target.startswith("asym"):
                np.testing.assert_allclose(a, -b, rtol=1e-15, atol=0)
            else:
                np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="unknown form"):
        design_matrix(feats, "quartic")


def test_shape_factors_reproduce_the_training_data():
    # the fit is what docs/make_closure_fit.py says: every factor within its worst residual
    data = json.loads((ROOT / "docs" / "closure_training.json").read_text(encoding="utf-8"))
    rows = [d for d in data["designs"] if d["status"] == "ok" and d["lift_off_fraction"] <= 1e-3]
    params = {k: np.array([d["inputs"][k] for d in rows]) for k in rows[0]["inputs"]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        res = st.linearize_batch(params, spring="taylor")
    from suspension_tf.linearization.closure import features_of

    shape, outside = shape_factors(features_of(res.columns))
    assert not outside.any()  # the training set lies in its own box
    for name, key in TARGETS.items():
        y = np.array([d["moments"][key] for d in rows])
        err = np.abs(shape[name] - y)
        scale = 0.1 if name.startswith("asym") else 0.05  # of the spread of the target
        assert np.sqrt(np.mean(err**2)) < scale * max(np.ptp(y), 1e-3) + 0.01, name


def test_closure_changes_the_damping_the_right_way():
    # the simulated velocity is flatter than Gaussian (c3 < sqrt(8/π)): less damping, larger σ
    g = st.linearize(PAPER, spring="gaussian")
    ng = st.linearize(PAPER, closure="fitted")
    assert ng.closure == "fitted" and g.closure == "gaussian"
    c3 = ng.equivalent_damping / (PAPER.hydraulic_damping * ng.rms["suspension_velocity"])
    assert 1.2 < c3 < 2 * math.sqrt(2 / math.pi)
    assert ng.rms["suspension_deflection"] > 1.03 * g.rms["suspension_deflection"]
    assert ng.rms["suspension_velocity"] > 1.03 * g.rms["suspension_velocity"]
    # the identity m2 z̈s = F: the acceleration carries the residual's variance, so it is
    # larger than the linear system's own (by 3.4 % on the paper's car)
    own = ng.car.rms(ng.road)["body_acceleration"]
    assert ng.rms["body_acceleration"] > 1.02 * own


def test_paper_design_against_its_monte_carlo():
    # design 0 of docs/validation_grid.json is the paper's car on class C at 20 m/s
    grid = json.loads((ROOT / "docs" / "validation_grid.json").read_text(encoding="utf-8"))
    ref = grid["designs"][0]
    assert ref["inputs"]["road_class"] == "C" and ref["inputs"]["friction_force"] == 0.0
    ng = st.linearize(PAPER, st.ISO8608Road("C", speed=20.0), closure="non-gaussian")
    g = st.linearize(PAPER, st.ISO8608Road("C", speed=20.0))
    for n in ("suspension_deflection", "suspension_velocity"):
        assert abs(ng.rms[n] / ref["rms"][n] - 1) < 0.01  # the Gaussian closure: 5.4 % low
        assert abs(g.rms[n] / ref["rms"][n] - 1) > 0.04
    assert abs(ng.mean_deflection / ref["mean_deflection"] - 1) < 0.05  # Gaussian: 15 % off
    assert abs(g.mean_deflection / ref["mean_deflection"] - 1) > 0.10


def test_batch_rows_equal_the_scalar_call():
    grid = {"hydraulic_damping": [1.0e5, 1.7e5, 3.0e5], "friction_force": [0.0, 400.0]}
    res = st.sweep(grid, closure="non-gaussian")
    assert res.options["spring"] == "gaussian"
    for i, r in enumerate(np.array(res["hydraulic_damping"]).ravel()):
        ff = float(np.array(res["friction_force"]).ravel()[i])
        one = st.linearize(st.HydropneumaticSuspension.paper(hydraulic_damping=float(r),
                                                             friction_force=ff),
                           closure="non-gaussian")  # fmt: skip
        for n in RESPONSES:
            assert float(np.ravel(res[n])[i]) == one.rms[n]


def test_extrapolated_features_warn():
    rough = st.ISO8608Road(roughness=8e-6, speed=10.0)  # class A, far below the training box
    with pytest.warns(st.SuspensionTFWarning, match="closure"):
        res = st.linearize(PAPER, rough, closure="fitted")
    assert "closure-extrapolated" in [w.code for w in res.warnings]
    assert "closure-extrapolated" not in [w.code for w in st.linearize(PAPER).warnings]


def test_closure_failures_say_so():
    """A 0.6 L gas volume on the paper's truck: on classes C and D the 20-node rule of the
    Gaussian step reaches V0/A, the derived closure starts from a coarser one, and its own
    series then fails, saying so; on E and F even the 8-node rule reaches it, and the error
    names the closure's reference. A sweep marks each row with its own failure."""
    s = st.HydropneumaticSuspension.paper(gas_volume=6e-4)
    for road_class in ("C", "D"):
        with pytest.raises(st.GasVolumeExhaustedError):
            st.linearize(s, st.ISO8608Road(road_class), spring="gaussian")
        with pytest.raises(st.ConvergenceError, match=r"^the quasi-moment closure's"):
            st.linearize(s, st.ISO8608Road(road_class), closure="non-gaussian")
    for road_class in ("E", "F"):
        with pytest.raises(st.GasVolumeExhaustedError, match=r"^non-gaussian closure: its") as e:
            st.linearize(s, st.ISO8608Road(road_class), closure="non-gaussian")
        assert "8-node" in str(e.value) and "V0" in str(e.value)
    rows = st.sweep({"gas_volume": [6e-4], "road_class": ["C", "F"]}, closure="non-gaussian")
    errors = list(np.ravel(rows["error"]))
    assert errors[0].startswith("ConvergenceError: the quasi-moment closure's")
    assert errors[1].startswith("GasVolumeExhaustedError: non-gaussian closure: its reference")


def test_non_gaussian_is_the_derived_closure_and_fitted_the_fit():
    """closure="non-gaussian" runs the derived closure (derived_closure's RMS values, its
    regression on z2 and ż2 as k and λ); "fitted" keeps the semi-empirical one."""
    assert is_fitted("fitted") and not is_fitted("non-gaussian") and not is_fitted("gaussian")
    road = st.ISO8608Road("D", speed=20.0)
    a = st.linearize(PAPER, road, closure="fitted")
    b = st.linearize(PAPER, road, closure="non-gaussian")
    d = derived_closure(PAPER, road)
    assert a.closure == "fitted" and b.closure == "non-gaussian"
    assert b.rms == d.rms and b.mean_deflection == d.mean_deflection
    assert (b.equivalent_stiffness, b.equivalent_damping) == tuple(d.regression[:2])
    assert list(b.regression.values()) == list(d.regression)
    assert a.regression is None and a.rms != b.rms
    assert math.isnan(b.hydraulic_equivalent_damping) and b.residual < 1e-10
    grid = {"friction_force": [0.0, 400.0], "speed": [15.0, 25.0]}
    rb = st.linearize_batch(grid, closure="non-gaussian")
    for i, (ff, v) in enumerate(zip(np.ravel(rb["friction_force"]), np.ravel(rb["speed"]))):
        one = derived_closure(st.HydropneumaticSuspension.paper(friction_force=float(ff)),
                              st.ISO8608Road("C", speed=float(v)))  # fmt: skip
        for name in RESPONSES:
            assert float(np.ravel(rb[name])[i]) == one.rms[name]


def test_fitted_refuses_a_real_strut_by_its_own_name():
    s = st.HydropneumaticSuspension.paper(rebound_damping=3e5)
    with pytest.raises(st.ParameterError, match="closure='fitted' is fitted to the paper's strut"):
        st.linearize(s, closure="fitted")


# --- the command line ----------------------------------------------------------------------------
@pytest.mark.parametrize("closure", ["fitted", "non-gaussian"])
def test_cli_fitted_closure_flag(capsys, closure):
    assert main(["analyze", "--closure", closure, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["inputs"]["closure"] == closure
    ref = st.linearize(PAPER, closure=closure)
    assert out["rms"]["suspension_deflection"] == pytest.approx(
        ref.rms["suspension_deflection"], rel=1e-12
    )


def test_cli_closure_flag(capsys):
    assert main(["analyze", "--closure", "non-gaussian", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    ref = st.linearize(PAPER, closure="non-gaussian")
    assert out["inputs"]["closure"] == "non-gaussian"
    assert out["rms"]["suspension_deflection"] == pytest.approx(
        ref.rms["suspension_deflection"], rel=1e-12
    )


def test_cli_non_gaussian_reports_the_regression_and_says_why_it_fails(capsys):
    assert main(["analyze", "--closure", "non-gaussian", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    ref = st.linearize(PAPER, closure="non-gaussian")
    assert out["regression"] == pytest.approx(ref.regression, rel=1e-12)
    # a 3x orifice on class E at 20 m/s with the unilateral tire (off the road 15 % of the
    # time by the Gaussian closure): the series has no positive definite fixed point, and
    # says so in one line, with where the design lies
    args = "--hydraulic-damping 5e5 --tire-contact unilateral --road-class E --speed 20"
    code = main(["analyze", "--closure", "non-gaussian", *args.split()])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "not positive definite" in err
    assert "derived-closure.md" in err


@pytest.mark.parametrize("cmd", ["analyze", "simulate", "sweep"])
def test_cli_bad_closure_exit_2_one_line(capsys, cmd):
    code = main([cmd, "--closure", "lognormal"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--closure" in err and "lognormal" in err


def test_simulate_reports_the_closures_prediction():
    mc = simulate(PAPER, st.ISO8608Road("C"), duration=5.0, transient=1.0, runs=2, seed=1,
                     closure="non-gaussian")  # fmt: skip
    ref = st.linearize(PAPER, st.ISO8608Road("C"), closure="non-gaussian")
    # to round-off, not bit for bit: the prediction is computed while the simulation holds
    # BLAS to one thread, and the derived closure's linear solves round by the thread count
    for n in RESPONSES:
        assert mc.prediction[n] == pytest.approx(ref.rms[n], rel=1e-12)
    assert "non-gaussian closure" in mc.prediction_note and "gaussian spring" in mc.prediction_note


def test_a_fitted_closure_failure_is_named_as_the_fitted_closure():
    """The paper's truck, unilateral tire, class E at 20 m/s: the Gaussian closure solves it,
    the fitted closure's wider deflection reaches the gas limit, and the error says which
    closure failed (closure="non-gaussian" is the derived one)."""
    s = st.HydropneumaticSuspension.paper(tire_contact="unilateral")
    road = st.ISO8608Road("E", speed=20.0)
    st.linearize(s, road, spring="gaussian")
    with pytest.raises(st.GasVolumeExhaustedError, match=r"^fitted closure: the gas volume"):
        st.linearize(s, road, closure="fitted")
