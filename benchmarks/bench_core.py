"""Benchmark: linearize() and the RMS of one linear system, against python-control.

Run by hand:  python benchmarks/bench_core.py
The baseline does the same computation through python-control: the same Newton iteration
(``linearization.fixed_point``) with its two variances from ``control.ss`` +
``control.norm(sys, 2)``
per output (the per-output H2 norm), measured in the same run. The printed figure is the
ratio baseline time / our time (> 1: we are faster).
"""

from __future__ import annotations

import math
import timeit
import warnings

import control
import numpy as np

import suspension_tf as st
from suspension_tf.linear.quarter_car import RESPONSES
from suspension_tf.linear.spectra import augmented_matrices
from suspension_tf.linearization import fixed_point


def _control_variances(m1, m2, kt, k, lam, intensity, cutoff):
    """deflection_variances through python-control, point by point."""
    var_z, var_v = np.empty(m1.size), np.empty(m1.size)
    for i in range(m1.size):
        car = st.QuarterCar(sprung_mass=m2[i], unsprung_mass=m1[i], tire_stiffness=kt[i],
                            stiffness=k[i], damping=lam[i])  # fmt: skip
        road = _ROAD[0]
        a, b, c = augmented_matrices(car, road)
        var_z[i] = float(control.norm(control.ss(a, b, c[1:2], 0), 2)) ** 2
        var_v[i] = float(control.norm(control.ss(a, b, c[2:3], 0), 2)) ** 2
    return var_z, var_v


_ROAD = [None]


def linearize_with_control(susp, road):
    orig = fixed_point.deflection_variances
    fixed_point.deflection_variances = _control_variances
    _ROAD[0] = road
    try:
        return st.linearize(susp, road)
    finally:
        fixed_point.deflection_variances = orig


def rms_with_control(car, road):
    a, b, c = augmented_matrices(car, road)
    return {
        name: float(control.norm(control.ss(a, b, c[i : i + 1], 0), 2))
        for i, name in enumerate(RESPONSES)
    }


def best(fn, number):
    return min(timeit.repeat(fn, number=number, repeat=7)) / number


def liftoff():
    """The series on three grid states: the paper's truck, unilateral tire, class E at 20 m/s
    (off the road about 12 % of the time), against the Gaussian closure on the same design,
    and against the same series with BLAS's threads left free (its spinning workers)."""
    import contextlib

    from suspension_tf.linearization import quarter_car_closure as qc

    susp = st.HydropneumaticSuspension.paper(tire_contact="unilateral")
    road = st.ISO8608Road("E", speed=20.0)
    t_gl = best(lambda: st.linearize(susp, road, spring="gaussian"), 5)
    t_dc = best(lambda: st.linearization.derived_closure(susp, road), 1)
    limited, qc.one_blas_thread = qc.one_blas_thread, contextlib.nullcontext  # threads free
    try:
        t_free = best(lambda: st.linearization.derived_closure(susp, road), 1)
    finally:
        qc.one_blas_thread = limited
    print(f"derived_closure, unilateral tire off the road (three grid states): {t_dc * 1e3:.0f} ms")
    print(f"  Gaussian closure, same design:                {t_gl * 1e3:8.1f} ms")
    print(f"  ratio derived/Gaussian closure (goal <= 20):  {t_dc / t_gl:8.1f}x")
    print(f"  ratio BLAS threads free/one thread:           {t_free / t_dc:8.1f}x")


def grid_led():
    """A design where order 8 has not settled and the grid-led series of order 14 is kept:
    lift-off development design 4 (docs/liftoff_grid.json: a heavy truck with an asymmetric
    orifice on class D at 23 m/s, the wheel off the road about 1 % of the time)."""
    susp = st.HydropneumaticSuspension(
        sprung_mass=3443.3, unsprung_mass=403.94, tire_stiffness=1.32644e6,
        piston_area=4.2399e-3, gas_volume=2.8856e-3, friction_force=240.66,
        compression_damping=78042.0, rebound_damping=244937.0, tire_contact="unilateral",
    )  # fmt: skip
    road = st.ISO8608Road("D", speed=22.898)
    from suspension_tf.linearization.hermite_tables import tables

    tables.cache_clear()
    t0 = timeit.default_timer()
    st.linearization.derived_closure(susp, road)  # the grid-led tables, built once
    t_first = timeit.default_timer() - t0
    t_gl = best(lambda: st.linearize(susp, road, spring="gaussian"), 5)
    t_8 = best(lambda: st.linearization.derived_closure(susp, road, order=8), 1)
    t_dc = best(lambda: st.linearization.derived_closure(susp, road), 1)
    family = st.linearization.derived_closure(susp, road).family
    print(f"derived_closure where order 8 has not settled ({family}): {t_dc * 1e3:.0f} ms")
    print(f"  order 8 alone:                                {t_8 * 1e3:8.1f} ms")
    print(f"  Gaussian closure, same design:                {t_gl * 1e3:8.1f} ms")
    print(f"  ratio derived/Gaussian closure (goal <= 20):  {t_dc / t_gl:8.1f}x")
    print(f"  ratio order 8 alone/Gaussian closure:         {t_8 / t_gl:8.1f}x")
    print(f"  first call of the process, tables built:      {t_first * 1e3:8.0f} ms "
          f"({t_first / t_gl:.0f}x the Gaussian closure)")  # fmt: skip


