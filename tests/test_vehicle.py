"""Whole vehicles on one track: static loads, the decoupling identity, the exact wheelbase delay."""

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf import Axle, ParameterError, Strut, Vehicle
from suspension_tf.linearization.vehicle import _matrices, _responses, linearize_vehicle

ROAD = st.ISO8608Road("C", speed=20.0)
M, A, B = 6500.0, 1.8, 2.2


def half_car(pitch_inertia=M * A * B, rear_strut=None, points=None):
    strut = Strut.paper()
    return Vehicle(M, pitch_inertia, [Axle(A, 650.0, 7.8e5, strut),
                                      Axle(-B, 600.0, 7.0e5, rear_strut or strut)],
                   points=points)  # fmt: skip


def test_static_loads_follow_the_lever_rule_or_are_given():
    v = half_car()
    g = st.STANDARD_GRAVITY
    assert v.static_loads == pytest.approx((M * g * B / (A + B), M * g * A / (A + B)), rel=1e-15)
    axles = [Axle(x, 600.0, 7e5, Strut.paper()) for x in (2.0, -1.0, -2.5)]
    with pytest.raises(ParameterError, match="indeterminate: give axle_loads"):
        Vehicle(M, 2e4, axles)
    w = M * g
    loads = (w * 0.4, w * 0.35, w * 0.25)
    with pytest.raises(ParameterError, match="no moment about the CG"):
        Vehicle(M, 2e4, axles, axle_loads=loads)
    # loads with no moment: 2 L1 - L2 - 2.5 L3 = 0 and L1 + L2 + L3 = w
    l3 = 0.2 * w
    l1 = (w - l3 + 2.5 * l3) / 3.0
    ok = Vehicle(M, 2e4, axles, axle_loads=(l1, w - l1 - l3, l3))
    assert ok.wheel_names == ("axle1", "axle2", "axle3")
    with pytest.raises(ParameterError, match="from the front"):
        Vehicle(
            M, 2e4, [Axle(-2.0, 600.0, 7e5, Strut.paper()), Axle(1.0, 600.0, 7e5, Strut.paper())]
        )


ROUGH = st.ISO8608Road("E", speed=20.0)


@pytest.mark.parametrize("tire_contact, road", [("bilateral", ROAD), ("unilateral", ROUGH)])
def test_a_half_car_with_iy_m_a_b_is_two_quarter_cars(tire_contact, road):
    """Iy = M a b: the body's front and rear move independently, each a quarter car of mass
    M b/(a+b) and M a/(a+b), charged for its load: the same fixed point, to 1e-10 — also with
    tires that only push, on a class E road where the wheels leave it 7–10 % of the time."""
    strut = Strut.paper()
    v = Vehicle(M, M * A * B, [Axle(A, 650.0, 7.8e5, strut, tire_contact=tire_contact),
                               Axle(-B, 600.0, 7.0e5, strut, tire_contact=tire_contact)],
                points={"front": A, "rear": (-B, 0.0)})  # fmt: skip
    res = st.linearize(v, road)
    for name, m2, m1, kt in (("front", M * B / (A + B), 650.0, 7.8e5),
                             ("rear", M * A / (A + B), 600.0, 7.0e5)):  # fmt: skip
        q = st.linearize(st.HydropneumaticSuspension.from_strut(
            Strut.paper(), sprung_mass=m2, unsprung_mass=m1, tire_stiffness=kt,
            tire_contact=tire_contact), road)  # fmt: skip
        if tire_contact == "unilateral":
            assert 0.05 < q.lift_off_fraction < 0.15
            assert res.equivalent_tire_stiffness[name] == pytest.approx(
                q.equivalent_tire_stiffness, rel=1e-10
            )
            assert res.tire_mean_deflection[name] == pytest.approx(q.tire_mean_deflection,
                                                                    rel=1e-9)  # fmt: skip
        assert res.equivalent_damping[name] == pytest.approx(q.equivalent_damping, rel=1e-10)
        assert res.equivalent_stiffness[name] == pytest.approx(q.equivalent_stiffness, rel=1e-10)
        assert res.mean_deflection[name] == pytest.approx(q.mean_deflection, rel=1e-10)
        for out in ("suspension_deflection", "suspension_velocity", "tire_deflection",
                    "relative_dynamic_load"):  # fmt: skip
            assert res.rms[f"{name}.{out}"] == pytest.approx(q.rms[out], rel=1e-10), out
        assert res.lift_off_probability[name] == pytest.approx(q.lift_off_probability, rel=1e-6)
        # the body point over the axle moves as the quarter car's body, Wk-weighted too
        for mine, theirs in (("acceleration", "body_acceleration"),
                             ("weighted_acceleration", "weighted_body_acceleration")):  # fmt: skip
            assert res.rms[f"{name}.{mine}"] == pytest.approx(q.rms[theirs], rel=1e-9)


