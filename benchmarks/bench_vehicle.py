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
   Then the full car with BLAS threads free (no threadpoolctl limit) against one thread.
2. Monte Carlo. Trajectory-steps per second of the half car and the full car against the
   quarter car's kernel in the same run, per degree of freedom (quarter car 2, half car 4,
   full car 7).
"""

from __future__ import annotations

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


def _responses_control(vehicle, road, lam, k, points=False, grid=None, pade_order=None):
    if points:  # the final report only: not part of the iteration being compared
        return _exact(vehicle, road, lam, k, points, grid, pade_order)
    a, b, jac, _ = vehicle_lin._matrices(vehicle, lam, k)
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


def _monte_carlo():
    warm = dict(duration=1.0, transient=0.1, runs=2)
    settings = dict(duration=60.0, transient=5.0, runs=16, seed=0)
    quarter = st.HydropneumaticSuspension.paper()
    simulate(quarter, ROAD, **warm)
    simulate_vehicle(half_car(), ROAD, **warm)
    simulate_vehicle(full_car(), ROAD, **warm)
    rate_q = max(simulate(quarter, ROAD, **settings).steps_per_second for _ in range(3))
    print(f"Monte Carlo, quarter car:    {rate_q:.3g} steps/s, {2 * rate_q:.3g} DOF-steps/s")
    for name, car, dof in (("half car", half_car(), 4), ("full car", full_car(), 7)):
        rate = max(simulate_vehicle(car, ROAD, **settings).steps_per_second for _ in range(3))
        share = dof * rate / (2 * rate_q)
        print(f"Monte Carlo, {name}:      {rate:.3g} steps/s, {dof * rate:.3g} DOF-steps/s: "
              f"{share:.2f} of the quarter car's per DOF (aim ≥ 0.5)")  # fmt: skip


def _blas_threads():
    """The full car with OpenBLAS's threads left as they are (what threadpoolctl avoids)."""
    import contextlib

    car = full_car()
    limited = _best(lambda: st.linearize(car, ROAD))
    original = vehicle_lin._one_blas_thread
    vehicle_lin._one_blas_thread = contextlib.nullcontext
    try:
        free = _best(lambda: st.linearize(car, ROAD))
    finally:
        vehicle_lin._one_blas_thread = original
    print(f"full car, BLAS on one thread: {limited * 1e3:7.1f} ms; threads left free: "
          f"{free * 1e3:7.1f} ms (ratio {free / limited:.2f})")  # fmt: skip


def main():
    warnings.simplefilter("ignore")
    _linearization("half car (one track)", half_car(), 20)
    _linearization("full car (Löhe–Zehelein C)", full_car(), 100)
    _blas_threads()
    _monte_carlo()


if __name__ == "__main__":
    main()
