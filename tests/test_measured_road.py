"""The suspension on a measured road: quadrature of the measured spectrum, and its replay."""

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf import MeasuredRoad, ParameterError
from suspension_tf.linear.metrics import response_rms
from suspension_tf.linear.quadrature import tabulated_rms
from suspension_tf.linearization.validity import DOCUMENTED_ACCURACY
from suspension_tf.road import synthetic_profile
from suspension_tf.simulation import simulate

PAPER = st.HydropneumaticSuspension.paper()


def test_quadrature_equals_the_closed_forms_on_a_rational_spectrum():
    road = st.ISO8608Road("C", speed=20.0)  # filtered model: every response band-limited
    f = np.geomspace(1e-4, 1e4, 40001)
    w = np.gradient(f)
    args = ([650.0], [3250.0], [7.8e5], [2.7e5], [3e4])
    q = tabulated_rms(*args, [9.81], (f, w, road.temporal_psd(f)))
    c = response_rms(*(np.array(a) for a in args), road.velocity_intensity,
                     road.cutoff_angular_frequency, 9.81)  # fmt: skip
    for name in c:
        assert q[name][0] == pytest.approx(c[name][0], rel=2e-4), name


def test_linearization_on_the_measured_spectrum_is_near_the_fitted_iso_road():
    road = MeasuredRoad(synthetic_profile(256e-6, 8000.0, spacing=0.1, seed=11), speed=20.0)
    measured = st.linearize(PAPER, road)
    fitted = st.linearize(PAPER, road.iso8608(model="white"))
    for name in ("body_acceleration", "suspension_deflection", "tire_deflection"):
        assert measured.rms[name] == pytest.approx(fitted.rms[name], rel=0.05), name


def test_measured_road_linearization_agrees_with_its_replay():
    """Frequency domain on the measured spectrum against Monte Carlo replaying the profile."""
    road = MeasuredRoad(synthetic_profile(256e-6, 40000.0, spacing=0.1, seed=5), speed=20.0)
    mc = simulate(PAPER, road, duration=120.0, runs=16, transient=5.0)
    lin = st.linearize(PAPER, road, spring="gaussian")
    for name, tol in DOCUMENTED_ACCURACY["gaussian"].items():
        if name in mc.rms:
            err = lin.rms[name] / mc.rms[name] - 1.0
            assert abs(err) < tol + 3 * mc.rms_stderr[name] / mc.rms[name], (name, err)


def test_replay_is_refused_when_the_profile_is_too_short():
    road = MeasuredRoad(synthetic_profile(256e-6, 500.0, seed=1), speed=20.0)
    with pytest.raises(ParameterError, match=r"need 1260 m of road profile"):
        simulate(PAPER, road, duration=30.0, runs=2, transient=3.0)
    mc = simulate(PAPER, road, duration=30.0, runs=2, transient=3.0, loop=True)
    assert mc.rms["body_acceleration"] > 0


def test_replayed_runs_are_consecutive_stretches():
    """Runs read disjoint stretches: two runs of 10 s equal the first two of four."""
    road = MeasuredRoad(synthetic_profile(256e-6, 2000.0, seed=2), speed=20.0)
    a = simulate(PAPER, road, duration=10.0, runs=2, transient=2.0)
    b = simulate(PAPER, road, duration=10.0, runs=4, transient=2.0, chunk_size=1)
    np.testing.assert_array_equal(a.per_run_mean_square, b.per_run_mean_square[:2])
    assert not np.array_equal(b.per_run_mean_square[0], b.per_run_mean_square[1])


def test_non_gaussian_closure_needs_a_rational_road():
    road = MeasuredRoad(synthetic_profile(256e-6, 2000.0, seed=3), speed=20.0)
    with pytest.raises(ParameterError, match="needs a rational road spectrum"):
        st.linearize(PAPER, road, closure="non-gaussian")
