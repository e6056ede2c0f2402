"""Benchmark: the exact-delay linearization of whole vehicles, and their Monte Carlo.

Run by hand:  python benchmarks/bench_vehicle.py
1. Linearization. The baseline runs the same fixed-point iteration (``linearization.vehicle``)
   but computes each strut's deflection and velocity variance as the frequency-domain integral
   ``∫ Σ_ij Y_i Y_j* e^(−j2πf(τ_i − τ_j)) S_ij(f) df`` (S_ij the road's PSD on one track, the
   coherence times it across), with Y from ``control.frequency_response`` of the equivalent
   vehicle (one call per evaluation) on a grid fine enough to follow the delay's oscillation
   (period 1/τ in f), and the trapezoidal rule. A half car (one track) and a full car (two
   tracks, the Löhe–Zehelein coherence of class C). Printed: our time, the baseline's, their
   ratio (> 1: we are faster) and the baseline's λ, k against ours.
   Then the corner closure (``closure="non-gaussian"``) of each against the Gaussian
   linearization with the same gas law, and the full car with BLAS threads free (no
   threadpoolctl limit) against one thread.
2. Monte Carlo. Trajectory-steps per second of the half car and the full car against the
   quarter car's in the same rounds, per degree of freedom (quarter car 2, half car 4, full car
   7): the median and the range over interleaved rounds. Then the same with OpenBLAS's threads
   left free, which ``one_blas_thread`` avoids.
"""

from __future__ import annotations

import contextlib
import timeit
import warnings

import control
import numpy as np

import suspension_tf as st
from suspension_tf.linearization import vehicle as vehicle_lin
from suspension_tf.simulation import simulate
from suspension_tf.simulation.vehicle import simulate_vehicle

ROAD = st.ISO8608Road("C", speed=20.0)
_exact = vehicle_lin._responses
# 0–20 Hz linear (step 1e-3 Hz: 200 points per period of a 0.2 s delay), a log tail to 2 kHz
_F = np.concatenate([np.linspace(1e-4, 20.0, 20_001)[:-1], np.geomspace(20.0, 2000.0, 2_001)])


def _responses_control(vehicle, road, lam, k, points=False, grid=None, pade_order=None,
                       tire=None):  # fmt: skip
    if points:  # the final report only: not part of the iteration being compared
        return _exact(vehicle, road, lam, k, points, grid, pade_order, tire)
    a, b, jac, _ = vehicle_lin._matrices(vehicle, lam, k, tire)
    c = np.vstack([np.hstack([jac, np.zeros_like(jac)]), np.hstack([np.zeros_like(jac), jac])])
    resp = control.frequency_response(control.ss(a, b, c, 0), 2.0 * np.pi * _F)
    h = np.asarray(resp.complex)  # (outputs, inputs, frequencies)
    taus = np.array(vehicle_lin._delays(vehicle, road))
    y = h * np.exp(-2j * np.pi * _F[None, None, :] * taus[None, :, None])
    sides = [w.side for w in vehicle.wheels]
    width = np.mean([a.track_width or 0.0 for a in vehicle.axles])
    cross = road.track_coherence(2.0 * np.pi * _F / road.speed, width)
    total = np.zeros((h.shape[0], _F.size))
    for i in range(len(sides)):
        for j in range(len(sides)):
            factor = 1.0 if sides[i] == sides[j] else cross
            total += factor * (y[:, i] * y[:, j].conj()).real
    var = np.trapezoid(total * road.temporal_psd(_F)[None, :], _F, axis=1)
    n = len(sides)
    return {}, [(float(var[i]), float(var[n + i])) for i in range(n)]


def half_car():
    strut = st.Strut.paper()
    return st.Vehicle(6500.0, 1.5e4, [st.Axle(1.8, 650.0, 7.8e5, strut),
                                       st.Axle(-2.2, 600.0, 7.0e5, strut)])  # fmt: skip


def full_car():
    strut = st.Strut.paper()
    return st.Vehicle(6500.0, 1.5e4, [st.Axle(1.8, 650.0, 7.8e5, strut, track_width=2.0),
                                       st.Axle(-2.2, 600.0, 7.0e5, strut, track_width=2.0)],
                      roll_inertia=3.5e3)  # fmt: skip


