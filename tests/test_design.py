"""Design matching and optimisation."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from suspension_tf import (
    HydropneumaticSuspension,
    ISO8608Road,
    ParameterError,
    linearize,
    linearize_batch,
)
from suspension_tf.design import match, optimize
from suspension_tf.errors import InfeasibleDesignError, UnreachableTargetError

PAPER = HydropneumaticSuspension.paper()


@settings(max_examples=30)
@given(
    st.floats(0.15, 0.9),
    st.floats(0.1, 0.4),
    st.sampled_from("ABCD"),
    st.floats(5.0, 30.0),
    st.sampled_from(["taylor", "gaussian"]),
    st.floats(0.0, 300.0),
)
# found by hypothesis: on class D the Gauss-Hermite rule's smallest gas volume lies beyond the
# one where the linear stiffness alone equals the target, and the bracket started below it
@example(0.41015625, 0.33372277210102697, "D", 15.03125, "gaussian", 0.0)
def test_matched_design_relinearizes_onto_its_target(xi, gamma, road_class, speed, spring, ff):
    road = ISO8608Road(road_class, speed=speed)
    base = HydropneumaticSuspension.paper(friction_force=ff)
    try:
        s = match(base, road, damping_ratio=xi, frequency_ratio=gamma, spring=spring)
    except UnreachableTargetError as exc:
        assert "frequency_ratio" in str(exc) or "damping_ratio" in str(exc)
        return
    assert s.sprung_mass == base.sprung_mass and s.friction_force == ff
    res = linearize(s, road, spring=spring)
    assert res.damping_ratio == pytest.approx(xi, rel=1e-8)
    assert res.frequency_ratio == pytest.approx(gamma, rel=1e-8)


def test_orifice_area_inverts_eq5():
    s = match(PAPER, ISO8608Road("C"), damping_ratio=0.3, frequency_ratio=0.25)
    ac = s.orifice_area()
    again = HydropneumaticSuspension.from_orifice(
        orifice_area=ac,
        sprung_mass=s.sprung_mass,
        unsprung_mass=s.unsprung_mass,
        tire_stiffness=s.tire_stiffness,
        piston_area=s.piston_area,
        gas_volume=s.gas_volume,
    )
    assert again.hydraulic_damping == pytest.approx(s.hydraulic_damping, rel=1e-13)
    # Eq. 5 written out: R = (A / (Cd Ac))² ρ A / 2
    assert s.hydraulic_damping == pytest.approx(
        (s.piston_area / (0.65 * ac)) ** 2 * 880.0 * s.piston_area / 2, rel=1e-13
    )


def test_unreachable_targets_name_their_limit():
    road = ISO8608Road("C")
    with pytest.raises(UnreachableTargetError, match=r"Coulomb friction alone .* Ff = 5000 N"):
        match(PAPER.__class__.paper(friction_force=5000.0), road, damping_ratio=0.05,
              frequency_ratio=0.25)  # fmt: skip
    with pytest.raises(UnreachableTargetError, match="most the Taylor gas spring reaches"):
        match(PAPER, ISO8608Road("E"), damping_ratio=0.3, frequency_ratio=3.0)
    with pytest.raises(UnreachableTargetError, match="Gauss-Hermite rule leaves the gas volume"):
        match(PAPER, ISO8608Road("E"), damping_ratio=0.3, frequency_ratio=3.0, spring="gaussian")


@pytest.mark.parametrize(
    "kwargs, match_",
    [
        (dict(damping_ratio=-0.3, frequency_ratio=0.2), "damping_ratio"),
        (dict(damping_ratio=True, frequency_ratio=0.2), "damping_ratio must be a number"),
        (dict(damping_ratio=0.3, frequency_ratio="0.2"), "frequency_ratio must be a number"),
        (dict(damping_ratio=0.3, frequency_ratio=0.2, spring="cubic"), "spring"),
    ],
)
def test_match_bad_input(kwargs, match_):
    with pytest.raises(ParameterError, match=match_):
        match(PAPER, ISO8608Road("C"), **kwargs)


def _brute_force(base, roads, weights, stroke, max_rate, max_load, n=250):
    """The best feasible point of a dense batched grid over the default bounds."""
    r = np.geomspace(base.hydraulic_damping / 10, base.hydraulic_damping * 10, n)
    v = np.geomspace(base.gas_volume / 10, base.gas_volume * 10, n)
    rr, vv = (x.ravel() for x in np.meshgrid(r, v, indexing="ij"))
    mean_square, ok = 0.0, np.ones(rr.size, dtype=bool)
    for road, w in zip(roads, weights):
        res = linearize_batch({"hydraulic_damping": rr, "gas_volume": vv,
                               "roughness": road.roughness_coefficient, "speed": road.speed},
                              stroke=stroke)  # fmt: skip
        mean_square = mean_square + w * res["weighted_body_acceleration"] ** 2
        ok &= res["converged"]
        if max_rate is not None:
            ok &= res["bump_stop_rate"] <= max_rate
        if max_load is not None:
            ok &= res["relative_dynamic_load"] <= max_load
    return float(np.sqrt(mean_square[ok]).min())


@pytest.mark.parametrize(
    "roads, weights, stroke, rate, load",
    [
        ((ISO8608Road("C"),), (1.0,), 0.05, 1.0, None),
        ((ISO8608Road("B", speed=30.0), ISO8608Road("D", speed=10.0)), (0.7, 0.3), 0.06, 0.5,
         0.2),
    ],
)  # fmt: skip
def test_optimum_beats_a_dense_grid_and_holds_its_constraints(roads, weights, stroke, rate, load):
    res = optimize(PAPER, roads, weights=weights, stroke=stroke, max_bump_stop_rate=rate,
                   max_relative_dynamic_load=load)  # fmt: skip
    best = _brute_force(PAPER, roads, weights, stroke, rate, load)
    assert res.objective <= 1.005 * best
    assert res.objective <= res.grid_objective
    # the constraints, checked by linearizing the result afresh
    for road in roads:
        lin = linearize(res.suspension, road, stroke=stroke)
        assert lin.bump_stop_rate <= rate * (1 + 1e-6)
        if load is not None:
            assert lin.rms["relative_dynamic_load"] <= load * (1 + 1e-6)
    assert "max_bump_stop_rate" in res.active
    combined = math.sqrt(sum(w * lin.rms["weighted_body_acceleration"] ** 2
                             for w, lin in zip(weights, res.linearizations)))  # fmt: skip
    assert combined == pytest.approx(res.objective, rel=1e-12)


def test_infeasible_constraints_say_which():
    with pytest.raises(InfeasibleDesignError, match=r"max_relative_dynamic_load = 0.05: the "
                                                    r"lowest value found is 0\.1"):  # fmt: skip
        optimize(PAPER, ISO8608Road("D", speed=10.0), max_relative_dynamic_load=0.05)


@pytest.mark.parametrize(
    "kwargs, match_",
    [
        (dict(objective="comfort"), "objective must be one of"),
        (dict(over=("colour",)), "over must name"),
        (dict(bounds={"gas_volume": (1e-3, 1e-2)}, over=("hydraulic_damping",)), "not in over"),
        (dict(bounds={"gas_volume": (1e-2, 1e-3)}), "low < high"),
        (dict(max_bump_stop_rate=1.0), "a stroke"),
        (dict(weights=[1.0, 2.0]), "weights must be 1"),
        (dict(stroke=-1.0), "stroke"),
    ],
)
def test_optimize_bad_input(kwargs, match_):
    with pytest.raises(ParameterError, match=match_):
        optimize(PAPER, ISO8608Road("C"), **kwargs)
