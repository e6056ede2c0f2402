"""Monte Carlo of whole vehicles: the road tracks it realises, its dynamics, its determinism."""

import math

import numpy as np
import pytest
import scipy.signal

import suspension_tf as st
from suspension_tf import Axle, ParameterError, Strut, Vehicle
from suspension_tf.road.tracks import track_profiles
from suspension_tf.simulation import simulate
from suspension_tf.simulation.vehicle import _geometry, simulate_vehicle

pytest.importorskip("numba")


@pytest.mark.parametrize("cls", ["B", "D"])
def test_a_realisation_has_the_coherence_and_the_spectrum_of_the_model(cls):
    """Welch estimates (1024-sample segments) over 8 independent pairs of 4 km tracks 1.6 m
    apart: the normalised cross-spectrum Re S_LR / sqrt(S_LL S_RR) of the pooled spectra, and
    each track's PSD, within 4.5 standard errors (the spread over the 8 pairs) of the
    Löhe-Zehelein model and of Gd(n), in every bin of 0.05–2 cycles/m."""
    road = st.ISO8608Road(cls, speed=20.0)
    h, width = 0.1, 1.6
    spectra = []
    for seed in range(8):
        left, right = track_profiles(road, 4000.0, h, 2, width, rng=seed)
        f, pll = scipy.signal.welch(left, fs=1.0 / h, nperseg=1024)
        _, prr = scipy.signal.welch(right, fs=1.0 / h, nperseg=1024)
        _, plr = scipy.signal.csd(left, right, fs=1.0 / h, nperseg=1024)
        spectra.append((pll, prr, plr.real))
    p = np.array(spectra)
    band = (f > 0.05) & (f < 2.0)
    pooled = p[:, 2].mean(0) / np.sqrt(p[:, 0].mean(0) * p[:, 1].mean(0))
    each = p[:, 2] / np.sqrt(p[:, 0] * p[:, 1])
    se = each.std(0, ddof=1) / math.sqrt(len(p))
    model = road.track_coherence(2.0 * math.pi * f, width)
    assert np.all(np.abs(pooled - model)[band] < 4.5 * se[band])
    assert model[band].min() < 0.2 and model[band].max() > 0.8  # coherent to incoherent
    level = p[:, 0].mean(0)
    level_se = p[:, 0].std(0, ddof=1) / math.sqrt(len(p))
    assert np.all(np.abs(level - road.spatial_psd(f))[band] < 4.5 * level_se[band])


def test_identical_tracks_are_one_profile_and_the_rear_reads_the_front_delayed():
    road = st.ISO8608Road("C", speed=20.0, coherence="identical")
    left, right = track_profiles(road, 500.0, 0.02, 2, 1.5, rng=3)
    assert np.array_equal(left, right)
    strut = Strut.paper()
    for xs in ((1.8, -2.2), (1.8, -2.2137), (2.4, -0.6, -1.9)):
        loads = None
        if len(xs) == 3:  # loads with no moment about the CG: 2.4 L1 = 0.6 L2 + 1.9 L3
            l1, l2 = 2.5e4, 3.0e4
            loads = (l1, l2, (2.4 * l1 - 0.6 * l2) / 1.9)
        mass = 6500.0 if loads is None else sum(loads) / st.STANDARD_GRAVITY
        car = Vehicle(mass, 2e4, [Axle(x, 650.0, 7.8e5, strut) for x in xs], axle_loads=loads)
        for dt in (1e-3, 7e-4):
            _, base, frac, _ = _geometry(car, road, dt)
            lag = (xs[0] - np.array(xs)) / (road.speed * dt)
            # wheel i at step k reads sample k + base_i - frac_i: the front's sample lag_i earlier
            assert (base[0] - frac[0]) - (base - frac) == pytest.approx(lag, abs=1e-9)
            assert np.all((frac >= 0.0) & (frac < 1.0))


def _linear_strut(c, volume=0.05):
    """A nearly linear strut: a large gas volume, a linear damper table, no orifice."""
    table = st.DamperTable(velocity=[-2.0, 0.0, 2.0], force=[-2.0 * c, 0.0, 2.0 * c])
    return Strut(piston_area=0.0123, gas_volume=volume, hydraulic_damping=0.0, damper_table=table)