def _best(fn, number=3, repeat=5):
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def _linearization(name, car, aim):
    ours = st.linearize(car, ROAD)
    t_ours = _best(lambda: st.linearize(car, ROAD))
    vehicle_lin._responses = _responses_control
    try:
        theirs = st.linearize(car, ROAD)
        t_theirs = _best(lambda: st.linearize(car, ROAD), number=1, repeat=2)
    finally:
        vehicle_lin._responses = _exact
    err = max(abs(theirs.equivalent_stiffness[n] / ours.equivalent_stiffness[n] - 1.0)
              for n in car.wheel_names)  # fmt: skip
    err = max(err, *(abs(theirs.equivalent_damping[n] / ours.equivalent_damping[n] - 1.0)
                     for n in car.wheel_names))  # fmt: skip
    print(f"{name}, exact delay:   {t_ours * 1e3:8.2f} ms  (aim ≤ {aim} ms; "
          f"{ours.iterations} iterations)")  # fmt: skip
    print(f"  python-control freq. loop: {t_theirs * 1e3:8.1f} ms  ({_F.size} frequencies, "
          f"λ and k within {err:.1e} of ours)")  # fmt: skip
    print(f"  ratio baseline / ours:     {t_theirs / t_ours:8.1f}")


def _corner_closure(name, car):
    """The corner closure (``closure="non-gaussian"``) against the Gaussian linearization of
    the same vehicle with the same gas law (the exact one), in the same run."""
    t_g = _best(lambda: st.linearize(car, ROAD, spring="gaussian"), number=1)
    t_ng = _best(lambda: st.linearize(car, ROAD, closure="non-gaussian"), number=1)
    print(f"{name}, corner closure: {t_ng * 1e3:8.1f} ms; Gaussian (exact gas law) "
          f"{t_g * 1e3:6.1f} ms; ratio {t_ng / t_g:5.1f} (the quarter car's bar: 20)")  # fmt: skip


def _mc_rounds(rounds=5):
    """Per-DOF speed of the half and the full car over the quarter car's, in interleaved rounds
    (quarter, half, full, quarter: the quarter car's mean rate of the round is the baseline),
    so that the machine's slow phases fall on both sides of each ratio."""
    settings = dict(duration=30.0, transient=5.0, runs=16, seed=0)
    quarter, cars = st.HydropneumaticSuspension.paper(), (half_car(), full_car())
    shares, rates = [], []
    for _ in range(rounds):
        q0 = simulate(quarter, ROAD, **settings).steps_per_second
        v = [simulate_vehicle(car, ROAD, **settings).steps_per_second for car in cars]
        q = 0.5 * (q0 + simulate(quarter, ROAD, **settings).steps_per_second)
        rates.append((q, *v))
        shares.append((4 * v[0] / (2 * q), 7 * v[1] / (2 * q)))
    return np.array(rates), np.array(shares)


def _monte_carlo():
    warm = dict(duration=1.0, transient=0.1, runs=2)
    simulate(st.HydropneumaticSuspension.paper(), ROAD, **warm)
    simulate_vehicle(half_car(), ROAD, **warm)
    simulate_vehicle(full_car(), ROAD, **warm)
    from suspension_tf.simulation import monte_carlo, vehicle

    for label, free in (("BLAS on one thread (as shipped)", False),
                        ("BLAS threads left free", True)):  # fmt: skip
        saved = monte_carlo.one_blas_thread, vehicle.one_blas_thread
        if free:  # what one_blas_thread avoids: OpenBLAS's idle threads take the cores
            monte_carlo.one_blas_thread = vehicle.one_blas_thread = contextlib.nullcontext
        try:
            rates, shares = _mc_rounds()
        finally:
            monte_carlo.one_blas_thread, vehicle.one_blas_thread = saved
        med = np.median(rates, axis=0)
        print(f"Monte Carlo, {label}: median of {len(rates)} interleaved rounds")
        print(
            f"  quarter car {med[0]:.3g}, half car {med[1]:.3g}, full car {med[2]:.3g} "
            "trajectory-steps/s"
        )
        for j, name in enumerate(("half car", "full car")):
            lo, mid, hi = np.min(shares[:, j]), np.median(shares[:, j]), np.max(shares[:, j])
            print(
                f"  {name}: {mid:.2f} of the quarter car's speed per DOF "
                f"(rounds {lo:.2f}–{hi:.2f}; aim ≥ 0.5)"
            )


def _blas_threads():
    """The full car with OpenBLAS's threads left as they are (what threadpoolctl avoids)."""
    car = full_car()
    limited = _best(lambda: st.linearize(car, ROAD))
    original = vehicle_lin.one_blas_thread
    vehicle_lin.one_blas_thread = contextlib.nullcontext
    try:
        free = _best(lambda: st.linearize(car, ROAD))
    finally:
        vehicle_lin.one_blas_thread = original
    print(f"full car, BLAS on one thread: {limited * 1e3:7.1f} ms; threads left free: "
          f"{free * 1e3:7.1f} ms (ratio {free / limited:.2f})")  # fmt: skip


def main():
    warnings.simplefilter("ignore")
    _linearization("half car (one track)", half_car(), 20)
    _linearization("full car (Löhe–Zehelein C)", full_car(), 100)
    _corner_closure("half car (one track)", half_car())
    _corner_closure("full car (Löhe–Zehelein C)", full_car())
    _blas_threads()
    _monte_carlo()


if __name__ == "__main__":
    main()
