"""Benchmark: Monte Carlo trajectory-steps per second against scipy.integrate.solve_ivp.

Run by hand:  python benchmarks/bench_simulation.py
Both integrate the same nonlinear model (exact gas law, quadratic orifice damping, the paper's
defaults) on the same class C filtered road at dt = 1 ms. The baseline runs one trajectory at
a time with solve_ivp (RK45, max_step = dt, the road's exact samples interpolated linearly);
the figure compared is trajectory-steps of dt per second of wall time, measured in this run.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.integrate

import suspension_tf as st
from suspension_tf.road.realisation import road_profile
from suspension_tf.simulation import simulate


def solve_ivp_run(susp, road, duration, dt, seed):
    prof = road_profile(road, duration, dt, seed=seed)
    t_grid, zr = prof.time, prof.displacement
    m1, m2, kt = susp.unsprung_mass, susp.sprung_mass, susp.tire_stiffness
    r = susp.hydraulic_damping

    def rhs(t, x):
        zu, zs, vu, vs = x
        z2, v2 = zu - zs, vu - vs
        f = float(susp.spring_force(z2)) + r * v2 * abs(v2)
        road_now = np.interp(t, t_grid, zr)
        return [vu, vs, (kt * (road_now - zu) - f) / m1, f / m2]

    x0 = [zr[0], zr[0], 0.0, 0.0]
    sol = scipy.integrate.solve_ivp(rhs, (0.0, t_grid[-1]), x0, method="RK45", max_step=dt,
                                    t_eval=t_grid, rtol=1e-6, atol=1e-9)  # fmt: skip
    z2 = sol.y[0] - sol.y[1]
    return z2.std(), sol.t.size, sol.nfev


def main():
    susp = st.HydropneumaticSuspension.paper()
    road = st.ISO8608Road("C", speed=20.0)
    dt = 1e-3
    simulate(susp, road, duration=1.0, runs=2)  # compile / load the kernel cache
    best = 0.0
    for _ in range(3):
        mc = simulate(susp, road, duration=60.0, transient=5.0, runs=64, dt=dt, seed=1)
        best = max(best, mc.steps_per_second)
    print(f"suspension_tf.simulate (64 runs x 65 s, numba, 2 cores): {best:.3g} steps/s")

    duration = 5.0
    t0 = time.perf_counter()
    std, n, nfev = solve_ivp_run(susp, road, duration, dt, seed=1)
    t_base = time.perf_counter() - t0
    base = n / t_base
    print(f"scipy solve_ivp RK45, one run of {duration:g} s: {base:.3g} steps/s "
          f"({nfev} RHS evaluations, suspension deflection std {std * 1e3:.2f} mm)")  # fmt: skip
    print(f"ratio: {best / base:.0f}x")


if __name__ == "__main__":
    main()
