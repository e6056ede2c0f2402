"""Benchmark: the IRI of a 100 km profile at 0.25 m, against a plain per-sample Python loop.

Run by hand:  python benchmarks/bench_roads.py
The baseline is the same recursion written the obvious way: one exact transition per sample
(the golden car's 4x4 transition matrix and its two input vectors, precomputed for the regular
spacing) in a Python loop, the rectified slope summed as it goes. Both run on the same profile
in the same run; the printed ratio is baseline time / our time (> 1: we are faster), and the
two IRIs must agree. Also: the ISO 8608 fit of the same profile.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.linalg

from suspension_tf.road import iri, synthetic_profile
from suspension_tf.road.iri import GOLDEN_CAR, INITIAL_LENGTH, golden_car_matrices


def loop_iri(x, y):
    """IRI (m/km) by a per-sample loop over the exact transitions (regular spacing)."""
    a, b, c = golden_car_matrices()
    v = GOLDEN_CAR["speed"]
    h = (x[1] - x[0]) / v
    m = np.zeros((6, 6))
    m[:4, :4], m[:4, 4], m[4, 5] = a, b, 1.0
    e = scipy.linalg.expm(m * h)
    phi, g0, g1 = e[:4, :4], e[:4, 4], e[:4, 5]
    y = y - y[0]
    slope = np.interp(x[0] + INITIAL_LENGTH, x, y) / INITIAL_LENGTH
    state = np.array([0.0, slope * v, 0.0, slope * v])
    total = 0.0
    for k in range(x.size - 1):
        rate = (y[k + 1] - y[k]) / h
        state = phi @ state + g0 * y[k] + g1 * rate
        total += abs(c @ state)
    return 1e3 * total / (x.size - 1) / v


def best_of(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def main():
    p = synthetic_profile(256e-6, 100_000.0, spacing=0.25, seed=1)
    x, y = p.distance, p.elevation
    print(f"profile: {p.length / 1e3:.0f} km at {p.spacing} m ({x.size} samples)")
    t_ours, ours = best_of(lambda: iri(x, y, segment_length=100.0), 5)
    t_loop, base = best_of(lambda: loop_iri(x, y), 1)
    print(f"suspension_tf.iri      {t_ours:8.3f} s   IRI {ours.iri:.6f} m/km (+ 1000 segments)")
    print(f"per-sample Python loop {t_loop:8.3f} s   IRI {base:.6f} m/km")
    print(f"ratio loop / ours: {t_loop / t_ours:.1f}x; IRIs agree to "
          f"{abs(ours.iri / base - 1):.1e}")  # fmt: skip
    t_fit, fit = best_of(lambda: p.fit_iso8608(), 3)
    print(f"ISO 8608 fit of the same profile: {t_fit:.3f} s (class {fit.road_class}, "
          f"w = {fit.waviness:.3f})")  # fmt: skip


if __name__ == "__main__":
    main()
