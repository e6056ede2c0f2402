"""Vehicles on two tracks: full cars, the left/right coherence, roll and the mean pose."""

import numpy as np
import pytest

import suspension_tf as st
from suspension_tf import Axle, ParameterError, Strut, Vehicle
from suspension_tf.linearization.vehicle import _delays, _matrices, _responses
from suspension_tf.linearization.vehicle_covariance import frequency_grid

M, IY, IX, A, B = 1400.0, 2100.0, 520.0, 1.15, 1.45
MU, KT, TRACK = 40.0, 2.2e5, 1.55
STRUT = Strut.paper(piston_area=2.5e-3, gas_volume=4e-4, hydraulic_damping=2.0e4,
                    friction_force=60.0)  # fmt: skip


def full_car(points=None, strut=STRUT, rear_track=TRACK):
    return Vehicle(M, IY, [Axle(A, MU, KT, strut, track_width=TRACK),
                           Axle(-B, MU * 1.1, KT, strut, track_width=rear_track)],
                   roll_inertia=IX, points=points)  # fmt: skip


def road(coherence, cls="C", speed=20.0):
    return st.ISO8608Road(cls, speed=speed, coherence=coherence)


def test_a_symmetric_full_car_on_identical_tracks_is_the_lumped_half_car():
    """No roll is excited, and each axle's two corners act as one wheel with the masses, tire
    stiffnesses, orifice coefficients and friction doubled, its strut charged for the doubled
    load (the gas law's force scales with the load at equal deflection): equal to 1e-10."""
    pts = {"driver": (0.4, 0.0)}
    full = st.linearize(full_car(points=pts), road("identical"))
    lumped_strut = Strut.paper(piston_area=STRUT.piston_area, gas_volume=STRUT.gas_volume,
                               hydraulic_damping=2.0 * STRUT.hydraulic_damping,
                               friction_force=2.0 * STRUT.friction_force)  # fmt: skip
    half = Vehicle(M, IY, [Axle(A, 2.0 * MU, 2.0 * KT, lumped_strut),
                           Axle(-B, 2.2 * MU, 2.0 * KT, lumped_strut)], points=pts)  # fmt: skip
    ref = st.linearize(half, road("identical"))
    # roll's variance is a rounding residue of the Lyapunov solution (its backward error,
    # condition number times 1e-16 of heave's variance)
    assert full.rms["roll_acceleration"] ** 2 < 1e-12 * full.rms["heave_acceleration"] ** 2
    for axle in ("front", "rear"):
        for side in ("left", "right"):
            wheel = f"{axle}_{side}"
            assert 2.0 * full.equivalent_damping[wheel] == pytest.approx(
                ref.equivalent_damping[axle], rel=1e-10
            )
            assert 2.0 * full.equivalent_stiffness[wheel] == pytest.approx(
                ref.equivalent_stiffness[axle], rel=1e-10
            )
            assert full.mean_deflection[wheel] == pytest.approx(
                ref.mean_deflection[axle], rel=1e-10
            )
            for out in ("suspension_deflection", "suspension_velocity", "tire_deflection",
                        "relative_dynamic_load"):  # fmt: skip
                assert full.rms[f"{wheel}.{out}"] == pytest.approx(
                    ref.rms[f"{axle}.{out}"], rel=1e-10
                ), out
    for key in ("heave_acceleration", "pitch_acceleration", "driver.weighted_acceleration"):
        assert full.rms[key] == pytest.approx(ref.rms[key], rel=1e-10), key


