"""The corner closure of whole vehicles (suspension_tf.linearization.vehicle_closure)."""

import dataclasses
import json
import pathlib
import sys
import warnings

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf.linearization.vehicle_closure import corner_closures, corner_suspension
from suspension_tf.model.vehicle_file import read_vehicle
from suspension_tf.simulation.vehicle import simulate_vehicle

M, A, B = 6500.0, 1.8, 2.2
REAR = st.Strut.paper(gas_volume=0.0025, hydraulic_damping=1.5e5, friction_force=300.0)


def _half_car(pitch_inertia=M * A * B, tire_contact="bilateral"):
    return st.Vehicle(M, pitch_inertia,
                      [st.Axle(A, 650.0, 7.8e5, st.Strut.paper(), tire_contact=tire_contact),
                       st.Axle(-B, 600.0, 7.0e5, REAR)],
                      points={"over_front": (A, 0.0), "over_rear": (-B, 0.0)})  # fmt: skip


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", st.SuspensionTFWarning)
        yield


def test_decoupled_half_car_is_its_two_corners_exactly():
    # Iy = M a b: the body point over each axle moves with that axle's strut alone, so each
    # corner of the vehicle is the quarter car of its strut under its static load, and the
    # corner closure must give that quarter car's derived closure: every response, the
    # accelerations over the axles with their residual force, Wk-weighted, and the mean.
    vehicle, road = _half_car(), st.ISO8608Road("D", speed=15.0)
    res = st.linearize(vehicle, road, closure="non-gaussian")
    assert res.closure == "non-gaussian" and res.iterations == 0
    for wheel, point in zip(vehicle.wheels, ("over_front", "over_rear")):
        q = st.linearize(corner_suspension(vehicle, wheel), road, closure="non-gaussian")
        for mine, theirs in (("suspension_deflection", "suspension_deflection"),
                             ("suspension_velocity", "suspension_velocity"),
                             ("tire_deflection", "tire_deflection"),
                             ("relative_dynamic_load", "relative_dynamic_load")):  # fmt: skip
            assert res.rms[f"{wheel.name}.{mine}"] == pytest.approx(q.rms[theirs], rel=1e-9)
        assert res.rms[f"{point}.acceleration"] == pytest.approx(q.rms["body_acceleration"],
                                                                 rel=1e-9)  # fmt: skip
        assert res.rms[f"{point}.weighted_acceleration"] == pytest.approx(
            q.rms["weighted_body_acceleration"], rel=1e-9
        )
        assert res.mean_deflection[wheel.name] == pytest.approx(q.mean_deflection, rel=1e-8)
        assert res.regression[wheel.name] == pytest.approx(q.regression, rel=1e-12)


def test_decoupled_half_car_with_unilateral_tires_is_its_two_corners():
    # the same with tires that only push, on a road that lifts the wheels off 0.1-0.2 % of
    # the time: each tire's clip regressed on its corner's states acts on its wheel, and the
    # transmitted load, the time off the road and the tire's mean are the corner's; not to
    # round-off, because the corner's closure integrates the clip along zt exactly but
    # reports its regression from the grid (up to 7e-5 here, 0.5 % on class E at 15 m/s)
    axles = [dataclasses.replace(a, tire_contact="unilateral") for a in _half_car().axles]
    vehicle = st.Vehicle(M, M * A * B, axles,
                         points={"over_front": (A, 0.0), "over_rear": (-B, 0.0)})  # fmt: skip
    road = st.ISO8608Road("D", speed=25.0)
    res = st.linearize(vehicle, road, closure="non-gaussian")
    for wheel, point in zip(vehicle.wheels, ("over_front", "over_rear")):
        q = st.linearize(corner_suspension(vehicle, wheel), road, closure="non-gaussian")
        assert 1e-3 < q.lift_off_fraction < 3e-3
        n = wheel.name
        pairs = ((res.rms[f"{n}.suspension_deflection"], q.rms["suspension_deflection"]),
                 (res.rms[f"{n}.tire_deflection"], q.rms["tire_deflection"]),
                 (res.rms[f"{n}.relative_dynamic_load"], q.rms["relative_dynamic_load"]),
                 (res.rms[f"{point}.weighted_acceleration"], q.rms["weighted_body_acceleration"]),
                 (res.mean_deflection[n], q.mean_deflection),
                 (res.lift_off_probability[n], q.lift_off_fraction),
                 (res.tire_mean_deflection[n], q.tire_mean_deflection),
                 (res.equivalent_tire_stiffness[n], q.equivalent_tire_stiffness))  # fmt: skip
        for mine, theirs in pairs:
            assert mine == pytest.approx(theirs, rel=1e-4)
    assert res.tire_regression["front"]["tire_deflection"] < 0.0  # the clip softens the tire