def _frequency_domain(vehicle, lam, k, output_row, road):
    """∫ |Σ_i H_i(j2πf) e^{-j2πf τ_i}|² G(f) df on a fine grid: the delay in frequency, as an
    independent route to the same variance."""
    a, b, _, _ = _matrices(vehicle, lam, k)
    n = a.shape[0]
    taus = [(vehicle.axles[0].position - ax.position) / road.speed for ax in vehicle.axles]
    f = np.concatenate([np.linspace(1e-4, 20.0, 400_001)[:-1], np.geomspace(20.0, 2000.0, 20_001)])
    total = np.zeros(f.size)
    chunk = 20_000
    for lo in range(0, f.size, chunk):
        fs = f[lo : lo + chunk]
        s = 2j * np.pi * fs
        h = np.linalg.solve(
            s[:, None, None] * np.eye(n)[None] - a[None], b[None].repeat(fs.size, 0)
        )
        y = np.einsum("j,fji->fi", output_row, h)
        total[lo : lo + chunk] = np.abs((y * np.exp(-s[:, None] * np.array(taus))).sum(1)) ** 2
    integrand = total * road.temporal_psd(f)
    return float(np.trapezoid(integrand, f))


def test_the_exact_delay_equals_the_frequency_domain_integral():
    """A coupled half car (Iy ≠ M a b), at a fixed equivalent (λ, k): the Lyapunov-and-matrix-
    exponential covariance against the oscillating frequency integral of the delayed inputs."""
    v = half_car(pitch_inertia=1.5e4)
    lam, k = np.array([3.2e4, 2.7e4]), np.array([2.9e5, 2.4e5])
    var, _ = _responses(v, ROAD, lam, k)
    _, _, jac, _ = _matrices(v, lam, k)
    n_q = 4
    row = np.concatenate([jac[1], np.zeros(n_q)])  # the rear strut's deflection
    ref = _frequency_domain(v, lam, k, row, ROAD)
    assert var["rear.suspension_deflection"] == pytest.approx(ref, rel=1e-5)


def test_vehicle_errors_name_the_input():
    with pytest.raises(ParameterError, match="strut must be a Strut"):
        Axle(1.0, 600.0, 7e5, "strut")
    with pytest.raises(ParameterError, match="has no roll"):
        half_car(points={"driver": (2.5, 0.6)})
    with pytest.raises(ParameterError, match="model='filtered'"):
        linearize_vehicle(half_car(), st.ISO8608Road("C", model="white"))


