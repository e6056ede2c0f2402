import concurrent.futures
import math
import multiprocessing
import tracemalloc

import numpy as np
import pytest
from scipy.signal import welch

from suspension_tf import (
    GasVolumeExhaustedError,
    HydropneumaticSuspension,
    ISO8608Road,
    ParameterError,
    QuarterCar,
    linearize,
)
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linear.spectra import rms_lyapunov
from suspension_tf.road.realisation import road_step_parameters
from suspension_tf.simulation import (
    SimulationError,
    check_time_step,
    max_time_step,
    simulate,
    time_history,
)

PAPER = HydropneumaticSuspension.paper()
CAR = QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
                 stiffness=2.7e5, damping=3.0e4)  # fmt: skip


@pytest.mark.parametrize("model", ["filtered", "white"])
def test_linear_car_monte_carlo_equals_lyapunov(model):
    """Road, integrator and statistics together: within 3 standard errors, every output."""
    mc = simulate(CAR, ISO8608Road("C", model=model), duration=100.0, runs=64, seed=7)
    assert mc.prediction_note.startswith("linear system")
    for name in RESPONSES:
        assert abs(mc.rms[name] - mc.prediction[name]) < 3 * mc.rms_stderr[name], name
        assert mc.rms_stderr[name] < 0.01 * mc.rms[name]
    # a linear car rides at zero mean deflection
    assert abs(mc.mean_deflection) < 3 * mc.mean_stderr["suspension_deflection"]


@pytest.mark.parametrize(
    "susp, model",
    [
        (PAPER, "filtered"),
        (PAPER, "white"),
        (HydropneumaticSuspension.paper(friction_force=500.0), "filtered"),
    ],
)
def test_rms_converged_to_half_a_percent_at_default_dt(susp, model):
    check = check_time_step(susp, ISO8608Road("C", model=model), dt=1e-3, duration=40.0, runs=4)
    for name in RESPONSES:
        assert abs(check.relative_difference[name]) < 0.005, (name, check.relative_difference)


def test_the_time_step_check_pairs_its_fine_run_with_simulate_and_cancels_the_road_noise():
    """The fine run is simulate's at dt/factor (same seed, same road paths), and the coarse
    one sees that road: the paired difference of the mean deflection has a standard error far
    below the mean's own, and the time off the road of a flying wheel converges with dt."""
    s, road = HydropneumaticSuspension.paper(tire_contact="unilateral"), ISO8608Road("E")
    kw = dict(duration=20.0, runs=4, seed=5)
    chk = check_time_step(s, road, dt=8e-4, factor=4, **kw)
    mc = simulate(s, road, dt=2e-4, **kw)
    assert chk.factor == 4
    assert chk.mean_deflection_fine == pytest.approx(mc.mean_deflection, rel=1e-12)
    assert chk.lift_off_fraction_fine == pytest.approx(mc.events["lift_off_fraction"], rel=1e-12)
    assert chk.rms_half == pytest.approx(mc.rms, rel=1e-12)
    assert chk.mean_difference == chk.mean_deflection - chk.mean_deflection_fine
    assert 0 < chk.mean_difference_stderr < 0.02 * mc.mean_stderr["suspension_deflection"]
    assert 0.05 < chk.lift_off_fraction_fine < 0.15  # off the road, about 9 % of the time
    assert abs(chk.lift_off_fraction / chk.lift_off_fraction_fine - 1) < 0.01
    assert abs(chk.mean_difference) < 0.01 * abs(chk.mean_deflection_fine)


def test_the_derived_closure_beside_a_taylor_monte_carlo_closes_the_taylor_car():
    kw = dict(duration=2.0, transient=0.5, runs=2, closure="non-gaussian")
    taylor = simulate(PAPER, spring="taylor", **kw)
    assert "taylor spring, non-gaussian" in taylor.prediction_note
    lin = linearize(PAPER, spring="taylor", closure="non-gaussian")
    assert taylor.prediction == {name: lin.rms[name] for name in RESPONSES}
    assert "gaussian spring" in simulate(PAPER, **kw).prediction_note  # the exact gas law
    named = simulate(PAPER, spring="taylor", prediction="gaussian", **kw)
    assert "gaussian spring" in named.prediction_note


