"""The unilateral tire's Gaussian equivalents against numerical quadrature."""

import math

import numpy as np
import pytest
import scipy.integrate
from hypothesis import given, settings
from hypothesis import strategies as hs

from suspension_tf.linearization.tire import unilateral_tire


def _quadrature(kt, load, m, s):
    """E over y ~ N(m, s²) of F = max(kt y, -L), F' and F², and P(y < -L/kt), by quad."""
    c = load / kt
    pdf = lambda y: math.exp(-0.5 * ((y - m) / s) ** 2) / (s * math.sqrt(2.0 * math.pi))  # noqa: E731
    force = lambda y: max(kt * y, -load)  # noqa: E731
    lo, hi = m - 12.0 * s, m + 12.0 * s
    opts = dict(points=[-c] if lo < -c < hi else None, limit=200, epsrel=1e-11)
    mean = scipy.integrate.quad(lambda y: force(y) * pdf(y), lo, hi, epsabs=1e-12 * kt * s,
                                **opts)[0]  # fmt: skip
    square = scipy.integrate.quad(lambda y: force(y) ** 2 * pdf(y), lo, hi, epsabs=0.0,
                                  **opts)[0]  # fmt: skip
    off = scipy.integrate.quad(pdf, lo, -c, limit=200)[0] if -c > lo else 0.0
    slope = kt * (1.0 - off)
    return mean, square, off, slope


@settings(max_examples=60, deadline=None)
@given(kt=hs.floats(1e5, 3e6), load=hs.floats(2e3, 2e5), ratio=hs.floats(0.3, 8.0))
def test_unilateral_tire_matches_quadrature(kt, load, ratio):
    """At its own mean deflection the mean force is zero; the stiffness, the time off the road
    and the force's mean square are the quadrature's (to 1e-8 of their scale)."""
    c = load / kt
    s = c / ratio
    out = unilateral_tire(kt, load, s)
    mean, square, off, slope = _quadrature(kt, load, float(out["mean_deflection"]), s)
    assert abs(mean) < 1e-9 * kt * s
    assert float(out["equivalent_stiffness"]) == pytest.approx(slope, rel=1e-8, abs=1e-9 * kt)
    assert float(out["lift_off"]) == pytest.approx(off, rel=1e-7, abs=1e-12)
    assert float(out["force_std"]) ** 2 == pytest.approx(square, rel=1e-8)


def test_a_far_road_is_the_bilateral_tire():
    out = unilateral_tire(7.8e5, 6.7e4, np.array([1e-4, 1e-3]))
    assert np.all(out["equivalent_stiffness"] == 7.8e5) and np.all(out["mean_deflection"] == 0.0)
    assert out["force_std"] == pytest.approx(7.8e5 * np.array([1e-4, 1e-3]), rel=1e-15)


def test_a_unilateral_tire_on_a_smooth_road_is_the_papers():
    import suspension_tf as st

    road = st.ISO8608Road("C", speed=20.0)
    b = st.linearize(st.HydropneumaticSuspension.paper(), road)
    u = st.linearize(st.HydropneumaticSuspension.paper(tire_contact="unilateral"), road)
    for key, value in b.rms.items():
        assert u.rms[key] == pytest.approx(value, rel=1e-12), key
    assert u.lift_off_fraction < 1e-12 and b.lift_off_fraction is None


def test_the_unilateral_linearization_is_its_equivalent_car():
    """Class E at 20 m/s (the wheel off the road 9 % of the time): the equivalent car with the
    tire's kt Φ(α) gives the result's RMS by Lyapunov, and the tire's columns are the closed
    forms at that car's tire-deflection std."""
    import suspension_tf as st
    from suspension_tf.linear.spectra import rms_lyapunov

    road = st.ISO8608Road("E", speed=20.0)
    s = st.HydropneumaticSuspension.paper(tire_contact="unilateral")
    res = st.linearize(s, road)
    assert res.car.tire_stiffness == res.equivalent_tire_stiffness < s.tire_stiffness
    lyap = rms_lyapunov(res.car, road)
    for key in ("body_acceleration", "suspension_deflection", "suspension_velocity",
                "tire_deflection"):  # fmt: skip
        assert res.rms[key] == pytest.approx(lyap[key], rel=1e-9), key
    load = (s.sprung_mass + s.unsprung_mass) * s.gravity
    tire = unilateral_tire(s.tire_stiffness, load, res.rms["tire_deflection"])
    assert res.equivalent_tire_stiffness == pytest.approx(float(tire["equivalent_stiffness"]),
                                                          rel=1e-10)  # fmt: skip
    assert res.lift_off_fraction == pytest.approx(float(tire["lift_off"]), rel=1e-10)
    assert res.rms["relative_dynamic_load"] == pytest.approx(float(tire["force_std"]) / load,
                                                             rel=1e-10)  # fmt: skip
    assert 0.05 < res.lift_off_fraction < 0.15 and res.tire_mean_deflection < 0.0
    assert not any(w.code == "tire-lift-off" for w in res.warnings)