def _brute_force(vehicle, rd, lam, k, row):
    """Var = ∫ Σ_ij Y_i Y_j* e^{-jω(τi-τj)} S_t(i)t(j)(ω) dω on a fine trapezoid grid, with the
    coherence written out independently here (Löhe-Zehelein for class C)."""
    a, b, _, _ = _matrices(vehicle, lam, k)
    n, n_w = a.shape[0], b.shape[1]
    taus = np.array([(vehicle.axles[0].position - w.x) / rd.speed for w in vehicle.wheels])
    sides = [w.side for w in vehicle.wheels]
    width = np.mean([a.track_width for a in vehicle.axles])
    omega = np.concatenate(
        [np.linspace(0.0, 400.0, 400_001)[:-1], np.geomspace(400.0, 4e5, 40_001)]
    )
    total = np.zeros(omega.size)
    for lo in range(0, omega.size, 20_000):
        s = 1j * omega[lo : lo + 20_000]
        h = np.linalg.solve(s[:, None, None] * np.eye(n) - a, np.broadcast_to(b, (s.size, n, n_w)))
        y = (row[n_w:] @ h + row[:n_w]) * np.exp(-s[:, None] * taus)
        big_omega = omega[lo : lo + 20_000] / rd.speed
        acc = np.zeros(s.size)
        for i in range(n_w):
            for j in range(n_w):
                if sides[i] == sides[j]:
                    coh = 1.0
                elif rd.coherence == "uncorrelated":
                    coh = 0.0
                else:  # (1 + (Ω B / 3.0)^2)^-1.3, class C, B the mean track width
                    coh = (1.0 + (big_omega * width / 3.0) ** 2) ** -1.3
                acc += (y[:, i] * y[:, j].conj()).real * coh
        total[lo : lo + 20_000] = acc
    g = rd.temporal_psd_angular(omega)
    return float(np.trapezoid(total * g, omega))


@pytest.mark.parametrize("coherence", ["uncorrelated", "loehe-zehelein"])
def test_the_covariance_equals_the_frequency_integral_with_delay_and_coherence(coherence):
    """At a fixed equivalent vehicle, with different track widths front and rear: the state
    space (uncorrelated) and its quadrature correction (partial coherence) against the brute
    frequency integral of every wheel pair."""
    v = full_car(rear_track=1.35)
    rd = road(coherence)
    lam = np.array([1.2e3, 1.2e3, 1.5e3, 1.5e3])
    k = np.array([2.3e4, 2.3e4, 2.0e4, 2.0e4])
    var, _ = _responses(v, rd, lam, k, points=True)
    _, _, jac, _ = _matrices(v, lam, k)
    n_w, n_q = jac.shape
    deflection = np.r_[np.zeros(n_w), jac[3], np.zeros(n_q)]
    velocity = np.r_[np.zeros(n_w + n_q), jac[0]]
    for name, row in (("rear_right.suspension_deflection", deflection),
                      ("front_left.suspension_velocity", velocity)):  # fmt: skip
        assert var[name] == pytest.approx(_brute_force(v, rd, lam, k, row), rel=2e-6), name


def test_the_coherence_quadrature_has_converged():
    """The default panels against four times the nodes per panel and per decade: 1e-9."""
    v = full_car(points={"driver": (1.0, 0.5)})
    rd = road("loehe-zehelein", "E", speed=8.0)
    lam = np.array([1.2e3, 1.2e3, 1.5e3, 1.5e3])
    k = np.array([2.3e4, 2.3e4, 2.0e4, 2.0e4])
    a = _matrices(v, lam, k)[0]
    fine = frequency_grid(a, _delays(v, rd), rd, order=16, per_decade=64)
    coarse, _ = _responses(v, rd, lam, k, points=True)
    ref, _ = _responses(v, rd, lam, k, points=True, grid=fine)
    for key in ref:
        assert coarse[key] == pytest.approx(ref[key], rel=1e-9), key


def test_roll_grows_as_the_tracks_decorrelate():
    v = full_car(points={"driver": (1.0, 0.5)})
    roll = [st.linearize(v, road(c)).rms["roll_acceleration"]
            for c in ("identical", (3.0, 0.4, 1.0), "loehe-zehelein", "uncorrelated")]  # fmt: skip
    assert roll[0] ** 2 < 1e-12 * roll[3] ** 2 and roll[1] < roll[2] < roll[3]