@pytest.mark.parametrize("factor", [1, 17, 2.5, True, "4"])
def test_the_time_step_check_refuses_a_factor_outside_its_range(factor):
    with pytest.raises(ParameterError, match=r"factor must be an int in 2.16.*got"):
        check_time_step(PAPER, dt=1e-3, duration=1.0, runs=2, factor=factor)


def test_same_seed_same_numbers_however_chunked():
    kw = dict(duration=3.0, transient=0.5, runs=5, seed=123)
    ref = simulate(PAPER, **kw)
    for chunk in (1, 2):
        other = simulate(PAPER, chunk_size=chunk, **kw)
        assert np.array_equal(other.per_run_mean_square, ref.per_run_mean_square)
        assert other.rms == ref.rms and other.rms_stderr == ref.rms_stderr
    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        threaded = simulate(PAPER, executor=ex, chunk_size=2, **kw)
    assert np.array_equal(threaded.per_run_mean_square, ref.per_run_mean_square)
    # a run does not depend on how many runs there are
    fewer = simulate(PAPER, **{**kw, "runs": 3})
    assert np.array_equal(fewer.per_run_mean_square, ref.per_run_mean_square[:3])
    assert not np.array_equal(simulate(PAPER, **{**kw, "seed": 124}).per_run_mean_square,
                              ref.per_run_mean_square)  # fmt: skip


def test_process_pool_gives_identical_numbers():
    kw = dict(duration=2.0, transient=0.5, runs=4, seed=9)
    ref = simulate(PAPER, **kw)
    spawn = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=spawn) as ex:
        other = simulate(PAPER, executor=ex, chunk_size=1, **kw)
    assert np.array_equal(other.per_run_mean_square, ref.per_run_mean_square)


def test_forked_pool_failure_says_how_to_fix_it():
    import numba

    simulate(PAPER, duration=1.0, transient=0.0, runs=2)  # numba's threads are now running
    fork = multiprocessing.get_context("fork")
    layer = numba.threading_layer()
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=fork) as ex:
        if layer == "omp":  # GNU OpenMP kills a child forked after its threads started
            with pytest.raises(SimulationError, match=r"get_context\('spawn'\)"):
                simulate(PAPER, duration=1.0, transient=0.0, runs=2, executor=ex)
        else:  # tbb and workqueue survive the fork: then the numbers must be the same
            res = simulate(PAPER, duration=1.0, transient=0.0, runs=2, executor=ex)
            ref = simulate(PAPER, duration=1.0, transient=0.0, runs=2)
            assert np.array_equal(res.per_run_mean_square, ref.per_run_mean_square)


def test_time_history_is_run_i_of_the_ensemble():
    kw = dict(duration=4.0, transient=1.0, seed=5)
    mc = simulate(PAPER, runs=3, **kw)
    h = time_history(PAPER, run=2, **kw)
    assert h.time[0] == pytest.approx(1.0) and h.time.size == 4000
    for j, name in enumerate(RESPONSES):
        assert np.mean(getattr(h, name) ** 2) == pytest.approx(mc.per_run_mean_square[2, j],
                                                                 rel=1e-12)  # fmt: skip
    assert np.allclose(h.suspension_deflection, h.unsprung_displacement - h.sprung_displacement)
    assert np.allclose(h.tire_deflection, h.road_displacement - h.unsprung_displacement)