def test_linear_struts_give_the_gaussian_vehicle():
    # the derived closure of a linear force is Gaussian linearization (its regression k, λ
    # and no residual), so the corner closure of a vehicle with linear struts (a linear
    # damper table, 50 L of gas: the spring's nonlinearity ~1e-3) is the Gaussian vehicle;
    # the car of docs/make_vehicle_validation.py, which checks the simulation the same way
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "docs"))
    from make_vehicle_validation import nearly_linear_full_car

    _, car, road = nearly_linear_full_car()
    ng = st.linearize(car, road, closure="non-gaussian")
    g = st.linearize(car, road, spring="gaussian")
    for key, value in g.rms.items():  # 4e-6 apart
        assert ng.rms[key] == pytest.approx(value, rel=1e-4), key
    for name in car.wheel_names:  # N: next to the damper's force λ σv
        damper = ng.equivalent_damping[name] * ng.rms[f"{name}.suspension_velocity"]
        assert ng.residual_force_std[name] < 1e-2 * damper


def test_the_corner_closure_is_closer_to_monte_carlo_than_the_gaussian():
    # the paper's truck as a half car (dynamic index 0.85, so its corners are coupled) on class
    # D: the Gaussian vehicle misses the struts' deflection and velocity by 5-8 %, which the
    # derived closure of their corners removes
    vehicle = _half_car(pitch_inertia=2.2e4)
    vehicle = st.Vehicle(M, 2.2e4, vehicle.axles, points={"driver": (2.6, 0.0)})
    road = st.ISO8608Road("D", speed=15.0)
    mc = simulate_vehicle(vehicle, road, duration=60.0, runs=32, seed=4)
    ng = st.linearize(vehicle, road, closure="non-gaussian")
    g = st.linearize(vehicle, road, spring="gaussian")
    for name in vehicle.wheel_names:
        for r in ("suspension_deflection", "suspension_velocity", "tire_deflection"):
            key = f"{name}.{r}"
            bound = 0.02 * mc.rms[key] + 3.0 * mc.rms_stderr[key]
            assert abs(ng.rms[key] - mc.rms[key]) < bound, key
        key = f"{name}.suspension_deflection"
        assert abs(g.rms[key] / mc.rms[key] - 1.0) > 0.04
        m, se = mc.mean[key], mc.mean_stderr[key]
        assert abs(ng.mean_deflection[name] - m) < max(0.05 * abs(m), 3.0 * se)
    for key in ("heave_acceleration", "pitch_acceleration", "driver.acceleration",
                "driver.weighted_acceleration"):  # fmt: skip
        assert abs(ng.rms[key] - mc.rms[key]) < 0.02 * mc.rms[key] + 3.0 * mc.rms_stderr[key]


def test_the_system_and_psd_carry_the_regression():
    # with the corner closure the equivalent vehicle feeds the road straight into the strut
    # forces: the system's D is not zero, and the suspension deflection's PSD (no residual
    # force in it) integrates to its variance
    vehicle, road = _half_car(pitch_inertia=2.2e4), st.ISO8608Road("C", speed=20.0)
    res = st.linearize(vehicle, road, closure="non-gaussian")
    sys_ = res.system
    row = sys_.output_index["front_suspension_deflection"]
    assert np.any(sys_.D[sys_.output_index["heave_acceleration"]] != 0.0)
    assert not np.any(sys_.D[row])
    f = np.geomspace(1e-3, 200.0, 40001)
    psd = res.psd("front.suspension_deflection", f)
    variance = float(np.sum(0.5 * (psd[1:] + psd[:-1]) * np.diff(f)))
    assert variance == pytest.approx(res.rms["front.suspension_deflection"] ** 2, rel=2e-3)


def test_mirror_wheels_share_their_axle_s_corner():
    strut = st.Strut.paper(piston_area=9.6e-4, gas_volume=4e-4, hydraulic_damping=6e3)
    car = st.Vehicle(1200.0, 1800.0, [st.Axle(1.2, 40.0, 2e5, strut, track_width=1.5),
                                      st.Axle(-1.4, 40.0, 2e5, strut, track_width=1.5)],
                     roll_inertia=450.0)  # fmt: skip
    corners = corner_closures(car, st.ISO8608Road("C", speed=20.0))
    assert len(corners) == 4
    assert corners[0] is corners[1] and corners[2] is corners[3] and corners[0] is not corners[2]
    # the front carries 1.4/2.6 of the body
    assert corners[0].suspension.sprung_mass == pytest.approx(0.5 * 1200.0 * 1.4 / 2.6)