def refinement():
    """What a factorization of the series' matrix costs in refinement steps (one product and
    one pair of triangular solves), on one BLAS thread as the closure runs: the budget of
    ``quasi_moment._refinement_budget`` must stay below it."""
    import scipy.linalg

    from suspension_tf._threads import one_blas_thread
    from suspension_tf.linearization.quasi_moment import _refinement_budget

    rng = np.random.default_rng(0)
    with one_blas_thread():
        for n in (656, 1146, 1902):  # the series of order 8, and the grid-led ones of 12 and 14
            m, r = rng.random((n, n)) + n * np.eye(n), rng.random(n)
            lu = scipy.linalg.lu_factor(m)
            t_lu = best(lambda m=m: scipy.linalg.lu_factor(m, check_finite=False), 3)
            t_step = best(lambda m=m, r=r, lu=lu: scipy.linalg.lu_solve(lu, m @ r - r,
                                                                         check_finite=False),
                          20)  # fmt: skip
            print(f"factorization of {n} unknowns: {t_lu * 1e3:6.1f} ms, a refinement step "
                  f"{t_step * 1e3:5.2f} ms; ratio {t_lu / t_step:5.0f} steps (budget "
                  f"{_refinement_budget(n)})")  # fmt: skip


def main():
    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    susp = st.HydropneumaticSuspension.paper()
    road = st.ISO8608Road("C", speed=20.0)
    ours = st.linearize(susp, road)
    theirs = linearize_with_control(susp, road)
    assert math.isclose(ours.equivalent_stiffness, theirs.equivalent_stiffness, rel_tol=1e-9)
    t_ours = best(lambda: st.linearize(susp, road), 100)
    t_base = best(lambda: linearize_with_control(susp, road), 5)
    print(f"linearize (paper defaults, class C, filtered): {t_ours * 1e3:8.3f} ms")
    print(f"  same through python-control:                  {t_base * 1e3:8.3f} ms")
    print(f"  ratio baseline/ours:                          {t_base / t_ours:8.1f}x")
    # the non-Gaussian closure against the Gaussian one it starts from
    t_ng = best(lambda: st.linearize(susp, road, closure="fitted"), 50)
    t_gl = best(lambda: st.linearize(susp, road, spring="gaussian"), 50)
    print(f"linearize, closure='fitted' (gas law):        {t_ng * 1e3:8.3f} ms")
    print(f"  Gaussian closure, same spring:                {t_gl * 1e3:8.3f} ms")
    print(f"  ratio fitted/Gaussian (goal <= 10):           {t_ng / t_gl:8.1f}x")
    print(f"  ratio fitted/paper's Taylor method:           {t_ng / t_ours:8.1f}x")
    # the derived closures over the car's whole state: the bar is 20x
    dc = st.linearization.derived_closure
    t_dc = best(lambda: dc(susp, road), 1)
    print(f"derived_closure (quasi-moment, order 8):       {t_dc * 1e3:8.1f} ms")
    print(f"  ratio derived/Gaussian closure (goal <= 20):  {t_dc / t_gl:8.0f}x")
    t_lin = best(lambda: st.linearize(susp, road, closure="non-gaussian"), 5)
    print(f"linearize, closure='non-gaussian' (derived):  {t_lin * 1e3:8.1f} ms")
    print(f"  ratio derived/Gaussian closure (goal <= 20):  {t_lin / t_gl:8.1f}x")
    grid = {"hydraulic_damping": np.linspace(1.2e5, 2.6e5, 8), "road_class": ["C", "D"]}
    t_batch = best(lambda: st.sweep(grid, closure="non-gaussian"), 1) / 16
    t_gbatch = best(lambda: st.sweep(grid, spring="gaussian"), 5) / 16
    print(f"linearize_batch, closure='non-gaussian', per design: {t_batch * 1e3:6.1f} ms")
    print(
        f"  ratio against the Gaussian closure's single call: {t_batch / t_gl:8.1f}x "
        f"(its batch: {t_gbatch * 1e6:.0f} us per design)"
    )
    liftoff()
    grid_led()
    refinement()
    t_me = best(lambda: dc(susp, road, method="maximum-entropy"), 1)
    print(f"derived_closure (maximum entropy, order 4):    {t_me * 1e3:8.1f} ms")
    print(f"  ratio derived/Gaussian closure (goal <= 20):  {t_me / t_gl:8.0f}x")

    car = ours.car
    r1, r2 = st.rms_lyapunov(car, road), rms_with_control(car, road)
    assert all(math.isclose(r1[n], r2[n], rel_tol=1e-9) for n in RESPONSES)
    tb = best(lambda: rms_with_control(car, road), 20)
    for label, fn in (
        ("rms_lyapunov", lambda: st.rms_lyapunov(car, road)),
        ("rms_james", lambda: st.rms_james(car, road)),
        ("car_variances (closed form)", lambda: st.car_variances(
            car.unsprung_mass, car.sprung_mass, car.tire_stiffness, car.stiffness, car.damping,
            road.velocity_intensity, road.cutoff_angular_frequency, car.gravity)),
    ):  # fmt: skip
        t = best(fn, 200)
        print(f"{label} (5 outputs): {t * 1e6:8.1f} us; python-control norm per output: "
              f"{tb * 1e6:8.1f} us; ratio {tb / t:6.1f}x")  # fmt: skip
    print(f"numpy {np.__version__}, control {control.__version__}")


if __name__ == "__main__":
    main()
