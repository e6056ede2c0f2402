"""The strut on its own: its force laws take the static load, and the quarter car is built on it."""

import dataclasses
import math

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf import HydropneumaticSuspension, ParameterError, Strut
from suspension_tf.linearization.elements import force_elements
from suspension_tf.linearization.fixed_point import build_problem
from suspension_tf.model.strut import StrutArrays

G = st.STANDARD_GRAVITY
PAPER_LOAD = 3250.0 * G


def test_quarter_car_is_masses_tire_and_a_strut():
    car = HydropneumaticSuspension.paper(friction_force=300.0, rebound_damping=2e5)
    assert car.strut == Strut.paper(friction_force=300.0, rebound_damping=2e5)
    again = HydropneumaticSuspension.from_strut(
        car.strut, sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5
    )
    assert again == car
    # the strut follows the fields through dataclasses.replace
    assert dataclasses.replace(car, gas_volume=3e-3).strut.gas_volume == 3e-3


def test_gas_spring_is_charged_for_its_static_load():
    s = Strut.paper()
    z = np.linspace(-0.1, 0.1, 9)
    n, lim = 1.4, 0.002 / 0.0123
    for w in (1e3, PAPER_LOAD, 1e5):
        np.testing.assert_allclose(s.spring_force(z, w), ((1 - z / lim) ** -n - 1) * w, rtol=1e-13)
        np.testing.assert_allclose(
            s.spring_stiffness(z, w), n * w / lim * (1 - z / lim) ** (-n - 1), rtol=1e-13
        )
        assert s.static_gas_pressure(w) == w / 0.0123
        k1, k2, k3 = s.taylor_coefficients(w)
        a = 0.0123 / 0.002
        assert math.isclose(k1, 1.4 * w * a, rel_tol=1e-15)
        assert math.isclose(k2, 1.68 * w * a**2, rel_tol=1e-15)
        assert math.isclose(k3, 1.904 * w * a**3, rel_tol=1e-15)
    assert s.spring_force(lim, PAPER_LOAD) == math.inf


def test_quarter_car_force_laws_are_the_struts_under_m2_g():
    car = HydropneumaticSuspension.paper(
        friction_force=400.0,
        compression_damping=1e5,
        bump_stop_compression=0.02,
        bump_stop_stiffness=1e6,
    )
    z, v = np.linspace(-0.05, 0.05, 11), np.linspace(-1, 1, 11)
    np.testing.assert_allclose(
        car.spring_force(z), car.strut.spring_force(z, PAPER_LOAD), rtol=1e-15
    )
    np.testing.assert_array_equal(car.damper_force(v), car.strut.damper_force(v))
    np.testing.assert_array_equal(car.bump_stop_force(z), car.strut.bump_stop_force(z))
    total = car.strut.force(z, v, PAPER_LOAD)
    np.testing.assert_allclose(
        total, car.spring_force(z) + car.bump_stop_force(z) + car.damper_force(v), rtol=1e-15
    )
    assert car.taylor_coefficients == car.strut.taylor_coefficients(PAPER_LOAD)


@pytest.mark.parametrize(
    "changes, needle",
    [
        ({"piston_area": 0.0}, "piston_area"),
        ({"gas_volume": -1.0}, "gas_volume"),
        ({"polytropic_index": 1.0}, "polytropic_index must be > 1"),
        ({"hydraulic_damping": 0.0}, "both 0"),
        ({"bump_stop_compression": 0.02}, "bump_stop_stiffness must be > 0"),
        ({"bump_stop_stiffness": 1e6}, "needs a clearance"),
        ({"damper_table": "table.csv"}, "damper_table must be a DamperTable"),
        ({"rebound_damping": -1.0}, "rebound_damping"),
    ],
)
def test_strut_validation_names_the_field(changes, needle):
    with pytest.raises(ParameterError, match=needle):
        Strut.paper(**changes)
    with pytest.raises(ParameterError, match=needle):  # the same rule on the quarter car
        HydropneumaticSuspension.paper(**changes)


def test_from_strut_refuses_other_objects():
    with pytest.raises(ParameterError, match="strut must be a Strut"):
        HydropneumaticSuspension.from_strut(
            {"piston_area": 0.01}, sprung_mass=1.0, unsprung_mass=1.0, tire_stiffness=1.0
        )