def test_bad_input_names_what_the_corner_closure_cannot_take():
    road = st.ISO8608Road("C", speed=20.0)
    with pytest.raises(st.ParameterError, match="closure must be 'gaussian' or 'non-gaussian'"):
        st.linearize(_half_car(), road, closure="fitted")
    with pytest.raises(st.ParameterError, match=r"closure_order .* closure='non-gaussian'"):
        st.linearize(_half_car(), road, closure_order=6)
    with pytest.raises(st.ParameterError, match="spring must be"):
        st.linearize(_half_car(), road, spring="cubic", closure="non-gaussian")


def test_cli_analyze_vehicle_with_the_corner_closure(capsys):
    from suspension_tf.cli import main

    path = str(pathlib.Path(__file__).resolve().parents[1] / "examples" / "truck_2axle.toml")
    assert main(["analyze", "--vehicle", path, "--closure", "non-gaussian", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["closure"] == "non-gaussian"
    assert set(data["regression"]["front"]) == {"suspension_deflection", "suspension_velocity",
                                                "tire_deflection", "sprung_velocity",
                                                "road_displacement"}  # fmt: skip
    assert "residual_force_std" in data["units"]
    ref = st.linearize(read_vehicle(path), st.ISO8608Road("C", speed=20.0),
                       closure="non-gaussian")  # fmt: skip
    assert data["rms"]["driver.weighted_acceleration"] == ref.rms["driver.weighted_acceleration"]
    for argv, said in ((["simulate", "--vehicle", path, "--closure", "non-gaussian",
                         "--closure-order", "6"], "--closure-order does not apply to --vehicle"),
                       (["analyze", "--vehicle", path, "--closure-order", "6"],
                        "--closure-order applies with --closure non-gaussian")):  # fmt: skip
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert said in err and err.count("\n") == 1


def test_simulate_reports_the_corner_closure_beside_the_monte_carlo(capsys):
    from suspension_tf.cli import main
    from suspension_tf.simulation import simulate

    vehicle, road = _half_car(pitch_inertia=2.2e4), st.ISO8608Road("C", speed=20.0)
    mc = simulate(vehicle, road, duration=5.0, runs=2, closure="non-gaussian")
    ref = st.linearize(vehicle, road, closure="non-gaussian")
    assert mc.prediction == ref.rms and "corner closure" in mc.prediction_note
    assert "gaussian spring" in mc.prediction_note
    with pytest.raises(st.ParameterError, match="closure must be 'gaussian' or 'non-gaussian'"):
        simulate(vehicle, road, duration=5.0, runs=2, closure="fitted")
    path = str(pathlib.Path(__file__).resolve().parents[1] / "examples" / "truck_2axle.toml")
    argv = ["simulate", "--vehicle", path, "--closure", "non-gaussian", "--runs", "2",
            "--duration", "5", "--json"]  # fmt: skip
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert "corner closure" in out["prediction_note"]


def test_unilateral_truck_against_monte_carlo():
    # the truck on class D at 25 m/s with tires that only push (off the road 0.1-0.4 % of the
    # time): the corner closure's struts and tire loads within the quarter car's bar, closer
    # than the Gaussian vehicle's strut deflections (which miss by about 6 %)
    axles = [dataclasses.replace(a, tire_contact="unilateral") for a in _half_car().axles]
    vehicle = st.Vehicle(M, 2.2e4, axles, points={"driver": (2.6, 0.0)})
    road = st.ISO8608Road("D", speed=25.0)
    mc = simulate_vehicle(vehicle, road, duration=60.0, runs=32, seed=5)
    ng = st.linearize(vehicle, road, closure="non-gaussian")
    g = st.linearize(vehicle, road)
    for name in vehicle.wheel_names:
        for r in ("suspension_deflection", "suspension_velocity", "relative_dynamic_load"):
            key = f"{name}.{r}"
            assert abs(ng.rms[key] - mc.rms[key]) < 0.02 * mc.rms[key] + 3.0 * mc.rms_stderr[key]
        key = f"{name}.suspension_deflection"
        assert abs(ng.rms[key] / mc.rms[key] - 1.0) < abs(g.rms[key] / mc.rms[key] - 1.0)
        m, se = mc.mean[key], mc.mean_stderr[key]
        assert abs(ng.mean_deflection[name] - m) < max(0.05 * abs(m), 3.0 * se)


def test_corner_tires_move_the_corner_by_the_gaussian_change():
    # the formula of corner_tires, against unilateral_tire itself: a corner whose tire
    # deflection std is half the vehicle's, with a mean force F̄ in the vehicle
    from suspension_tf.linearization.tire import unilateral_tire
    from suspension_tf.linearization.vehicle_closure import corner_tires

    axles = [dataclasses.replace(a, tire_contact="unilateral") for a in _half_car().axles]
    vehicle = st.Vehicle(M, 2.2e4, axles)
    road = st.ISO8608Road("D", speed=25.0)
    corners = corner_closures(vehicle, road)
    sigma = [2.0 * c.tire_deflection_std for c in corners]
    var = {f"{w.name}.tire_deflection": s * s for w, s in zip(vehicle.wheels, sigma)}
    force = np.array([500.0, -300.0])
    out = corner_tires(vehicle, corners, var, force)
    for i, (w, c) in enumerate(zip(vehicle.wheels, corners)):
        load = w.static_load + w.unsprung_mass * vehicle.gravity
        here = unilateral_tire(w.tire_stiffness, load, sigma[i], force[i])
        there = unilateral_tire(w.tire_stiffness, load, c.tire_deflection_std, 0.0)
        assert out[i]["force_std"] == pytest.approx(
            c.transmitted_force_std * float(here["force_std"] / there["force_std"]), rel=1e-12
        )
        assert out[i]["mean_deflection"] == pytest.approx(
            c.tire_mean_deflection + float(here["mean_deflection"] - there["mean_deflection"]),
            rel=1e-12,
        )
        assert out[i]["lift_off"] == pytest.approx(
            c.lift_off_fraction + float(here["lift_off"] - there["lift_off"]), rel=1e-12
        )
        assert out[i]["lift_off"] > c.lift_off_fraction  # a wider tire deflection lifts more


def test_three_axles_share_the_mean_force_with_the_unilateral_tires_compliance():
    # three axles on one track are statically indeterminate: the mean strut forces F̄ and the
    # pose solve the body's equilibria (Σ P_i F̄_i = 0) and each wheel's compatibility
    # m_i + y_i(F̄_i) + P_i·pose = 0 with the tire's mean deflection y_i of a unilateral tire
    # at its deflection std (a bilateral tire's F̄_i/kt would not close it)
    from suspension_tf.linearization.tire import unilateral_tire

    strut = st.Strut.paper()
    axles = [st.Axle(x, 600.0, 7.8e5, strut, tire_contact="unilateral") for x in (2.5, -1.0, -2.3)]
    weight = 12000.0 * st.STANDARD_GRAVITY
    tandem = weight / (2.0 + (1.0 + 2.3) / 2.5)  # each tandem axle's: no moment about the CG
    loads = [weight - 2.0 * tandem, tandem, tandem]
    truck = st.Vehicle(12000.0, 4.0e4, axles, axle_loads=loads)
    road = st.ISO8608Road("D", speed=20.0)
    res = st.linearize(truck, road, closure="non-gaussian")
    force = np.array([res.mean_strut_force[n] for n in truck.wheel_names])
    assert np.max(np.abs(force)) > 10.0  # indeterminate: F̄ is not zero
    rows = np.array([(1.0, w.x) for w in truck.wheels])
    assert np.max(np.abs(rows.T @ force)) < 1e-6 * np.max(np.abs(force))
    pose = np.array([res.mean_pose["heave"], res.mean_pose["pitch"]])
    for i, w in enumerate(truck.wheels):
        load = w.static_load + w.unsprung_mass * truck.gravity
        sigma = res.rms[f"{w.name}.tire_deflection"]
        y = float(unilateral_tire(w.tire_stiffness, load, sigma, force[i])["mean_deflection"])
        gap = res.mean_deflection[w.name] + y + rows[i] @ pose
        assert abs(gap) < 1e-9 * abs(res.mean_deflection[w.name])


def test_closure_order_reaches_the_corners():
    # the corners' series order: the decoupled half car at order 6 is its corners at order 6
    vehicle, road = _half_car(), st.ISO8608Road("C", speed=20.0)
    res = st.linearize(vehicle, road, closure="non-gaussian", closure_order=6)
    default = st.linearize(vehicle, road, closure="non-gaussian")
    for wheel in vehicle.wheels:
        q = st.linearize(corner_suspension(vehicle, wheel), road, closure="non-gaussian",
                         closure_order=6)  # fmt: skip
        assert res.regression[wheel.name] == pytest.approx(q.regression, rel=1e-12)
        assert res.regression[wheel.name] != pytest.approx(default.regression[wheel.name],
                                                           rel=1e-6)  # fmt: skip
