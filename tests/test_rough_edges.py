"""The design tools and the low-level functions: package errors naming the argument, never a raw
Python or numpy error, a NaN, or an allocation of terabytes (fuzz reproducers)."""

import math
import warnings

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf import ParameterError, UnstableSystemError
from suspension_tf.design import friction_share, match, optimize
from suspension_tf.errors import UnreachableTargetError
from suspension_tf.linear.weighting import weighted_variance
from suspension_tf.linearization.residual import residual_responses
from suspension_tf.road import road_profile, sinusoid_profile
from suspension_tf.simulation import simulate

PAPER = st.HydropneumaticSuspension.paper()
ROAD = st.ISO8608Road("C", speed=20.0)


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        yield


@pytest.mark.parametrize(
    "road, kwargs",
    [
        (st.ISO8608Road("A", speed=5.0), {"objective": "lift_off_probability"}),
        (ROAD, {"objective": "stroke_exceedance_probability", "stroke": 0.2}),
    ],
)
def test_optimize_with_a_best_objective_of_zero(road, kwargs):
    res = optimize(PAPER, road, grid_points=3, **kwargs)
    assert res.objective == 0.0 and res.grid_objective == 0.0


def test_optimize_over_a_field_the_strut_leaves_to_its_default():
    res = optimize(PAPER, ROAD, over=("rebound_damping",), bounds={"rebound_damping": (5e4, 5e5)},
                   grid_points=5)  # fmt: skip
    assert 5e4 <= res.suspension.rebound_damping <= 5e5
    with pytest.raises(ParameterError, match=r"bounds\['gas_volume'\] must be a pair"):
        optimize(PAPER, ROAD, bounds={"gas_volume": None})
    with pytest.raises(ParameterError, match="bump_stop_compression is not set on this strut"):
        optimize(PAPER, ROAD, over=("bump_stop_compression",))


@pytest.mark.parametrize(
    "suspension, kwargs, error, needle",
    [
        (PAPER, {"damping_ratio": 1e300}, UnreachableTargetError, "outside physical ranges"),
        (
            PAPER,
            {"damping_ratio": 5e-324, "spring": "gaussian"},
            UnreachableTargetError,
            "outside physical ranges",
        ),
        (
            st.HydropneumaticSuspension.paper(gravity=5e-324),
            {},
            UnreachableTargetError,
            "double precision",
        ),
        (PAPER, {"quadrature_nodes": 1}, ParameterError, "quadrature_nodes"),
    ],
)
def test_match_raises_package_errors(suspension, kwargs, error, needle):
    args = {"damping_ratio": 0.3, "frequency_ratio": 0.25, **kwargs}
    with pytest.raises(error, match=needle):
        match(suspension, ROAD, **args)


def test_match_for_the_non_gaussian_closure_hits_its_target():
    design = match(PAPER, ROAD, damping_ratio=0.3, frequency_ratio=0.25, closure="non-gaussian")
    res = st.linearize(design, ROAD, closure="non-gaussian")
    assert res.damping_ratio == pytest.approx(0.3, rel=1e-8)
    assert res.frequency_ratio == pytest.approx(0.25, rel=1e-8)


@pytest.mark.parametrize(
    "car, road, method, needle",
    [
        ({"gravity": 5e-324}, ROAD, "lyapunov", "relative_dynamic_load"),
        ({}, st.ISO8608Road("C", speed=1e308), "james", "body_acceleration"),
    ],
)
def test_quarter_car_rms_is_never_a_silent_nan(car, road, method, needle):
    qc = st.QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
                       stiffness=2.7e5, damping=3e4, **car)  # fmt: skip
    with pytest.raises(UnstableSystemError, match=needle):
        qc.rms(road, method=method)


def test_low_level_functions_name_their_argument():
    with pytest.raises(ParameterError, match="Cd Ac is too small"):
        st.HydropneumaticSuspension.from_orifice(
            orifice_area=1e-4, flow_coefficient=5e-324, sprung_mass=3250.0, unsprung_mass=650.0,
            tire_stiffness=7.8e5, piston_area=0.0123, gas_volume=0.002)  # fmt: skip
    assert math.isfinite(float(st.ISO8608Road("C", speed=1e308).velocity_psd(1.0)))
    with pytest.raises(ParameterError, match="kt must be finite and > 0"):
        st.car_variances(650.0, 3250.0, 0.0, 2.7e5, 3e4, 0.01, 1.0, 9.81)
    with pytest.raises(ParameterError, match="gravity must be finite and > 0"):
        st.white_road_variances(st.DimensionlessParameters(0.3, 0.2, 5.0, 60.0), 0.01, 0.0)
    with pytest.raises(ParameterError, match="tire_stiffness"):
        st.white_road_damping(1.7e5, 0.0, 0.0, 0.01)
    with pytest.raises(ParameterError, match="suspension must be a HydropneumaticSuspension"):
        friction_share(["abc"])
    with pytest.raises(ParameterError, match="roughness must be numbers"):
        friction_share(roughness=["abc"])
    with pytest.raises(ParameterError, match="at least one value"):
        st.batch_rms(ROAD, damping_ratio=[], frequency_ratio=0.2, mass_ratio=5.0,
                     tire_frequency=60.0)  # fmt: skip
    with pytest.raises(ParameterError, match="strictly proper"):
        weighted_variance([[1, 2, 3, 4, 5, 6, 7]], [[1, 2, 3]], 1.0)


@pytest.mark.parametrize(
    "call",
    [
        lambda: road_profile(ROAD, duration=10.0, dt=1e-11),
        lambda: sinusoid_profile(ROAD, duration=1e12, dt=1e-3),
    ],
)
def test_realisations_refuse_terabytes_with_the_size_they_need(call):
    with pytest.raises(ParameterError, match="GB"):
        call()


def test_simulate_refuses_a_road_it_cannot_resolve():
    with pytest.raises(ParameterError, match="cannot resolve the car's motion"):
        simulate(PAPER, st.ISO8608Road("C", cutoff=1e-300), duration=2.0, runs=2, transient=0.5)


def test_the_residual_response_of_a_row_does_not_depend_on_its_batch():
    rng = np.random.default_rng(1)
    n = 7
    args = [rng.uniform(400, 700, n), rng.uniform(2500, 3500, n), rng.uniform(6e5, 9e5, n),
            rng.uniform(2e5, 3e5, n), rng.uniform(2e4, 4e4, n), rng.uniform(5e-3, 2e-2, n),
            np.full(n, 1.38), rng.uniform(1e5, 3e5, n), rng.uniform(0.0, 500.0, n)]  # fmt: skip
    many = residual_responses(*args)
    for i in range(n):
        one = residual_responses(*(a[i : i + 1] for a in args))
        assert many[0][i] == one[0][0] and many[1][i] == one[1][0]