def test_force_element_seam_takes_a_strut_or_arrays():
    """The seam gives the same elements for a Strut as the batch's arrays of it."""
    strut = Strut.paper(
        compression_damping=1e5,
        rebound_damping=2.5e5,
        bump_stop_extension=0.03,
        bump_stop_stiffness=2e6,
        friction_force=200.0,
    )
    one = force_elements(strut, PAPER_LOAD, "gaussian")
    arr = force_elements(StrutArrays.of(strut), np.array([PAPER_LOAD]), "gaussian")
    assert [type(e).__name__ for e in one.velocity_elements] == [
        "AsymmetricOrificeDamper",
        "CoulombFriction",
    ]
    assert type(one.spring).__name__ == "SpringWithStops"
    sv = np.array([0.2])
    idx = np.array([0])
    for a, b in zip(one.velocity_elements, arr.velocity_elements):
        assert a.damping(idx, sv)[0] == b.damping(idx, sv)[0]
    m1, k1, _ = one.spring.solve_mean(idx, np.array([0.01]), 0.0)
    m2, k2, _ = arr.spring.solve_mean(idx, np.array([0.01]), 0.0)
    assert (m1, k1) == (m2, k2)
    # and the engine's problem for the quarter car is built on that seam
    car = HydropneumaticSuspension.from_strut(
        strut, sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5
    )
    fields = (
        "sprung_mass",
        "unsprung_mass",
        "tire_stiffness",
        "gravity",
        *StrutArrays.__dataclass_fields__,
    )
    cols = {
        f: np.array([float(getattr(car, f))])
        for f in fields
        if f not in ("damper_table", "bump_stop_compression")
    }
    cols["bump_stop_compression"] = np.array([np.inf])
    cols["compression_damping"] = np.array([1e5])
    problem = build_problem(cols, np.array([1e-3]), np.array([1.0]), "gaussian")
    assert problem.k1[0] == one.k1


def test_terminal_velocity_is_where_the_whole_force_vanishes_in_closed_form():
    """Rebound orifice Rr, friction Ff, an extension stop kb beyond se: in extension the
    strut's whole force is W + F_k(z2) + F_stop(z2) − Rr v² − Ff, zero at
    v_t = −√((W + F_k + F_stop − Ff) / Rr); 0 where the force at rest is already ≤ 0; −inf at
    the gas limit, where no velocity balances the spring."""
    s = Strut.paper(friction_force=400.0, compression_damping=9e4, rebound_damping=2.6e5,
                    bump_stop_extension=0.03, bump_stop_stiffness=4e6)  # fmt: skip
    z = np.array([-0.05, -0.02, 0.0, 0.04, 0.12])
    lim = 0.002 / 0.0123
    stop = np.where(z < -0.03, 4e6 * (z + 0.03), 0.0)
    whole = PAPER_LOAD * (1 - z / lim) ** -1.4 + stop - 400.0  # at rest, just extending
    expected = np.where(whole > 0, -np.sqrt(np.maximum(whole, 0) / 2.6e5), 0.0)
    np.testing.assert_allclose(s.terminal_velocity(z, PAPER_LOAD), expected, rtol=1e-12,
                               atol=1e-15)  # fmt: skip
    assert expected[0] == 0.0 and np.all(expected[1:] < 0)  # the stop unloads the first
    assert s.terminal_velocity(lim, PAPER_LOAD) == -math.inf
    car = HydropneumaticSuspension.paper(friction_force=400.0, rebound_damping=2.6e5)
    assert car.terminal_velocity(0.0) == pytest.approx(
        -math.sqrt((car.static_load - 400.0) / 2.6e5), rel=1e-12
    )


def test_terminal_velocity_balances_a_damper_table_too():
    """With a tabulated damper the closed form is gone: the whole force at v_t is zero to
    the bisection's resolution, and it rises through zero there."""
    table = st.DamperTable(velocity=[-1.0, -0.1, 0.0, 0.1, 1.0],
                           force=[-6e3, -2.5e3, 0.0, 1e3, 3e3])  # fmt: skip
    s = Strut.paper(damper_table=table, friction_force=150.0)
    z = np.linspace(-0.06, 0.08, 8)
    v = s.terminal_velocity(z, PAPER_LOAD)
    whole = s.force(z, v, PAPER_LOAD) + PAPER_LOAD
    assert np.all(np.abs(whole) < 1e-6 * PAPER_LOAD)
    assert np.all(s.force(z, v * (1 + 1e-6), PAPER_LOAD) + PAPER_LOAD < 0)
    assert np.all(s.force(z, v * (1 - 1e-6), PAPER_LOAD) + PAPER_LOAD > 0)
