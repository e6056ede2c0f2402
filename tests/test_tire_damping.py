"""A damped tire (ct, N·s/m): Eq. 24 with kt z1 + ct ż1, by Lyapunov, quadrature and Monte Carlo."""

import math
import warnings

import numpy as np
import pytest
import scipy.integrate

import suspension_tf as st
from suspension_tf import ParameterError
from suspension_tf.cli import main
from suspension_tf.simulation import simulate

ROAD = st.ISO8608Road("C", speed=20.0)
CT = 3e3


def car(ct=CT):
    return st.QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
                         stiffness=2.7e5, damping=3e4, tire_damping=ct)  # fmt: skip


def independent_rms(m1, m2, kt, ct, k, lam, road):
    """RMS of the body acceleration and the deflection from the equations of motion alone:
    m1 s² zu = (kt + ct s)(zr - zu) - (k + λ s)(zu - zs), m2 s² zs = (k + λ s)(zu - zs),
    integrated over the road's one-sided temporal PSD by adaptive quadrature."""

    def gains(f):
        s = 2j * math.pi * f
        t, c = kt + ct * s, k + lam * s
        zu = t * (m2 * s * s + c) / ((m1 * s * s + t) * (m2 * s * s + c) + c * m2 * s * s)
        zs = c * zu / (m2 * s * s + c)
        return abs(s * s * zs) ** 2, abs(zu - zs) ** 2

    out = []
    for j in range(2):

        def integrand(logf, j=j):
            f = math.exp(logf)
            return gains(f)[j] * float(road.temporal_psd(f)) * f

        # to 1 MHz: with a damped tire the body acceleration has a direct path λ ct/(m1 m2)
        var, _ = scipy.integrate.quad(integrand, math.log(1e-4), math.log(1e6), limit=1000,
                                      epsrel=1e-12)  # fmt: skip
        out.append(math.sqrt(var))
    return out


def test_lyapunov_and_quadrature_agree_with_the_equations_of_motion():
    got = car().rms(ROAD, method="lyapunov", weighted=True)
    quad = car().rms(ROAD, method="quadrature", weighted=True)
    for name in got:
        assert got[name] == pytest.approx(quad[name], rel=1e-9), name
    acc, defl = independent_rms(650.0, 3250.0, 7.8e5, CT, 2.7e5, 3e4, ROAD)
    assert got["body_acceleration"] == pytest.approx(acc, rel=1e-6)
    assert got["suspension_deflection"] == pytest.approx(defl, rel=1e-6)
    assert got["body_acceleration"] < car(0.0).rms(ROAD)["body_acceleration"]  # it damps


def test_the_closed_forms_refuse_a_damped_tire_and_zero_is_the_paper():
    with pytest.raises(ParameterError, match="has no tire damping"):
        car().rms(ROAD, method="james")
    with pytest.raises(ParameterError, match="tire_damping"):
        st.QuarterCar(sprung_mass=1.0, unsprung_mass=1.0, tire_stiffness=1.0, stiffness=1.0,
                      damping=1.0, tire_damping=-1.0)  # fmt: skip
    assert car(0.0).rms(ROAD) == car(0.0).rms(ROAD, method="lyapunov")
    paper = st.HydropneumaticSuspension.paper()
    same = st.HydropneumaticSuspension.paper(tire_damping=0.0)
    assert st.linearize(paper).rms == st.linearize(same).rms


def test_monte_carlo_of_the_linear_car_with_a_damped_tire():
    mc = simulate(car(), ROAD, duration=100.0, runs=64, seed=5)
    ly = car().rms(ROAD)
    for name in mc.rms:
        assert abs(mc.rms[name] - ly[name]) < 3 * mc.rms_stderr[name] + 0.005 * ly[name], name


def test_linearization_with_a_damped_tire_batch_scalar_and_monte_carlo():
    s = st.HydropneumaticSuspension.paper(tire_damping=CT)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        res = st.linearize(s, ROAD)
        batch = st.linearize_batch({"tire_damping": [0.0, CT, 2 * CT]})
    assert batch["equivalent_damping"][1] == res.equivalent_damping  # one engine, bit for bit
    for name in res.rms:
        assert batch[name][1] == res.rms[name], name
    assert batch["body_acceleration"][0] == st.linearize(st.HydropneumaticSuspension.paper()).rms[
        "body_acceleration"]  # fmt: skip
    # the equivalent car carries the tire damping, and its own Lyapunov RMS is what linearize
    # reports
    assert res.car.tire_damping == CT
    again = res.car.rms(ROAD, weighted=True)
    for name in res.rms:
        assert again[name] == pytest.approx(res.rms[name], rel=1e-9), name
    mc = simulate(s, ROAD, duration=60.0, runs=32, seed=4)
    from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY

    for name, err in mc.relative_error.items():
        tol = DOCUMENTED_ACCURACY["gaussian"][name] + 3 * mc.rms_stderr[name] / mc.rms[name]
        assert abs(err) < tol, (name, err)


def test_the_fitted_closure_refuses_a_damped_tire_the_derived_one_and_the_cli_take_it(capsys):
    import json

    damped = st.HydropneumaticSuspension.paper(tire_damping=CT)
    with pytest.raises(ParameterError, match="undamped tire"):
        st.linearize(damped, ROAD, closure="fitted")
    derived = st.linearize(damped, ROAD, closure="non-gaussian")
    closed = st.linearization.derived_closure(damped, ROAD)
    assert derived.rms["tire_deflection"] == closed.rms["tire_deflection"]
    assert all(np.isfinite(v) for v in derived.rms.values())
    assert main(["analyze", "--tire-damping", "3000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["inputs"]["tire_damping"] == 3000.0
    ref = st.linearize(st.HydropneumaticSuspension.paper(tire_damping=3000.0))
    assert out["rms"]["body_acceleration"] == ref.rms["body_acceleration"]
    assert np.isfinite(out["rms"]["relative_dynamic_load"])
    assert main(["analyze", "--tire-damping", str(CT), "--closure", "non-gaussian", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["rms"]["suspension_deflection"] == derived.rms["suspension_deflection"]