def test_a_nearly_linear_full_car_matches_its_linearization_on_correlated_tracks():
    """Gas volume 50 L (spring nonlinearity 1e-3), a linear damper: the linearization is exact
    to 1e-5, so the Monte Carlo of the full car — roads realised by FFT in space, the delay by
    reading one profile, the coherence by the symmetric/antisymmetric split — must agree with
    its quadrature and matrix exponentials within 3.5 standard errors, every output."""
    car = Vehicle(6500.0, 1.2e4, [Axle(1.8, 650.0, 7.8e5, _linear_strut(1.2e4), track_width=2.0),
                                  Axle(-2.2, 600.0, 7.0e5, _linear_strut(1.0e4), track_width=2.0)],
                  roll_inertia=3.5e3, points={"cab": (2.6, 0.7)})  # fmt: skip
    road = st.ISO8608Road("D", speed=15.0)
    mc = simulate_vehicle(car, road, duration=60.0, transient=5.0, runs=16, dt=1e-3, seed=5)
    assert mc.prediction is not None
    for key, value in mc.rms.items():
        assert abs(mc.prediction[key] - value) < 3.5 * mc.rms_stderr[key], key


def test_a_decoupled_half_car_simulates_as_two_quarter_cars():
    """Iy = M a b: the Monte Carlo of the half car's front and rear against the quarter car's
    (a different road generator: an exact first-order recursion in time), within 3 combined
    standard errors, the nonlinear gas spring and orifice included."""
    m, a, b = 6500.0, 1.8, 2.2
    strut = Strut.paper(friction_force=200.0)
    car = Vehicle(m, m * a * b, [Axle(a, 650.0, 7.8e5, strut), Axle(-b, 600.0, 7.0e5, strut)])
    road = st.ISO8608Road("C", speed=20.0)
    mc = simulate_vehicle(car, road, duration=60.0, transient=5.0, runs=64, seed=1)
    for wheel, m2, m1, kt in (("front", m * b / (a + b), 650.0, 7.8e5),
                              ("rear", m * a / (a + b), 600.0, 7.0e5)):  # fmt: skip
        q = st.HydropneumaticSuspension.from_strut(strut, sprung_mass=m2, unsprung_mass=m1,
                                                   tire_stiffness=kt)  # fmt: skip
        ref = simulate(q, road, duration=60.0, transient=5.0, runs=64, seed=2)
        for out in ("suspension_deflection", "suspension_velocity", "tire_deflection",
                    "relative_dynamic_load"):  # fmt: skip
            mine, se = mc.rms[f"{wheel}.{out}"], mc.rms_stderr[f"{wheel}.{out}"]
            theirs, se2 = ref.rms[out], ref.rms_stderr[out]
            assert abs(mine - theirs) < 3.0 * math.hypot(se, se2), (wheel, out)
        key = f"{wheel}.suspension_deflection"
        assert abs(mc.mean[key] - ref.mean["suspension_deflection"]) < 3.0 * math.hypot(
            mc.mean_stderr[key], ref.mean_stderr["suspension_deflection"]
        )


def test_the_runs_do_not_depend_on_the_chunking_or_the_executor():
    car = Vehicle(1300.0, 2000.0, [Axle(1.1, 38.0, 2e5, Strut.paper(piston_area=9.6e-4,
                  gas_volume=4e-4, hydraulic_damping=6e3), track_width=1.5),
                  Axle(-1.5, 35.0, 2e5, Strut.paper(piston_area=9.6e-4, gas_volume=4.5e-4,
                  hydraulic_damping=5.5e3), track_width=1.5)], roll_inertia=480.0)  # fmt: skip
    one = simulate_vehicle(car, duration=3.0, transient=0.5, runs=5, seed=9)
    many = simulate_vehicle(car, duration=3.0, transient=0.5, runs=5, seed=9, chunk_size=2)
    assert one.rms == many.rms and one.mean == many.mean
    import concurrent.futures

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        spread = simulate_vehicle(car, duration=3.0, transient=0.5, runs=5, seed=9,
                                  executor=pool, chunk_size=1)  # fmt: skip
    assert spread.rms == one.rms and spread.mean == one.mean
    other = simulate_vehicle(car, duration=3.0, transient=0.5, runs=5, seed=10)
    assert other.rms != one.rms