def test_three_axles_share_a_mean_force_imbalance_by_their_compliance():
    """Asymmetric orifices on the middle axle jack it: the mean strut forces no longer vanish
    but the body stays in equilibrium (Σ F̄ = 0, Σ x F̄ = 0) and every wheel compatible."""
    from suspension_tf.linearization.vehicle import _equivalents

    g = st.STANDARD_GRAVITY
    w = 6500.0 * g
    xs = (2.0, -1.0, -2.5)
    l3 = 0.2 * w
    l1 = (w - l3 + 2.5 * l3) / 3.0
    loads = (l1, w - l1 - l3, l3)
    asym = Strut.paper(compression_damping=0.6e5, rebound_damping=2.4e5)
    axles = [Axle(xs[0], 600.0, 7e5, Strut.paper()), Axle(xs[1], 600.0, 7e5, asym),
             Axle(xs[2], 600.0, 7e5, Strut.paper())]  # fmt: skip
    truck = Vehicle(6500.0, 2e4, axles, axle_loads=loads)
    res = st.linearize(truck, st.ISO8608Road("D", speed=15.0))
    lam = np.array(list(res.equivalent_damping.values()))
    k = np.array(list(res.equivalent_stiffness.values()))
    _, strut = _responses(truck, res.road, lam, k)
    eq, pose, _ = _equivalents(truck, strut, "taylor", 20)
    m = np.array([e[2] for e in eq])
    # F̄ from the compatibility, then the equilibria
    force = -(m + pose[0] + np.array(xs) * pose[1]) * 7e5
    assert np.max(np.abs(force)) > 100.0  # a real imbalance, N
    assert abs(force.sum()) < 1e-8 * w and abs(force @ np.array(xs)) < 1e-8 * w
    assert m == pytest.approx(list(res.mean_deflection.values()), rel=1e-12)


def test_two_track_errors_name_the_input():
    s = Strut.paper()
    with pytest.raises(ParameterError, match="track_width must be finite and > 0 m"):
        Axle(1.0, 600.0, 7e5, s, track_width=-2.0)
    with pytest.raises(ParameterError, match="every axle a track width"):
        Vehicle(M, IY, [Axle(A, MU, KT, s, track_width=1.5), Axle(-B, MU, KT, s)], roll_inertia=IX)
    with pytest.raises(ParameterError, match="roll_inertia: needed"):
        Vehicle(M, IY, [Axle(A, MU, KT, s, track_width=1.5), Axle(-B, MU, KT, s, track_width=1.5)])
    with pytest.raises(ParameterError, match="one track has no roll"):
        Vehicle(M, IY, [Axle(A, MU, KT, s), Axle(-B, MU, KT, s)], roll_inertia=IX)
    with pytest.raises(ParameterError, match="coherence must be one of"):
        st.ISO8608Road("C", coherence="partly")
    with pytest.raises(ParameterError, match="3 or 4 positive numbers"):
        st.ISO8608Road("C", coherence=(3.0, -1.0, 1.0))
    car = full_car()
    assert car.wheel_names == ("front_left", "front_right", "rear_left", "rear_right")
    assert [w.static_load for w in car.wheels][:2] == [0.5 * car.static_loads[0]] * 2


