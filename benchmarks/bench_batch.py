"""Benchmark: batched statistical linearization and vectorised RMS, against loops measured here.

Run by hand:  python benchmarks/bench_batch.py [--big]

* ``linearize_batch`` on 10^5 random road-vehicle designs (filtered road; Taylor and Gaussian
  spring): designs per second, and the ratio to a Python loop of scalar ``linearize`` over a
  subsample, timed in the same run.
* ``batch_rms`` on a 10^6-point (ξe, γ, μ) grid, white and filtered road: points per second,
  and the ratio to a loop of ``QuarterCar.rms`` (Lyapunov) over a subsample.
* ``--big``: a 10^7-design ``sweep``, with its peak memory (tracemalloc) and wall time.
"""

from __future__ import annotations

import sys
import time
import tracemalloc

import numpy as np

import suspension_tf as st
from suspension_tf.linearization.evaluation import SUSPENSION_FIELDS


def random_designs(n, seed=0):
    rng = np.random.default_rng(seed)
    m2 = rng.uniform(500.0, 8000.0, n)
    m1 = m2 / rng.uniform(3.0, 12.0, n)
    return {
        "sprung_mass": m2,
        "unsprung_mass": m1,
        "tire_stiffness": m1 * rng.uniform(30.0, 100.0, n) ** 2,
        "piston_area": rng.uniform(5e-3, 2e-2, n),
        "gas_volume": rng.uniform(1e-3, 5e-3, n),
        "hydraulic_damping": 10 ** rng.uniform(4.0, 6.0, n),
        "friction_force": rng.uniform(0.0, 800.0, n),
        "roughness": 10 ** rng.uniform(-5.0, -3.3, n),
        "speed": rng.uniform(5.0, 30.0, n),
    }


def best_of(fn, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def scalar_loop(params, idx, spring):
    fields = [f for f in SUSPENSION_FIELDS if f in params]
    t0 = time.perf_counter()
    for i in idx:
        susp = st.HydropneumaticSuspension(**{f: float(params[f][i]) for f in fields})
        road = st.ISO8608Road(roughness=float(params["roughness"][i]),
                              speed=float(params["speed"][i]))  # fmt: skip
        try:
            st.linearize(susp, road, spring=spring)
        except st.SuspensionTFError:
            pass
    return (time.perf_counter() - t0) / len(idx)


def main():
    import warnings

    warnings.simplefilter("ignore", st.SuspensionTFWarning)
    n = 100_000
    params = random_designs(n)
    sub = np.random.default_rng(1).choice(n, 300, replace=False)
    print(f"suspension_tf {st.__version__}, numpy {np.__version__}")
    for spring in ("taylor", "gaussian"):
        st.linearize_batch({k: v[:1000] for k, v in params.items()}, spring=spring)  # warm up
        t, res = best_of(lambda spring=spring: st.linearize_batch(params, spring=spring), 3)
        per_scalar = scalar_loop(params, sub, spring)
        rate = n / t
        print(f"linearize_batch, {spring} spring, filtered road: {rate:10.4g} designs/s "
              f"({int(res.failed.sum())} of {n} failed, max {res['iterations'].max()} "
              f"iterations)")  # fmt: skip
        print(f"  Python loop of linearize:                {1 / per_scalar:10.4g} designs/s "
              f"({per_scalar * 1e6:.0f} us each); ratio {rate * per_scalar:.0f}x")  # fmt: skip

    grid = dict(
        damping_ratio=np.linspace(0.05, 1.5, 100)[:, None, None],
        frequency_ratio=np.linspace(0.05, 0.6, 100)[None, :, None],
        mass_ratio=np.linspace(2.0, 15.0, 100)[None, None, :],
        tire_frequency=60.0,
    )
    for model in ("white", "filtered"):
        road = st.ISO8608Road("C", model=model)
        t, _ = best_of(lambda road=road: st.batch_rms(road, **grid), 5)
        cars = [st.QuarterCar.from_dimensionless(x, g, m, 60.0) for x, g, m in
                zip(np.linspace(0.05, 1.5, 200), np.linspace(0.05, 0.6, 200),
                    np.linspace(2, 15, 200))]  # fmt: skip
        t0 = time.perf_counter()
        for car in cars:
            car.rms(road)
        loop = (time.perf_counter() - t0) / len(cars)
        print(f"batch_rms, 10^6-point grid, {model:8s} road: {1e6 / t:10.4g} points/s; "
              f"QuarterCar.rms loop {1 / loop:.4g}/s; ratio {1e6 / t * loop:.0f}x")  # fmt: skip
    t, _ = best_of(lambda: st.batch_rms(st.ISO8608Road("C"), **{
        **grid, "damping_ratio": grid["damping_ratio"][:10]}, weighted=True), 3)  # fmt: skip
    print(f"batch_rms with the Wk-weighted acceleration, filtered road: {1e5 / t:10.4g} points/s")

    susp = st.HydropneumaticSuspension.paper()
    road = st.ISO8608Road("C")
    for spring in ("taylor", "gaussian"):
        st.linearize(susp, road, spring=spring)
        t, _ = best_of(lambda spring=spring: [st.linearize(susp, road, spring=spring)
                                              for _ in range(200)], 5)  # fmt: skip
        print(f"scalar linearize, paper's defaults, {spring} spring: {t / 200 * 1e6:8.1f} us")

    if "--big" in sys.argv:
        grid7 = {
            "hydraulic_damping": np.geomspace(3e4, 1e6, 100),
            "gas_volume": np.geomspace(1e-3, 5e-3, 100),
            "speed": np.linspace(5.0, 30.0, 100),
            "road_class": list("ABCDEFGHAB"),
        }
        tracemalloc.start()
        t0 = time.perf_counter()
        res = st.sweep(grid7, chunk_size=100_000)
        elapsed = time.perf_counter() - t0
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        result_bytes = sum(np.asarray(c).nbytes for c in res.columns.values())
        print(f"sweep of {len(res):.3g} designs: {elapsed:.1f} s ({len(res) / elapsed:.4g}/s), "
              f"peak traced memory {peak / 1e9:.2f} GB, of which the result columns "
              f"{result_bytes / 1e9:.2f} GB")  # fmt: skip


if __name__ == "__main__":
    main()