def test_vehicle_simulation_errors_name_the_input():
    car = Vehicle(6500.0, 2e4, [Axle(1.8, 650.0, 7.8e5, Strut.paper()),
                                Axle(-2.2, 650.0, 7.8e5, Strut.paper())])  # fmt: skip
    with pytest.raises(ParameterError, match=r"dt = 0\.01 s is too large"):
        simulate_vehicle(car, dt=0.01, duration=2.0, runs=2)
    with pytest.raises(ParameterError, match="model='filtered'"):
        simulate_vehicle(car, st.ISO8608Road("C", model="white"), duration=2.0, runs=2)
    with pytest.raises(ParameterError, match=r"stroke = 0\.1 does not apply to a Vehicle"):
        simulate(car, stroke=0.1)
    with pytest.raises(ParameterError, match="runs must be"):
        simulate_vehicle(car, runs=1)


def test_simulate_vehicle_on_the_command_line(capsys):
    import json
    import pathlib

    from suspension_tf.cli import main

    path = pathlib.Path(__file__).resolve().parents[1] / "examples" / "truck_2axle.toml"
    args = ["simulate", "--vehicle", str(path), "--duration", "3", "--transient", "0.5",
            "--runs", "3", "--seed", "4"]  # fmt: skip
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    from suspension_tf.model.vehicle_file import read_vehicle

    ref = simulate_vehicle(read_vehicle(path), duration=3.0, transient=0.5, runs=3, seed=4)
    assert out["rms"] == ref.rms and out["prediction"] == ref.prediction
    assert "rear.lift_off_fraction" in out["events"] and "m/s^2" in out["units"]["rms"]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "driver.acceleration" in text and "Monte Carlo" in text
    assert main([*args, "--stroke", "0.1"]) == 2
    err = capsys.readouterr().err
    assert "--stroke does not apply to --vehicle" in err and err.count("\n") == 1


def test_a_truck_with_tires_that_only_push_leaves_the_road():
    """Class E at 20 m/s: the Monte Carlo's time off the road per wheel within 15 % of the
    linearization's, and the transmitted load lower than the paper's tire's on the same roads."""
    road = st.ISO8608Road("E", speed=20.0)
    out = {}
    for contact in ("bilateral", "unilateral"):
        axles = [Axle(1.8, 650.0, 7.8e5, Strut.paper(), tire_contact=contact),
                 Axle(-2.2, 600.0, 7.0e5, Strut.paper(), tire_contact=contact)]  # fmt: skip
        car = Vehicle(6500.0, 1.5e4, axles)
        out[contact] = simulate_vehicle(car, road, duration=60.0, runs=32, seed=6)
    uni, bi = out["unilateral"], out["bilateral"]
    for wheel in ("front", "rear"):
        off = uni.events[f"{wheel}.lift_off_fraction"]
        pred = uni.linearization.lift_off_probability[wheel]
        assert 0.03 < off < 0.2 and abs(pred / off - 1.0) < 0.15, wheel
        key = f"{wheel}.relative_dynamic_load"
        assert uni.rms[key] < 0.97 * bi.rms[key]


def test_jupyter_shows_each_vehicle_rms_with_its_error_and_unit():
    """A notebook cell shows every output's RMS ± standard error, its SI unit (pitch in
    rad/s²) and the prediction's error, from the result's own fields."""
    from IPython.lib.pretty import pretty

    car = Vehicle.half_car(1300.0, 2000.0, 1.1, 1.5, Strut.paper(), 38.0, 2.0e5)
    mc = simulate(car, st.ISO8608Road("C"), runs=2, duration=2.0, transient=0.5, dt=3e-4)
    lines = pretty(mc).splitlines()
    assert lines[0].startswith("VehicleMonteCarloResult (2 runs × 2 s, dt 0.0003 s,")
    units = {"heave_acceleration": "m/s^2", "pitch_acceleration": "rad/s^2",
             "front.suspension_velocity": "m/s", "rear.tire_deflection": "m"}  # fmt: skip
    for name, value in mc.rms.items():
        line = next(row for row in lines if row.split()[:1] == [name])
        text = f"{value:.4g} ± {mc.rms_stderr[name]:.2g}"
        assert text in line and f"(prediction {100 * mc.relative_error[name]:+.2f} %)" in line
        if name in units:
            assert f"{text} {units[name]} " in line
    assert lines[-1] == f"prediction: {mc.prediction_note}"