def test_the_four_corner_car_file_and_the_command_line(tmp_path, capsys):
    import json
    import pathlib

    from suspension_tf.cli import main
    from suspension_tf.model.vehicle_file import read_vehicle

    path = pathlib.Path(__file__).resolve().parents[1] / "examples" / "car_4corner.toml"
    car = read_vehicle(path)
    assert car.two_tracks and car.points["driver"] == (0.3, 0.37)
    assert main(["analyze", "--vehicle", str(path), "--json", "--coherence", "uncorrelated"]) == 0
    out = json.loads(capsys.readouterr().out)
    ref = st.linearize(car, st.ISO8608Road("C", speed=20.0, coherence="uncorrelated"))
    assert out["rms"]["roll_acceleration"] == ref.rms["roll_acceleration"] > 0.0
    assert out["road"]["coherence"] == "uncorrelated"
    assert (
        out["rms"]["rear_passenger.weighted_acceleration"]
        == (ref.rms["rear_passenger.weighted_acceleration"])
    )
    text = path.read_text().replace("roll_inertia = 480.0", "")
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    assert main(["analyze", "--vehicle", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "roll_inertia: needed with two tracks" in err and err.count("\n") == 1
    assert main(["analyze", "--vehicle", str(path), "--coherence", "1,2"]) == 2
    assert "3 or 4 positive numbers" in capsys.readouterr().err


def test_every_output_psd_integrates_to_its_variance():
    """∫ psd df (its own route: a solve per frequency, every wheel pair with its delay and
    coherence) against the RMS (Lyapunov, matrix exponentials and the panel quadrature):
    1e-6 on a full car with a partial coherence, Wk-weighted points included."""
    res = st.linearize(full_car(points={"driver": (0.4, 0.37)}), road("loehe-zehelein", "D"))
    f = np.concatenate([np.linspace(0.0, 30.0, 30_001)[:-1], np.geomspace(30.0, 3e4, 6_001)])
    for key, rms in res.rms.items():
        psd = res.psd(key, f)
        # beyond 30 kHz the slowest output (the tire deflection) falls as the road, f^-2
        total = np.trapezoid(psd, f) + psd[-1] * f[-1]
        assert total == pytest.approx(rms**2, rel=1e-6), key
    with pytest.raises(ParameterError, match="output must be one of"):
        res.psd("body_acceleration", [1.0])


def test_the_system_is_the_equivalent_vehicle_with_named_signals():
    """python-control's frequency response of ``system``, delayed per wheel, gives the PSD."""
    import control

    truck = Vehicle(6500.0, 1.5e4, [Axle(1.8, 650.0, 7.8e5, Strut.paper()),
                                    Axle(-2.2, 600.0, 7.0e5, Strut.paper())],
                    points={"driver": (2.6, 0.0)})  # fmt: skip
    res = st.linearize(truck)
    sys = res.system
    assert sys.input_labels == ["road_front", "road_rear"]
    assert "driver_acceleration" in sys.output_labels and sys.nstates == 8
    f = np.array([0.3, 1.1, 2.5, 9.0])
    w = 2.0 * np.pi * f
    h = control.frequency_response(sys, w).complex  # (outputs, inputs, frequencies)
    out = sys.output_labels.index("rear_suspension_deflection")
    tau = 4.0 / res.road.speed
    y = h[out, 0] + h[out, 1] * np.exp(-1j * w * tau)
    expected = 2.0 * np.pi * res.road.temporal_psd_angular(w) * np.abs(y) ** 2
    assert res.psd("rear.suspension_deflection", f) == pytest.approx(expected, rel=1e-10)


def test_the_readme_vehicle_example_runs(tmp_path):
    import pathlib
    import re
    import subprocess
    import sys

    root = pathlib.Path(__file__).resolve().parents[1]
    readme = (root / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Whole vehicles") :]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    script = tmp_path / "vehicle_block.py"
    script.write_text(block, encoding="utf-8")
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "m/s^2 Wk-weighted" in run.stdout and "Monte Carlo: front left strut" in run.stdout
    commands = re.search(r"```bash\n(suspension-tf analyze --vehicle.*?)```", section, re.S)
    for line in commands.group(1).strip().splitlines():
        args = line.split()[1:]
        out = subprocess.run([sys.executable, "-m", "suspension_tf.cli", *args],
                             capture_output=True, text=True, cwd=root)  # fmt: skip
        assert out.returncode == 0, (line, out.stderr[-2000:])