def test_vehicle_files_and_the_command_line(tmp_path, capsys):
    import json
    import pathlib

    from suspension_tf.cli import main
    from suspension_tf.model.vehicle_file import read_vehicle

    root = pathlib.Path(__file__).resolve().parents[1] / "examples"
    truck = read_vehicle(root / "truck_2axle.toml")
    assert truck.wheel_names == ("front", "rear") and truck.points == {"driver": (2.6, 0.0)}
    hauler = read_vehicle(root / "hauler_3axle.toml")
    assert len(hauler.axles) == 3
    assert main(["analyze", "--vehicle", str(root / "truck_2axle.toml"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    ref = st.linearize(truck, ROAD)
    assert out["rms"]["driver.weighted_acceleration"] == ref.rms["driver.weighted_acceleration"]
    assert out["equivalent_stiffness"]["rear"] == ref.equivalent_stiffness["rear"]
    bad = tmp_path / "bad.toml"
    cases = [
        ("[body]\nmass = 6500.0\n", "body.pitch_inertia: missing"),
        ("[body]\nmass = 6500.0\npitch_inertia = 2e4\nwheels = 3\n", "body.wheels: unknown key"),
        ("[body]\nmass = -1.0\npitch_inertia = 2e4\n" + 2 * (
            "[[axle]]\nposition = 1.0\nunsprung_mass = 600.0\ntire_stiffness = 7e5\n"
            "strut = {piston_area = 0.0123, gas_volume = 0.002}\n"),
         "body: body_mass must be finite and > 0 kg, got -1.0"),
        ("[body]\nmass = 6500.0\npitch_inertia = 2e4\n[[axle]]\nposition = 1.8\n"
         "unsprung_mass = 650.0\ntire_stiffness = 7.8e5\n"
         "strut = {piston_area = 0.0123, gas_volume = -0.002}\n"
         "[[axle]]\nposition = -2.2\nunsprung_mass = 650.0\ntire_stiffness = 7.8e5\n"
         "strut = {piston_area = 0.0123, gas_volume = 0.002}\n", "axle[1].strut: gas_volume"),
        ("not toml = = 1", "not valid TOML"),
    ]  # fmt: skip
    for text, needle in cases:
        bad.write_text(text)
        assert main(["analyze", "--vehicle", str(bad)]) == 2
        err = capsys.readouterr().err
        assert needle in err and err.count("\n") == 1, (needle, err)
    assert main(["analyze", "--vehicle", str(root / "truck_2axle.toml"), "--gas-volume", "1"]) == 2
    assert "does not apply to --vehicle" in capsys.readouterr().err
    # the corners' series order without their closure is refused, not ignored, and so is
    # the fitted closure (the paper's strut's quarter car only)
    assert main(["analyze", "--vehicle", str(root / "truck_2axle.toml"), "--closure-order",
                 "6"]) == 2  # fmt: skip
    assert "--closure-order applies with --closure non-gaussian" in capsys.readouterr().err
    assert main(["analyze", "--vehicle", str(root / "truck_2axle.toml"), "--closure",
                 "fitted"]) == 2  # fmt: skip
    assert "--closure fitted does not apply to --vehicle" in capsys.readouterr().err


def test_the_exact_delay_against_pade_and_against_no_delay():
    """Padé cascades of rising order converge on the exact delay (order 12 within 1e-5 at
    20 m/s); with every delay zero the exact route equals a plain Lyapunov equation of the
    road filter and the car (python-control's lyap, independent of our block assembly)."""
    import control

    from suspension_tf.linearization.vehicle_covariance import state_covariance

    v = half_car(pitch_inertia=1.5e4, points={"driver": (2.6, 0.0)})
    exact = st.linearize(v, ROAD)
    errors = [st.linearize(v, ROAD, method="pade", pade_order=n).pade_error for n in (4, 8, 12)]
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-5
    pade = st.linearize(v, ROAD, method="pade", pade_order=12)
    for key, value in exact.rms.items():
        assert pade.rms[key] == pytest.approx(value, rel=1e-5), key
    lam, k = np.array([3.2e4, 2.7e4]), np.array([2.9e5, 2.4e5])
    a, b, _, _ = _matrices(v, lam, k)
    cov = state_covariance(a, b, [0.0, 0.0], ROAD, [[0, 1]])
    n = a.shape[0]
    big = np.zeros((n + 1, n + 1))
    big[0, 0] = -ROAD.cutoff_angular_frequency
    big[1:, 1:], big[1:, 0] = a, b.sum(axis=1)
    q = np.zeros((n + 1, n + 1))
    q[0, 0] = ROAD.velocity_intensity
    ref = control.lyap(big, q)
    assert cov[2:, 2:] == pytest.approx(ref[1:, 1:], rel=1e-10, abs=1e-12 * abs(ref).max())
    assert cov[0, 2:] == pytest.approx(ref[0, 1:], rel=1e-10, abs=1e-12 * abs(ref).max())
    with pytest.raises(ParameterError, match="pade_order must be an int in 1–40"):
        st.linearize(v, ROAD, method="pade", pade_order=0)
    with pytest.raises(ParameterError, match="method must be 'exact' or 'pade'"):
        st.linearize(v, ROAD, method="taylor")
    with pytest.raises(ParameterError, match="no wheelbase delay"):
        st.linearize(st.HydropneumaticSuspension.paper(), ROAD, method="pade")


def test_the_delay_method_on_the_command_line(capsys):
    import json
    import pathlib

    from suspension_tf.cli import main
    from suspension_tf.model.vehicle_file import read_vehicle

    path = pathlib.Path(__file__).resolve().parents[1] / "examples" / "truck_2axle.toml"
    args = ["analyze", "--vehicle", str(path), "--json", "--delay-method", "pade"]
    assert main([*args, "--pade-order", "6"]) == 0
    out = json.loads(capsys.readouterr().out)
    ref = st.linearize(read_vehicle(path), ROAD, method="pade", pade_order=6)
    assert out["method"] == "pade" and out["pade_error"] == ref.pade_error > 0.0
    assert main([*args, "--pade-order", "0"]) == 2
    assert "pade_order must be an int in 1–40" in capsys.readouterr().err
    assert main(["analyze", "--delay-method", "pade"]) == 2
    assert "apply to --vehicle" in capsys.readouterr().err


def test_half_car_and_full_car_conveniences_build_the_same_vehicles():
    strut, rear = Strut.paper(), Strut.paper(gas_volume=0.0025)
    by_hand = Vehicle(M, 1.5e4, [Axle(A, 650.0, 7.8e5, strut), Axle(-B, 600.0, 7.0e5, rear)])
    quick = Vehicle.half_car(M, 1.5e4, A, B, strut, 650.0, 7.8e5, rear_strut=rear,
                             rear_unsprung_mass=600.0, rear_tire_stiffness=7.0e5)  # fmt: skip
    assert quick == by_hand
    full = Vehicle.full_car(M, 1.5e4, 4e3, A, B, 2.0, strut, 650.0, 7.8e5, rear_track_width=1.8,
                            tire_contact="unilateral")  # fmt: skip
    assert [a.track_width for a in full.axles] == [2.0, 1.8] and full.roll_inertia == 4e3
    assert {w.tire_contact for w in full.wheels} == {"unilateral"}


def test_jupyter_shows_a_row_per_wheel_and_the_body():
    """A notebook cell shows each wheel's equivalent strut and RMS responses in a row and
    the body's RMS below, from the result's own fields, in SI units."""
    from IPython.lib.pretty import pretty

    car = Vehicle.full_car(1300.0, 2000.0, 480.0, 1.1, 1.5, 1.5, Strut.paper(), 38.0, 2.0e5,
                           points={"driver": (0.3, 0.4)})  # fmt: skip
    res = st.linearize(car, ROAD)
    lines = pretty(res).splitlines()
    assert (
        lines[0] == f"VehicleLinearizationResult (4 wheels, {res.iterations} iterations, "
        "wheelbase delay exact)"
    )
    for wheel in car.wheel_names:
        row = next(line.split() for line in lines if line.split()[:1] == [wheel])
        want = (res.equivalent_stiffness[wheel], res.equivalent_damping[wheel],
                res.mean_deflection[wheel], res.rms[f"{wheel}.suspension_deflection"],
                res.rms[f"{wheel}.suspension_velocity"], res.rms[f"{wheel}.tire_deflection"],
                res.rms[f"{wheel}.relative_dynamic_load"])  # fmt: skip
        assert row[1:] == [f"{v:.4g}" for v in want]
    body = {line.split()[0]: line.split()[1:] for line in lines[lines.index("body") + 1 :]}
    assert body["pitch_acceleration"] == [f"{res.rms['pitch_acceleration']:.4g}", "rad/s^2"]
    assert body["driver.weighted_acceleration"][1] == "m/s^2"
    assert set(body) == {k for k in res.rms if k.split(".")[0] not in car.wheel_names}