def test_kernel_road_has_the_model_psd():
    """The compiled loop's own road (its RNG and recursion), checked by Welch."""
    road = ISO8608Road("C")
    dt = 2.5e-3
    h = time_history(PAPER, road, duration=2000.0, dt=dt, seed=3, transient=0.0)
    f, p = welch(h.road_displacement, fs=1 / dt, nperseg=4096)
    phi, s = road_step_parameters(road, dt)
    model = 2 * dt * s**2 / np.abs(1 - phi * np.exp(-2j * math.pi * f * dt)) ** 2
    band = (f > 0.2) & (f < 50.0)
    assert (p[band] / model[band]).mean() == pytest.approx(1.0, abs=0.015)
    g = np.diff(h.road_displacement) - (phi - 1) * h.road_displacement[:-1]
    z = g / s  # the normals
    assert z.mean() == pytest.approx(0.0, abs=5 * z.size**-0.5)
    assert z.std() == pytest.approx(1.0, abs=5 * z.size**-0.5)
    assert np.mean(z**4) == pytest.approx(3.0, abs=0.05)


def test_exact_gas_law_is_stiffer_than_taylor_by_what_the_gaussian_spring_predicts():
    """Same road paths (seed): the full gas law (k3 > 0) raises the body acceleration over the
    Taylor spring; the Gaussian-spring linearization predicts +0.28 % here, and the Monte
    Carlo gives +0.26 to +0.36 % over seeds 0-4."""
    kw = dict(duration=20.0, transient=2.0, runs=4, seed=1)
    exact = simulate(PAPER, spring="exact", **kw)
    taylor = simulate(PAPER, spring="taylor", prediction="gaussian", **kw)
    assert exact.spring == "exact" and taylor.spring == "taylor"
    measured = exact.rms["body_acceleration"] / taylor.rms["body_acceleration"] - 1
    g, t = linearize(PAPER, spring="gaussian"), linearize(PAPER, spring="taylor")
    predicted = g.rms["body_acceleration"] / t.rms["body_acceleration"] - 1
    assert 0.0 < measured < 0.006
    assert measured == pytest.approx(predicted, abs=0.0015)
    assert "gaussian" in taylor.prediction_note
    assert set(exact.relative_error) == set(RESPONSES)
    d = exact.as_dict()
    assert set(d["rms"]) == set(RESPONSES) and "rms_stderr" in d and "mean_deflection" in d


def test_memory_does_not_grow_with_duration():
    def peak(duration):
        tracemalloc.start()
        simulate(PAPER, duration=duration, transient=0.0, runs=2, seed=0)
        _, top = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        return top

    peak(1.0)  # warm caches
    small, large = peak(5.0), peak(200.0)
    assert large < small + 200_000  # bytes: nothing scales with the 200 000 steps


def test_gas_volume_exhausted_is_a_clear_error():
    """The gas law stiffens without bound, so only a violent road and a light orifice get a
    step past V0/A; the run then stops with an error, never a NaN."""
    light = HydropneumaticSuspension.paper(hydraulic_damping=1e3)
    road = ISO8608Road(roughness=0.1, speed=30.0)
    with pytest.raises(GasVolumeExhaustedError, match=r"run 0 reached the gas-volume limit"):
        simulate(light, road, dt=max_time_step(light, road), duration=20.0, transient=0.0, runs=2)


def test_dt_limit_names_the_tire_mode():
    tire = 0.2 / math.sqrt((7.8e5 + PAPER.linear_stiffness) / 650.0)
    assert max_time_step(PAPER, ISO8608Road("A", speed=5.0)) == pytest.approx(tire)
    with pytest.raises(
        ParameterError, match=r"dt = 0.01 s is too large: the tire mode .* 0.004966"
    ):
        simulate(PAPER, dt=0.01)
    with pytest.raises(ParameterError, match=r"orifice damping's tangent 2 R v"):
        simulate(PAPER, ISO8608Road("H"), dt=1e-3)
    assert max_time_step(CAR) == pytest.approx(
        min(0.2 / math.sqrt((7.8e5 + 2.7e5) / 650.0), 1 / (3e4 * (1 / 650 + 1 / 3250)))
    )


def test_progress_bar_only_when_asked(capsys):
    simulate(PAPER, duration=1.0, transient=0.0, runs=2)
    assert capsys.readouterr().err == ""  # not a terminal: off
    simulate(PAPER, duration=1.0, transient=0.0, runs=2, progress=True)
    err = capsys.readouterr().err
    # tqdm: percentage, count, elapsed<remaining (the ETA) and the rate
    assert "100%" in err and "2.00k/2.00k" in err and "step/s" in err and "<" in err


