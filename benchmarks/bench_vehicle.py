"""Benchmark: the exact-delay linearization of a half car, against python-control.

Run by hand:  python benchmarks/bench_vehicle.py
The baseline runs the same Newton iteration (``linearization.vehicle``) but computes each
strut's deflection and velocity variance as the frequency-domain integral
∫ |Σ_i H_i(j2πf) e^(−j2πf τ_i)|² G(f) df, with H from ``control.frequency_response`` of
the equivalent vehicle (one call per evaluation) on a grid fine enough to follow the delay's
oscillation (period 1/τ in f), and the trapezoidal rule. Both run in the same process; the
printed figure is baseline time / our time (> 1: we are faster), and the baseline's accuracy
against ours.
"""

from __future__ import annotations

import timeit
import warnings

import control
import numpy as np

import suspension_tf as st
from suspension_tf.linearization import vehicle as vehicle_lin

ROAD = st.ISO8608Road("C", speed=20.0)
_exact = vehicle_lin._responses
# 0–20 Hz linear (step 1e-3 Hz: 200 points per period of a 0.2 s delay), a log tail to 2 kHz
_F = np.concatenate([np.linspace(1e-4, 20.0, 20_001)[:-1], np.geomspace(20.0, 2000.0, 2_001)])


def _responses_control(vehicle, road, lam, k, points=False):
    if points:  # the final report only: not part of the iteration being compared
        return _exact(vehicle, road, lam, k, points)
    a, b, jac, _ = vehicle_lin._matrices(vehicle, lam, k)
    c = np.vstack([np.hstack([jac, np.zeros_like(jac)]), np.hstack([np.zeros_like(jac), jac])])
    sys = control.ss(a, b, c, 0)
    resp = control.frequency_response(sys, 2.0 * np.pi * _F)
    h = np.asarray(resp.complex)  # (outputs, inputs, frequencies)
    taus = np.array(
        [(vehicle.axles[0].position - ax.position) / road.speed for ax in vehicle.axles]
    )
    delayed = (h * np.exp(-2j * np.pi * _F[None, None, :] * taus[None, :, None])).sum(axis=1)
    g = road.temporal_psd(_F)
    var = np.trapezoid(np.abs(delayed) ** 2 * g[None, :], _F, axis=1)
    n_ax = len(vehicle.axles)
    return {}, [(float(var[i]), float(var[n_ax + i])) for i in range(n_ax)]


def half_car():
    strut = st.Strut.paper()
    return st.Vehicle(6500.0, 1.5e4, [st.Axle(1.8, 650.0, 7.8e5, strut),
                                       st.Axle(-2.2, 600.0, 7.0e5, strut)])  # fmt: skip


def _best(fn, number=3, repeat=5):
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def main():
    warnings.simplefilter("ignore")
    car = half_car()
    ours = st.linearize(car, ROAD)
    t_ours = _best(lambda: st.linearize(car, ROAD))
    vehicle_lin._responses = _responses_control
    try:
        theirs = st.linearize(car, ROAD)
        t_theirs = _best(lambda: st.linearize(car, ROAD), number=1, repeat=3)
    finally:
        vehicle_lin._responses = _exact
    err = max(abs(theirs.equivalent_stiffness[n] / ours.equivalent_stiffness[n] - 1.0)
              for n in car.wheel_names)  # fmt: skip
    err = max(err, *(abs(theirs.equivalent_damping[n] / ours.equivalent_damping[n] - 1.0)
                     for n in car.wheel_names))  # fmt: skip
    print(f"half car, exact delay:       {t_ours * 1e3:8.2f} ms  (aim ≤ 20 ms)")
    print(f"python-control freq. loop:   {t_theirs * 1e3:8.2f} ms  "
          f"({_F.size} frequencies, λ and k within {err:.1e} of ours)")  # fmt: skip
    print(f"ratio baseline / ours:       {t_theirs / t_ours:8.1f}")
    print(f"Newton steps: {ours.iterations}")


if __name__ == "__main__":
    main()