def test_the_simulated_unilateral_tire_leaves_the_road():
    """Monte Carlo, class E at 20 m/s, 32 runs × 60 s: the tire that can only push lowers the
    body acceleration and the transmitted load by more than 5 % against the paper's tire (the
    same roads); its time off the road is within 10 % of the linearization's."""
    pytest.importorskip("numba")
    import warnings

    import suspension_tf as st
    from suspension_tf.simulation import simulate

    road = st.ISO8608Road("E", speed=20.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        bi = simulate(st.HydropneumaticSuspension.paper(), road, runs=32, seed=4)
        uni = simulate(st.HydropneumaticSuspension.paper(tire_contact="unilateral"), road,
                       runs=32, seed=4)  # fmt: skip
    for key in ("body_acceleration", "relative_dynamic_load"):
        assert uni.rms[key] / bi.rms[key] - 1.0 < -0.05, key
    off, pred = uni.events["lift_off_fraction"], uni.prediction_events["lift_off_fraction"]
    assert 0.05 < off < 0.15 and abs(pred / off - 1.0) < 0.1


def test_tire_contact_errors_name_the_input():
    import suspension_tf as st

    with pytest.raises(st.ParameterError, match="tire_contact must be one of"):
        st.HydropneumaticSuspension.paper(tire_contact="sticky")
    with pytest.raises(st.ParameterError, match="unilateral tire is modelled undamped"):
        st.HydropneumaticSuspension.paper(tire_contact="unilateral", tire_damping=500.0)


def test_tire_contact_on_the_command_line(capsys):
    import json

    import suspension_tf as st
    from suspension_tf.cli import main

    assert main(["analyze", "--road-class", "E", "--tire-contact", "unilateral", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    ref = st.linearize(st.HydropneumaticSuspension.paper(tire_contact="unilateral"),
                       st.ISO8608Road("E", speed=20.0))  # fmt: skip
    assert out["lift_off_fraction"] == ref.lift_off_fraction
    assert out["inputs"]["tire_contact"] == "unilateral" and out["units"]["lift_off_fraction"]
    assert main(["analyze", "--road-class", "E", "--tire-contact", "unilateral"]) == 0
    assert "off the road" in capsys.readouterr().out
    assert main(["analyze", "--tire-contact", "sticky"]) == 2
    err = capsys.readouterr().err
    assert "--tire-contact" in err and err.count("\n") == 1
    assert main(["analyze", "--tire-contact", "unilateral", "--tire-damping", "300"]) == 2
    assert "undamped" in capsys.readouterr().err


def test_a_batch_of_unilateral_tires_is_the_scalar_call_bit_for_bit():
    """Each row leaves the tire's outer fixed point on its own: rows equal linearize exactly."""
    import warnings

    import suspension_tf as st

    roads = [("C", 20.0, 3250.0), ("D", 20.0, 3250.0), ("E", 20.0, 3250.0), ("E", 30.0, 2500.0)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        res = st.linearize_batch({"road_class": [r[0] for r in roads],
                                  "speed": [r[1] for r in roads],
                                  "sprung_mass": [r[2] for r in roads]},
                                 tire_contact="unilateral")  # fmt: skip
        for i, (cls, speed, m2) in enumerate(roads):
            car = st.HydropneumaticSuspension.paper(sprung_mass=m2, tire_contact="unilateral")
            q = st.linearize(car, st.ISO8608Road(cls, speed=speed))
            assert res["lift_off_fraction"][i] == q.lift_off_fraction
            assert res["equivalent_tire_stiffness"][i] == q.equivalent_tire_stiffness
            for key, value in q.rms.items():
                assert res[key][i] == value, key
    with pytest.raises(st.ParameterError, match="tire_contact must be one of"):
        st.linearize_batch({}, tire_contact="glued")


def test_an_unsettled_tire_fixed_point_raises_its_own_error(monkeypatch):
    import suspension_tf as st
    from suspension_tf.linearization import evaluation

    monkeypatch.setattr(evaluation, "_TIRE_ITERATIONS", 2)
    car = st.HydropneumaticSuspension.paper(tire_contact="unilateral")
    with pytest.raises(st.ConvergenceError, match="did not settle in 2 outer iterations"):
        st.linearize(car, st.ISO8608Road("E", speed=20.0))
    res = st.linearize_batch({"road_class": ["C", "E"]}, tire_contact="unilateral")
    assert list(res["converged"]) == [True, False] and "did not settle" in res["error"][1]