def test_linear_car_stop_contacts_exceedance_and_lift_off_match_the_gaussian_formulas():
    """Rice's rate, the exceedance and the lift-off fraction, counted in time, within 3 SE."""
    car = QuarterCar(sprung_mass=3250.0, unsprung_mass=650.0, tire_stiffness=7.8e5,
                     stiffness=2.7e5, damping=1.5e4)  # fmt: skip
    road = ISO8608Road("E", speed=20.0)
    sz = rms_lyapunov(car, road)["suspension_deflection"]
    mc = simulate(car, road, duration=100.0, runs=32, seed=3, stroke=1.5 * sz)
    for name in ("bump_stop_rate", "stroke_exceedance_probability", "lift_off_probability"):
        got, se, pred = mc.events[name], mc.events_stderr[name], mc.prediction_events[name]
        assert abs(got - pred) < 3 * se, (name, got, pred, se)
        assert se < 0.05 * got  # the counts are informative
    assert set(mc.as_dict()) >= {"bump_stop_rate", "bump_stop_rate_stderr", "stroke"}


def test_absurd_step_counts_are_refused_before_running():
    with pytest.raises(
        ParameterError, match=r"trajectory-steps, above max_steps = 2e\+11 \(about 148 h"
    ):
        simulate(PAPER, transient=1e9)
    with pytest.raises(ParameterError, match="time history of"):
        time_history(PAPER, duration=1e5)
    with pytest.raises(ParameterError, match="max_steps"):
        simulate(PAPER, max_steps=-1)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(duration=0.0), "duration"),
        (dict(duration=-5.0), "duration"),
        (dict(runs=0), "runs"),
        (dict(runs=1), "runs must be an int >= 2"),
        (dict(runs=2.5), "runs"),
        (dict(seed="abc"), "seed"),
        (dict(seed=1.5), "seed"),
        (dict(seed=True), "seed"),
        (dict(seed=-1), "seed"),
        (dict(transient=-1.0), "transient"),
        (dict(dt=0.0), "dt"),
        (dict(spring="cubic"), "spring"),
        (dict(prediction="exact"), "prediction"),
        (dict(chunk_size=0), "chunk_size"),
    ],
)
def test_bad_input(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        simulate(PAPER, **{"duration": 1.0, "transient": 0.0, **kwargs})
    with pytest.raises(ParameterError, match="system must be"):
        simulate("paper")


def test_missing_numba_is_a_clear_error(monkeypatch):
    from suspension_tf import MissingDependencyError
    from suspension_tf.simulation import _kernels

    monkeypatch.setattr(_kernels, "HAVE_NUMBA", False)
    with pytest.raises(MissingDependencyError, match=r"pip install 'suspension-tf\[simulation\]'"):
        simulate(PAPER, duration=1.0)


def test_jupyter_shows_each_rms_with_its_error_and_the_prediction():
    """A notebook cell shows the Monte Carlo's RMS ± standard error, the prediction's
    relative error and the mean deflection, from the result's own fields, in SI units."""
    from IPython.lib.pretty import pretty

    mc = simulate(PAPER, ISO8608Road("C"), duration=3.0, runs=2, transient=1.0, seed=3)
    text = pretty(mc)
    assert text.startswith("MonteCarloResult (2 runs × 3 s, dt 0.001 s, exact spring;")
    for name in RESPONSES:
        line = next(row for row in text.splitlines() if row.split()[:1] == [name])
        assert f"{mc.rms[name]:.4g} ± {mc.rms_stderr[name]:.2g}" in line
        assert f"(prediction {100 * mc.relative_error[name]:+.2f} %)" in line
    line = next(row for row in text.splitlines() if row.split()[:1] == ["mean_deflection"])
    assert f"{mc.mean_deflection:.4g} ± " in line and line.rstrip().endswith(" m")
    assert f"prediction: {mc.prediction_note}" in text
