"""Benchmark: linearize() and the RMS of one linear system, against python-control.

Run by hand:  python benchmarks/bench_core.py
The baseline does the same computation through python-control (control.ss + control.norm(sys, 2)
per output, the per-output H2 norm), measured in the same run; the printed figure is the ratio
baseline time / our time (> 1: we are faster).
"""

from __future__ import annotations

import math
import timeit

import control
import numpy as np

import suspension_tf as st
from suspension_tf import linearization as lin
from suspension_tf.quarter_car import RESPONSES
from suspension_tf.spectra import augmented_matrices


class _ControlModel(lin._Model):
    """The same fixed-point map, with its two standard deviations from python-control."""

    def stds(self, lam, k):
        s = self.s
        car = st.QuarterCar(
            sprung_mass=s.sprung_mass,
            unsprung_mass=s.unsprung_mass,
            tire_stiffness=s.tire_stiffness,
            stiffness=k,
            damping=lam,
            gravity=s.gravity,
        )
        a, b, c = augmented_matrices(car, self.road)
        sz = control.norm(control.ss(a, b, c[1:2], 0), 2)
        sv = control.norm(control.ss(a, b, c[2:3], 0), 2)
        return float(sz), float(sv)


def linearize_with_control(susp, road):
    orig = lin._Model
    lin._Model = _ControlModel
    try:
        return st.linearize(susp, road)
    finally:
        lin._Model = orig


def rms_with_control(car, road):
    a, b, c = augmented_matrices(car, road)
    return {
        name: float(control.norm(control.ss(a, b, c[i : i + 1], 0), 2))
        for i, name in enumerate(RESPONSES)
    }


def best(fn, number):
    return min(timeit.repeat(fn, number=number, repeat=7)) / number


def main():
    susp = st.HydropneumaticSuspension.paper()
    road = st.ISO8608Road("C", speed=20.0)
    ours = st.linearize(susp, road)
    theirs = linearize_with_control(susp, road)
    assert math.isclose(ours.equivalent_stiffness, theirs.equivalent_stiffness, rel_tol=1e-9)
    t_ours = best(lambda: st.linearize(susp, road), 50)
    t_base = best(lambda: linearize_with_control(susp, road), 5)
    print(f"linearize (paper defaults, class C, filtered): {t_ours * 1e3:8.3f} ms")
    print(f"  same through python-control:                  {t_base * 1e3:8.3f} ms")
    print(f"  ratio baseline/ours:                          {t_base / t_ours:8.1f}x")

    car = ours.car
    r1, r2 = st.rms_lyapunov(car, road), rms_with_control(car, road)
    assert all(math.isclose(r1[n], r2[n], rel_tol=1e-9) for n in RESPONSES)
    for label, fn in (
        ("rms_lyapunov", lambda: st.rms_lyapunov(car, road)),
        ("rms_james", lambda: st.rms_james(car, road)),
    ):
        t = best(fn, 200)
        tb = best(lambda: rms_with_control(car, road), 20)
        print(
            f"{label} (5 outputs): {t * 1e6:8.1f} us; python-control norm per output: "
            f"{tb * 1e6:8.1f} us; ratio {tb / t:6.1f}x"
        )
    print(f"numpy {np.__version__}, control {control.__version__}")


if __name__ == "__main__":
    main()
